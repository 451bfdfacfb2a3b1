/**
 * Share on the farm → the link opened in a fresh page: the champion replays
 * in the shared creature view and the fitness recomputed there has the
 * stored bits. The clipboard is granted, so the copied link is the one read
 * back (the read-only field shows the same text and its length).
 */
import type { PlayHooks } from '../web/src/play/play-hooks';
import { expect, test, watchBrowserProblems } from './fixtures';
import { openFarm } from './farm-helpers';

test('Share copies a link that replays the champion with identical bits', async ({ page, context, browser }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await openFarm(page, 'task=quadbot-stand&mode=turbo&pop=8&episode=1&start=1');
  await expect(page.getByTestId('farm-share')).toBeEnabled({ timeout: 90_000 });
  await page.getByTestId('farm-share').click();
  await expect(page.getByTestId('farm-share-note')).toHaveText(/characters/, { timeout: 30_000 });
  const link = await page.getByTestId('farm-share-link').inputValue();
  expect(link).toMatch(/#\/play\?c=[A-Za-z0-9_-]+$/);
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(link);
  console.log(`share link: ${link.length} characters`);

  const fresh = await browser.newPage();
  const freshProblems = watchBrowserProblems(fresh);
  try {
    await fresh.goto(link);
    await expect(fresh.getByTestId('play-verdict')).toHaveText(/identical bits/, { timeout: 60_000 });
    await expect(fresh.getByTestId('play-verdict')).toHaveAttribute('data-state', 'identical');
    await expect(fresh.getByTestId('play-task')).toHaveText('quadbot-stand');
    expect(await fresh.getByTestId('play-stored').textContent()).toBe(
      await fresh.getByTestId('play-recomputed').textContent(),
    );
    await expect
      .poll(() => fresh.evaluate(() => (window as { __play?: PlayHooks }).__play?.scene?.content))
      .toBe('single');
    await expect(fresh.getByTestId('scene-caption')).toHaveText(/replay/);
    await expect(fresh.getByTestId('play-problem')).toBeHidden();
    expect(freshProblems, 'console errors in the fresh page').toEqual([]);
  } finally {
    await fresh.close();
  }
});
