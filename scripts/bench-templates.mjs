#!/usr/bin/env node
// `npm run bench:templates` (issue 18's benchmark): do the task templates
// give motion worth keeping on the example models? For every model of
// web/public/models it imports the model with its templates (`npm run
// import -- MODEL --task-templates`, again at the scale the importer's size
// warning offers when it gives one, as a user would), then evolves each
// template with `bench_tasks` (native, --threads, until solved or the cap)
// and prints a table, then as its last line one JSON object:
//
//   {"templates":[{"model","legs","template","seeds","solved",
//     "generations_to_solve":[..],"gen0_solved","champion_disagrees_share",
//     "step_frequency_hz","step_frequency_limit_hz","every_foot_steps",
//     "body_up","energy_flagged_episodes","wall_seconds_to_solve"}, ...]}
//
// step_frequency_hz: the fastest of the template's feet in the last
// champion's gait (mean over seeds); every_foot_steps: each of those feet
// steps at least the criterion's rate (0.5 Hz); body_up: the champion's mean
// root up axis at least the template's bound; both null for a template
// without feet or without that bound. champion_disagrees_share: generations
// in which some genome met the criterion and the champion did not.
// Targets (issue 18): four or more legs, walk and stand solved 5 / 5 within
// 150 generations; two legs, stand 5 / 5 within 150 and walk 3 / 5 within
// 300; gen0_solved 0; walk feet within their limit and every foot stepping;
// champion_disagrees_share at most 0.05; no energy-flagged champion.
//
// Usage: node scripts/bench-templates.mjs [--seeds N] [--generations N]
//   [--models dog.glb,bird-animations.glb] [--templates stand,walk]
//   [--threads T] [--quick] (one seed, at most 20 generations, dog and spider)

import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runSimBin, simBinJson } from './lib/cargo-bin.mjs';
import { MODELS_DIR, MODEL_FILES } from './lib/models.mjs';
import { StepError, info, runMain, section } from './lib/run.mjs';

/** The templates `import --task-templates` writes, in its order. */
const TEMPLATES = ['stand', 'stand-up', 'walk', 'turn', 'raise'];
/** Generation caps (issue 18): 150, a two-legged walk 300; --quick 20. */
const CAP = 150;
const BIPED_WALK_CAP = 300;
const QUICK_CAP = 20;

function option(name) {
  const i = process.argv.indexOf(name);
  return i < 0 ? undefined : process.argv[i + 1];
}

function wholeOption(name) {
  const text = option(name);
  if (text === undefined) return undefined;
  const v = Number(text);
  if (!Number.isInteger(v) || v < 1) throw new StepError(`${name} takes a whole number, not '${text}'`);
  return v;
}

function listOption(name, all) {
  const text = option(name);
  if (text === undefined) return undefined;
  const list = text.split(',').filter(Boolean);
  for (const item of list) {
    if (!all.includes(item)) throw new StepError(`${name}: unknown '${item}' (one of ${all.join(', ')})`);
  }
  return list;
}

/** A creature name for a model file (`spider-animations.glb` → `spider`). */
function creatureName(file) {
  return file
    .replace(/\.glb$/, '')
    .replace(/-animations$/, '')
    .toLowerCase();
}

/** Imports `file` with its templates into `dir`; the scale its size warning offers, if any. */
function importModel(file, dir) {
  const name = creatureName(file);
  const args = [join(MODELS_DIR, file), '--out', join(dir, `${name}.creature.json`), '--task-templates'];
  let r = runSimBin('import', args, { showErr: false });
  const offered = /--scale ([0-9.]+)/.exec(r.stdout + r.stderr);
  let scale = null;
  if (offered) {
    scale = Number(offered[1]);
    info(`${file}: the importer offers --scale ${scale}; importing at that scale`);
    r = runSimBin('import', [...args, '--scale', String(scale)], { showErr: false });
  }
  const legs = /\((\d+) legs?,/.exec(r.stdout + r.stderr);
  return { name, scale, legs: legs ? Number(legs[1]) : 0 };
}

/** What a template's criterion asks of the feet and the body. */
function criterionFigures(task) {
  const all = task.solved?.all ?? [];
  const at = (type) => all.find((c) => c.type === type);
  const up = all.find((c) => c.type === 'hold_above' && typeof c.slot === 'string' && c.slot.endsWith('.up_y'));
  return {
    feet: at('gait_each_foot_at_least')?.parts ?? at('gait_each_foot_at_most')?.parts ?? [],
    limit: at('gait_each_foot_at_most')?.value ?? null,
    least: at('gait_each_foot_at_least')?.value ?? null,
    upBound: up?.value ?? null,
  };
}

/** One benchmark row from bench_tasks' result for one template. */
function row(model, template, task, result) {
  const c = criterionFigures(task);
  const rates = c.feet.map((f) => result.foot_step_frequency_hz?.[f] ?? 0);
  const round = (v, d = 3) => (v === null || v === undefined ? null : Number(v.toFixed(d)));
  return {
    model: model.scale === null ? model.file : `${model.file}@${model.scale}`,
    legs: model.legs,
    template,
    seeds: result.seeds,
    solved: result.solved,
    generations_to_solve: result.generations_to_solve,
    gen0_solved: result.gen0_solved,
    champion_disagrees_share: round(result.champion_disagrees_share),
    step_frequency_hz: rates.length ? round(Math.max(...rates)) : round(result.step_frequency_hz),
    step_frequency_limit_hz: c.limit,
    every_foot_steps: c.least === null || !rates.length ? null : rates.every((r) => r >= c.least),
    body_up: c.upBound === null || result.champion_mean_up_y === null ? null : result.champion_mean_up_y >= c.upBound,
    energy_flagged_episodes: result.energy_flagged_episodes,
    wall_seconds_to_solve: round(result.wall_seconds_to_solve, 1),
  };
}

function table(rows) {
  const head = [
    'model',
    'legs',
    'template',
    'solved',
    'generations',
    'gen 0',
    'disagree',
    'Hz (limit)',
    'feet step',
    'up',
    's to solve',
  ];
  const lines = [`| ${head.join(' | ')} |`, `|${head.map(() => '---').join('|')}|`];
  for (const r of rows) {
    const cells = [
      r.model,
      r.legs,
      r.template,
      `${r.solved} / ${r.seeds}`,
      r.generations_to_solve.map((g) => g ?? '–').join(', '),
      r.gen0_solved,
      r.champion_disagrees_share,
      `${r.step_frequency_hz ?? '–'} (${r.step_frequency_limit_hz ?? '–'})`,
      r.every_foot_steps ?? '–',
      r.body_up ?? '–',
      r.wall_seconds_to_solve ?? '–',
    ];
    lines.push(`| ${cells.join(' | ')} |`);
  }
  return lines.join('\n');
}

await runMain('bench:templates', async () => {
  const quick = process.argv.includes('--quick');
  const seeds = wholeOption('--seeds') ?? (quick ? 1 : 5);
  const capOverride = wholeOption('--generations');
  const threads = wholeOption('--threads') ?? 2;
  const models = listOption('--models', MODEL_FILES) ?? (quick ? ['dog.glb', 'spider-animations.glb'] : MODEL_FILES);
  const templates = listOption('--templates', TEMPLATES) ?? TEMPLATES;
  const dir = mkdtempSync(join(tmpdir(), 'bench-templates-'));
  const rows = [];
  for (const file of models) {
    section(`${file}: import with its task templates`);
    const model = { file, ...importModel(file, dir) };
    for (const template of templates) {
      const path = join(dir, `${model.name}-${template}.task.json`);
      const task = JSON.parse(readFileSync(path, 'utf8'));
      const cap =
        capOverride ??
        (quick ? QUICK_CAP : template === 'walk' && model.legs > 0 && model.legs < 4 ? BIPED_WALK_CAP : CAP);
      section(`${file}: ${template}, ${seeds} seed(s), at most ${cap} generations`);
      const out = simBinJson('bench_tasks', [
        '--tasks',
        path,
        '--seeds',
        String(seeds),
        '--generations',
        String(cap),
        '--threads',
        String(threads),
        '--svg-dir',
        dir,
      ]);
      rows.push(row(model, template, task, out.tasks[0]));
    }
  }
  section('Task templates on the example models');
  console.log(table(rows));
  console.log(JSON.stringify({ templates: rows }));
});
