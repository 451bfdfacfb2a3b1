/**
 * Hostile share links (issue 9): invalid base64, truncated, wrong version,
 * a genome that does not fit the task, an evaluator over the length limit,
 * a decompression bomb. Each shows a clear message in the shared creature
 * view, and the app keeps working: the farm then runs a generation.
 */
import { expect, test } from './fixtures';
import { openFarm, shownGeneration } from './farm-helpers';
import { hostileLinks } from './hostile-links';

test('hostile links give a clear message and the page keeps working', async ({ page }) => {
  const { hostile } = await hostileLinks();
  await page.goto('./#/farm');
  for (const h of hostile) {
    await page.goto(`./#/play?c=${h.payload}`);
    const problem = page.getByTestId('play-problem');
    await expect(problem, h.what).toBeVisible({ timeout: 30_000 });
    await expect(problem, h.what).toHaveText(h.message);
    await expect(problem, h.what).toHaveText(/^This link cannot be opened: /);
    await expect(page.getByTestId('play-verdict')).toBeHidden();
  }
  await openFarm(page, 'task=quadbot-stand&mode=turbo&pop=8&episode=1&start=1');
  await expect.poll(() => shownGeneration(page), { timeout: 90_000 }).toBeGreaterThanOrEqual(1);
});
