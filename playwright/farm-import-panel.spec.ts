/**
 * The import card as a newcomer meets it (issue 19 §4, issue 18 §4), at
 * 1440×900: the jump button near the top brings the card into view; *Try
 * it* imports an example model from `models/`; the card names the feet and
 * warns about a body far from its kind's size with the scale that fixes it,
 * and says which body detail it chose; a click on a foot in the preview drops it from the feet;
 * each template's description shows before *Evolve*; while the imported
 * task runs, the Task picker shows it selected.
 */
import { expect, test } from './fixtures';
import { envStates, openFarm } from './farm-helpers';

test.use({ viewport: { width: 1440, height: 900 } });

test('an example model: found, sized, described, and its task shown in the picker', async ({ page }) => {
  await openFarm(page, 'task=quadbot-stand&mode=turbo&pop=6&episode=1');
  const card = page.getByTestId('farm-import');
  await page.getByTestId('farm-byo-jump').click();
  await expect(card).toBeInViewport({ ratio: 0.2 });

  await page.getByTestId('import-example').selectOption('dog.glb');
  await page.getByTestId('import-example-load').click();
  const note = page.getByTestId('import-note');
  await expect(note).toHaveText(/dog\.glb: 48 bones/, { timeout: 30_000 });
  await expect(page.getByTestId('import-feet')).toHaveText(/Feet \(4 legs.*front_leg_/);
  // The body detail the importer chose: the dog cut at the default 0.02 sags at rest.
  await expect(page.getByTestId('import-detail')).toContainText('chosen because the finer 0.02');
  await expect(page.getByTestId('import-merge')).toHaveAttribute('placeholder', /^auto \(0\.0\d\)$/);
  // 3.86 m long: far from a four-legged creature's usual size; the offered scale fixes it.
  const warning = page.getByTestId('import-size-warning');
  await expect(warning).toBeVisible();
  await expect(warning).toContainText('3.86 m long');
  await page.getByTestId('import-use-scale').click();
  await expect(page.getByTestId('import-scale')).toHaveValue('0.259');
  await expect(warning).toBeHidden({ timeout: 30_000 });
  await expect(note).toHaveText(/0\.9\d m/);

  // The feet are drawn solid in the preview; a click on one drops it from the feet.
  const preview = page.getByTestId('import-preview');
  await preview.scrollIntoViewIfNeeded();
  const box = (await preview.boundingBox())!;
  const seen = new Set<string>();
  let foot: string | null = null;
  for (let j = 1; j < 12 && !foot; j += 1) {
    for (let i = 1; i < 16 && !foot; i += 1) {
      const [x, y] = [box.x + (box.width * i) / 16, box.y + (box.height * j) / 12];
      await page.mouse.move(x, y);
      const title = (await preview.getAttribute('title')) ?? '';
      seen.add(title.split(':')[0]!);
      const m = /^(\S+) \(foot\)/.exec(title);
      if (m) {
        foot = m[1]!;
        await page.mouse.click(x, y);
      }
    }
  }
  expect(foot, `a foot under some point of the preview (parts seen: ${[...seen].join(', ')})`).not.toBeNull();
  await expect(page.getByTestId('import-feet')).toHaveText(/Feet \(3 legs.*\(your choice\)/, { timeout: 30_000 });
  await expect(page.getByTestId('import-feet')).not.toContainText(foot!);

  await page.getByTestId('import-template').selectOption('walk');
  await expect(page.getByTestId('import-template-description')).toContainText('Walk forward');
  await expect(page.getByTestId('import-template-description')).toContainText('Hz clock');
  await page.getByTestId('import-evolve').click();
  await expect.poll(async () => (await envStates(page))[0]?.task, { timeout: 30_000 }).toBe('dog-walk');
  // The picker shows the imported task, not a blank.
  await expect(page.getByTestId('farm-task')).toHaveValue('dog-walk');
  await expect(page.getByTestId('farm-task').locator('option:checked')).toHaveText('dog-walk');
});
