/**
 * The farm shows generation 0 before Start: as soon as the task is loaded
 * every creature of the population stands at rest (its episode's start pose)
 * on the farm grid, coloured by species, without anything being simulated;
 * Reset shows the new population the same way. The page's hooks say what
 * the view holds, and the canvas shows it: at each creature's screen
 * position the picture differs from the bare ground between two creatures.
 * The start-up overlay comes off only once the view has drawn them: never a
 * caption saying "… creatures at rest" over an empty sky.
 */
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';
import { firstEnv, openFarm } from './farm-helpers';
import { decodePng, type Pixels } from './png';

const POPULATION = 6;

/** Mean RGB of the 5 × 5 pixels around (x, y). */
function patch(p: Pixels, x: number, y: number): [number, number, number] {
  const sum = [0, 0, 0];
  let n = 0;
  for (let dy = -2; dy <= 2; dy += 1) {
    for (let dx = -2; dx <= 2; dx += 1) {
      const px = Math.round(x) + dx;
      const py = Math.round(y) + dy;
      if (px < 0 || py < 0 || px >= p.width || py >= p.height) continue;
      const o = (py * p.width + px) * p.channels;
      for (let c = 0; c < 3; c += 1) sum[c] = (sum[c] as number) + (p.data[o + c] as number);
      n += 1;
    }
  }
  return sum.map((v) => v / Math.max(1, n)) as [number, number, number];
}

const distance = (a: readonly number[], b: readonly number[]): number =>
  a.reduce((s, v, i) => s + Math.abs(v - (b[i] as number)), 0);

/** Waits until the view holds the farm at rest: every creature placed, nothing streamed. */
async function expectFarmAtRest(page: Page, updatesBefore: number): Promise<Array<[number, number]>> {
  await expect.poll(() => page.evaluate(() => window.__farm?.scene.content)).toBe('farm');
  await expect.poll(() => page.evaluate(() => window.__farm?.scene.creatures)).toBe(POPULATION);
  await expect.poll(() => page.evaluate(() => window.__farm?.scene.poseUpdates ?? 0)).toBeGreaterThan(updatesBefore);
  await expect(page.getByTestId('scene-caption')).toHaveText(
    `Generation 0 · ${POPULATION} creatures at rest · press Start`,
  );
  const env = await firstEnv(page);
  expect(env.status).toBe('ready');
  expect(env.generationsDone).toBe(0);
  expect(env.posesReceived, 'poses streamed before Start').toBe(0);
  const points = await page.evaluate((n) => window.__farm?.probe(n) ?? [], POPULATION);
  expect(points).toHaveLength(POPULATION);
  return points;
}

type Overlaid = { __overlayOff?: unknown };

test('the farm shows generation 0 at rest before Start, and again after Reset', async ({ page }) => {
  // What the view had drawn at the moment the start-up overlay was hidden.
  await page.addInitScript(() => {
    new MutationObserver((records) => {
      for (const r of records) {
        const el = r.target as HTMLElement;
        if (el.dataset.testid === 'scene-overlay' && el.hidden && (window as Overlaid).__overlayOff === undefined) {
          (window as Overlaid).__overlayOff = window.__farm ? { ...window.__farm.scene } : 'no hooks';
        }
      }
    }).observe(document, { subtree: true, attributes: true, attributeFilter: ['hidden'] });
  });
  await openFarm(page, `task=quadbot-stand&mode=watch&pop=${POPULATION}&episode=1`);
  const points = await expectFarmAtRest(page, 0);
  await expect(page.getByTestId('scene-overlay')).toBeHidden();
  const atOff = await page.evaluate(() => (window as Overlaid).__overlayOff);
  expect(atOff, 'the view when the overlay came off').toMatchObject({ content: 'farm', creatures: POPULATION });
  const { poseUpdates, drawnPoseUpdates } = atOff as { poseUpdates: number; drawnPoseUpdates: number };
  expect(poseUpdates, 'poses placed when the overlay came off').toBeGreaterThan(0);
  expect(drawnPoseUpdates, 'the placed poses were drawn when the overlay came off').toBe(poseUpdates);

  // Every creature is in view, and no two share a grid cell.
  const box = await page.getByTestId('scene-canvas').boundingBox();
  if (!box) throw new Error('the canvas has no box');
  for (const [x, y] of points) {
    expect(x).toBeGreaterThan(0);
    expect(x).toBeLessThan(box.width);
    expect(y).toBeGreaterThan(0);
    expect(y).toBeLessThan(box.height);
  }
  const gaps = points.flatMap((a, i) => points.slice(i + 1).map((b) => Math.hypot(a[0] - b[0], a[1] - b[1])));
  expect(Math.min(...gaps), 'closest two creatures on screen (px)').toBeGreaterThan(10);

  // The canvas shows them: a creature's body differs from the ground halfway to
  // its neighbour in the row (the grid leaves ground between creatures).
  await expect.poll(() => page.evaluate(() => window.__farm?.scene.framesRendered ?? 0)).toBeGreaterThan(0);
  const shot = decodePng(await page.getByTestId('scene-canvas').screenshot());
  const scaleX = shot.width / box.width;
  const scaleY = shot.height / box.height;
  const contrasts: number[] = [];
  for (let i = 0; i + 1 < points.length; i += 1) {
    const [ax, ay] = points[i] as [number, number];
    const [bx, by] = points[i + 1] as [number, number];
    const body = patch(shot, ax * scaleX, ay * scaleY);
    const ground = patch(shot, ((ax + bx) / 2) * scaleX, ((ay + by) / 2) * scaleY);
    contrasts.push(distance(body, ground));
  }
  const visible = contrasts.filter((d) => d > 40).length;
  expect(
    visible,
    `colour difference creature vs ground between creatures: ${contrasts.map((d) => d.toFixed(0)).join(', ')}`,
  ).toBeGreaterThanOrEqual(Math.ceil(contrasts.length / 2));

  // Reset: a new population, shown at rest the same way.
  const updates = await page.evaluate(() => window.__farm?.scene.poseUpdates ?? 0);
  await page.getByTestId('farm-reset').click();
  await expect(page.getByTestId('farm-status')).toHaveText('Ready', { timeout: 30_000 });
  await expectFarmAtRest(page, updates);

  // Start: the same creatures come alive (poses stream), still POPULATION of them.
  await page.getByTestId('farm-start').click();
  await expect.poll(async () => (await firstEnv(page)).posesReceived, { timeout: 30_000 }).toBeGreaterThan(0);
  expect(await page.evaluate(() => window.__farm?.scene.creatures)).toBe(POPULATION);
});
