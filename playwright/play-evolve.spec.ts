/**
 * *Evolve from this*: the shared creature view links to the farm with the
 * payload (`#/farm?task=…&from=…`), on the link's task or another task of
 * the same creature; the farm's environment starts from the champion
 * (`SimEnvironment.fromChampion`) on that task and runs generations.
 */
import type { PlayHooks } from '../web/src/play/play-hooks';
import { expect, test } from './fixtures';
import { firstEnv, openFarm, shownGeneration } from './farm-helpers';
import { hostileLinks } from './hostile-links';

test('Evolve from this seeds a farm run with the shared champion', async ({ page }) => {
  const { valid } = await hostileLinks();
  await page.goto(`./#/play?c=${valid}`);
  await expect(page.getByTestId('play-verdict')).toHaveAttribute('data-state', 'identical', { timeout: 60_000 });
  expect(await page.evaluate(() => (window as { __play?: PlayHooks }).__play?.state)).toBe('shown');
  expect(await page.getByTestId('play-evolve').getAttribute('href')).toBe(`#/farm?task=quadbot-stand&from=${valid}`);
  // Another task of the same creature: the stand champion goes on to the two-stage wave.
  await expect(page.getByTestId('play-evolve-task').locator('option')).toHaveText([
    'quadbot-stand',
    'quadbot-walk',
    'quadbot-jump',
    'quadbot-wave',
  ]);
  await page.getByTestId('play-evolve-task').selectOption('quadbot-wave');
  const href = await page.getByTestId('play-evolve').getAttribute('href');
  expect(href).toBe(`#/farm?task=quadbot-wave&from=${valid}`);
  // Small settings so a generation is quick on 2 cores.
  await openFarm(page, `${(href ?? '').replace('#/farm?', '')}&pop=8&episode=1&mode=turbo&start=1`);
  await expect.poll(() => shownGeneration(page), { timeout: 90_000 }).toBeGreaterThanOrEqual(1);
  const env = await firstEnv(page);
  expect(env.error).toBeNull();
  expect(env.seeded).toBe(true);
  expect(env.task).toBe('quadbot-wave');
  await expect(page.getByTestId('farm-seeded')).toBeVisible();
});
