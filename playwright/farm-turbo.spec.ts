/**
 * Turbo mode on quadbot-stand: generations run as fast as the helpers
 * allow, the generation counter advances past 3, the fitness chart has a
 * point per generation, the status shows throughput, and the champion of
 * the last generation replays in the 3D view.
 */
import { expect, test } from './fixtures';
import { firstEnv, openFarm, shownGeneration } from './farm-helpers';

test('quadbot-stand runs generations in turbo', async ({ page }) => {
  await openFarm(page, 'task=quadbot-stand&mode=turbo&pop=10&episode=1.5&start=1');
  await expect(page.getByTestId('farm-speed-turbo')).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(() => shownGeneration(page), { timeout: 90_000 }).toBeGreaterThanOrEqual(3);
  const env = await firstEnv(page);
  expect(env.generationsDone).toBeGreaterThanOrEqual(3);
  expect(env.mode).toBe('turbo');
  expect(await page.evaluate(() => window.__farm?.chartPoints ?? 0)).toBeGreaterThanOrEqual(3);
  // Throughput and workers are shown.
  await expect(page.getByTestId('farm-evals')).not.toHaveText('–');
  await expect(page.getByTestId('farm-steps')).not.toHaveText('–');
  expect(Number(await page.getByTestId('farm-workers').textContent())).toBeGreaterThanOrEqual(1);
  expect(env.lastCreatureSteps).toBe(10 * 90);
  // The champion replays: one creature on screen, and its network is drawn.
  await expect.poll(() => page.evaluate(() => window.__farm?.scene.content)).toBe('single');
  await expect(page.getByTestId('scene-caption')).toHaveText(
    /^Replay of the champion of generation \d+ \(\d+ evaluated\)$/,
  );
  await expect(page.getByTestId('farm-network').locator('svg.network-diagram .node-output')).toHaveCount(48);
  await expect(page.getByTestId('farm-best')).not.toHaveText('–');
});
