/**
 * The gait table under the charts: after a generation it shows the
 * champion's feet with their step frequency and duty factor, and its mean
 * speed, effort and cost of transport, as numbers the engine measured on
 * the champion's episode.
 */
import { expect, test } from './fixtures';
import { openFarm, shownGeneration } from './farm-helpers';

/** A decimal number, e.g. "1.25" or "0.00". */
const NUMBER = /^-?\d+\.\d+$/;

test('the gait table shows the champion’s gait after a generation', async ({ page }) => {
  await openFarm(page, 'task=quadbot-stand&mode=turbo&pop=10&episode=1.5&start=1');
  await expect(page.getByTestId('farm-gait-caption')).toHaveText('after the first generation');
  await expect.poll(() => shownGeneration(page), { timeout: 90_000 }).toBeGreaterThanOrEqual(1);
  await expect(page.getByTestId('farm-gait-caption')).toHaveText(/^champion of generation \d+ \(\d+ evaluated\)$/);
  // The quad bot's champion stands on its shins: at least one foot, each with two numbers.
  const feet = page.getByTestId('farm-gait-foot');
  await expect.poll(() => feet.count()).toBeGreaterThanOrEqual(1);
  // One snapshot of the rows: in turbo the table is redrawn every generation,
  // and a later champion may have fewer feet than the count just read.
  const rows = await feet.evaluateAll((trs) =>
    trs.map((tr) => ({
      part: tr.querySelector('th')?.textContent ?? '',
      cells: [...tr.querySelectorAll('td')].map((td) => td.textContent ?? ''),
    })),
  );
  expect(rows.length).toBeGreaterThanOrEqual(1);
  for (const { part, cells } of rows) {
    expect(part).toMatch(/\S/);
    expect(cells).toHaveLength(2);
    const [hz, duty] = cells;
    expect(hz).toMatch(NUMBER);
    expect(duty).toMatch(NUMBER);
    expect(Number(duty)).toBeGreaterThan(0);
    expect(Number(duty)).toBeLessThanOrEqual(1);
  }
  await expect(page.getByTestId('farm-gait-steps')).toHaveText(/^\d+\.\d\d Hz$/);
  await expect(page.getByTestId('farm-gait-speed')).toHaveText(/^\d+\.\d{3} m\/s \(\d+\.\d\d m\)$/);
  await expect(page.getByTestId('farm-gait-effort')).toHaveText(/^\d+\.\d J$/);
  // Motors did work to hold it up: the effort is more than nothing.
  const effort = Number((await page.getByTestId('farm-gait-effort').textContent())?.replace(' J', ''));
  expect(effort).toBeGreaterThan(0);
  await expect(page.getByTestId('farm-gait-cot')).toHaveText(/^(\d+\.\d\d|–)$/);
});
