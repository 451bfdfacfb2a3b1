/**
 * `#/play?…&t=<seconds>` (issue 12 §4, the stills of `npm run stills`): the
 * shared creature view holds both replays at the recorded frame nearest to
 * that episode time instead of playing them. The 3D view shows that frame
 * and stays on it (its pixels do not change), the exported clip stands at
 * the same time with the pose the physics replay recorded for that frame,
 * and the captions say so; a time that is not one, or is past the episode,
 * is said in the page.
 */
import type { Locator, Page } from '@playwright/test';
import type { PlayHooks } from '../web/src/play/play-hooks';
import { EXPORT_TOLERANCE } from '../web/src/protocol/env';
import { expect, test } from './fixtures';
import { decodePng } from './png';
import { serveSrcFiles, type SrcFiles } from './src-server';

type W = { __play?: PlayHooks };

// The test server's certificate is self-signed.
test.use({ ignoreHTTPSErrors: true, viewport: { width: 1280, height: 800 } });

let files: SrcFiles;
test.beforeAll(async () => {
  files = await serveSrcFiles();
});
test.afterAll(async () => {
  await files.close();
});

const open = (page: Page, query: string): Promise<unknown> =>
  page.goto(`./#/play?src=${encodeURIComponent(`${files.origin}/cors/champion.run.json`)}${query}`);
/** The hooks' plain values now. */
const state = (
  page: Page,
): Promise<{
  heldFrame: number | null;
  shownFrame: number;
  physicsFrames: number;
  dtSeconds: number;
  kinematicState: string;
  kinematicTime: number;
} | null> =>
  page.evaluate(() => {
    const p = (window as W).__play;
    return p
      ? {
          heldFrame: p.heldFrame,
          shownFrame: p.shownFrame,
          physicsFrames: p.physicsFrames,
          dtSeconds: p.dtSeconds,
          kinematicState: p.kinematicState,
          kinematicTime: p.kinematic?.time ?? -1,
        }
      : null;
  });

/** The 3D view's pixels, caption masked (its text names the frame). */
async function pixels(page: Page, scene: Locator): Promise<Uint8Array> {
  return decodePng(await scene.screenshot({ mask: [page.getByTestId('scene-caption')], animations: 'disabled' })).data;
}

function differing(a: Uint8Array, b: Uint8Array): number {
  let n = 0;
  for (let i = 0; i < Math.min(a.length, b.length); i += 4)
    if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2]) n += 1;
  return n + Math.abs(a.length - b.length) / 4;
}

/** The 3D view's statistics (what its worker reported last). */
const sceneStats = (page: Page) => page.evaluate(() => (window as W).__play?.scene ?? null);

/** Waits until the 3D view has drawn the latest poses it was given (the held frame). */
async function drawn(page: Page): Promise<void> {
  await expect
    .poll(
      async () => {
        const s = await sceneStats(page);
        return s !== null && s.poseUpdates > 0 && s.drawnPoseUpdates === s.poseUpdates;
      },
      { timeout: 15_000 },
    )
    .toBe(true);
}

/** Opens the run file held at `t` and waits until both views show it. */
async function openHeld(page: Page, t: string): Promise<number> {
  await open(page, `&t=${t}`);
  await expect(page.getByTestId('play-verdict')).toHaveAttribute('data-state', 'identical', { timeout: 60_000 });
  await expect.poll(async () => (await state(page))?.kinematicState, { timeout: 30_000 }).toBe('shown');
  const held = (await state(page))?.heldFrame;
  if (typeof held !== 'number') throw new Error('no held frame');
  await expect.poll(async () => (await state(page))?.shownFrame, { timeout: 15_000 }).toBe(held);
  return held;
}

test('t= holds the physics replay and the clip at one recorded frame', async ({ page }) => {
  const held = await openHeld(page, '1.5');
  const dt = (await state(page))?.dtSeconds ?? 0;
  expect(held).toBe(Math.round(1.5 / dt));
  await expect(page.getByTestId('scene-caption')).toHaveText(
    new RegExp(`physics replay .* held at 1\\.5 s \\(frame ${held}, of \\d+ recorded\\)`),
  );
  await expect(page.getByTestId('kinematic-caption')).toHaveText(
    new RegExp(`no physics · held at 1\\.5 s \\(frame ${held},`),
  );

  // The pose held differs from the start's: the test would see a replay stuck at frame 0.
  const start = (await page.evaluate(() => (window as W).__play?.physicsPose(0))) ?? [];
  const pose = (await page.evaluate((f) => (window as W).__play?.physicsPose(f), held)) ?? [];
  expect(pose.length).toBe(start.length);
  expect(Math.hypot(...pose.slice(0, 3).map((v, i) => v - (start[i] as number)))).toBeGreaterThan(0.01);

  // Held: while the replay's clock runs on two more seconds (120 frames a playing
  // replay would show), the view reports no other frame and draws the same pixels.
  const scene = page.getByTestId('scene');
  await drawn(page);
  const first = await pixels(page, scene);
  const clock = (await sceneStats(page))?.replayClockMs ?? 0;
  await expect
    .poll(async () => (await sceneStats(page))?.replayClockMs ?? 0, { timeout: 30_000 })
    .toBeGreaterThanOrEqual(clock + 2000);
  const after = await state(page);
  expect(after?.physicsFrames).toBe(1);
  expect(after?.shownFrame).toBe(held);
  expect(differing(first, await pixels(page, scene)), 'pixels changed while held').toBe(0);

  // The clip stands at the held frame's time with the pose the physics replay recorded there.
  expect(after?.kinematicTime).toBeCloseTo(held * dt, 6);
  const got =
    (await page.evaluate(() => (window as W).__play?.kinematicPose((window as W).__play?.kinematic?.time ?? -1))) ?? [];
  expect(got.length).toBe(pose.length);
  let mm = 0;
  let deg = 0;
  for (let o = 0; o < pose.length; o += 7) {
    const [x, y, z, qx, qy, qz, qw] = pose.slice(o, o + 7) as [number, number, number, number, number, number, number];
    const [gx, gy, gz, hx, hy, hz, hw] = got.slice(o, o + 7) as [
      number,
      number,
      number,
      number,
      number,
      number,
      number,
    ];
    mm = Math.max(mm, 1000 * Math.hypot(gx - x, gy - y, gz - z));
    deg = Math.max(deg, (2 * Math.acos(Math.min(1, Math.abs(qx * hx + qy * hy + qz * hz + qw * hw))) * 180) / Math.PI);
  }
  expect(mm).toBeLessThanOrEqual(EXPORT_TOLERANCE.mm);
  expect(deg).toBeLessThanOrEqual(EXPORT_TOLERANCE.deg);

  // Another time draws another picture, from the same camera (framed on the first frame).
  await openHeld(page, '0');
  await drawn(page);
  await expect
    .poll(async () => differing(first, await pixels(page, scene)), { message: 't=0 looks like t=1.5', timeout: 15_000 })
    .toBeGreaterThan(200);
});

test('a time that is not one, or is past the episode, is said in the page', async ({ page }) => {
  const cases: Array<[string, RegExp]> = [
    ['&t=abc', /t=abc is not an episode time: give seconds from 0 to 600/],
    ['&t=-1', /t=-1 is not an episode time/],
    ['&t=601', /t=601 is not an episode time/],
    ['&t=7.5', /t=7\.5 is past the end of this episode: its last frame is at 5 s \(frame 300;/],
  ];
  for (const [query, message] of cases) {
    await open(page, query);
    const problem = page.getByTestId('play-problem');
    await expect(problem, query).toBeVisible({ timeout: 60_000 });
    await expect(problem, query).toHaveText(message);
    await expect(page.getByTestId('scene-caption')).toBeHidden();
  }
});
