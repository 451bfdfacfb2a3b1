/**
 * The shared fixture of every browser test: it records console errors (of
 * the page and of its Web Workers) and uncaught page errors, and fails the
 * test after its body if there was any, listing them. Tests import `test`
 * and `expect` from here instead of from @playwright/test.
 */
import { test as base, expect, type ConsoleMessage, type Page } from '@playwright/test';

/** One problem seen in the browser while a test ran. */
export interface BrowserProblem {
  kind: 'console.error' | 'pageerror' | 'worker console.error' | 'crash';
  text: string;
}

function describe(msg: ConsoleMessage): string {
  const loc = msg.location();
  const where = loc.url ? ` (${loc.url}:${loc.lineNumber}:${loc.columnNumber})` : '';
  return `${msg.text()}${where}`;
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
    if (msg.type() === 'error') add({ kind: msg.worker() ? 'worker console.error' : 'console.error', text: describe(msg) });
  });
  page.on('pageerror', (err) => add({ kind: 'pageerror', text: err.stack ?? err.message }));
  page.on('crash', () => add({ kind: 'crash', text: 'the page crashed' }));
  page.on('worker', (worker) => {
    worker.on('console', (msg) => {
      if (msg.type() === 'error') add({ kind: 'worker console.error', text: describe(msg) });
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
