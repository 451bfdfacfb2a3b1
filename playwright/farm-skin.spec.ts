/**
 * Skinned rendering of an imported creature (issue 10 §4): after *Evolve*
 * on RiggedFigure, watch mode draws the original mesh and its bones follow
 * the bodies. Read through the page's probe (`__farm.skinProbe()`: what
 * three.js skins with): every followed bone sits at `body · offset` (the
 * offsets from the downloaded creature file, computed here), a vertex its
 * bone moves alone keeps its place in that body's frame while the bodies
 * move, and the "Model mesh" toggle switches to the bodies as shapes and
 * back; the turbo replay is drawn as the mesh too, and so is the farm when
 * the page renders the view itself (no OffscreenCanvas). A reloaded page
 * that resumes the run without the model says why it draws bodies, and
 * draws the mesh once the model is imported again; a share link's play view
 * says why it draws bodies.
 */
import { readModel } from '../scripts/lib/models.mjs';
import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import type { PlayHooks } from '../web/src/play/play-hooks';
import type { SkinProbePart } from '../web/src/protocol/render';
import { envStates, openFarm } from './farm-helpers';
import { expect, test } from './fixtures';

const QUERY = 'task=quadbot-stand&mode=watch&pop=4&episode=4&seed=2';
/** How far a bone may sit from `body · offset` (m): float32 poses and matrices. */
const BONE_TOLERANCE_M = 2e-3;
/** How far a probed vertex may drift in its body's frame (m). */
const VERTEX_TOLERANCE_M = 5e-3;

type V3 = [number, number, number];
type Q = [number, number, number, number];

/** Each followed bone at `body · offset` (the creature file's offsets); throws naming the part otherwise. */
function expectBonesOnBodies(
  probe: SkinProbePart[],
  creature: { parts: Array<{ bone: { offset: { translation: V3 } } }> },
): void {
  probe.forEach((part, k) => {
    const t = creature.parts[k]!.bone.offset.translation;
    const r = rotate(part.body.slice(3, 7) as Q, t);
    const gap = dist(part.bone!, [part.body[0]! + r[0], part.body[1]! + r[1], part.body[2]! + r[2]]);
    expect(gap, `part ${k}'s bone is ${gap} m from body · offset`).toBeLessThan(BONE_TOLERANCE_M);
  });
}

function rotate(q: Q, v: V3): V3 {
  const [x, y, z, w] = q;
  // v + 2w(q×v) + 2 q×(q×v)
  const cx = y * v[2] - z * v[1];
  const cy = z * v[0] - x * v[2];
  const cz = x * v[1] - y * v[0];
  const ccx = y * cz - z * cy;
  const ccy = z * cx - x * cz;
  const ccz = x * cy - y * cx;
  return [v[0] + 2 * (w * cx + ccx), v[1] + 2 * (w * cy + ccy), v[2] + 2 * (w * cz + ccz)];
}
const conj = (q: Q): Q => [-q[0], -q[1], -q[2], q[3]];
const dist = (a: readonly number[], b: readonly number[]): number =>
  Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);
/** `p` (world) in the frame of the body pose `b` (x, y, z, qx, qy, qz, qw). */
const inBody = (b: number[], p: number[]): V3 =>
  rotate(conj(b.slice(3, 7) as Q), [p[0]! - b[0]!, p[1]! - b[1]!, p[2]! - b[2]!]);

async function skinProbe(page: Page): Promise<SkinProbePart[] | null> {
  return page.evaluate(() => (window.__farm ? window.__farm.skinProbe() : null));
}
const skinState = (page: Page): Promise<string> => page.evaluate(() => window.__farm?.scene.skin ?? 'none');

async function importFigure(page: Page): Promise<{ parts: Array<{ bone: { offset: { translation: V3 } } }> }> {
  const figure = Buffer.from(readModel('RiggedFigure.glb'));
  await page
    .getByTestId('import-file')
    .setInputFiles({ name: 'RiggedFigure.glb', mimeType: 'model/gltf-binary', buffer: figure });
  await expect(page.getByTestId('import-note')).toHaveAttribute('data-parts', '15', { timeout: 30_000 });
  const download = page.waitForEvent('download');
  await page.getByTestId('import-download').click();
  return JSON.parse(readFileSync(await (await download).path(), 'utf8'));
}

/** Imports the figure and *Evolve*s its stand template; resolves with the creature file once the environment is ready. */
async function evolveFigure(page: Page): Promise<Awaited<ReturnType<typeof importFigure>>> {
  const creature = await importFigure(page);
  await page.getByTestId('import-template').selectOption('stand');
  await page.getByTestId('import-evolve').click();
  await expect.poll(async () => (await envStates(page))[0]?.status, { timeout: 60_000 }).toBe('ready');
  return creature;
}

/** Starts watch mode with the mesh shown; resolves once poses flow. */
async function watchMesh(page: Page): Promise<void> {
  await expect.poll(() => skinState(page), { timeout: 30_000 }).toBe('shown');
  await page.getByTestId('farm-start').click();
  await expect
    .poll(async () => (await envStates(page))[0]?.posesReceived ?? 0, { timeout: 60_000 })
    .toBeGreaterThan(20);
}

test('the imported figure is drawn as its mesh, bones following the bodies; the toggle shows the bodies', async ({
  page,
}) => {
  test.setTimeout(180_000);
  await openFarm(page, QUERY);
  const creature = await evolveFigure(page);
  await watchMesh(page);
  await expect(page.getByTestId('scene-skin-note')).toHaveText(
    /Drawn as RiggedFigure\.glb, its skeleton following the bodies/,
  );

  const first = await skinProbe(page);
  expect(first).toHaveLength(15);
  // Probes until some body has moved 2 cm (otherwise the checks below could pass on a frozen mesh).
  const moved = (a: SkinProbePart[], b: SkinProbePart[] | null): number =>
    a.filter((p, k) => b?.[k] && dist(p.body, b[k]!.body) > 0.02).length;
  let second = null as SkinProbePart[] | null;
  await expect
    .poll(
      async () => {
        second = await skinProbe(page);
        return moved(first!, second);
      },
      { timeout: 30_000 },
    )
    .toBeGreaterThan(0);
  expect(second).toHaveLength(15);
  let vertices = 0;
  for (const probe of [first!, second!]) expectBonesOnBodies(probe, creature);
  first!.forEach((a, k) => {
    const b = second![k]!;
    if (!a.vertex || !b.vertex) return;
    // The skinned vertex rides with its body: same place in the body's frame.
    expect(dist(inBody(a.body, a.vertex), inBody(b.body, b.vertex))).toBeLessThan(VERTEX_TOLERANCE_M);
    vertices += 1;
  });
  expect(vertices).toBeGreaterThan(5);

  // The toggle: bodies as shapes, then the mesh again.
  await page.getByTestId('farm-skin').uncheck();
  await expect.poll(() => skinState(page)).toBe('hidden');
  expect(await skinProbe(page)).toBeNull();
  await expect(page.getByTestId('scene-skin-note')).toHaveText(/Drawn as bodies \(“Model mesh” is off\)/);
  await page.getByTestId('farm-skin').check();
  await expect.poll(() => skinState(page)).toBe('shown');
  expect(await skinProbe(page)).toHaveLength(15);

  // Turbo: the champion's replay is drawn as the mesh too.
  await page.getByTestId('farm-speed-turbo').click();
  await expect
    .poll(async () => (await envStates(page))[0]?.replayGeneration ?? null, { timeout: 90_000 })
    .not.toBeNull();
  await expect.poll(() => page.evaluate(() => window.__farm?.scene.content)).toBe('single');
  await expect.poll(() => skinState(page)).toBe('shown');
  const replayed = await skinProbe(page);
  expect(replayed).toHaveLength(15);
  expectBonesOnBodies(replayed!, creature);
});

test('without OffscreenCanvas the page draws the mesh itself, bones on the bodies', async ({ page }) => {
  test.setTimeout(120_000);
  await page.addInitScript(() => {
    delete (HTMLCanvasElement.prototype as { transferControlToOffscreen?: unknown }).transferControlToOffscreen;
  });
  await openFarm(page, QUERY);
  const creature = await evolveFigure(page);
  await watchMesh(page);
  const probe = await skinProbe(page);
  expect(probe).toHaveLength(15);
  expectBonesOnBodies(probe!, creature);
});

test('a resumed run without its model is drawn as bodies and says why, until the model is imported again', async ({
  page,
}) => {
  test.setTimeout(180_000);
  await openFarm(page, 'task=quadbot-stand&mode=turbo&pop=4&episode=1&seed=5&skin=on');
  await evolveFigure(page);
  await page.getByTestId('farm-step').click();
  await expect(page.getByTestId('farm-saved-note')).toHaveAttribute('data-generation', '1', { timeout: 60_000 });

  await page.reload();
  await openFarm(page, 'task=quadbot-stand&mode=turbo&pop=4&episode=1&seed=5');
  const resume = page.getByTestId('farm-resume-run');
  await expect(resume).toHaveText(/riggedfigure-stand/);
  await resume.click();
  await expect.poll(async () => (await envStates(page))[0]?.task, { timeout: 60_000 }).toBe('riggedfigure-stand');
  const note = page.getByTestId('scene-skin-note');
  await expect(note).toHaveText(
    /Drawn as bodies: RiggedFigure\.glb is not loaded in this page; import it under “Bring your own creature”/,
    { timeout: 30_000 },
  );
  await expect(note).toHaveAttribute('data-state', 'fallback');
  expect(await skinState(page)).toBe('none');
  // Importing the model again pairs it with the running creature (same hash).
  await importFigure(page);
  await expect.poll(() => skinState(page), { timeout: 30_000 }).toBe('shown');
  await expect(note).toHaveText(/Drawn as RiggedFigure\.glb/);
});

test('a share link of an imported creature says why the play view draws bodies', async ({ page }) => {
  test.setTimeout(180_000);
  await openFarm(page, 'task=quadbot-stand&mode=turbo&pop=4&episode=1&seed=6');
  await evolveFigure(page);
  await page.getByTestId('farm-step').click();
  await expect
    .poll(async () => (await envStates(page))[0]?.replayGeneration ?? null, { timeout: 90_000 })
    .not.toBeNull();
  await page.getByTestId('farm-share').click();
  const link = page.getByTestId('farm-share-link');
  await expect(link).toHaveValue(/#\/play\?c=/, { timeout: 30_000 });
  await page.goto(await link.inputValue());
  await expect
    .poll(() => page.evaluate(() => (window as { __play?: PlayHooks }).__play?.state), { timeout: 60_000 })
    .toBe('shown');
  await expect(page.getByTestId('scene-skin-note')).toHaveText(
    /Drawn as bodies: this link carries the creature file but not the model/,
  );
});
