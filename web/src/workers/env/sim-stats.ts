/**
 * Reads the generation statistics JSON that `SimEnvironment.advance()`
 * returns (sim-wasm's `GenerationReport`): NEAT's `GenerationStats` under
 * `neat` (generation, best/mean/best-ever fitness, species with stable ids,
 * champion size, evaluations), how many genomes met the task's solved
 * criterion or broke, whether the champion solved it and the first
 * generation it did, and the physics steps taken. The NEAT part may also sit
 * at the top level; `solved` may be a count, a flag or a list of indices.
 * Every field used is type-checked and a missing one is named, since this
 * JSON crosses the WASM boundary.
 */
import type { SpeciesReport } from '../../protocol/views';

/** The engine's part of a generation report. */
export interface SimGenerationStats {
  generation: number;
  best: number;
  mean: number;
  bestEver: number;
  species: SpeciesReport[];
  solvedCount: number;
  championIndex: number;
  championNodes: number;
  championHidden: number;
  championConnections: number;
  evaluations: number;
  /** Whether the generation's champion met the solved criterion (null when the engine does not say). */
  championSolved: boolean | null;
  /** The first generation whose champion met it, so far in the run (null: not yet, or not said). */
  firstSolvedGeneration: number | null;
  /** Creatures whose physics broke (exploded, NaN). */
  brokenCount: number;
  /** Physics steps simulated (all creatures), when the engine counts them. */
  creatureSteps: number | null;
}

type Json = Record<string, unknown>;
const isObject = (v: unknown): v is Json => typeof v === 'object' && v !== null && !Array.isArray(v);

function count(o: Json, key: string, fallback?: number): number {
  const v = o[key];
  if (v === undefined && fallback !== undefined) return fallback;
  if (typeof v !== 'number' || !Number.isInteger(v) || v < 0) throw new Error(`generation statistics: "${key}" must be a whole number ≥ 0, got ${JSON.stringify(v)}`);
  return v;
}

/** A fitness: a number, or null (serde writes NaN and infinities as null) read as NaN. */
function fitness(o: Json, key: string): number {
  const v = o[key];
  if (v === null) return Number.NaN;
  if (typeof v !== 'number') throw new Error(`generation statistics: "${key}" must be a number, got ${JSON.stringify(v)}`);
  return v;
}

function solvedCount(root: Json, neat: Json): number {
  for (const o of [root, neat]) {
    for (const key of ['solved_count', 'solvedCount', 'solved']) {
      const v = o[key];
      if (typeof v === 'number' && Number.isInteger(v) && v >= 0) return v;
      if (typeof v === 'boolean') return v ? 1 : 0;
      if (Array.isArray(v)) return v.length;
      if (isObject(v) && typeof v.count === 'number') return Math.max(0, Math.floor(v.count));
    }
  }
  return 0;
}

/** Parses the JSON text; throws an Error naming the first bad field. */
export function parseSimGenerationStats(text: string): SimGenerationStats {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (err) {
    throw new Error(`generation statistics are not JSON: ${err instanceof Error ? err.message : String(err)}`);
  }
  if (!isObject(value)) throw new Error('generation statistics: expected a JSON object');
  const neat = isObject(value.neat) ? value.neat : isObject(value.stats) ? value.stats : value;
  const rawSpecies = neat.species;
  if (!Array.isArray(rawSpecies)) throw new Error('generation statistics: "species" must be a list');
  const species: SpeciesReport[] = rawSpecies.map((s: unknown, i: number) => {
    if (!isObject(s)) throw new Error(`generation statistics: species[${i}] must be an object`);
    return { id: count(s, 'id'), size: count(s, 'size'), best: fitness(s, 'best_fitness') };
  });
  return {
    generation: count(neat, 'generation'),
    best: fitness(neat, 'best_fitness'),
    mean: fitness(neat, 'mean_fitness'),
    bestEver: neat.best_ever_fitness === undefined ? fitness(neat, 'best_fitness') : fitness(neat, 'best_ever_fitness'),
    species,
    solvedCount: solvedCount(value, neat),
    championIndex: count(neat, 'champion_index', 0),
    championNodes: count(neat, 'champion_nodes', 0),
    championHidden: count(neat, 'champion_hidden_nodes', 0),
    championConnections: count(neat, 'champion_connections', 0),
    evaluations: count(neat, 'evaluations', 0),
    championSolved: typeof value.champion_solved === 'boolean' ? value.champion_solved : null,
    firstSolvedGeneration: typeof value.first_solved_generation === 'number' && Number.isInteger(value.first_solved_generation) && value.first_solved_generation >= 0 ? value.first_solved_generation : null,
    brokenCount: count(value, 'broken_count', 0),
    creatureSteps: typeof value.creature_steps === 'number' && Number.isInteger(value.creature_steps) && value.creature_steps >= 0 ? value.creature_steps : null,
  };
}
