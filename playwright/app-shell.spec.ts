/**
 * The app shell: the production build loads without errors, the navigation
 * shows the pages, unknown routes fall back to the first page (the farm),
 * and the XOR page's worker loads its WASM module.
 */
import { expect, test } from './fixtures';

test('the shell loads, routes and starts the workers', async ({ page }) => {
  const wasmResponse = page.waitForResponse((r) => r.url().endsWith('.wasm'));
  await page.goto('./#/no-such-page');
  await expect(page.locator('.brand')).toHaveText('Creature Farm');
  await expect(page.locator('.nav-link.active')).toHaveText('Creature farm');
  await expect(page.locator('.nav-link')).toHaveText(['Creature farm', 'XOR proof']);
  const response = await wasmResponse;
  expect(response.status()).toBe(200);
  expect(response.headers()['content-type']).toContain('application/wasm');
  await expect(page.getByTestId('farm-status')).toHaveText('Ready', { timeout: 60_000 });

  // The task picker's XOR entry opens the teaching demo.
  await page.getByTestId('farm-task').selectOption('xor');
  await expect(page.locator('h1')).toHaveText('XOR proof');
  await expect(page.getByTestId('xor-status')).toHaveText('Ready', { timeout: 30_000 });
  await expect(page.getByTestId('error-banner')).toBeHidden();
});
