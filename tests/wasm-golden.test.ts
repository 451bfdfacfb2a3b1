/**
 * Native and WASM give the same bits: this repeats, against the WASM build in
 * Node, the run that rust/neat-wasm/tests/golden.rs pins natively (XOR, the
 * experiment's config as the module exports it, seed 7, 30 generations), and checks the same stored
 * constants. If one side drifts, exactly one of the two tests fails.
 * Needs the WASM build (`npm run build:wasm`; `npm test` builds it first).
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import init, { NeatPopulation, xorConfigJson } from '../web/src/wasm/pkg/creature_farm.js';
import { XOR_CASES, XOR_INPUTS, XOR_OUTPUTS, xorFitness, xorInputBatch } from '../web/src/xor/xor-task';

/** The same constants as rust/neat-wasm/tests/golden.rs. */
const XOR_SEED = 7;
const XOR_GENERATIONS = 30;
const XOR_CHECKPOINT_FNV1A = 0xec36ada7a8e89abfn;
const XOR_LAST_BEST_BITS = 0x40091a2411eed800n;

/** FNV-1a 64, as in the Rust test. */
function fnv1a(bytes: Uint8Array): bigint {
  let h = 0xcbf29ce484222325n;
  for (const b of bytes) {
    h ^= BigInt(b);
    h = (h * 0x100000001b3n) & 0xffffffffffffffffn;
  }
  return h;
}

function f64Bits(x: number): bigint {
  const view = new DataView(new ArrayBuffer(8));
  view.setFloat64(0, x, true);
  return view.getBigUint64(0, true);
}

describe('WASM build against the native golden values', () => {
  it('replays the pinned XOR run bit for bit', async () => {
    const wasmPath = fileURLToPath(new URL('../web/src/wasm/pkg/creature_farm_bg.wasm', import.meta.url));
    await init({ module_or_path: readFileSync(wasmPath) });
    const pop = new NeatPopulation(xorConfigJson(), XOR_INPUTS, XOR_OUTPUTS, XOR_SEED);
    const batch = xorInputBatch();
    let lastBest = Number.NaN;
    for (let g = 0; g < XOR_GENERATIONS; g += 1) {
      const fitness = new Float64Array(pop.size());
      for (let i = 0; i < fitness.length; i += 1) {
        fitness[i] = xorFitness(pop.activateBatch(i, batch, XOR_CASES.length));
      }
      const stats = JSON.parse(pop.advance(fitness)) as { best_fitness: number };
      lastBest = stats.best_fitness;
    }
    expect(fnv1a(pop.checkpoint()).toString(16)).toBe(XOR_CHECKPOINT_FNV1A.toString(16));
    expect(f64Bits(lastBest).toString(16)).toBe(XOR_LAST_BEST_BITS.toString(16));
    pop.free();
  });
});
