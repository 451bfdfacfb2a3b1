/**
 * The shared fixture of every browser test: it records console errors and
 * warnings (of the page and of its Web Workers) and uncaught page errors,
 * and fails the test after its body if there was any, listing them. Tests
 * import `test` and `expect` from here instead of from @playwright/test.
 *
 * One kind of warning is not the page's: Chromium's software GL prints
 * "GL Driver Message … GPU stall due to ReadPixels" when the test itself
 * reads the canvas back for a screenshot; those are ignored.
 */
import { test as base, expect, type ConsoleMessage, type Page } from '@playwright/test';

/** One problem seen in the browser while a test ran. */
export interface BrowserProblem {
  kind: 'console.error' | 'console.warning' | 'pageerror' | 'worker console.error' | 'worker console.warning' | 'crash';
  text: string;
}

function describe(msg: ConsoleMessage): string {
  const loc = msg.location();
  const where = loc.url ? ` (${loc.url}:${loc.lineNumber}:${loc.columnNumber})` : '';
  return `${msg.text()}${where}`;
}

/** Messages Chromium itself prints about its software GL, not the page's doing. */
function isBrowserNoise(text: string): boolean {
  return /GL Driver Message|GPU stall due to ReadPixels/.test(text);
}

/** Starts recording problems on `page`; returns the live list. */
export function watchBrowserProblems(page: Page): BrowserProblem[] {
  const problems: BrowserProblem[] = [];
  const seen = new Set<string>();
  const add = (p: BrowserProblem): void => {
    const key = p.text;
    if (!seen.has(key)) {
      seen.add(key);
      problems.push(p);
    }
  };
  page.on('console', (msg) => {
    if (msg.type() === 'error')
      add({ kind: msg.worker() ? 'worker console.error' : 'console.error', text: describe(msg) });
    if (msg.type() === 'warning' && !isBrowserNoise(msg.text()))
      add({ kind: msg.worker() ? 'worker console.warning' : 'console.warning', text: describe(msg) });
  });
  page.on('pageerror', (err) => add({ kind: 'pageerror', text: err.stack ?? err.message }));
  page.on('crash', () => add({ kind: 'crash', text: 'the page crashed' }));
  page.on('worker', (worker) => {
    worker.on('console', (msg) => {
      if (msg.type() === 'error') add({ kind: 'worker console.error', text: describe(msg) });
      if (msg.type() === 'warning' && !isBrowserNoise(msg.text()))
        add({ kind: 'worker console.warning', text: describe(msg) });
    });
  });
  return problems;
}

export const test = base.extend<{ browserProblems: BrowserProblem[] }>({
  browserProblems: [
    async ({ page }, use) => {
      const problems = watchBrowserProblems(page);
      await use(problems);
      expect(problems, 'console errors or page errors during the test').toEqual([]);
    },
    { auto: true },
  ],
});

export { expect };
