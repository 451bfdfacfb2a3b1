/**
 * Pause holds the generation counter (the champion keeps replaying, so the
 * page is demonstrably alive while the counter stands still); resume moves
 * it again. Space is the shortcut for both. In turbo the generation under
 * way runs to its end first ("Pausing…"); "Paused" means the counter holds.
 */
import { expect, test } from './fixtures';
import { firstEnv, openFarm, shownGeneration } from './farm-helpers';

test('pause holds the generation, resume continues', async ({ page }) => {
  await openFarm(page, 'task=quadbot-stand&mode=turbo&pop=8&episode=1&start=1');
  await expect.poll(() => shownGeneration(page), { timeout: 60_000 }).toBeGreaterThanOrEqual(2);

  await page.getByTestId('farm-start').click();
  await expect(page.getByTestId('farm-status')).toHaveText('Paused', { timeout: 30_000 });
  await expect(page.getByTestId('farm-start')).toHaveText('Resume');
  await expect(page.getByTestId('farm-step')).toBeEnabled();
  const held = await shownGeneration(page);
  expect((await firstEnv(page)).generation).toBe(held);

  // While paused, let the replay draw a good many frames (about two seconds of it).
  const frames0 = await page.evaluate(() => window.__farm?.scene.framesRendered ?? 0);
  await expect
    .poll(() => page.evaluate(() => window.__farm?.scene.framesRendered ?? 0), { timeout: 30_000 })
    .toBeGreaterThan(frames0 + 60);
  expect(await shownGeneration(page)).toBe(held);
  expect((await firstEnv(page)).generation).toBe(held);

  // Step runs exactly one generation and stays paused.
  await page.getByTestId('farm-step').click();
  await expect.poll(() => shownGeneration(page), { timeout: 30_000 }).toBe(held + 1);
  await expect(page.getByTestId('farm-status')).toHaveText('Paused');

  // Space resumes (focus away from the buttons, so it is the page's shortcut).
  await page.getByTestId('scene-canvas').click();
  await page.keyboard.press(' ');
  await expect(page.getByTestId('farm-status')).toHaveText('Evolving');
  await expect.poll(() => shownGeneration(page), { timeout: 60_000 }).toBeGreaterThan(held + 2);
});
