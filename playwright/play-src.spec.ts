/**
 * `#/play?src=<URL>` (issue 9 §1): the shared creature view fetches a run
 * file or a genome file from another origin (the test's own HTTPS server) and
 * replays it; a run file's champion recomputes its stored fitness bit for
 * bit, a genome file is replayed on the `task=` it names. An oversized
 * file, a 404, a server without CORS headers and a genome file without its
 * task each give a message saying what happened and how to fix it, and the
 * page keeps working (a good file opens right after).
 */
import type { Page } from '@playwright/test';
import type { PlayHooks } from '../web/src/play/play-hooks';
import { expect, test } from './fixtures';
import { serveSrcFiles, type SrcFiles } from './src-server';

// The test server's certificate is self-signed.
test.use({ ignoreHTTPSErrors: true });

let files: SrcFiles;
test.beforeAll(async () => {
  files = await serveSrcFiles();
});
test.afterAll(async () => {
  await files.close();
});

const open = (page: Page, query: string): Promise<unknown> => page.goto(`./#/play?${query}`);
const src = (path: string): string => `src=${encodeURIComponent(`${files.origin}${path}`)}`;

test('a served run file opens its champion with the stored fitness bits', async ({ page }) => {
  await open(page, src('/cors/champion.run.json'));
  await expect(page.getByTestId('play-verdict')).toHaveAttribute('data-state', 'identical', { timeout: 60_000 });
  await expect(page.getByTestId('play-task')).toHaveText('quadbot-stand');
  await expect(page.getByTestId('play-generation')).toHaveText(String(files.champion.generation));
  expect(Number(await page.getByTestId('play-stored').textContent())).toBe(files.champion.fitness);
  expect(await page.evaluate(() => (window as { __play?: PlayHooks }).__play?.state)).toBe('shown');
  await expect(page.getByTestId('play-evolve')).toBeHidden();
});

test('a served genome file replays on the task the link names', async ({ page }) => {
  await open(page, `${src('/cors/champion.genome.json')}&task=quadbot-stand`);
  await expect(page.getByTestId('play-verdict')).toHaveAttribute('data-state', 'recomputed', { timeout: 60_000 });
  await expect(page.getByTestId('play-verdict')).toHaveText(/stores no fitness/);
  await expect(page.getByTestId('play-task')).toHaveText('quadbot-stand');
  await expect
    .poll(() => page.evaluate(() => (window as { __play?: PlayHooks }).__play?.scene?.content))
    .toBe('single');
});

/** What Chromium itself logs for the refused fetches this test makes on purpose (not the page's errors). */
const EXPECTED_NETWORK_NOISE = /blocked by CORS policy|the server responded with a status of 404|net::ERR_FAILED/;

test('files that cannot be read are explained and the page keeps working', async ({ page, browserProblems }) => {
  const cases: Array<[string, RegExp]> = [
    [src('/cors/big.run.json'), /more than 16\.0 MiB; the page reads at most 16\.0 MiB/],
    [src('/cors/missing.json'), /HTTP 404 .*no file at that address/],
    [
      src('/nocors/champion.run.json'),
      /does not allow other sites to read the file: it must send the header "Access-Control-Allow-Origin: \*"/,
    ],
    [src('/cors/champion.genome.json'), /is a genome file, which does not say its task: add &task=<name>/],
    [`${src('/cors/champion.genome.json')}&task=xor`, /task=xor is not a built-in task/],
  ];
  for (const [query, message] of cases) {
    await open(page, query);
    const problem = page.getByTestId('play-problem');
    await expect(problem, query).toBeVisible({ timeout: 30_000 });
    await expect(problem, query).toHaveText(message);
    await expect(page.getByTestId('play-verdict')).toBeHidden();
  }
  await open(page, src('/cors/champion.run.json'));
  await expect(page.getByTestId('play-verdict')).toHaveAttribute('data-state', 'identical', { timeout: 60_000 });
  const noise = browserProblems.filter((p) => EXPECTED_NETWORK_NOISE.test(p.text));
  expect(noise.length, 'the CORS refusal and the 404 are logged by the browser').toBeGreaterThanOrEqual(1);
  for (const p of noise) browserProblems.splice(browserProblems.indexOf(p), 1);
});
