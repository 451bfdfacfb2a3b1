/**
 * The built page's Content-Security-Policy (issue 9): a meta tag without
 * 'unsafe-eval' (WebAssembly runs under 'wasm-unsafe-eval'), and no
 * `securitypolicyviolation` while the farm runs a generation, shares its
 * champion and the share link is opened.
 */
import { expect, test } from './fixtures';
import { openFarm, shownGeneration } from './farm-helpers';

test('the page runs, shares and replays with no CSP violation', async ({ page }) => {
  await page.addInitScript(() => {
    const seen: string[] = [];
    (window as unknown as { __csp: string[] }).__csp = seen;
    document.addEventListener('securitypolicyviolation', (e) => seen.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
  await openFarm(page, 'task=quadbot-stand&mode=turbo&pop=8&episode=1&start=1');
  const policy = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
  expect(policy).toContain("'wasm-unsafe-eval'");
  expect(policy).not.toContain("'unsafe-eval'");
  await expect.poll(() => shownGeneration(page), { timeout: 90_000 }).toBeGreaterThanOrEqual(1);
  await expect(page.getByTestId('farm-share')).toBeEnabled();
  await page.getByTestId('farm-share').click();
  await expect(page.getByTestId('farm-share-note')).toHaveText(/characters/, { timeout: 30_000 });
  const link = await page.getByTestId('farm-share-link').inputValue();
  const violations = (): Promise<string[]> => page.evaluate(() => (window as unknown as { __csp: string[] }).__csp);
  expect(await violations()).toEqual([]);
  await page.goto(link);
  await page.reload();
  await expect(page.getByTestId('play-verdict')).toHaveText(/identical bits/, { timeout: 60_000 });
  expect(await violations()).toEqual([]);
});
