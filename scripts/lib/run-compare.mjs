// Run files compared across the WASM build and the native CLI: the page's
// way of stepping a `SimEnvironment` (turbo mode: the whole population in one
// batch per generation), and the parts of a run file that must be equal
// between a continued run and one never interrupted (everything but measured
// wall times). Shared by `npm run bench:share` and tests/run-portability.test.ts,
// so the benchmark checks exactly what the test pins.

/** Evaluates and advances `n` generations of a WASM `SimEnvironment`, as the page's turbo mode does. */
export function evolveWasm(env, n) {
  for (let g = 0; g < n; g += 1) {
    env.beginGeneration();
    const batch = env.evaluateRange(0, env.populationSize());
    const { fitness, flags, creatureSteps } = batch;
    batch.free();
    env.advance(fitness, flags, creatureSteps);
  }
}

/** A run file's (text or parsed) parts that must match between a continued and an uninterrupted run. */
export function comparableRun(run) {
  const r = typeof run === 'string' ? JSON.parse(run) : run;
  return {
    generations: r.generations,
    champion: r.champion,
    statistics: r.statistics.map((s) => ({ ...s, wall_seconds: 0 })),
    checkpoint: r.resume?.checkpoint,
  };
}
