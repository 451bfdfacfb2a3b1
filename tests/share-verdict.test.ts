import { describe, expect, it } from 'vitest';
import { parseShareDescription } from '../web/src/protocol/play';
import { exactNumber, verdictOf } from '../web/src/share/verdict';

describe('shared creature verdict', () => {
  const base = { storedFitness: 1.5, recomputedFitness: 1.5, fitnessMatches: true, filesMatch: true, evaluatorEdited: false };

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

  it('notes changed built-in files and an edited evaluator', () => {
    expect(verdictOf({ ...base, filesMatch: false, evaluatorEdited: true }).notes).toHaveLength(2);
    expect(exactNumber(Number.NaN)).toBe('NaN');
    expect(exactNumber(0.1 + 0.2)).toBe('0.30000000000000004');
  });

  it('reads describeShareLink JSON', () => {
    const d = parseShareDescription('{"task":{"builtin":"quadbot-stand"},"creature":{"embedded":true},"generation":3,"runSeed":1,"fitness":2.5,"flags":0,"evaluatorEdited":false,"inputs":10,"outputs":8}');
    expect(d).toEqual({ taskBuiltin: 'quadbot-stand', creatureBuiltin: null, generation: 3, runSeed: 1, fitness: 2.5, evaluatorEdited: false, inputs: 10, outputs: 8 });
    expect(() => parseShareDescription('{"task":{"builtin":"../x"},"creature":{"embedded":true}}')).toThrow(/no task/);
    expect(() => parseShareDescription('[]')).toThrow();
  });
});
