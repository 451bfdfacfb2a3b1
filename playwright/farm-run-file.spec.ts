/**
 * Download run / Open run (issue 9 §2): after 3 generations *Download run*
 * saves `quadbot-stand-seed3-gen2.run.json` (generation 2: its last
 * champion's, as every file name says); opening it (the file picker,
 * and a drop on the page — a DataTransfer dispatched in the page) continues
 * the run from generation 3, and its next generations have the same best
 * and mean fitness, bit for bit, as a run never interrupted (in a fresh
 * context). A drop a nested drop zone already handled is left alone; a
 * dropped `.genome.json` replays in the shared creature view.
 */
import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { firstEnv, openFarm, stepTo, uninterruptedHistory } from './farm-helpers';
import { expect, test } from './fixtures';
import { srcFixtures } from './src-server';

const QUERY = 'task=quadbot-stand&mode=turbo&pop=8&episode=1&seed=3';
/** Another page's parameters: opening the file must replace them by the file's own. */
const OTHER_QUERY = 'task=quadbot-stand&mode=turbo&pop=12&episode=2&seed=5';

/** Waits until the first environment continues the opened run at `generation`. */
async function continuesAt(page: Page, generation: number, runId: string): Promise<void> {
  await expect
    .poll(
      async () => {
        const e = await firstEnv(page);
        if (e.error) throw new Error(e.error);
        return e.runId !== runId && e.generation === generation && e.status === 'ready';
      },
      { timeout: 60_000 },
    )
    .toBe(true);
}

/**
 * Drops `text` as a file named `name` on the element with `testid` (a
 * DataTransfer made in the page). Says whether the drop was taken
 * (`prevented`) and whether the page began reading the file while the drop
 * was dispatched (`read`: the page's handler calls `file.text()` at once, so
 * a drop it left alone is known without waiting).
 */
async function dropFile(
  page: Page,
  testid: string,
  name: string,
  text: string,
): Promise<{ prevented: boolean; read: boolean }> {
  return page.evaluate(
    ([id, n, t]) => {
      const dt = new DataTransfer();
      dt.items.add(new File([t], n, { type: 'application/json' }));
      const target = document.querySelector(`[data-testid="${id}"]`);
      if (!target) throw new Error(`no element ${id}`);
      const event = new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true });
      const text = Blob.prototype.text;
      let read = false;
      Blob.prototype.text = function (this: Blob) {
        read = true;
        return text.call(this);
      };
      try {
        target.dispatchEvent(event);
      } finally {
        Blob.prototype.text = text;
      }
      return { prevented: event.defaultPrevented, read };
    },
    [testid, name, text] as const,
  );
}

test('a downloaded run opens by picker and by drop and continues exactly', async ({ page, browser }) => {
  test.setTimeout(240_000);
  const uninterrupted = await uninterruptedHistory(browser, QUERY, 5);

  await openFarm(page, QUERY);
  await stepTo(page, 3);
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('farm-download-run').click()]);
  expect(download.suggestedFilename()).toBe('quadbot-stand-seed3-gen2.run.json');
  const text = readFileSync(await download.path(), 'utf8');
  expect(JSON.parse(text)).toMatchObject({
    format: 'creature-farm/run',
    task: 'quadbot-stand',
    seed: 3,
    generations: 3,
  });
  await expect(page.getByTestId('farm-share-note')).toHaveText(/Downloaded quadbot-stand-seed3-gen2\.run\.json/);

  // The file picker, in a fresh page whose own run parameters differ from the file's.
  await page.goto('about:blank');
  await openFarm(page, OTHER_QUERY);
  let runId = (await firstEnv(page)).runId;
  await page.getByTestId('farm-open-run-input').setInputFiles({
    name: 'quadbot-stand-seed3-gen2.run.json',
    mimeType: 'application/json',
    buffer: Buffer.from(text),
  });
  await continuesAt(page, 3, runId);
  // The parameters panel shows what the file runs with, not the page's defaults.
  const runField = (name: string) =>
    page.getByTestId('farm-gui').locator('.lil-controller').filter({ hasText: name }).locator('input').first();
  await expect(runField('population')).toHaveValue('8');
  await expect(runField('episode')).toHaveValue('1');
  await expect(page.getByTestId('farm-params-note')).not.toHaveText(/Run parameters changed/);
  const opened = (await firstEnv(page)).history;
  expect(opened.generations).toEqual([0, 1, 2]);
  expect(opened.best).toEqual(uninterrupted.best.slice(0, 3));
  expect(opened.mean).toEqual(uninterrupted.mean.slice(0, 3));
  await stepTo(page, 5);
  const continued = (await firstEnv(page)).history;
  expect(continued.generations).toEqual(uninterrupted.generations);
  expect(continued.best).toEqual(uninterrupted.best);
  expect(continued.mean).toEqual(uninterrupted.mean);

  // Drag and drop, anywhere on the page.
  await page.reload();
  await openFarm(page, QUERY);
  runId = (await firstEnv(page)).runId;
  // A nested zone that handles the drop itself keeps the page's handler out.
  await page.evaluate(() =>
    document.querySelector('[data-testid="farm-take-home"]')?.addEventListener('drop', (e) => e.preventDefault()),
  );
  expect(await dropFile(page, 'farm-take-home', 'quadbot-stand-seed3-gen2.run.json', text)).toEqual({
    prevented: true,
    read: false,
  });
  expect((await firstEnv(page)).runId).toBe(runId);
  expect(await dropFile(page, 'scene-canvas', 'quadbot-stand-seed3-gen2.run.json', text)).toEqual({
    prevented: true,
    read: true,
  });
  await continuesAt(page, 3, runId);
  await stepTo(page, 4);
  const dropped = (await firstEnv(page)).history;
  expect(dropped.best).toEqual(uninterrupted.best.slice(0, 4));
  expect(dropped.mean).toEqual(uninterrupted.mean.slice(0, 4));
});

test('a file that is not a run is refused with a message and the farm goes on', async ({ page }) => {
  await openFarm(page, QUERY);
  await page.getByTestId('farm-open-run-input').setInputFiles({
    name: 'broken.run.json',
    mimeType: 'application/json',
    buffer: Buffer.from('{"format":"creature-farm/run","task":"quadbot-stand","version":2,"seed":1}'),
  });
  // The engine reads the rest: the error names the file's problem.
  await expect(page.getByTestId('error-banner')).toBeVisible({ timeout: 30_000 });
  await expect(page.getByTestId('error-message')).toHaveText(/run\.json/);
  await page.getByTestId('farm-reset').click();
  await stepTo(page, 1);
  expect((await dropFile(page, 'scene-canvas', 'notes.txt', 'hello')).prevented).toBe(true);
  await expect(page.getByTestId('error-message')).toHaveText(/drop a \.run\.json/);
});

test('a genome file dropped on the farm replays in the shared creature view', async ({ page }) => {
  const { genomeJson } = await srcFixtures();
  await openFarm(page, QUERY);
  expect((await dropFile(page, 'scene-canvas', 'champion.genome.json', genomeJson)).prevented).toBe(true);
  await expect(page.getByTestId('play-verdict')).toHaveAttribute('data-state', 'recomputed', { timeout: 60_000 });
  await expect(page.getByTestId('play-task')).toHaveText('quadbot-stand');
  expect(page.url()).toMatch(/#\/play\?src=blob%3A.*&task=quadbot-stand$/);
});
