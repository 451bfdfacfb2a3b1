/**
 * Export animation on the farm: after a generation, the button downloads
 * `<task>-gen<N>.glb`, and the Khronos validator finds 0 errors in it.
 */
import { readFileSync } from 'node:fs';
import { validateBytes } from 'gltf-validator';
import { expect, test } from './fixtures';
import { openFarm } from './farm-helpers';

test('Export animation downloads a valid .glb', async ({ page }) => {
  await openFarm(page, 'task=quadbot-stand&mode=turbo&pop=8&episode=1&start=1');
  await expect(page.getByTestId('farm-export')).toBeEnabled({ timeout: 90_000 });
  await page.getByTestId('farm-export-fps').selectOption('30');
  const download = page.waitForEvent('download');
  await page.getByTestId('farm-export').click();
  const file = await download;
  expect(file.suggestedFilename()).toMatch(/^quadbot-stand-gen\d+\.glb$/);
  const bytes = new Uint8Array(readFileSync(await file.path()));
  expect(new TextDecoder().decode(bytes.slice(0, 4))).toBe('glTF');
  const report = await validateBytes(bytes, { maxIssues: 20 });
  expect(report.issues.messages.filter((m) => m.severity === 0)).toEqual([]);
  expect(report.issues.numErrors).toBe(0);
  await expect(page.getByTestId('farm-share-note')).toHaveText(/Downloaded quadbot-stand-gen\d+\.glb/);
});
