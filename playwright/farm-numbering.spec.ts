/**
 * One numbering of generations (issue 19 §4): generations count from 0, so
 * after 3 the Generations tile says 3 and everything about the last
 * champion says "champion of generation 2 (3 evaluated)" — the replay's
 * caption, the gait table, Share's note, the shared view's caption — and
 * every file about it carries 2: the animation `quadbot-stand-gen2.glb`,
 * the run `quadbot-stand-seed3-gen2.run.json`, the shared view's genome
 * `quadbot-stand-gen2.genome.json`.
 */
import type { PlayHooks } from '../web/src/play/play-hooks';
import { openFarm, shownGeneration, stepTo } from './farm-helpers';
import { expect, test, watchBrowserProblems } from './fixtures';

const CHAMPION = 'champion of generation 2 (3 evaluated)';
/** CHAMPION inside a regular expression. */
const CHAMPION_RE = CHAMPION.replace(/[()]/g, '\\$&');

test('the tile, the captions, the notes and the file names agree on the champion’s generation', async ({
  page,
  context,
  browser,
}) => {
  test.setTimeout(180_000);
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await openFarm(page, 'task=quadbot-stand&mode=turbo&pop=8&episode=1&seed=3');
  await stepTo(page, 3);
  expect(await shownGeneration(page)).toBe(3);
  await expect(page.locator('.stat', { has: page.getByTestId('farm-generation') })).toContainText(
    'Generations evaluated',
  );
  await expect(page.getByTestId('scene-caption')).toHaveText(`Replay of the ${CHAMPION}`, { timeout: 30_000 });
  await expect(page.getByTestId('farm-gait-caption')).toHaveText(CHAMPION);

  const note = page.getByTestId('farm-share-note');
  const [animation] = await Promise.all([page.waitForEvent('download'), page.getByTestId('farm-export').click()]);
  expect(animation.suggestedFilename()).toBe('quadbot-stand-gen2.glb');
  await expect(note).toHaveText(
    new RegExp(
      `^Downloaded quadbot-stand-gen2\\.glb, the ${CHAMPION_RE} \\(\\d+ bytes\\): the whole episode \\([\\d.]+ s\\); the root's travel is on the root bone\\.$`,
    ),
  );

  const [run] = await Promise.all([page.waitForEvent('download'), page.getByTestId('farm-download-run').click()]);
  expect(run.suggestedFilename()).toBe('quadbot-stand-seed3-gen2.run.json');
  await expect(note).toContainText(`up to the ${CHAMPION}: Open run continues it here at generation 3`);

  await page.getByTestId('farm-share').click();
  await expect(note).toHaveText(new RegExp(`— ${CHAMPION_RE}, \\d+ characters\\.$`), { timeout: 30_000 });
  const link = await page.getByTestId('farm-share-link').inputValue();

  const shared = await browser.newPage();
  const problems = watchBrowserProblems(shared);
  try {
    await shared.goto(link);
    await expect
      .poll(() => shared.evaluate(() => (window as { __play?: PlayHooks }).__play?.state), { timeout: 60_000 })
      .toBe('shown');
    await expect(shared.getByTestId('play-generation')).toHaveText('2');
    await expect(shared.getByTestId('scene-caption')).toHaveText(
      new RegExp(`^quadbot-stand · ${CHAMPION_RE} · physics replay`),
    );
    await expect(shared.getByTestId('play-status')).toHaveText(`The ${CHAMPION}, run seed 3.`);
    const [genome] = await Promise.all([shared.waitForEvent('download'), shared.getByTestId('play-download').click()]);
    expect(genome.suggestedFilename()).toBe('quadbot-stand-gen2.genome.json');
    expect(problems, 'console errors in the shared view').toEqual([]);
  } finally {
    await shared.close();
  }
});
