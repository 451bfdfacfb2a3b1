import { describe, expect, it } from 'vitest';
import {
  describeStorageError,
  isSavedRun,
  newRunId,
  SAVED_RUN_VERSION,
  type SavedRun,
} from '../web/src/farm/saved-runs';

function savedRun(): SavedRun {
  return {
    version: SAVED_RUN_VERSION,
    id: newRunId(),
    savedAt: 1_700_000_000_000,
    task: 'quadbot-stand',
    taskJson: '{}',
    creatureJson: '{}',
    seed: 1,
    overrides: { population: 8, episodeSeconds: 1 },
    neat: { weight_mutate_rate: 0.8 },
    evaluator: 'fitness += body.y',
    mode: 'turbo',
    generation: 5,
    checkpoint: new Uint8Array([67, 70, 83, 69, 1]),
    history: {
      fitness: { generations: [0, 1, 2, 3, 4], best: [1, 2, 2, 3, 4.5], mean: [0.1, 0.2, Number.NaN, 0.4, 0.5] },
      species: [0, 1, 2, 3, 4].map((generation) => ({
        generation,
        sizes: [
          [1, 6],
          [2, 2],
        ] as Array<[number, number]>,
      })),
      solvedAt: null,
      last: null,
    },
  };
}

describe('saved runs', () => {
  it('accepts a whole record as storage gives it back', () => {
    expect(isSavedRun(structuredClone(savedRun()))).toBe(true);
    // An imported creature's run carries its template's name (and its own files).
    expect(isSavedRun({ ...savedRun(), task: 'figure-stand' })).toBe(true);
  });

  it('refuses records of another version or with a damaged field', () => {
    const r = savedRun();
    expect(isSavedRun({ ...r, version: 2 })).toBe(false);
    expect(isSavedRun({ ...r, task: 'xor' })).toBe(false);
    expect(isSavedRun({ ...r, task: '../quadbot-stand' })).toBe(false);
    expect(isSavedRun({ ...r, task: '' })).toBe(false);
    expect(isSavedRun({ ...r, seed: -1 })).toBe(false);
    expect(isSavedRun({ ...r, checkpoint: [1, 2, 3] })).toBe(false);
    expect(isSavedRun({ ...r, checkpoint: new Uint8Array(0) })).toBe(false);
    expect(isSavedRun({ ...r, neat: { x: 'big' } })).toBe(false);
    expect(isSavedRun({ ...r, mode: 'fast' })).toBe(false);
    expect(isSavedRun({ ...r, history: { ...r.history, fitness: { generations: [0], best: [], mean: [] } } })).toBe(
      false,
    );
    expect(isSavedRun({ ...r, history: { ...r.history, species: [{ generation: 0, sizes: [[1]] }] } })).toBe(false);
    expect(isSavedRun({ ...r, history: { ...r.history, last: { generation: 'x' } } })).toBe(false);
    expect(isSavedRun(null)).toBe(false);
    expect(isSavedRun('run')).toBe(false);
  });

  it('says what a storage failure means', () => {
    expect(describeStorageError(new DOMException('quota', 'QuotaExceededError'))).toMatch(/full/);
    expect(describeStorageError(new DOMException('no', 'SecurityError'))).toMatch(/private mode/);
    expect(describeStorageError(new Error('disk gone'))).toBe('disk gone');
  });

  it('gives every run its own id', () => {
    const ids = new Set(Array.from({ length: 100 }, newRunId));
    expect(ids.size).toBe(100);
  });
});
