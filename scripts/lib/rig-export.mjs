// A champion to export, made on the WASM build in Node: `evolveHere` runs
// generations of a `SimEnvironment` in this thread (tests/gltf-export.test.ts),
// `evolveImportedStand` imports a model with the page's `importGltf` and
// evolves its *stand* template (tests/gltf-rig-export.test.ts and `npm run
// bench:rig-export`, which export it on the original rig with
// `exportRigAnimation`). The caller has initialised the WASM module.

/** Runs `generations` generations of `env`, evaluating every genome in this thread. */
export function evolveHere(env, generations, untilSolved = false) {
  for (let g = 0; g < generations; g += 1) {
    env.beginGeneration();
    const batch = env.evaluateRange(0, env.populationSize());
    const fitness = batch.fitness;
    const flags = batch.flags;
    batch.free();
    const report = JSON.parse(env.advance(fitness, flags, fitness.length * env.frames()));
    if (untilSolved && report.championSolved) break;
  }
  return env;
}

/**
 * `wasm`: the module's exports ({ importGltf, SimEnvironment }); `bytes`: the
 * model. Returns the environment (free it), the creature file (text and
 * parsed), the importer's report, its stand template, the champion's
 * recorded poses and the physics step.
 */
export function evolveImportedStand(wasm, bytes, fileName, options) {
  return evolveImported(wasm, bytes, fileName, 'stand', options);
}

/**
 * As `evolveImportedStand`, on the import's template of `kind` ('stand',
 * 'walk', …; `npm run bench:clips` evolves a stand and a walk); the
 * template is returned as `stand` too.
 */
export function evolveImported(
  wasm,
  bytes,
  fileName,
  kind,
  { population, generations, seed, scale = 1, untilSolved = false },
) {
  const c = JSON.parse(wasm.importGltf(bytes, JSON.stringify({ name: 'figure', fileName, scale })));
  const stand = (c.templates ?? []).find((t) => t.kind === kind);
  if (!stand) throw new Error(`${fileName}: no ${kind} template`);
  // Population 0: the template's own.
  const neat = population > 0 ? { population_size: population } : {};
  const env = evolveHere(
    new wasm.SimEnvironment(stand.json, c.creature, seed, JSON.stringify(neat)),
    generations,
    untilSolved,
  );
  return {
    env,
    creatureJson: c.creature,
    creature: JSON.parse(c.creature),
    report: c.report,
    stand,
    poses: env.recordChampion(),
    dt: env.dtSeconds(),
  };
}
