import { describe, expect, it } from 'vitest';
import { FitnessAssembler, scheduleChunks, type Chunk } from '../web/src/workers/env/chunking';

/** A stand-in for pure genome evaluation: fitness depends on the index only. */
const fitnessOf = (i: number): number => Math.sin(i * 12.9898) * 43758.5453;

/** Evaluates `total` genomes in the given chunks, returning results in a shuffled arrival order. */
function evaluateInChunks(total: number, workers: number): Float64Array {
  const chunks = scheduleChunks(total, workers);
  const results = chunks.map((c) => {
    const f = new Float64Array(c.end - c.start);
    for (let i = c.start; i < c.end; i += 1) f[i - c.start] = fitnessOf(i);
    return { start: c.start, f, flags: new Uint8Array(c.end - c.start).fill(c.start % 2) };
  });
  // Helpers finish in any order: arrival order must not matter.
  results.reverse();
  const a = new FitnessAssembler(total);
  for (const r of results) a.put(r.start, r.f, r.flags);
  expect(a.complete).toBe(true);
  return a.fitness;
}

/** Checks that `chunks` cover 0..total once, in order, none empty; returns their sizes. */
function expectContiguous(chunks: Chunk[], total: number): number[] {
  let next = 0;
  for (const c of chunks) {
    expect(c.start).toBe(next);
    expect(c.end).toBeGreaterThan(c.start);
    next = c.end;
  }
  expect(next).toBe(total);
  return chunks.map((c) => c.end - c.start);
}

describe('chunking genomes across helpers', () => {
  it('schedules big chunks first and small ones last, covering every genome once', () => {
    for (const total of [0, 1, 3, 8, 77, 84, 150]) {
      for (const workers of [1, 2, 3, 4, 8]) {
        const sizes = expectContiguous(scheduleChunks(total, workers), total);
        for (let i = 1; i < sizes.length; i += 1) expect(sizes[i]).toBeLessThanOrEqual(sizes[i - 1] as number);
        expect(Math.min(...sizes, 1)).toBeGreaterThanOrEqual(1);
        // Each chunk takes 1 / (2 × workers) of what is left, rounded up.
        if (total > 0) expect(sizes[0]).toBe(Math.ceil(total / (2 * workers)));
      }
    }
    const paper = scheduleChunks(77, 2).map((c) => c.end - c.start);
    expect(paper[0]).toBe(20); // a quarter of 77, rounded up
    expect(paper.at(-1)).toBe(1); // the tail is single creatures
    expect(paper.length).toBeLessThanOrEqual(16); // and messages stay few
    expect(scheduleChunks(3, 4).length).toBe(3);
    // A larger minimum keeps chunks at that size until the last one.
    const coarse = scheduleChunks(77, 2, 4).map((c) => c.end - c.start);
    coarse.slice(0, -1).forEach((n) => expect(n).toBeGreaterThanOrEqual(4));
  });

  it('puts fitness back in genome order whatever the number of workers (bit for bit)', () => {
    const one = evaluateInChunks(84, 1);
    for (const workers of [2, 3, 4, 16]) {
      const many = evaluateInChunks(84, workers);
      expect(new Uint8Array(many.buffer)).toEqual(new Uint8Array(one.buffer));
    }
  });

  it('sums the evaluator time of the chunks', () => {
    const a = new FitnessAssembler(4);
    a.put(0, new Float64Array(2), new Uint8Array(2), 12.5);
    a.put(2, new Float64Array(2), new Uint8Array(2), 7.5);
    expect(a.busyMs).toBe(20);
  });

  it('refuses overlaps, out-of-range chunks and mismatched flags', () => {
    const a = new FitnessAssembler(10);
    a.put(0, new Float64Array(5), new Uint8Array(5));
    expect(() => a.put(4, new Float64Array(2), new Uint8Array(2))).toThrow(/genome 4 was evaluated twice/);
    expect(() => a.put(8, new Float64Array(3), new Uint8Array(3))).toThrow(/outside the generation/);
    expect(() => a.put(5, new Float64Array(2), new Uint8Array(1))).toThrow(/flags/);
    expect(a.complete).toBe(false);
    a.put(5, new Float64Array(5), new Uint8Array(5));
    expect(a.complete).toBe(true);
    expect(a.done).toBe(10);
  });

  it('rejects nonsense sizes', () => {
    expect(() => scheduleChunks(-1, 2)).toThrow();
    expect(() => scheduleChunks(5, 0)).toThrow();
  });
});
