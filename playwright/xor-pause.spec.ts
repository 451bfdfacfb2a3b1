/**
 * Start/Pause/Resume: pausing holds the run (status, locked settings), resuming
 * continues it past the generation it paused at.
 * Hidden nodes are switched off (see UNSOLVABLE), so the run is still going
 * when we pause it.
 */
import { XOR_CONFIG } from '../web/src/xor/xor-config';
import { expect, test } from './fixtures';

/** The page's XOR settings (sigmoid only, no hidden node at the start) without add-node: a linear model, which cannot solve XOR. */
const UNSOLVABLE = JSON.stringify({ ...XOR_CONFIG, add_node_prob: 0 });

test('pause stops the generations, resume continues them', async ({ page }) => {
  await page.goto('./#/xor');
  await expect(page.getByTestId('xor-status')).toHaveText('Ready', { timeout: 30_000 });
  await page.locator('details.config summary').click();
  await page.getByTestId('xor-config').fill(UNSOLVABLE);
  await page.getByTestId('xor-max-generations').fill('100000');

  const start = page.getByTestId('xor-start');
  const generation = page.getByTestId('xor-generation');
  const readGeneration = async (): Promise<number> => Number(((await generation.textContent()) ?? '').replace(/\s/g, ''));

  await start.click();
  await expect(start).toHaveText('Pause');
  await expect.poll(readGeneration, { timeout: 30_000 }).toBeGreaterThan(20);

  await start.click();
  await expect(page.getByTestId('xor-status')).toHaveText('Paused');
  await expect(start).toHaveText('Resume');
  const paused = await readGeneration();
  // The run is held, not ended: the settings stay locked and the number stays.
  await expect(page.getByTestId('xor-seed')).toBeDisabled();
  await expect(page.getByTestId('xor-solved')).toBeHidden();
  expect(await readGeneration()).toBe(paused);

  await start.click();
  await expect(page.getByTestId('xor-status')).toHaveText('Evolving');
  await expect.poll(readGeneration, { timeout: 30_000 }).toBeGreaterThan(paused);
  await expect(page.getByTestId('xor-solved')).toBeHidden();
});
