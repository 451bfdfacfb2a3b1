/**
 * Vite configuration of the Creature Farm web app. The Vite root is `web/`
 * (index.html, src/, public/). `base: './'` keeps every URL relative, so the
 * built site can be hosted from any folder of any static server.
 *
 * Two builds:
 * - production (`vite build`, `npm run build`) → `web/dist/`: the app alone.
 *   `__TEST_BUILD__` is false, so the read-only test hooks (`window.__farm`,
 *   `window.__play`) and the render worker's probe messages are dead code the
 *   minifier drops; the benchmark page (web/bench/) is not an input.
 *   scripts/check-bundle.mjs checks that none of it is in the bundle.
 * - test (`vite build --mode test`) → `web/dist-test/`: the same app with the
 *   hooks and probes, plus the benchmark page `bench/index.html`. The browser
 *   tests (playwright.config.ts serves it with `vite preview --mode test`)
 *   and the browser benchmarks run against this one.
 */
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const webRoot = fileURLToPath(new URL('.', import.meta.url));
const page = (file: string): string => fileURLToPath(new URL(file, import.meta.url));

export default defineConfig(({ mode }) => {
  const testBuild = mode === 'test';
  return {
    root: webRoot,
    base: './',
    publicDir: 'public',
    define: { __TEST_BUILD__: JSON.stringify(testBuild) },
    build: {
      outDir: testBuild ? 'dist-test' : 'dist',
      emptyOutDir: true,
      target: 'es2022',
      // three.js alone is ~600 kB minified; the warning at 500 kB would fire
      // on every build once the playground lands without telling us anything.
      chunkSizeWarningLimit: 1500,
      rolldownOptions: {
        // bench/index.html is the browser benchmark's page (scripts/bench-browser.mjs):
        // in the test build only, linked from nowhere.
        input: { main: page('index.html'), ...(testBuild ? { bench: page('bench/index.html') } : {}) } as Record<
          string,
          string
        >,
      },
    },
    // Workers are module workers (`new Worker(url, { type: 'module' })`), so
    // they are bundled as ES modules too.
    worker: { format: 'es' as const },
    server: { port: 5173, host: 'localhost' },
    preview: { port: 4173, host: 'localhost' },
  };
});
