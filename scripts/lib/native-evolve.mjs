// The native side of the benchmarks that compare the WASM build with it:
// sim-wasm's `evolve` binary on one thread, same task and seed as the WASM
// run, so it evaluates the very same genomes (evaluation is deterministic).

import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { runSimBin } from './cargo-bin.mjs';
import { ROOT, StepError } from './run.mjs';

/**
 * Runs `evolve --threads 1` for `generations` generations and returns, per
 * generation number, its wall time (`wallMs`: evaluation and reproduction,
 * as `evolve` reports it) and creature-steps per second over that time
 * (`perGeneration`), plus the command as `source`.
 */
export function nativeEvolve(task, seed, generations) {
  const out = join(ROOT, 'rust', 'target', `bench-native-${task}-seed${seed}.run.json`);
  runSimBin('evolve', [
    '--task',
    task,
    '--seed',
    String(seed),
    '--generations',
    String(generations),
    '--threads',
    '1',
    '--out',
    out,
  ]);
  const run = JSON.parse(readFileSync(out, 'utf8'));
  if (!Array.isArray(run.statistics)) throw new StepError(`${out}: no statistics`);
  const perGeneration = new Map();
  const wallMs = new Map();
  for (const g of run.statistics) {
    if (g.wall_seconds > 0) {
      perGeneration.set(g.neat.generation, g.creature_steps / g.wall_seconds);
      wallMs.set(g.neat.generation, g.wall_seconds * 1000);
    }
  }
  return {
    perGeneration,
    wallMs,
    source: `evolve --task ${task} --seed ${seed} --generations ${generations} --threads 1`,
  };
}
