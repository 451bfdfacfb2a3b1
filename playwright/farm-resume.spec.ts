/**
 * Resume after reload (issue 9 §3): a run evolved to generation 5 is saved
 * in IndexedDB after every generation; after a reload the farm offers
 * "Resume run (quadbot-stand, generation 5)", and continuing to generation
 * 8 gives the same per-generation best and mean fitness, bit for bit, as a
 * run of 8 generations that was never interrupted (run in a fresh browser
 * context, so it shares no storage). Saved runs can be deleted.
 */
import type { Page } from '@playwright/test';
import { envStates, firstEnv, openFarm, shownGeneration, stepTo, uninterruptedHistory } from './farm-helpers';
import { expect, test, watchBrowserProblems } from './fixtures';

const QUERY = 'task=quadbot-stand&mode=turbo&pop=8&episode=1&seed=3';

async function historyOf(page: Page): Promise<{ generations: number[]; best: number[]; mean: number[] }> {
  return (await firstEnv(page)).history;
}

test('a reloaded page resumes the saved run and continues exactly as an uninterrupted one', async ({
  page,
  browser,
}) => {
  test.setTimeout(240_000);
  const uninterrupted = await uninterruptedHistory(browser, QUERY, 8);
  expect(uninterrupted.generations).toEqual([0, 1, 2, 3, 4, 5, 6, 7]);

  await openFarm(page, QUERY);
  await expect(page.getByTestId('farm-saved-card')).toHaveAttribute('data-count', '0');
  await stepTo(page, 5);
  // Saved after the fifth generation: the note names it.
  await expect(page.getByTestId('farm-saved-note')).toHaveAttribute('data-generation', '5');
  const savedId = (await firstEnv(page)).runId;
  await expect(page.getByTestId('farm-saved-note')).toHaveAttribute('data-run', savedId);

  await page.reload();
  await openFarm(page, QUERY);
  const resume = page.getByTestId('farm-resume-run');
  await expect(resume).toHaveCount(1);
  await expect(resume).toHaveText('Resume run (quadbot-stand, generation 5)');
  await resume.click();
  await expect
    .poll(
      async () => {
        const e = await firstEnv(page);
        return e.runId === savedId && e.generation === 5 && e.status === 'ready';
      },
      { timeout: 60_000 },
    )
    .toBe(true);
  expect(await shownGeneration(page)).toBe(5);
  // The charts show the saved past: generations 0-4 as they were.
  const past = await historyOf(page);
  expect(past.generations).toEqual([0, 1, 2, 3, 4]);
  expect(past.best).toEqual(uninterrupted.best.slice(0, 5));
  expect(past.mean).toEqual(uninterrupted.mean.slice(0, 5));
  // The resumed run is live here, so it is no longer offered.
  await expect(resume).toHaveCount(0);

  await stepTo(page, 8);
  const resumed = await historyOf(page);
  expect(resumed.generations).toEqual(uninterrupted.generations);
  expect(resumed.best).toEqual(uninterrupted.best);
  expect(resumed.mean).toEqual(uninterrupted.mean);
  expect((await envStates(page)).length).toBe(1);
  await expect(page.getByTestId('farm-saved-note')).toHaveAttribute('data-generation', '8');

  // A later visit offers it at generation 8; Delete removes it for good.
  await page.reload();
  await openFarm(page, QUERY);
  await expect(resume).toHaveText('Resume run (quadbot-stand, generation 8)');
  await page.getByTestId('farm-delete-run').click();
  await expect(resume).toHaveCount(0);
  await page.reload();
  await openFarm(page, QUERY);
  await expect(page.getByTestId('farm-saved-card')).toHaveAttribute('data-count', '0');
});

test('storage that is full or missing is said in the status line and evolution goes on', async ({ page, browser }) => {
  // Full: every put is refused the way a browser over its quota refuses it.
  await page.addInitScript(() => {
    IDBObjectStore.prototype.put = function put(): IDBRequest {
      throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    };
  });
  await openFarm(page, QUERY);
  await stepTo(page, 2);
  await expect(page.getByTestId('farm-saved-note')).toHaveText(/Generation 2 was not saved: .*full.*Evolution goes on/);
  await expect(page.getByTestId('farm-saved-note')).toHaveAttribute('data-state', 'error');
  expect((await firstEnv(page)).generationsDone).toBe(2);

  // Missing (as in some private modes): no IndexedDB at all.
  const other = await browser.newContext();
  const bare = await other.newPage();
  const problems = watchBrowserProblems(bare);
  await bare.addInitScript(() => {
    Object.defineProperty(window, 'indexedDB', { value: undefined });
  });
  await openFarm(bare, QUERY);
  await expect(bare.getByTestId('farm-saved-note')).toHaveText(
    /Runs are not saved: this browser has no IndexedDB\. Evolution goes on\./,
  );
  await stepTo(bare, 1);
  expect((await firstEnv(bare)).generationsDone).toBe(1);
  expect(problems).toEqual([]);
  await other.close();
});
