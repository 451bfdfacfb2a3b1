/**
 * The panel's NEAT defaults must equal `NeatConfig::default()` (the engine's
 * defaults, exported by the WASM module as `neatDefaultsJson`), or "restore
 * defaults" would silently change the run. Compared key by key.
 * Needs the WASM build (`npm run build:wasm`; `npm test` builds it first).
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import init, { neatDefaultsJson } from '../web/src/wasm/pkg/creature_farm.js';
import {
  changedKeys,
  clampNeatValue,
  NEAT_DEFAULTS,
  NEAT_PARAMS,
  neatOverridesJson,
  taskNeatDefaults,
} from '../web/src/farm/neat-params';

beforeAll(async () => {
  const wasmPath = fileURLToPath(new URL('../web/src/wasm/pkg/creature_farm_bg.wasm', import.meta.url));
  await init({ module_or_path: readFileSync(wasmPath) });
});

describe('NEAT parameters of the panel', () => {
  it('have the engine’s defaults', () => {
    const engine = JSON.parse(neatDefaultsJson()) as Record<string, unknown>;
    const keys = Object.keys(NEAT_DEFAULTS);
    expect(keys.length).toBeGreaterThan(10);
    for (const key of keys) {
      expect(engine[key], `NeatConfig::default().${key}`).toBe(NEAT_DEFAULTS[key]);
    }
  });

  it('cover every key of the defaults table with a range containing the default', () => {
    expect(NEAT_PARAMS.map((p) => p.key).sort()).toEqual(Object.keys(NEAT_DEFAULTS).sort());
    for (const p of NEAT_PARAMS) {
      const d = NEAT_DEFAULTS[p.key] as number;
      expect(d).toBeGreaterThanOrEqual(p.min);
      expect(d).toBeLessThanOrEqual(p.max);
    }
  });

  it('take a task file’s own values over the engine’s', () => {
    const v = taskNeatDefaults({ add_node_prob: 0.2, population_size: 5, elitism: 'x' });
    expect(v.add_node_prob).toBe(0.2);
    expect(v.elitism).toBe(NEAT_DEFAULTS.elitism);
    expect('population_size' in v).toBe(false);
  });

  it('clamp into range, round integers and refuse non-numbers', () => {
    expect(clampNeatValue('add_node_prob', 3)).toEqual({ ok: true, value: 1 });
    expect(clampNeatValue('elitism', 2.6)).toEqual({ ok: true, value: 3 });
    expect(clampNeatValue('elitism', Number.NaN).ok).toBe(false);
    expect(clampNeatValue('no_such_key', 1)).toEqual({ ok: false, error: 'no_such_key: not a tunable NEAT parameter' });
  });

  it('send every tunable key, keeping the task’s other keys', () => {
    const values = taskNeatDefaults({});
    values.add_node_prob = 0.5;
    const sent = JSON.parse(neatOverridesJson({ activation_options: ['sigmoid'] }, values)) as Record<string, unknown>;
    expect(sent.activation_options).toEqual(['sigmoid']);
    expect(sent.add_node_prob).toBe(0.5);
    for (const p of NEAT_PARAMS) expect(p.key in sent).toBe(true);
    expect(changedKeys(values, taskNeatDefaults({}))).toEqual(['add_node_prob']);
  });
});
