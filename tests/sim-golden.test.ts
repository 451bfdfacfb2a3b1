/**
 * Native and WASM physics give the same bits: this repeats, against the WASM
 * build in Node through `SimEnvironment`, the runs that
 * rust/sim-wasm/tests/golden.rs pins natively (each paper task, seed 3,
 * population 6, two generations) and checks the same stored hashes of every
 * fitness and flag. If one side drifts, exactly one of the two tests fails.
 * Needs the WASM build (`npm run build:wasm`; `npm test` builds it first).
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import init, { SimEnvironment } from '../web/src/wasm/pkg/creature_farm.js';

/** The same constants as rust/sim-wasm/tests/golden.rs. */
const SEED = 3;
const GENERATIONS = 2;
const OVERRIDES = '{"population_size": 6}';
const GOLDEN: [string, bigint][] = [
  ['quadbot-stand', 0xff0d536cab80a304n],
  ['spiderbot-stand', 0xf3b6be12ae98e18an],
  ['humanoid-arm', 0xfa0e8d0594956b47n],
  ['spider-walk', 0x0cb96dd8f95b5bccn],
];

const FNV_OFFSET = 0xcbf29ce484222325n;

/** FNV-1a 64 continuing from `h`, as in the Rust test. */
function fnv1a(h: bigint, bytes: Uint8Array): bigint {
  for (const b of bytes) {
    h ^= BigInt(b);
    h = (h * 0x100000001b3n) & 0xffffffffffffffffn;
  }
  return h;
}

const creatures = (file: string): string =>
  readFileSync(fileURLToPath(new URL(`../web/public/creatures/${file}`, import.meta.url)), 'utf8');

beforeAll(async () => {
  const wasmPath = fileURLToPath(new URL('../web/src/wasm/pkg/creature_farm_bg.wasm', import.meta.url));
  await init({ module_or_path: readFileSync(wasmPath) });
});

describe('WASM physics against the native golden values', () => {
  for (const [task, stored] of GOLDEN) {
    it(`${task}: two generations give the stored fitness bits`, () => {
      const taskJson = creatures(`${task}.task.json`);
      const creature = (JSON.parse(taskJson) as { creature: string }).creature;
      const env = new SimEnvironment(taskJson, creatures(`${creature}.creature.json`), SEED, OVERRIDES);
      let h = FNV_OFFSET;
      for (let g = 0; g < GENERATIONS; g += 1) {
        env.beginGeneration();
        const batch = env.evaluateRange(0, env.populationSize());
        const fitness = batch.fitness;
        const flags = batch.flags;
        batch.free();
        h = fnv1a(h, new Uint8Array(fitness.buffer, fitness.byteOffset, fitness.byteLength));
        h = fnv1a(h, flags);
        env.advance(fitness, flags, fitness.length * env.frames());
      }
      env.free();
      expect(`0x${h.toString(16).padStart(16, '0')}`).toBe(`0x${stored.toString(16).padStart(16, '0')}`);
    });
  }
});
