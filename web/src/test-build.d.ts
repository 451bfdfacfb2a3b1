/**
 * `__TEST_BUILD__` is replaced at build time (web/vite.config.ts `define`;
 * vitest.config.ts sets it too): true in the test build (`vite build --mode
 * test`), false in production, where every `if (__TEST_BUILD__)` branch (the
 * test hooks, the render probes) is dropped by the minifier.
 */
declare const __TEST_BUILD__: boolean;
