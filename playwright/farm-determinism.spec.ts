/**
 * Same task, genomes and seed give the same result bit for bit whatever the
 * number of workers: the environment worker alone, one helper, two helpers
 * (chunks evaluated in parallel, put back in genome order) produce the same
 * best and mean fitness generation after generation.
 */
import { expect, test } from './fixtures';
import { firstEnv, openFarm } from './farm-helpers';

const GENERATIONS = 4;

test('results do not depend on the number of helper workers', async ({ page }) => {
  const runs: Array<Array<[number, number]>> = [];
  for (const helpers of [0, 1, 2]) {
    await openFarm(page, `task=quadbot-stand&mode=turbo&pop=12&episode=1&seed=5&helpers=${helpers}&start=1`);
    await expect
      .poll(async () => (await firstEnv(page)).generationsDone, { timeout: 60_000 })
      .toBeGreaterThanOrEqual(GENERATIONS);
    const env = await firstEnv(page);
    expect(env.helpers).toBe(helpers);
    runs.push(env.recent.filter((r) => r.generation < GENERATIONS).map((r) => [r.best, r.mean]));
  }
  expect(runs[0]).toHaveLength(GENERATIONS);
  // Object.is-exact: toEqual compares numbers with ===, which is bit equality for finite values.
  expect(runs[1]).toEqual(runs[0]);
  expect(runs[2]).toEqual(runs[0]);
});
