/**
 * The task's world objects are drawn: spider-steps' five steps and landing
 * (6 boxes, as the physics builds them) stand in the farm's 3D view, one
 * copy per creature; after switching to a flat-ground task none are left.
 */
import { expect, test } from './fixtures';
import { openFarm } from './farm-helpers';

const worldBoxes = (page: import('@playwright/test').Page): Promise<number> =>
  page.evaluate(() => window.__farm?.scene.worldBoxes ?? -1);

test('the steps of spider-steps are in the 3D view, none on flat ground', async ({ page }) => {
  await openFarm(page, 'task=spider-steps&pop=4&episode=1');
  await expect(page.getByTestId('farm-status')).toHaveText('Ready');
  await expect.poll(() => worldBoxes(page)).toBe(6);
  await expect(page.getByTestId('error-banner')).toBeHidden();

  await page.getByTestId('farm-task').selectOption('spider-walk');
  await expect(page.getByTestId('farm-status')).toHaveText('Ready', { timeout: 60_000 });
  await expect.poll(() => worldBoxes(page)).toBe(0);
});
