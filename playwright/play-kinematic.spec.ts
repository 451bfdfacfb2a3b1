/**
 * The kinematic replay (issue 9 §4): the shared creature view plays the
 * exported `.glb` clip with three.js (GLTFLoader + AnimationMixer, no
 * physics) beside the physics replay. Both must move, and at sampled
 * recorded frames every part of the clip must sit where the physics replay
 * put it, within the export's keyframe-reduction tolerance (1 mm, 0.5°).
 */
import type { PlayHooks } from '../web/src/play/play-hooks';
import { EXPORT_TOLERANCE } from '../web/src/protocol/env';
import { expect, test } from './fixtures';
import { hostileLinks } from './hostile-links';

type W = { __play?: PlayHooks };

test('the exported clip replays beside the physics replay with the same poses', async ({ page }) => {
  const { valid } = await hostileLinks();
  await page.goto(`./#/play?c=${valid}`);
  await expect(page.getByTestId('play-verdict')).toHaveAttribute('data-state', 'identical', { timeout: 60_000 });
  await expect.poll(() => page.evaluate(() => (window as W).__play?.kinematicState), { timeout: 30_000 }).toBe('shown');
  await expect(page.getByTestId('kinematic-caption')).toHaveText(
    /kinematic replay: the exported \.glb clip .* no physics/,
  );
  await expect(page.getByTestId('scene-caption')).toHaveText(/physics replay/);

  // Both play: the physics replay's frames and the clip's clock move.
  const before = await page.evaluate(() => {
    const p = (window as W).__play;
    return { frames: p?.physicsFrames ?? 0, time: p?.kinematic?.time ?? -1, drawn: p?.kinematic?.framesDrawn ?? 0 };
  });
  await expect
    .poll(() => page.evaluate(() => (window as W).__play?.physicsFrames ?? 0), { timeout: 15_000 })
    .toBeGreaterThan(before.frames);
  await expect
    .poll(() => page.evaluate(() => (window as W).__play?.kinematic?.time), { timeout: 15_000 })
    .not.toBe(before.time);
  const k = await page.evaluate(() => (window as W).__play?.kinematic);
  expect(k?.duration).toBeGreaterThan(0.5);
  if (k?.drawing)
    await expect
      .poll(() => page.evaluate(() => (window as W).__play?.kinematic?.framesDrawn ?? 0))
      .toBeGreaterThan(before.drawn);

  // Poses agree at sampled recorded frames.
  const errors = await page.evaluate(() => {
    const p = (window as W).__play;
    if (!p || !p.kinematic) throw new Error('no kinematic replay');
    const frames = Math.floor(p.kinematic.duration / p.dtSeconds) + 1;
    let mm = 0;
    let deg = 0;
    let samples = 0;
    for (const f of [0, Math.floor(frames / 3), Math.floor(frames / 2), Math.floor((2 * frames) / 3), frames - 1]) {
      const want = p.physicsPose(f);
      const got = p.kinematicPose(f * p.dtSeconds);
      if (!want || !got) throw new Error(`no pose at frame ${f}`);
      for (let o = 0; o < want.length; o += 7) {
        const [x, y, z, qx, qy, qz, qw] = want.slice(o, o + 7) as [
          number,
          number,
          number,
          number,
          number,
          number,
          number,
        ];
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
        const dot = Math.min(1, Math.abs(qx * hx + qy * hy + qz * hz + qw * hw));
        deg = Math.max(deg, (2 * Math.acos(dot) * 180) / Math.PI);
        samples += 1;
      }
    }
    return { mm, deg, samples };
  });
  console.log(`kinematic vs physics replay: ${JSON.stringify(errors)}`);
  expect(errors.samples).toBeGreaterThanOrEqual(5);
  expect(errors.mm).toBeLessThanOrEqual(EXPORT_TOLERANCE.mm);
  expect(errors.deg).toBeLessThanOrEqual(EXPORT_TOLERANCE.deg);
});
