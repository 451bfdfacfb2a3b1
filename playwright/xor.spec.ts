/**
 * The XOR proof end to end: the page loads the WASM module in a module
 * worker, evolves XOR until the UI says solved, shows a network and a truth
 * table that agree, and a second run with the same seed solves at the same
 * generation (determinism in the browser).
 */
import { expect, test } from './fixtures';

/** Generous: XOR usually solves in well under a second, CI machines are slow and shared. */
const SOLVE_TIMEOUT_MS = 90_000;

test('XOR is solved in the browser, reproducibly', async ({ page }, testInfo) => {
  await page.goto('./#/xor');
  await expect(page).toHaveTitle(/XOR proof · Creature Farm/);
  await expect(page.getByTestId('xor-status')).toHaveText('Ready', { timeout: 30_000 });

  await page.getByTestId('xor-seed').fill('1');
  await page.getByTestId('xor-start').click();
  const solved = page.getByTestId('xor-solved');
  await expect(solved).toBeVisible({ timeout: SOLVE_TIMEOUT_MS });
  await expect(page.getByTestId('xor-status')).toHaveText('Solved');

  const text = (await solved.textContent()) ?? '';
  const match = /XOR solved at generation (\d+)/.exec(text);
  expect(match, `solved note "${text}"`).not.toBeNull();
  const generation = Number(match?.[1]);
  testInfo.annotations.push({ type: 'solved at generation', description: String(generation) });

  // The truth table shows all four cases right, the diagram the network.
  await expect(page.locator('[data-testid="xor-truth"] tbody tr.right')).toHaveCount(4);
  const diagram = page.getByTestId('xor-network').locator('svg.network-diagram');
  await expect(diagram).toBeVisible();
  expect(await diagram.locator('.node-input').count()).toBe(2);
  expect(await diagram.locator('.node-output').count()).toBe(1);
  expect(await diagram.locator('.link').count()).toBeGreaterThan(0);
  await expect(page.getByTestId('xor-generation')).not.toHaveText('–');
  expect(Number(await page.getByTestId('xor-species').textContent())).toBeGreaterThanOrEqual(1);

  // Same seed, same config: same generation.
  await expect(page.getByTestId('xor-status')).toHaveAttribute('data-run', '1');
  await page.getByTestId('xor-start').click();
  await expect(page.getByTestId('xor-status')).toHaveAttribute('data-run', '2');
  await expect(page.getByTestId('xor-status')).toHaveText('Solved', { timeout: SOLVE_TIMEOUT_MS });
  await expect(solved).toHaveText(`XOR solved at generation ${generation}`);
});
