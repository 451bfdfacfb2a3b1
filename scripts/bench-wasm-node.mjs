#!/usr/bin/env node
// The WASM module outside the browser: quadbot-stand generations evaluated
// by `SimEnvironment.evaluateRange` in Node, against the native build
// (sim-wasm's `evolve --threads 1`, same task and seed, so the same genomes),
// and the same module in one Node worker thread against two at once. Runs
// alternate (WASM, native, one thread, two threads, again), and each
// generation keeps its best time of the runs: the machine is shared, and
// load only slows a run down. Prints, as its last line, one JSON object:
//
//   wasm_node_vs_native        native ms ÷ WASM ms (evaluation and reproduction
//                              on both sides), summed over generations 1–3
//   node_two_threads_slowdown  ms of a generation with two threads each
//                              evaluating it at once ÷ ms with one thread alone
//                              (1.0 = the two instances do not slow each other)
//   ms                         the per-generation best times behind them
//
// This is how the WASM build choices are compared (libm's intrinsics,
// wasm-opt levels: build once, copy web/src/wasm/pkg away, rebuild, and pass
// both folders with --pkg), and it separates the browser's two-helper
// scaling from what two WASM instances cost each other anyway.
//
// Usage: node scripts/bench-wasm-node.mjs [--runs N] [--pkg DIR ...]
//   Generation 0 is left out of the sums: it also pays for V8 tiering up.

import { readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { Worker, isMainThread, parentPort, workerData } from 'node:worker_threads';
import { nativeEvolve } from './lib/native-evolve.mjs';
import { ROOT, StepError, info, runMain, section } from './lib/run.mjs';

const GENERATIONS = 4;
const TASK = 'quadbot-stand';
const SEED = 1;
const CREATURES = join(ROOT, 'web', 'public', 'creatures');

/** Milliseconds of `evaluateRange` + `advance` for each of GENERATIONS generations of the package in `dir`. */
async function wasmGenerations(dir, module) {
  const pkg = await import(pathToFileURL(join(dir, 'creature_farm.js')).href);
  pkg.initSync({ module });
  const task = readFileSync(join(CREATURES, `${TASK}.task.json`), 'utf8');
  const creature = readFileSync(join(CREATURES, `${JSON.parse(task).creature}.creature.json`), 'utf8');
  const env = new pkg.SimEnvironment(task, creature, SEED, '');
  const ms = [];
  for (let g = 0; g < GENERATIONS; g += 1) {
    // Evaluation and reproduction, as the native side's wall time counts them.
    const t0 = performance.now();
    env.beginGeneration();
    const batch = env.evaluateRange(0, env.populationSize());
    const fitness = batch.fitness;
    env.advance(fitness, batch.flags, fitness.length * env.frames());
    batch.free();
    ms.push(performance.now() - t0);
  }
  env.free();
  return ms;
}

if (!isMainThread) {
  wasmGenerations(workerData.dir, workerData.module).then((ms) => parentPort.postMessage(ms));
} else {
  /** Runs the package in `threads` worker threads at once; returns each generation's slowest thread. */
  const inThreads = async (dir, module, threads) => {
    const workers = Array.from(
      { length: threads },
      () => new Worker(new URL(import.meta.url), { workerData: { dir, module } }),
    );
    const runs = await Promise.all(
      workers.map((w) => new Promise((ok, fail) => w.once('message', ok).once('error', fail))),
    );
    await Promise.all(workers.map((w) => w.terminate()));
    return runs[0].map((_, g) => Math.max(...runs.map((r) => r[g])));
  };
  /** Native `evolve --threads 1` wall time per generation (ms), evaluation and reproduction. */
  const native = () => {
    const run = nativeEvolve(TASK, SEED, GENERATIONS);
    return Array.from({ length: GENERATIONS }, (_, g) => run.wallMs.get(g) ?? Number.NaN);
  };
  const best = (a, b) => (a ? a.map((x, g) => Math.min(x, b[g])) : b);
  const sum = (ms) => ms.slice(1).reduce((a, b) => a + b, 0);

  await runMain('bench-wasm-node', async () => {
    const argv = process.argv.slice(2);
    const runsAt = argv.indexOf('--runs');
    const runs = runsAt >= 0 ? Number(argv[runsAt + 1]) : 3;
    if (!Number.isInteger(runs) || runs < 1 || runs > 20)
      throw new StepError('--runs wants a whole number from 1 to 20');
    const pkgs = argv.flatMap((a, i) => (argv[i - 1] === '--pkg' ? [resolve(a)] : []));
    if (pkgs.length === 0) pkgs.push(join(ROOT, 'web', 'src', 'wasm', 'pkg'));
    const modules = pkgs.map((d) => new WebAssembly.Module(readFileSync(join(d, 'creature_farm_bg.wasm'))));

    section(`${TASK} seed ${SEED}, ${GENERATIONS} generations, ${runs} alternating runs, best per generation`);
    const wasm = pkgs.map(() => null);
    let nat = null;
    let one = null;
    let two = null;
    for (let k = 0; k < runs; k += 1) {
      for (let p = 0; p < pkgs.length; p += 1) wasm[p] = best(wasm[p], await wasmGenerations(pkgs[p], modules[p]));
      nat = best(nat, native());
      one = best(one, await inThreads(pkgs[0], modules[0], 1));
      two = best(two, await inThreads(pkgs[0], modules[0], 2));
    }
    const round = (ms) => ms.map((x) => Math.round(x));
    pkgs.forEach((d, p) => info(`WASM ${d}: ${round(wasm[p]).join(' / ')} ms`));
    info(`native evolve --threads 1: ${round(nat).join(' / ')} ms`);
    info(
      `one worker thread: ${round(one).join(' / ')} ms; two at once: ${round(two).join(' / ')} ms (slowest of the two)`,
    );
    console.log(
      JSON.stringify({
        wasm_node_vs_native: Number((sum(nat) / sum(wasm[0])).toFixed(2)),
        node_two_threads_slowdown: Number((sum(two) / sum(one)).toFixed(2)),
        ms: { wasm: wasm.map(round), native: round(nat), one_thread: round(one), two_threads: round(two) },
      }),
    );
  });
}
