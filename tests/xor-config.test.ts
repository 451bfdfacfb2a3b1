/**
 * The XOR page's NEAT settings must equal the engine's XOR experiment, or the
 * browser and native runs of a seed diverge. This reads the field list of
 * `pub fn config()` in rust/neat-wasm/src/experiments/xor.rs and compares.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { XOR_CONFIG, xorConfigText } from '../web/src/xor/xor-config';

const SOURCE = new URL('../rust/neat-wasm/src/experiments/xor.rs', import.meta.url);

/** Rust literal → the JSON value serde would read for it. */
function rustValue(text: string): unknown {
  const t = text.trim();
  if (/^-?\d+(\.\d+)?(e-?\d+)?$/.test(t.replace(/_/g, ''))) return Number(t.replace(/_/g, ''));
  if (t === 'true' || t === 'false') return t === 'true';
  const initial: Record<string, string> = { Full: 'full', FullNoDirect: 'full_nodirect', Partial: 'partial', Empty: 'none' };
  const ic = /^InitialConnection::(\w+)$/.exec(t);
  if (ic) return initial[ic[1] as string] ?? `unknown ${t}`;
  const list = /^vec!\[(.*)\]$/.exec(t);
  if (list) {
    return (list[1] as string)
      .split(',')
      .map((x) => x.trim())
      .filter(Boolean)
      .map((x) => (/Activation::(\w+)$/.exec(x)?.[1] ?? x).toLowerCase());
  }
  return `unparsed: ${t}`;
}

function rustXorConfig(): Record<string, unknown> {
  const src = readFileSync(SOURCE, 'utf8');
  const start = src.indexOf('pub fn config() -> NeatConfig');
  expect(start, 'xor.rs has pub fn config() -> NeatConfig').toBeGreaterThanOrEqual(0);
  const body = src.slice(start, src.indexOf('..NeatConfig::default()', start));
  const fields: Record<string, unknown> = {};
  for (const line of body.split('\n')) {
    const m = /^\s*([a-z_]+):\s*(.+),\s*$/.exec(line.replace(/\/\/.*$/, ''));
    if (m) fields[m[1] as string] = rustValue(m[2] as string);
  }
  return fields;
}

describe('XOR config', () => {
  it('equals neat::experiments::xor::config()', () => {
    const rust = rustXorConfig();
    expect(Object.keys(rust).length).toBeGreaterThan(5);
    expect(XOR_CONFIG).toEqual(rust);
  });

  it('is valid JSON text for the config box', () => {
    expect(JSON.parse(xorConfigText())).toEqual(XOR_CONFIG);
  });
});
