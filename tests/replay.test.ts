import { describe, expect, it } from 'vitest';
import { frameAtSeconds, replayFrameAt } from '../web/src/creature/replay';

describe('champion replay timing', () => {
  it('plays at real time, holds the last frame, then loops', () => {
    const dt = 1 / 50; // 20 ms per frame
    expect(replayFrameAt(0, 100, dt, 500)).toBe(0);
    expect(replayFrameAt(19, 100, dt, 500)).toBe(0);
    expect(replayFrameAt(20, 100, dt, 500)).toBe(1);
    expect(replayFrameAt(1999, 100, dt, 500)).toBe(99);
    expect(replayFrameAt(2300, 100, dt, 500)).toBe(99);
    expect(replayFrameAt(2500, 100, dt, 500)).toBe(0);
    expect(replayFrameAt(2540, 100, dt, 500)).toBe(2);
  });

  it('is safe on degenerate input', () => {
    expect(replayFrameAt(100, 0, 0.02)).toBe(0);
    expect(replayFrameAt(Number.NaN, 10, 0.02)).toBe(0);
    expect(replayFrameAt(100, 10, 0)).toBe(0);
  });

  it('finds the frame a still holds: the nearest recorded one, none past the last', () => {
    const dt = 1 / 60;
    expect(frameAtSeconds(0, 301, dt)).toBe(0);
    expect(frameAtSeconds(0.3, 301, dt)).toBe(18);
    expect(frameAtSeconds(0.6, 301, dt)).toBe(36);
    expect(frameAtSeconds(0.305, 301, dt)).toBe(18);
    expect(frameAtSeconds(0.31, 301, dt)).toBe(19);
    expect(frameAtSeconds(5, 301, dt)).toBe(300);
    expect(frameAtSeconds(5.02, 301, dt)).toBeNull();
    // An episode that ended early (121 frames: 2 s).
    expect(frameAtSeconds(2, 121, dt)).toBe(120);
    expect(frameAtSeconds(3, 121, dt)).toBeNull();
    expect(frameAtSeconds(-0.1, 301, dt)).toBeNull();
    expect(frameAtSeconds(Number.NaN, 301, dt)).toBeNull();
    expect(frameAtSeconds(1, 0, dt)).toBeNull();
    expect(frameAtSeconds(1, 10, 0)).toBeNull();
  });
});
