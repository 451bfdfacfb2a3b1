#!/usr/bin/env node
// `npm run bench:share` (issue 9's benchmark): what taking a result home
// costs and whether it stays exact. Prints progress, then one JSON object as
// its last line:
//
//   links        characters of the share link of each built-in task's
//                champion after --generations generations (seed 1), naming
//                the built-in files; custom_creature: the longest link that
//                embeds its task and creature texts: the built-in tasks' and
//                that of a real custom creature, web/public/models'
//                RiggedFigure imported with its stand template (native
//                `bench_share --custom`)
//   export       the Khronos validator's errors over every task's exported
//                champion GLB, its bytes, and the largest pose and rotation
//                error of three.js's playback against the recorded replay
//                (the WASM build in Node opens each link, as the page does)
//   resume       a quadbot-stand run (seed 1) evolved 10 generations in the
//                WASM build and continued 5 by the native `evolve --resume`,
//                and the other way (10 native, 5 in WASM via fromRunFile):
//                whether each gives the champion fitness bits, statistics and
//                population of 15 uninterrupted native generations
//   incremental  generations to solve the two-stage quadbot-wave from the
//                30-generation quadbot-stand champion (evolve --from) and from
//                scratch, seeds 1..5 (null: not solved within
//                --wave-generations), their means (unsolved counted as that
//                limit), and how many seeded wave champions still meet the
//                stand criterion while waving
//   fuzz         inputs fed to every decoder and the panics (`fuzz_decoders`)
//
// Usage: node scripts/bench-share.mjs [--generations N] [--tasks A,B] [--fuzz-iterations N]
//   [--wave-seeds N] [--wave-generations N]
//   [--links DIR]: measure the links a `bench_share --out DIR` wrote (or the
//   fixtures in rust/sim-wasm/tests/links, `<task>.link` and
//   `<task>.embedded.link`) instead of evolving again.
// Limits (issue 9): links <= 4,000 characters, embedded <= 16,000; 0
// validator errors; 0 panics over >= 10^6 inputs; the seeded wave solved in
// fewer mean generations than from scratch.

import { existsSync, mkdtempSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { runSimBin, simBinJson } from './lib/cargo-bin.mjs';
import { loadGlb, poseErrors, validatorErrors } from './lib/gltf-check.mjs';
import { MODELS_DIR } from './lib/models.mjs';
import { comparableRun, evolveWasm } from './lib/run-compare.mjs';
import { ROOT, StepError, info, runMain, section } from './lib/run.mjs';

const CREATURES = join(ROOT, 'web', 'public', 'creatures');

function option(name, fallback) {
  const i = process.argv.indexOf(name);
  if (i < 0) return fallback;
  const v = Number(process.argv[i + 1]);
  if (!Number.isInteger(v) || v < 1) throw new StepError(`${name} takes a whole number`);
  return v;
}

function textOption(name) {
  const i = process.argv.indexOf(name);
  return i < 0 ? undefined : process.argv[i + 1];
}

/** The link lengths of a folder `bench_share --out` wrote (`<task>.link`, `<task>.embedded.link`). */
function measuredLinks(dir) {
  const links = {};
  let custom = 0;
  for (const file of readdirSync(dir).sort()) {
    const chars = readFileSync(join(dir, file), 'utf8').trim().length;
    if (file.endsWith('.embedded.link')) custom = Math.max(custom, chars);
    else if (file.endsWith('.link')) links[file.slice(0, -'.link'.length)] = chars;
  }
  return { links, custom_creature: custom };
}

/**
 * A real custom creature for the embedded-link limit: the rigged
 * RiggedFigure example model (`web/public/models`) imported by `npm run import`
 * with its task templates; `bench_share --custom` evolves its stand task.
 * Empty (and said) when the model is not there.
 */
function customTasks(dir) {
  const model = join(MODELS_DIR, 'RiggedFigure.glb');
  if (!existsSync(model)) {
    info(`no ${model}: the custom creature is measured with the built-in files embedded only`);
    return [];
  }
  runSimBin('import', [model, '--out', join(dir, 'figure.creature.json'), '--task-templates']);
  return ['--custom', join(dir, 'figure-stand.task.json')];
}

/** Loads the WASM build into Node (once). */
let wasm;
async function wasmPackage() {
  if (!wasm) {
    wasm = await import(pathToFileURL(join(ROOT, 'web', 'src', 'wasm', 'pkg', 'creature_farm.js')).href);
    wasm.initSync({ module: readFileSync(join(ROOT, 'web', 'src', 'wasm', 'pkg', 'creature_farm_bg.wasm')) });
  }
  return wasm;
}

/** Run files continued across the WASM build and the native CLI, both ways, against 15 native generations. */
async function checkResume(dir) {
  const pkg = await wasmPackage();
  const task = 'quadbot-stand';
  const seed = '1';
  const file = (name) => join(dir, `${name}.run.json`);
  const evolve = (args) => runSimBin('evolve', args);
  evolve(['--task', task, '--seed', seed, '--generations', '15', '--out', file('native-15')]);
  evolve(['--task', task, '--seed', seed, '--generations', '10', '--out', file('native-10')]);
  const whole = JSON.stringify(comparableRun(readFileSync(file('native-15'), 'utf8')));
  const taskJson = readFileSync(join(CREATURES, `${task}.task.json`), 'utf8');
  const creatureJson = readFileSync(join(CREATURES, 'quadbot.creature.json'), 'utf8');
  const browser = new pkg.SimEnvironment(taskJson, creatureJson, Number(seed), '');
  evolveWasm(browser, 10);
  writeFileSync(file('browser-10'), browser.runFile());
  browser.free();
  evolve(['--resume', file('browser-10'), '--generations', '5', '--out', file('browser-10-native-5')]);
  const toNative = JSON.stringify(comparableRun(readFileSync(file('browser-10-native-5'), 'utf8'))) === whole;
  const continued = pkg.SimEnvironment.fromRunFile(readFileSync(file('native-10'), 'utf8'));
  evolveWasm(continued, 5);
  const toBrowser = JSON.stringify(comparableRun(continued.runFile())) === whole;
  continued.free();
  info(
    `browser 10 + native 5 ${toNative ? '==' : '!='} native 15; native 10 + browser 5 ${toBrowser ? '==' : '!='} native 15`,
  );
  return { browser_to_native_identical: toNative, native_to_browser_identical: toBrowser };
}

/**
 * Evolving on top of old behaviour (issue 9 §5): generations to solve the
 * two-stage `quadbot-wave` from the 30-generation `quadbot-stand` champion
 * (seed 1; `evolve --from`) against from scratch, on seeds 1..`seeds`, each
 * stopped at the first solve or after `maxGenerations` (null: not solved).
 * The means count an unsolved run as `maxGenerations`. `standing_retained`:
 * how many seeded wave champions also meet quadbot-stand's solved
 * criterion in their own wave episode (the genome replayed on the wave task
 * with the stand's criterion, in the WASM build).
 */
async function checkIncremental(dir, seeds, maxGenerations) {
  const pkg = await wasmPackage();
  const file = (name) => join(dir, `${name}.run.json`);
  const read = (name) => JSON.parse(readFileSync(file(name), 'utf8'));
  const evolve = (args) => runSimBin('evolve', args);
  evolve(['--task', 'quadbot-stand', '--seed', '1', '--generations', '30', '--out', file('stand')]);
  const waveJson = readFileSync(join(CREATURES, 'quadbot-wave.task.json'), 'utf8');
  const standJson = readFileSync(join(CREATURES, 'quadbot-stand.task.json'), 'utf8');
  const creatureJson = readFileSync(join(CREATURES, 'quadbot.creature.json'), 'utf8');
  const standCriterionOnWave = JSON.stringify({ ...JSON.parse(waveJson), solved: JSON.parse(standJson).solved });
  const out = {
    seeded_generations: [],
    scratch_generations: [],
    standing_retained: 0,
    seeds,
    max_generations: maxGenerations,
  };
  for (let seed = 1; seed <= seeds; seed += 1) {
    const common = [
      '--task',
      'quadbot-wave',
      '--seed',
      String(seed),
      '--generations',
      String(maxGenerations),
      '--until-solved',
    ];
    evolve([...common, '--from', file('stand'), '--out', file(`seeded-${seed}`)]);
    evolve([...common, '--out', file(`scratch-${seed}`)]);
    const seeded = read(`seeded-${seed}`);
    out.seeded_generations.push(seeded.solved_generation ?? null);
    out.scratch_generations.push(read(`scratch-${seed}`).solved_generation ?? null);
    const episodeSeed = seeded.statistics[seeded.champion.generation].evaluation_seed;
    const replay = pkg.SharedCreature.fromGenome(
      JSON.stringify(seeded.champion.genome),
      standCriterionOnWave,
      creatureJson,
      episodeSeed,
    );
    const standing = (replay.flags & 1) === 1;
    replay.free();
    if (standing && seeded.solved_generation !== null) out.standing_retained += 1;
    info(
      `seed ${seed}: seeded solved at ${out.seeded_generations.at(-1) ?? 'never'}, from scratch at ${out.scratch_generations.at(-1) ?? 'never'}; seeded champion ${standing ? 'still meets' : 'no longer meets'} the stand criterion`,
    );
  }
  const mean = (xs) => xs.reduce((a, g) => a + (g ?? maxGenerations), 0) / xs.length;
  out.seeded_mean = mean(out.seeded_generations);
  out.scratch_mean = mean(out.scratch_generations);
  return out;
}

/** Opens each `<task>.link` in `dir` with the WASM build and checks its exported animation. */
async function checkExports(dir) {
  const pkg = await wasmPackage();
  const out = {
    validator_errors: 0,
    bytes: {},
    max_pose_error_mm: 0,
    max_rotation_error_deg: 0,
    replays_identical: true,
  };
  for (const file of readdirSync(dir)
    .filter((f) => f.endsWith('.link') && !f.endsWith('.embedded.link'))
    .sort()) {
    const task = file.slice(0, -'.link'.length);
    const payload = readFileSync(join(dir, file), 'utf8').trim();
    const names = JSON.parse(pkg.describeShareLink(payload));
    const text = (kind, name) => (name ? readFileSync(join(CREATURES, `${name}.${kind}.json`), 'utf8') : '');
    const shared = new pkg.SharedCreature(
      payload,
      text('task', names.task?.builtin),
      text('creature', names.creature?.builtin),
    );
    out.replays_identical &&= shared.fitnessMatches;
    const glb = shared.exportAnimation(0, 1, 0.5);
    const report = await validatorErrors(glb);
    const e = await poseErrors(await loadGlb(glb), shared.poses(), shared.partCount, shared.dtSeconds, 1);
    info(
      `${task}: ${glb.length} bytes, ${report.count} validator errors, ${e.mm.toFixed(3)} mm / ${e.deg.toFixed(3)}° over ${e.samples} samples, replay ${shared.fitnessMatches ? 'identical' : 'DIFFERS'}`,
    );
    out.validator_errors += report.count;
    out.bytes[task] = glb.length;
    out.max_pose_error_mm = Math.max(out.max_pose_error_mm, Number(e.mm.toFixed(3)));
    out.max_rotation_error_deg = Math.max(out.max_rotation_error_deg, Number(e.deg.toFixed(3)));
    shared.free();
  }
  return out;
}

await runMain('bench:share', async () => {
  const generations = option('--generations', 30);
  const fuzzIterations = option('--fuzz-iterations', 1_000_000);
  const waveSeeds = option('--wave-seeds', 5);
  const waveGenerations = option('--wave-generations', 60);
  const tasks = textOption('--tasks');
  const given = textOption('--links');
  const dir = given ?? mkdtempSync(join(tmpdir(), 'bench-share-'));

  section(
    given
      ? `links: measured in ${given}`
      : `links: every built-in task's champion after ${generations} generations, seed 1`,
  );
  const links = given
    ? measuredLinks(given)
    : simBinJson('bench_share', [
        '--generations',
        String(generations),
        '--seed',
        '1',
        '--out',
        dir,
        ...(tasks !== undefined ? ['--tasks', tasks] : []),
        ...customTasks(dir),
      ]);

  section('export: each champion opened from its link in the WASM build, exported, validated, played back');
  const exported = await checkExports(dir);

  section('resume: run files continued across the WASM build and the native CLI');
  const resume = await checkResume(mkdtempSync(join(tmpdir(), 'bench-share-runs-')));

  section(
    `incremental: quadbot-wave from a quadbot-stand champion and from scratch, ${waveSeeds} seeds, at most ${waveGenerations} generations`,
  );
  const incremental = await checkIncremental(
    mkdtempSync(join(tmpdir(), 'bench-share-wave-')),
    waveSeeds,
    waveGenerations,
  );

  section(`fuzz: ${fuzzIterations} inputs over every decoder`);
  const fuzz = simBinJson('fuzz_decoders', ['--iterations', String(fuzzIterations)]);

  console.log(
    JSON.stringify({
      links: { ...links.links, custom_creature: links.custom_creature },
      export: exported,
      resume,
      incremental,
      fuzz: { inputs: fuzz.inputs, panics: fuzz.panics },
    }),
  );
});
