/**
 * Errors from the WASM engine reach the page: a NEAT config the Rust side
 * rejects shows its message (naming the key) in the error banner, and the
 * page keeps working: fixing the config and starting again evolves.
 */
import { expect, test } from './fixtures';

test('a rejected NEAT config is shown and the page recovers', async ({ page }) => {
  await page.goto('./#/xor');
  await expect(page.getByTestId('xor-status')).toHaveText('Ready', { timeout: 30_000 });

  await page.locator('details.config summary').click();
  const config = page.getByTestId('xor-config');
  await config.fill('{"population_size": 1}');
  await page.getByTestId('xor-start').click();

  const banner = page.getByTestId('error-banner');
  await expect(banner).toBeVisible();
  await expect(page.getByTestId('error-message')).toContainText('population_size');
  await expect(page.getByTestId('xor-status')).toHaveText('Stopped by an error');

  // A form error is caught on the page, before the worker.
  await config.fill('{"population_size": ');
  await page.getByTestId('xor-start').click();
  await expect(page.getByTestId('xor-settings-error')).toContainText('not valid JSON');

  await config.fill('{}');
  await page.getByTestId('xor-max-generations').fill('5');
  await page.getByTestId('xor-start').click();
  await expect(banner).toBeHidden();
  await expect(page.getByTestId('xor-status')).toHaveText(/Solved|Not solved within the generation limit/, {
    timeout: 60_000,
  });
  // It evolved: from 1 to the limit of 5 generations ran (an empty or dashed tile fails here).
  await expect(page.getByTestId('xor-generation')).toHaveText(/^[1-5]$/);
});
