/**
 * The panel's NEAT defaults must equal `impl Default for NeatConfig` in
 * rust/neat-wasm/src/config.rs, or "restore defaults" would silently change
 * the run. This reads the Rust source and compares key by key.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { changedKeys, clampNeatValue, NEAT_DEFAULTS, NEAT_PARAMS, neatOverridesJson, taskNeatDefaults } from '../web/src/farm/neat-params';

const SOURCE = new URL('../rust/neat-wasm/src/config.rs', import.meta.url);

function rustDefaults(): Record<string, number> {
  const src = readFileSync(SOURCE, 'utf8');
  const start = src.indexOf('impl Default for NeatConfig');
  expect(start, 'config.rs has impl Default for NeatConfig').toBeGreaterThanOrEqual(0);
  const body = src.slice(start, src.indexOf('\n}\n', start));
  const out: Record<string, number> = {};
  for (const line of body.split('\n')) {
    const m = /^\s*([a-z_]+):\s*(-?[\d_.]+(e-?\d+)?),\s*(\/\/.*)?$/.exec(line);
    if (m) out[m[1] as string] = Number((m[2] as string).replace(/_/g, ''));
  }
  return out;
}

describe('NEAT parameters of the panel', () => {
  it('have the engine’s defaults', () => {
    const rust = rustDefaults();
    for (const key of Object.keys(NEAT_DEFAULTS)) {
      expect(rust[key], `NeatConfig::default().${key}`).toBe(NEAT_DEFAULTS[key]);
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
