/**
 * Browser tests: Debian's Chromium (/usr/bin/chromium, installed by
 * `scripts/setup.mjs --test`) against the test build in web/dist-test (the
 * production build plus the read-only test hooks and render probes, see
 * web/vite.config.ts), served by `vite preview --mode test`. Playwright's own
 * browser download cannot work on our machines, so `playwright install` is
 * never needed nor called.
 *
 * `npm test` builds web/dist-test before this runs; `npm run test:browser`
 * does too (`npm run build:test` alone).
 */
import { defineConfig } from '@playwright/test';

/**
 * Not 4173, so a running `npm start` is never mistaken for the test server;
 * `PLAYWRIGHT_PORT` moves it, so two checkouts can run their browser tests side by side.
 */
const PORT = Number(process.env.PLAYWRIGHT_PORT ?? 4174);
const isCI = Boolean(process.env.CI);

export default defineConfig({
  testDir: 'playwright',
  testMatch: '**/*.spec.ts',
  // Evolution is CPU heavy and the machines have 2 cores: one test at a time
  // keeps timings stable.
  workers: 1,
  fullyParallel: false,
  forbidOnly: isCI,
  retries: 0,
  timeout: 120_000,
  expect: { timeout: 15_000 },
  reporter: isCI ? [['list']] : [['list'], ['html', { open: 'never', outputFolder: 'playwright-report' }]],
  outputDir: 'test-results',
  use: {
    baseURL: `http://localhost:${PORT}/`,
    browserName: 'chromium',
    headless: true,
    trace: 'retain-on-failure',
    screenshot: 'only-on-failure',
    launchOptions: {
      executablePath: '/usr/bin/chromium',
      args: [
        '--no-sandbox',
        '--disable-background-networking',
        '--disable-component-update',
        '--disable-sync',
        '--no-first-run',
      ],
    },
  },
  webServer: {
    command: `node node_modules/vite/bin/vite.js preview --config web/vite.config.ts --mode test --port ${PORT} --strictPort --bypass-lock`,
    url: `http://localhost:${PORT}/`,
    reuseExistingServer: !isCI,
    timeout: 60_000,
    stdout: 'ignore',
    stderr: 'pipe',
  },
});
