import { describe, expect, it } from 'vitest';
import { parseSimGenerationStats } from '../web/src/workers/env/sim-stats';

const NEAT = {
  generation: 4,
  best_fitness: 12.5,
  mean_fitness: 3.25,
  best_ever_fitness: 13,
  species_count: 2,
  species: [
    { id: 1, size: 50, best_fitness: 12.5, stagnation: 0 },
    { id: 3, size: 27, best_fitness: null, stagnation: 2 },
  ],
  champion_index: 17,
  champion_nodes: 52,
  champion_hidden_nodes: 2,
  champion_connections: 60,
  evaluations: 385,
  compatibility_threshold: 3,
  stagnant_species_removed: 0,
};

describe('sim generation statistics', () => {
  it('reads NEAT’s fields at the top level with a solved count', () => {
    const s = parseSimGenerationStats(JSON.stringify({ ...NEAT, solved_count: 3 }));
    expect(s).toMatchObject({ generation: 4, best: 12.5, mean: 3.25, bestEver: 13, solvedCount: 3, championIndex: 17, championHidden: 2, evaluations: 385 });
    expect(s.species).toEqual([
      { id: 1, size: 50, best: 12.5 },
      { id: 3, size: 27, best: Number.NaN },
    ]);
  });

  it('reads sim-wasm’s GenerationReport', () => {
    const s = parseSimGenerationStats(
      JSON.stringify({ neat: NEAT, solved_count: 2, broken_count: 1, champion_solved: true, first_solved_generation: 3, evaluation_seed: 12345, creature_steps: 23100, wall_seconds: 0 }),
    );
    expect(s).toMatchObject({ generation: 4, solvedCount: 2, brokenCount: 1, championSolved: true, firstSolvedGeneration: 3, creatureSteps: 23100 });
    const unsolved = parseSimGenerationStats(JSON.stringify({ neat: NEAT, solved_count: 0, broken_count: 0, champion_solved: false, first_solved_generation: null, creature_steps: 1 }));
    expect(unsolved.firstSolvedGeneration).toBeNull();
    expect(unsolved.championSolved).toBe(false);
  });

  it('reads them nested, with solved as a flag or a list', () => {
    expect(parseSimGenerationStats(JSON.stringify({ neat: NEAT, solved: true })).solvedCount).toBe(1);
    expect(parseSimGenerationStats(JSON.stringify({ stats: NEAT, solved: [1, 5] })).solvedCount).toBe(2);
    expect(parseSimGenerationStats(JSON.stringify(NEAT)).solvedCount).toBe(0);
  });

  it('names the bad field', () => {
    expect(() => parseSimGenerationStats(JSON.stringify({ ...NEAT, generation: -1 }))).toThrow(/"generation"/);
    expect(() => parseSimGenerationStats(JSON.stringify({ ...NEAT, species: {} }))).toThrow(/"species" must be a list/);
    expect(() => parseSimGenerationStats(JSON.stringify({ ...NEAT, best_fitness: 'high' }))).toThrow(/"best_fitness"/);
    expect(() => parseSimGenerationStats('[]')).toThrow(/object/);
  });
});
