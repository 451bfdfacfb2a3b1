/**
 * The evaluator editor: an invalid evaluator is marked at the right line
 * and column with the compiler's message, evolution keeps going with the
 * last valid evaluator, and fixing the text applies it from a later
 * generation.
 */
import { expect, test } from './fixtures';
import { firstEnv, openFarm, shownGeneration } from './farm-helpers';

test('an invalid evaluator is marked in place and never stops the run', async ({ page }) => {
  await openFarm(page, 'task=quadbot-stand&mode=turbo&pop=8&episode=1&start=1');
  await expect.poll(() => shownGeneration(page), { timeout: 60_000 }).toBeGreaterThanOrEqual(1);
  const original = (await firstEnv(page)).evaluatorInForce;

  const editor = page.getByTestId('evaluator-input');
  await editor.click();
  await page.keyboard.press('ControlOrMeta+a');
  // Line 2, column 12 starts the unknown name `bodyy.y`. Inserted in one
  // edit: typed key by key, the valid first line alone could be checked (and
  // applied) while a loaded machine lags between the two lines. Escape closes
  // a completion list.
  await page.keyboard.insertText('fitness += body.y * time\nfitness += bodyy.y');
  await page.keyboard.press('Escape');
  const status = page.getByTestId('evaluator-status');
  await expect(status).toHaveText(/Not applied — 1 problem, first at 2:12 /, { timeout: 15_000 });
  await expect(status).toContainText('bodyy.y');
  // The mark sits under exactly the bad name.
  await expect(page.locator('.cm-lintRange-error')).toHaveText('bodyy.y');
  const marked = await shownGeneration(page);

  // Evolution goes on, with the evaluator that was valid.
  await expect.poll(() => shownGeneration(page), { timeout: 60_000 }).toBeGreaterThan(marked + 1);
  expect((await firstEnv(page)).evaluatorInForce).toBe(original);
  expect((await firstEnv(page)).status).toBe('running');

  // Fix it: the new evaluator applies from a later generation.
  await page.keyboard.press('Backspace');
  await page.keyboard.press('Backspace');
  await page.keyboard.press('Backspace');
  await page.keyboard.press('Backspace');
  await page.keyboard.press('Backspace');
  await page.keyboard.press('Backspace');
  await page.keyboard.press('Backspace');
  await page.keyboard.type('body.y * 2');
  await page.keyboard.press('Escape');
  const fixed = 'fitness += body.y * time\nfitness += body.y * 2';
  await expect(page.locator('.cm-lintRange-error')).toHaveCount(0, { timeout: 15_000 });
  await expect(status).toHaveText(/^Valid\. In force from generation \d+\./, { timeout: 30_000 });
  await expect.poll(async () => (await firstEnv(page)).evaluatorInForce).toBe(fixed);
  const from = (await firstEnv(page)).evaluatorFrom;
  expect(from).toBeGreaterThan(marked);
  await expect.poll(() => shownGeneration(page), { timeout: 60_000 }).toBeGreaterThan(from);
});
