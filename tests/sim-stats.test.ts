import { describe, expect, it } from 'vitest';
import { parseSimGenerationStats } from '../web/src/workers/env/sim-stats';

/** A report in the shape SimEnvironment.advance() writes (camelCase, the boundary contract). */
const REPORT = {
  generation: 4,
  best: 12.5,
  mean: 3.25,
  bestEver: 13,
  species: [
    { id: 1, size: 50, best: 12.5, stagnation: 0 },
    { id: 3, size: 27, best: null, stagnation: 2 },
  ],
  championIndex: 17,
  championNodes: 52,
  championHidden: 2,
  championConnections: 60,
  evaluations: 385,
  solvedCount: 2,
  brokenCount: 1,
  energyFlaggedCount: 1,
  championSolved: true,
  firstSolvedGeneration: 3,
  evaluationSeed: 12345,
  creatureSteps: 23100,
};

describe('sim generation report', () => {
  it('reads every field of the report, null fitness as NaN', () => {
    const s = parseSimGenerationStats(JSON.stringify(REPORT));
    expect(s).toEqual({
      ...REPORT,
      species: [
        { id: 1, size: 50, best: 12.5 },
        { id: 3, size: 27, best: Number.NaN },
      ],
    });
    const unsolved = parseSimGenerationStats(
      JSON.stringify({ ...REPORT, championSolved: false, firstSolvedGeneration: null, best: null }),
    );
    expect(unsolved.firstSolvedGeneration).toBeNull();
    expect(unsolved.championSolved).toBe(false);
    expect(unsolved.best).toBeNaN();
  });

  it('refuses shapes Rust never writes, naming the field', () => {
    const without = (key: string): string =>
      JSON.stringify(Object.fromEntries(Object.entries(REPORT).filter(([k]) => k !== key)));
    expect(() => parseSimGenerationStats(without('creatureSteps'))).toThrow(/"creatureSteps" is missing/);
    expect(() => parseSimGenerationStats(without('firstSolvedGeneration'))).toThrow(
      /"firstSolvedGeneration" is missing/,
    );
    // The run files' snake_case report (NEAT's stats under `neat`) is not what advance() returns.
    expect(() => parseSimGenerationStats(JSON.stringify({ ...REPORT, solved_count: 2 }))).toThrow(
      /"solved_count" is not a field/,
    );
    expect(() => parseSimGenerationStats(JSON.stringify({ neat: { generation: 4 }, solved_count: 2 }))).toThrow(
      /is missing/,
    );
    expect(() => parseSimGenerationStats(JSON.stringify({ ...REPORT, generation: -1 }))).toThrow(
      /"generation" must be a whole number/,
    );
    expect(() => parseSimGenerationStats(JSON.stringify({ ...REPORT, best: 'high' }))).toThrow(
      /"best" must be a number or null/,
    );
    expect(() => parseSimGenerationStats(JSON.stringify({ ...REPORT, championSolved: 1 }))).toThrow(/"championSolved"/);
    expect(() => parseSimGenerationStats(JSON.stringify({ ...REPORT, firstSolvedGeneration: 2.5 }))).toThrow(
      /"firstSolvedGeneration"/,
    );
    expect(() => parseSimGenerationStats(JSON.stringify({ ...REPORT, species: {} }))).toThrow(
      /"species" must be a list/,
    );
    expect(() =>
      parseSimGenerationStats(JSON.stringify({ ...REPORT, species: [{ id: 1, size: 2, best: 1 }] })),
    ).toThrow(/"species\[0\]\.stagnation" is missing/);
    expect(() =>
      parseSimGenerationStats(
        JSON.stringify({ ...REPORT, species: [{ id: 1, size: 2, best_fitness: 1, best: 1, stagnation: 0 }] }),
      ),
    ).toThrow(/"species\[0\]\.best_fitness" is not a field/);
    expect(() => parseSimGenerationStats('[]')).toThrow(/object/);
    expect(() => parseSimGenerationStats('{')).toThrow(/not JSON/);
  });
});
