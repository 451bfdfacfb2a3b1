import { describe, expect, it } from 'vitest';
import { isMainToPlay, isPlayToMain, parseShareDescription } from '../web/src/protocol/play';
import { exactNumber, verdictOf } from '../web/src/share/verdict';

describe('shared creature verdict', () => {
  const base = {
    storedFitness: 1.5,
    recomputedFitness: 1.5,
    fitnessMatches: true,
    filesMatch: true,
    evaluatorEdited: false,
  };

  it('says identical bits when they are', () => {
    const v = verdictOf(base);
    expect(v.state).toBe('identical');
    expect(v.text).toMatch(/identical bits/);
    expect(v.notes).toEqual([]);
  });

  it('says a mismatch with both numbers, never hides it', () => {
    const v = verdictOf({ ...base, recomputedFitness: 1.5000000000000002, fitnessMatches: false });
    expect(v.state).toBe('mismatch');
    expect(v.text).toContain('1.5000000000000002');
    expect(v.text).toContain('1.5');
    expect(v.text).not.toMatch(/identical/);
  });

  it('says there is nothing to compare when no fitness was stored (a genome file)', () => {
    const v = verdictOf({
      ...base,
      storedFitness: Number.NaN,
      recomputedFitness: 3.25,
      fitnessMatches: false,
      hasStoredFitness: false,
    });
    expect(v.state).toBe('recomputed');
    expect(v.text).toContain('3.25');
    expect(v.text).toMatch(/stores no fitness/);
  });

  it('notes changed built-in files and an edited evaluator', () => {
    expect(verdictOf({ ...base, filesMatch: false, evaluatorEdited: true }).notes).toHaveLength(2);
    expect(exactNumber(Number.NaN)).toBe('NaN');
    expect(exactNumber(0.1 + 0.2)).toBe('0.30000000000000004');
  });

  it('reads describeShareLink JSON', () => {
    const d = parseShareDescription(
      '{"task":{"builtin":"quadbot-stand"},"creature":{"embedded":true},"generation":3,"runSeed":1,"fitness":2.5,"flags":0,"evaluatorEdited":false,"inputs":10,"outputs":8}',
    );
    expect(d).toEqual({
      taskBuiltin: 'quadbot-stand',
      creatureBuiltin: null,
      generation: 3,
      runSeed: 1,
      fitness: 2.5,
      evaluatorEdited: false,
      inputs: 10,
      outputs: 8,
    });
    expect(() => parseShareDescription('{"task":{"builtin":"../x"},"creature":{"embedded":true}}')).toThrow(/no task/);
    expect(() => parseShareDescription('[]')).toThrow();
  });
});

describe('play channel guards', () => {
  const replay = {
    generation: 1,
    species: 0,
    frameCount: 2,
    partCount: 1,
    poses: new Float32Array(14),
    activations: new Float32Array(0),
    activationNodes: [],
    network: null,
  };
  const view = {
    taskName: 'quadbot-stand',
    generation: 1,
    runSeed: 1,
    storedFitness: 2,
    recomputedFitness: 2,
    fitnessMatches: true,
    filesMatch: true,
    hasStoredFitness: true,
    evaluatorEdited: false,
    partShapesJson: '[]',
    worldShapesJson: '[]',
    dtSeconds: 1 / 60,
    replay,
  };

  it('accepts well-formed requests and answers', () => {
    expect(isMainToPlay({ type: 'play/describe', id: 1, payload: 'abc' })).toBe(true);
    expect(isMainToPlay({ type: 'play/open', id: 2, payload: 'abc', taskJson: '', creatureJson: '' })).toBe(true);
    expect(isMainToPlay({ type: 'play/export', id: 3, fps: 30 })).toBe(true);
    expect(isMainToPlay({ type: 'play/open-run', id: 4, text: '{}' })).toBe(true);
    expect(
      isMainToPlay({ type: 'play/open-genome', id: 5, genomeJson: '{}', taskJson: '{}', creatureJson: '{}', seed: 0 }),
    ).toBe(true);
    expect(isPlayToMain({ type: 'play/opened', id: 2, view })).toBe(true);
    expect(isPlayToMain({ type: 'play/export', id: 3, bytes: new Uint8Array(1), note: 'the whole episode' })).toBe(
      true,
    );
    expect(isPlayToMain({ type: 'play/export', id: 3, bytes: new Uint8Array(1) })).toBe(false);
    expect(isPlayToMain({ type: 'play/failed', id: 3, during: 'x', message: 'y', fatal: false })).toBe(true);
  });

  it('refuses malformed ones', () => {
    expect(isMainToPlay({ type: 'play/describe', payload: 'abc' })).toBe(false);
    expect(isMainToPlay({ type: 'play/export', id: 3, fps: 24 })).toBe(false);
    expect(isMainToPlay({ type: 'play/export', id: 3, fps: 0, model: new ArrayBuffer(8) })).toBe(true);
    expect(isMainToPlay({ type: 'play/export', id: 3, fps: 0, model: new Uint8Array(8) })).toBe(false);
    expect(
      isMainToPlay({ type: 'play/export', id: 3, fps: 0, clip: { loop: true, inPlace: false, name: 'walk' } }),
    ).toBe(true);
    expect(
      isMainToPlay({ type: 'play/export', id: 3, fps: 0, clip: { loop: 'yes', inPlace: false, name: 'walk' } }),
    ).toBe(false);
    expect(
      isMainToPlay({ type: 'play/export', id: 3, fps: 0, clip: { loop: true, inPlace: false, name: 'w'.repeat(101) } }),
    ).toBe(false);
    expect(isMainToPlay({ type: 'play/open-run', id: 4, text: 7 })).toBe(false);
    expect(
      isMainToPlay({ type: 'play/open-genome', id: 5, genomeJson: '{}', taskJson: '{}', creatureJson: '{}', seed: -1 }),
    ).toBe(false);
    expect(isPlayToMain({ type: 'play/opened', id: 2, view: { ...view, hasStoredFitness: undefined } })).toBe(false);
    expect(
      isPlayToMain({
        type: 'play/opened',
        id: 2,
        view: { ...view, replay: { ...replay, poses: new Float32Array(13) } },
      }),
    ).toBe(false);
    expect(isPlayToMain({ type: 'play/opened', id: 2, view: { ...view, dtSeconds: 0 } })).toBe(false);
    expect(isPlayToMain({ type: 'play/nope', id: 1 })).toBe(false);
  });
});
