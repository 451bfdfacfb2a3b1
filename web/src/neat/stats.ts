/**
 * Reads the generation statistics JSON that `NeatPopulation.advance()`
 * returns. Only the fields the pages show are taken, each type-checked; a
 * missing or malformed field becomes null rather than a wrong number.
 */

/** The statistics the pages use. */
export interface GenerationStats {
  /** Number of species after speciation. */
  species: number | null;
}

const isObject = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);

/** A non-negative integer count, from a number or from an array's length. */
function count(v: unknown): number | null {
  if (Array.isArray(v)) return v.length;
  if (typeof v === 'number' && Number.isInteger(v) && v >= 0) return v;
  return null;
}

/** Parses the JSON text; throws an Error naming the problem when it is not a JSON object. */
export function parseGenerationStats(text: string): GenerationStats {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (err) {
    throw new Error(`generation statistics are not JSON: ${err instanceof Error ? err.message : String(err)}`);
  }
  if (!isObject(value)) throw new Error('generation statistics: expected a JSON object');
  // `species_count` is the engine's field; `species` (the per-species list) is the fallback.
  return { species: count(value.species_count) ?? count(value.species) };
}
