/**
 * Browsers without OffscreenCanvas (older Safari) draw the 3D view on the
 * page instead of in the render worker, behind the same interface: with
 * `transferControlToOffscreen` removed, the farm still draws the replaying
 * champion and the camera still orbits.
 */
import { expect, test } from './fixtures';
import { openFarm, shownGeneration } from './farm-helpers';

test('the 3D view falls back to the page without OffscreenCanvas', async ({ page }) => {
  await page.addInitScript(() => {
    delete (HTMLCanvasElement.prototype as { transferControlToOffscreen?: unknown }).transferControlToOffscreen;
  });
  await openFarm(page, 'task=quadbot-stand&mode=turbo&pop=6&episode=1&start=1');
  await expect.poll(() => shownGeneration(page), { timeout: 60_000 }).toBeGreaterThanOrEqual(2);
  expect(page.workers().some((w) => /render\.worker/.test(w.url()))).toBe(false);
  await expect.poll(() => page.evaluate(() => window.__farm?.scene.content)).toBe('single');
  const frames = await page.evaluate(() => window.__farm?.scene.framesRendered ?? 0);
  await expect.poll(() => page.evaluate(() => window.__farm?.scene.framesRendered ?? 0)).toBeGreaterThan(frames + 5);
  expect(await page.evaluate(() => window.__farm?.probe(1))).toHaveLength(1);
});
