/**
 * Start/Pause/Resume: pausing holds the run (status, locked settings), resuming
 * continues it past the generation it paused at.
 * Adding hidden nodes is switched off, so the run is still going when we
 * pause it.
 */
import { expect, test } from './fixtures';

test('pause stops the generations, resume continues them', async ({ page }) => {
  await page.goto('./#/xor');
  await expect(page.getByTestId('xor-status')).toHaveText('Ready', { timeout: 30_000 });
  await page.locator('details.config summary').click();
  const config = page.getByTestId('xor-config');
  // The page's XOR settings (the engine's: sigmoid only, no hidden node at the
  // start) without add-node: a linear model, which cannot solve XOR.
  const base = JSON.parse(await config.inputValue()) as Record<string, unknown>;
  expect(base.add_node_prob).toBeGreaterThan(0);
  await config.fill(JSON.stringify({ ...base, add_node_prob: 0 }));
  await page.getByTestId('xor-max-generations').fill('100000');

  const start = page.getByTestId('xor-start');
  const generation = page.getByTestId('xor-generation');
  const readGeneration = async (): Promise<number> =>
    Number(((await generation.textContent()) ?? '').replace(/\s/g, ''));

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
