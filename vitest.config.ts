/**
 * Unit tests (Vitest) of the TypeScript modules and the build scripts'
 * helpers. They run in Node: modules under test are kept free of DOM
 * rendering; what needs a browser is tested with Playwright (playwright/).
 */
import { defineConfig } from 'vitest/config';

export default defineConfig({
  // The modules' test-only code (render probes, test hooks; web/src/test-build.d.ts) is tested too.
  define: { __TEST_BUILD__: 'true' },
  test: {
    include: ['tests/**/*.test.ts'],
    environment: 'node',
    // The build scripts' tests spawn nothing heavy; 10 s catches a hang.
    testTimeout: 10_000,
  },
});
