/**
 * Checks the generation report JSON that `SimEnvironment.advance()` returns:
 * Rust writes it in exactly this camelCase shape (sim-wasm's web report, not
 * the run files' snake_case `GenerationReport`), so anything else is a bug on
 * one side of the boundary and is refused, naming the field. Fitness values
 * may be `null` (serde writes NaN and infinities so) and are read as NaN.
 */
import type { SpeciesReport } from '../../protocol/views';

/** The engine's part of a generation report. */
export interface SimGenerationStats {
  generation: number;
  best: number;
  mean: number;
  bestEver: number;
  species: SpeciesReport[];
  championIndex: number;
  championNodes: number;
  championHidden: number;
  championConnections: number;
  /** Genomes evaluated in the run so far. */
  evaluations: number;
  /** Genomes of this generation that met the task's solved criterion. */
  solvedCount: number;
  /** Creatures whose physics broke (exploded, NaN, free energy). */
  brokenCount: number;
  /** Of those, the ones the energy audit flagged (gained energy no motor gave). */
  energyFlaggedCount: number;
  /** Whether the generation's champion met the solved criterion. */
  championSolved: boolean;
  /** The first generation whose champion met it, so far in the run (null: not yet). */
  firstSolvedGeneration: number | null;
  evaluationSeed: number;
  /** Physics steps simulated (all creatures), as passed to `advance`. */
  creatureSteps: number;
}

type Json = Record<string, unknown>;
const isObject = (v: unknown): v is Json => typeof v === 'object' && v !== null && !Array.isArray(v);

const REPORT_KEYS = [
  'generation',
  'best',
  'mean',
  'bestEver',
  'species',
  'championIndex',
  'championNodes',
  'championHidden',
  'championConnections',
  'evaluations',
  'solvedCount',
  'brokenCount',
  'energyFlaggedCount',
  'championSolved',
  'firstSolvedGeneration',
  'evaluationSeed',
  'creatureSteps',
] as const;
const SPECIES_KEYS = ['id', 'size', 'best', 'stagnation'] as const;

function fail(path: string, want: string, got: unknown): never {
  throw new Error(`generation report: "${path}" must be ${want}, got ${JSON.stringify(got)}`);
}

/** Exactly `keys`, no more, no fewer. */
function checkKeys(o: Json, keys: readonly string[], path: string): void {
  for (const k of keys) if (!(k in o)) throw new Error(`generation report: "${path}${k}" is missing`);
  for (const k of Object.keys(o))
    if (!keys.includes(k)) throw new Error(`generation report: "${path}${k}" is not a field of the report`);
}

function count(o: Json, key: string, path = ''): number {
  const v = o[key];
  if (typeof v !== 'number' || !Number.isSafeInteger(v) || v < 0) fail(`${path}${key}`, 'a whole number ≥ 0', v);
  return v;
}

/** A fitness: a number, or null (NaN or an infinity in Rust) read as NaN. */
function fitness(o: Json, key: string, path = ''): number {
  const v = o[key];
  if (v === null) return Number.NaN;
  if (typeof v !== 'number') fail(`${path}${key}`, 'a number or null', v);
  return v;
}

/** Parses and checks the report text; throws an Error naming the first bad field. */
export function parseSimGenerationStats(text: string): SimGenerationStats {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (err) {
    throw new Error(`generation report is not JSON: ${err instanceof Error ? err.message : String(err)}`);
  }
  if (!isObject(value)) throw new Error('generation report: expected a JSON object');
  checkKeys(value, REPORT_KEYS, '');
  const rawSpecies = value.species;
  if (!Array.isArray(rawSpecies)) fail('species', 'a list', rawSpecies);
  const species: SpeciesReport[] = rawSpecies.map((s: unknown, i: number) => {
    const path = `species[${i}].`;
    if (!isObject(s)) fail(`species[${i}]`, 'an object', s);
    checkKeys(s, SPECIES_KEYS, path);
    count(s, 'stagnation', path);
    return { id: count(s, 'id', path), size: count(s, 'size', path), best: fitness(s, 'best', path) };
  });
  const first = value.firstSolvedGeneration;
  if (first !== null && (typeof first !== 'number' || !Number.isSafeInteger(first) || first < 0))
    fail('firstSolvedGeneration', 'a whole number ≥ 0 or null', first);
  if (typeof value.championSolved !== 'boolean') fail('championSolved', 'true or false', value.championSolved);
  return {
    generation: count(value, 'generation'),
    best: fitness(value, 'best'),
    mean: fitness(value, 'mean'),
    bestEver: fitness(value, 'bestEver'),
    species,
    championIndex: count(value, 'championIndex'),
    championNodes: count(value, 'championNodes'),
    championHidden: count(value, 'championHidden'),
    championConnections: count(value, 'championConnections'),
    evaluations: count(value, 'evaluations'),
    solvedCount: count(value, 'solvedCount'),
    brokenCount: count(value, 'brokenCount'),
    energyFlaggedCount: count(value, 'energyFlaggedCount'),
    championSolved: value.championSolved,
    firstSolvedGeneration: first,
    evaluationSeed: count(value, 'evaluationSeed'),
    creatureSteps: count(value, 'creatureSteps'),
  };
}
