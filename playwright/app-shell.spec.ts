/**
 * The app shell: the production build loads without errors, the navigation
 * shows the pages, unknown routes fall back to the first page, and the
 * worker's WASM module loads (status leaves "Loading WASM…").
 */
import { expect, test } from './fixtures';

test('the shell loads, routes and starts the worker', async ({ page }) => {
  const wasmResponse = page.waitForResponse((r) => r.url().endsWith('.wasm'));
  await page.goto('./#/no-such-page');
  await expect(page.locator('.brand')).toHaveText('Creature Farm');
  await expect(page.locator('.nav-link.active')).toHaveText('XOR proof');
  await expect(page.locator('h1')).toHaveText('XOR proof');
  const response = await wasmResponse;
  expect(response.status()).toBe(200);
  expect(response.headers()['content-type']).toContain('application/wasm');
  await expect(page.getByTestId('xor-status')).toHaveText('Ready', { timeout: 30_000 });
  await expect(page.getByTestId('error-banner')).toBeHidden();
});
