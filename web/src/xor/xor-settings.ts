/**
 * Reads the XOR page's form (seed, generation limit, NEAT config overrides)
 * into run settings, with a message naming the field for anything wrong.
 * The config JSON is only checked to be a JSON object here; its keys and
 * ranges are checked by the Rust side (`NeatConfig`), whose message the page
 * shows if it rejects them.
 */
import { MAX_GENERATIONS_LIMIT, type XorRunSettings } from '../protocol/xor';

/** Raw text of the form's fields. */
export interface SettingsInput {
  seed: string;
  maxGenerations: string;
  configJson: string;
}

/** Longest config text accepted (a full NeatConfig is about 2 kB). */
export const MAX_CONFIG_CHARS = 64 * 1024;

export type SettingsResult = { ok: true; settings: XorRunSettings } | { ok: false; error: string };

function integerField(name: string, text: string, min: number, max: number): number | string {
  const t = text.trim();
  if (!/^\d+$/.test(t)) return `${name}: expected a whole number from ${min} to ${max}, got "${t.slice(0, 40)}"`;
  const n = Number(t);
  if (!Number.isSafeInteger(n) || n < min || n > max) return `${name}: ${t} is outside ${min}–${max}`;
  return n;
}

/** Parses the form; never throws. */
export function parseXorSettings(input: SettingsInput): SettingsResult {
  const seed = integerField('Seed', input.seed, 0, 0xffff_ffff);
  if (typeof seed === 'string') return { ok: false, error: seed };
  const maxGenerations = integerField('Generation limit', input.maxGenerations, 1, MAX_GENERATIONS_LIMIT);
  if (typeof maxGenerations === 'string') return { ok: false, error: maxGenerations };
  const configJson = input.configJson.trim() === '' ? '{}' : input.configJson;
  if (configJson.length > MAX_CONFIG_CHARS) {
    return {
      ok: false,
      error: `NEAT config: ${configJson.length} characters is more than the ${MAX_CONFIG_CHARS} accepted`,
    };
  }
  let value: unknown;
  try {
    value = JSON.parse(configJson);
  } catch (err) {
    return { ok: false, error: `NEAT config: not valid JSON (${err instanceof Error ? err.message : String(err)})` };
  }
  if (typeof value !== 'object' || value === null || Array.isArray(value)) {
    return { ok: false, error: 'NEAT config: expected a JSON object such as {"population_size": 150}' };
  }
  return { ok: true, settings: { seed, maxGenerations, configJson } };
}
