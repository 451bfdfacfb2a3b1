import { describe, expect, it } from 'vitest';
import { SpeciesHistory } from '../web/src/farm/species-history';

const sp = (id: number, size: number) => ({ id, size, best: 0 });

describe('species history', () => {
  it('stacks bands bottom-up with the tops as running sums', () => {
    const h = new SpeciesHistory();
    h.push(0, [sp(1, 10)]);
    h.push(1, [sp(1, 6), sp(2, 4)]);
    h.push(2, [sp(2, 7), sp(3, 3)]);
    const s = h.stacked();
    expect(s.generations).toEqual([0, 1, 2]);
    expect(s.bands.map((b) => b.id)).toEqual([1, 2, 3]);
    expect(s.bands[0]?.size).toEqual([10, 6, 0]);
    expect(s.bands[2]?.top).toEqual([10, 10, 10]);
  });

  it('groups small species into one band beyond the limit', () => {
    const h = new SpeciesHistory();
    h.push(0, [sp(1, 50), sp(2, 20), sp(3, 5), sp(4, 5)]);
    const s = h.stacked(2);
    expect(s.bands.map((b) => b.id)).toEqual([1, 2, null]);
    expect(s.bands[2]?.size).toEqual([10]);
    expect(s.bands[2]?.top).toEqual([80]);
  });

  it('keeps bounded memory and the newest generation', () => {
    const h = new SpeciesHistory(10);
    for (let g = 0; g < 100; g += 1) h.push(g, [sp(g % 3, 5)]);
    expect(h.length).toBeLessThanOrEqual(10);
    expect(h.stacked().generations.at(-1)).toBe(99);
    expect(() => new SpeciesHistory(1)).toThrow();
  });
});
