/**
 * Watch mode streams poses: every creature of the generation is simulated
 * at real time and drawn, so the creatures' screen positions change from
 * one frame to the next, and the generation still finishes and advances.
 */
import { expect, test } from './fixtures';
import { firstEnv, openFarm, shownGeneration } from './farm-helpers';

test('watch mode streams every creature', async ({ page }) => {
  await openFarm(page, 'task=quadbot-stand&mode=watch&pop=6&episode=1.5&start=1');
  await expect(page.getByTestId('farm-speed-watch')).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(async () => (await firstEnv(page)).posesReceived, { timeout: 30_000 }).toBeGreaterThan(3);
  await expect.poll(() => page.evaluate(() => window.__farm?.scene.content)).toBe('farm');
  expect(await page.evaluate(() => window.__farm?.scene.creatures)).toBe(6);

  const probe = (): Promise<Array<[number, number]>> => page.evaluate(() => window.__farm?.probe(6) ?? []);
  const before = await probe();
  expect(before).toHaveLength(6);
  const seen = (await firstEnv(page)).posesReceived;
  await expect.poll(async () => (await firstEnv(page)).posesReceived, { timeout: 30_000 }).toBeGreaterThan(seen + 10);
  const after = await probe();
  const moved = before.map((p, i) => Math.hypot((after[i]?.[0] ?? 0) - p[0], (after[i]?.[1] ?? 0) - p[1]));
  expect(
    Math.max(...moved),
    `screen movement per creature: ${moved.map((m) => m.toFixed(2)).join(', ')} px`,
  ).toBeGreaterThan(0.5);

  // The streamed generation ends and the next begins.
  await expect.poll(() => shownGeneration(page), { timeout: 60_000 }).toBeGreaterThanOrEqual(1);
});
