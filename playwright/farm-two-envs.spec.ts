/**
 * Two environments side by side, each in its own worker: both advance at
 * once, and each keeps its own seed.
 */
import { expect, test } from './fixtures';
import { envStates, openFarm } from './farm-helpers';

test('two environments evolve at once in two workers', async ({ page }) => {
  await openFarm(page, 'task=quadbot-stand&mode=turbo&pop=6&episode=1&envs=2&helpers=1&start=1');
  await expect(page.getByTestId('env-tabs').locator('[role="tab"]')).toHaveCount(2);
  await expect
    .poll(async () => (await envStates(page)).map((e) => Math.min(e.generationsDone, 2)), { timeout: 90_000 })
    .toEqual([2, 2]);
  const envs = await envStates(page);
  expect(envs.map((e) => e.status)).toEqual(['running', 'running']);
  // Each environment runs in a worker of its own.
  const envWorkers = page.workers().filter((w) => /env\.worker/.test(w.url()));
  expect(envWorkers.length).toBeGreaterThanOrEqual(2);
  // The tabs show both; the second is a different seed.
  await expect(page.getByTestId('env-tab-1')).toContainText('seed 1');
  await expect(page.getByTestId('env-tab-2')).toContainText('seed 2');

  // A third one can be added from the page and starts on its own.
  await page.getByTestId('env-add').click();
  await expect(page.getByTestId('env-tabs').locator('[role="tab"]')).toHaveCount(3);
  await expect(page.getByTestId('env-tab-3')).toHaveAttribute('aria-selected', 'true');
  await expect(page.getByTestId('farm-status')).toHaveText('Ready', { timeout: 30_000 });
  await page.getByTestId('farm-start').click();
  await expect
    .poll(async () => (await envStates(page))[2]?.generationsDone ?? 0, { timeout: 60_000 })
    .toBeGreaterThanOrEqual(1);
});
