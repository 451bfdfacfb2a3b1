/**
 * The farm page loads without console errors or warnings, the WASM module
 * compiles, the first environment becomes ready, and the 3D view shows a
 * rendered scene (sky, ground, grid): the canvas screenshot is far from one
 * flat colour. Dragging on the view turns the orbit camera (the events reach
 * the render worker): the picture changes while nothing else moves.
 */
import { expect, test } from './fixtures';
import { openFarm } from './farm-helpers';
import { decodePng, luminanceStats } from './png';

test('the farm loads and renders a scene', async ({ page }) => {
  const wasm = page.waitForResponse((r) => r.url().endsWith('.wasm'));
  await openFarm(page, 'task=quadbot-stand&pop=6&episode=1');
  const response = await wasm;
  expect(response.headers()['content-type']).toContain('application/wasm');
  await expect(page).toHaveTitle(/Creature farm · Creature Farm/);
  await expect(page.getByTestId('farm-status')).toHaveText('Ready');
  await expect(page.getByTestId('scene-overlay')).toBeHidden();
  await expect(page.getByTestId('error-banner')).toBeHidden();
  await expect(page.getByTestId('farm-task')).toHaveValue('quadbot-stand');
  // The evaluator of the task file is in the editor and valid.
  await expect(page.getByTestId('evaluator-input')).toHaveText('fitness += body.y * time');
  await expect(page.getByTestId('evaluator-status')).toHaveText(/^Valid/, { timeout: 15_000 });

  // Something was drawn: the scene has rendered frames and is not a flat colour.
  await expect.poll(() => page.evaluate(() => window.__farm?.scene.framesRendered ?? 0)).toBeGreaterThan(0);
  const shot = await page.getByTestId('scene-canvas').screenshot();
  const stats = luminanceStats(decodePng(shot));
  expect(stats.variance, `luminance variance of the canvas (mean ${stats.mean.toFixed(1)})`).toBeGreaterThan(150);
  expect(stats.colours).toBeGreaterThan(40);

  // Orbit: drag across the canvas; nothing runs, so only the camera can change the picture.
  const box = await page.getByTestId('scene-canvas').boundingBox();
  if (!box) throw new Error('the canvas has no box');
  const frames = await page.evaluate(() => window.__farm?.scene.framesRendered ?? 0);
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 160, box.y + box.height / 2 + 40, { steps: 8 });
  await page.mouse.up();
  await expect.poll(() => page.evaluate(() => window.__farm?.scene.framesRendered ?? 0)).toBeGreaterThan(frames);
  const after = await page.getByTestId('scene-canvas').screenshot();
  expect(after.equals(shot), 'the canvas looks the same after an orbit drag').toBe(false);
});
