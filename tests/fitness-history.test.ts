import { describe, expect, it } from 'vitest';
import { FitnessHistoryRecorder } from '../web/src/neat/fitness-history';

describe('fitness history', () => {
  it('keeps everything below capacity', () => {
    const h = new FitnessHistoryRecorder(10);
    for (let g = 0; g < 10; g += 1) h.push(g, g / 10, g / 20);
    expect(h.snapshot().generations).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9]);
  });

  it('thins to at most capacity, keeping the newest and staying aligned', () => {
    const h = new FitnessHistoryRecorder(8);
    for (let g = 0; g < 1000; g += 1) h.push(g, g * 2, g * 3);
    const s = h.snapshot();
    expect(s.generations.length).toBeLessThanOrEqual(8);
    expect(s.generations.length).toBeGreaterThanOrEqual(4);
    expect(s.generations[s.generations.length - 1]).toBe(999);
    s.generations.forEach((g, i) => {
      expect(s.best[i]).toBe(g * 2);
      expect(s.mean[i]).toBe(g * 3);
    });
    const sorted = [...s.generations].sort((a, b) => a - b);
    expect(s.generations).toEqual(sorted);
  });

  it('returns copies', () => {
    const h = new FitnessHistoryRecorder(4);
    h.push(0, 1, 1);
    const s = h.snapshot();
    s.best.push(99);
    expect(h.snapshot().best).toEqual([1]);
  });

  it('rejects a useless capacity', () => {
    expect(() => new FitnessHistoryRecorder(1)).toThrow(/capacity/);
  });
});
