import { describe, expect, it } from 'vitest';
import { POSE_FLOATS } from '../web/src/creature/farm-layout';
import { leaderIndex } from '../web/src/scene/follow-camera';
import { ReplayClock } from '../web/src/scene/replay-clock';

/** Poses of `xy.length` one-part creatures with their first part at (x, y, 0). */
function poses(xy: Array<[number, number]>): Float32Array {
  const out = new Float32Array(xy.length * POSE_FLOATS);
  xy.forEach(([x, y], i) => {
    out[i * POSE_FLOATS] = x;
    out[i * POSE_FLOATS + 1] = y;
    out[i * POSE_FLOATS + 6] = 1;
  });
  return out;
}

describe('the follow camera', () => {
  it('follows the walker furthest along, or the stander highest, skipping positions that are not finite', () => {
    const p = poses([
      [1, 0.5],
      [3, 0.2],
      [Number.NaN, Number.NaN],
      [2, 0.9],
    ]);
    expect(leaderIndex(p, 1, 4, true)).toBe(1);
    expect(leaderIndex(p, 1, 4, false)).toBe(3);
    // Only the creatures shown count.
    expect(leaderIndex(p, 1, 1, true)).toBe(0);
    expect(leaderIndex(new Float32Array(0), 1, 4, true)).toBeNull();
  });
});

describe('the replay clock', () => {
  const data = {
    poses: new Float32Array(3 * 2 * POSE_FLOATS).map((_, i) => i),
    frameCount: 3,
    partCount: 2,
    dtSeconds: 0.5,
    species: 1,
  };

  it('plays the recording at real time in a loop from when it began', () => {
    const clock = new ReplayClock(data, 1000);
    expect(clock.held).toBe(false);
    expect(clock.frameAt(1000)).toBe(0);
    expect(clock.frameAt(1600)).toBe(1);
    expect(clock.clockMs(1600.4)).toBe(600);
    expect(clock.clockMs(900)).toBe(0);
    expect(clock.posesAt(1)).toEqual(data.poses.subarray(2 * POSE_FLOATS, 4 * POSE_FLOATS));
    expect(clock.shown).toBe(-1);
  });

  it('holds a frame of the recording, and plays on when the held frame is not in it', () => {
    expect(new ReplayClock({ ...data, holdFrame: 2 }, 0).frameAt(123_456)).toBe(2);
    const outside = new ReplayClock({ ...data, holdFrame: 7 }, 0);
    expect(outside.held).toBe(true);
    expect(outside.frameAt(0)).toBe(0);
  });
});
