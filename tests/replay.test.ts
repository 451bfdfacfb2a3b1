import { describe, expect, it } from 'vitest';
import { replayFrameAt } from '../web/src/farm/replay';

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
});
