/**
 * The shared creature view's card and captions as a newcomer sees them
 * (issue 19 §4), at 1440 × 900 and in a narrow window: the "Drawn as
 * bodies…" note sits under the whole caption (which takes two lines there),
 * never over it; an imported creature's link, which has no built-in task to
 * evolve on, shows neither the "Evolve on task" field nor its button (a
 * built-in task's link shows both, its tasks listed); each fitness value
 * stays on one line, beside its name or under it.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Locator, Page } from '@playwright/test';
import type { PlayHooks } from '../web/src/play/play-hooks';
import { expect, test } from './fixtures';

const link = (name: string): string =>
  readFileSync(join(import.meta.dirname, '..', 'rust', 'sim-wasm', 'tests', 'links', name), 'utf8').trim();

async function openLink(page: Page, name: string): Promise<void> {
  await page.goto(`./#/play?c=${link(name)}`);
  await expect
    .poll(() => page.evaluate(() => (window as { __play?: PlayHooks }).__play?.state), { timeout: 60_000 })
    .toBe('shown');
}

async function box(l: Locator): Promise<{ x: number; y: number; width: number; height: number }> {
  const b = await l.boundingBox();
  if (!b) throw new Error('not on screen');
  return b;
}

/** How many lines the element's text takes (its line boxes). */
const lines = (l: Locator): Promise<number> =>
  l.evaluate((el) => {
    const range = document.createRange();
    range.selectNodeContents(el);
    return new Set(Array.from(range.getClientRects(), (r) => Math.round(r.top))).size;
  });

async function expectFitnessOnOneLine(page: Page): Promise<void> {
  for (const id of ['play-stored', 'play-recomputed']) {
    const value = page.getByTestId(id);
    const text = (await value.textContent()) ?? '';
    expect(text, `${id} holds a number`).toMatch(/^-?\d+(\.\d+)?(e[+-]?\d+)?$/);
    expect(await lines(value), `${id} (${text}) is broken over lines`).toBe(1);
    // Not clipped either: all of it inside the card.
    const card = await box(page.locator('.play-grid > aside'));
    const b = await box(value);
    expect(b.x + b.width).toBeLessThanOrEqual(card.x + card.width);
  }
}

for (const viewport of [
  { width: 1440, height: 900 },
  { width: 900, height: 900 },
]) {
  test(`an imported creature's link at ${viewport.width} × ${viewport.height}: note under the caption, no evolve field, fitness on one line`, async ({
    page,
  }) => {
    await page.setViewportSize(viewport);
    await openLink(page, 'figure-stand.embedded.link');
    const caption = page.getByTestId('scene-caption');
    const note = page.getByTestId('scene-skin-note');
    await expect(note).toBeVisible();
    await expect(note).toHaveText(/^Drawn as bodies: /);
    const c = await box(caption);
    const n = await box(note);
    if (viewport.width === 1440)
      expect(
        await lines(caption),
        'the caption takes two lines here, which the note once covered',
      ).toBeGreaterThanOrEqual(2);
    expect(n.y, 'the note starts under the caption').toBeGreaterThanOrEqual(c.y + c.height);

    await expect(page.getByTestId('play-evolve-task')).toBeHidden();
    await expect(page.getByText('Evolve on task')).toBeHidden();
    await expect(page.getByTestId('play-evolve')).toBeHidden();
    await expectFitnessOnOneLine(page);
  });
}

test('a built-in task’s link offers Evolve on its creature’s tasks, beside the button', async ({ page }) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await openLink(page, 'quadbot-stand.link');
  await expect(page.getByTestId('play-evolve-task')).toBeVisible();
  await expect(page.getByTestId('play-evolve-task')).toHaveValue('quadbot-stand');
  expect(await page.getByTestId('play-evolve-task').locator('option').count()).toBeGreaterThan(1);
  await expect(page.getByTestId('play-evolve')).toBeVisible();
  await expect(page.getByTestId('scene-skin-note')).toBeHidden();
  await expectFitnessOnOneLine(page);
});
