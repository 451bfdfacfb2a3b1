#!/usr/bin/env node
// Benchmarks the production build in headless Chromium (Debian's
// /usr/bin/chromium, the browser tests' settings) and prints, as its last
// line, one JSON object:
//
//   wasm_vs_native                creature-steps/s of the WASM build evaluating
//                                 quadbot-stand generations in one worker, divided by
//                                 the native build on the same generations (sim-wasm's
//                                 `evolve` on one thread, same seed, run from here right
//                                 after each browser run, so both see the same machine)
//   two_workers_speedup           one generation on two helper workers vs one (3D view
//                                 off: evaluation alone; with it on as a detail)
//   generation_wall_seconds       one full generation of the paper's setups (77 quad
//                                 bots × 5 s; 84 spiders × 10 s) with a helper per core
//                                 (3D view off; with it on as a detail)
//   rapier_compat_baseline_ratio  our in-WASM loop vs the same quad bot built with
//                                 @dimforge/rapier3d-compat stepped from JS in a worker,
//                                 network in JS (bench/index.html); our speedup
//   wasm_gzip_bytes               the module, gzipped (level 9)
//   main_thread_longest_task_ms   longest main-thread task while two environments
//                                 evolve in turbo: the longest 'longtask' entry if any;
//                                 else the longest task of a 'long-animation-frame'
//                                 entry (rendering included); else, since both report
//                                 only from 50 ms, the longest gap of an event-loop
//                                 probe (an upper bound: it adds scheduling delay)
//
// Everything goes through the real page (`#/farm?...` URL options, read through
// the read-only `window.__farm` hooks), so the figures include the workers,
// messages and the page, not the engine alone. Same seed, same genomes: the
// one- and two-helper runs evaluate identical generations, so they compare
// equal work.
//
// `npm run bench:browser` builds first; run directly it expects the test build
// web/dist-test (`npm run build:test`: the page's test hooks and the bench page).
// Usage: node scripts/bench-browser.mjs [--generations N] [--repeat R] [--json FILE] [--skip-native] [--only PARTS]
//   --repeat: runs per configuration for the worker and native figures, best kept (default 2).
//   --only: comma-separated parts to run (workers, paper, baseline, main, native); default all.
//   Figures of parts not run are null.

import { existsSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { chromium } from '@playwright/test';
import { preview } from 'vite';
import { ROOT, StepError, formatSeconds, info, runMain, section, warn } from './lib/run.mjs';
import { nativeEvolve } from './lib/native-evolve.mjs';

const CHROMIUM = '/usr/bin/chromium';
/** The browser tests' launch arguments (playwright.config.ts). */
const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

function intArg(name, fallback, min, max) {
  const i = process.argv.indexOf(name);
  if (i < 0) return fallback;
  const v = Number(process.argv[i + 1]);
  if (!Number.isInteger(v) || v < min || v > max)
    throw new StepError(`${name} wants a whole number from ${min} to ${max}, got ${process.argv[i + 1]}`);
  return v;
}

function stringArg(name) {
  const i = process.argv.indexOf(name);
  if (i < 0) return null;
  const v = process.argv[i + 1];
  if (!v || v.startsWith('--')) throw new StepError(`${name} wants a value`);
  return v;
}

function median(values) {
  const s = [...values].filter(Number.isFinite).sort((a, b) => a - b);
  if (s.length === 0) return Number.NaN;
  const m = Math.floor(s.length / 2);
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

const round = (v, digits = 3) => (Number.isFinite(v) ? Number(v.toFixed(digits)) : null);

/** Opens the farm with URL options and waits until `generations` generations of every environment are done. */
async function runFarm(browser, url, query, generations, { timeoutMs = 600_000, init } = {}) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  const problems = [];
  page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
  page.on('pageerror', (e) => problems.push(e.message));
  if (init) await page.addInitScript(init);
  await page.goto(`${url}#/farm?${query}`);
  const t0 = Date.now();
  for (;;) {
    const envs = await page.evaluate(() => (window.__farm ? window.__farm.envs : []));
    const failed = envs.find((e) => e.status === 'failed' || e.error);
    if (failed) throw new StepError(`farm ${query}: environment ${failed.id} failed: ${failed.error}`);
    if (envs.length > 0 && envs.every((e) => e.generationsDone >= generations)) return { page, envs, problems };
    if (Date.now() - t0 > timeoutMs)
      throw new StepError(`farm ${query}: ${generations} generations did not finish in ${formatSeconds(timeoutMs)}`);
    await page.waitForTimeout(100);
  }
}

/** Timing of generations ≥ `from` (generation 0 also pays for compiling the module's hot code). */
function timings(env, from = 1) {
  return env.recent.filter((r) => r.generation >= from);
}

/**
 * Quadbot generations in one worker, then on one and two helpers (same
 * seed: identical work). Evaluation alone, so with the 3D view off: with
 * software WebGL the view's frames take a good part of one of the two cores
 * (the same runs with the view on are reported as a detail).
 */
async function benchWorkers(browser, url, generations, repeat, figures, details, withNative, native) {
  section(
    `quadbot-stand, 77 × 5 s, turbo: 1 worker, then 1 and 2 helpers (${generations} generations, best of ${repeat} runs)`,
  );
  const q = 'task=quadbot-stand&mode=turbo&seed=1&start=1';
  // Best of `repeat` runs per generation: the machine is shared, and another
  // process can only slow a run down, never speed it up.
  const evaluate = async (helpers, view, afterEach) => {
    const best = new Map();
    for (let k = 0; k < repeat; k += 1) {
      const run = await runFarm(browser, url, `${q}&helpers=${helpers}&view=${view}`, generations);
      await run.page.close();
      afterEach?.();
      for (const r of timings(run.envs[0])) {
        const b = best.get(r.generation);
        if (!b || r.evaluateMs < b.evaluateMs) best.set(r.generation, r);
      }
    }
    return [...best.values()].sort((a, b) => a.generation - b.generation);
  };
  // The native runs alternate with the one-worker runs, so both sides see
  // the same machine (it is shared: load comes and goes over minutes).
  const soloT = await evaluate(0, 'off', withNative ? () => collectNative(generations, native) : undefined);
  const soloRate = median(soloT.map((r) => r.creatureSteps / (r.evaluateMs / 1000)));
  info(
    `one worker (environment worker evaluates), view off: ${Math.round(soloRate)} creature-steps/s (median of generations 1–${generations - 1})`,
  );
  const speedupOf = (oneT, twoT) =>
    median(
      oneT
        .map((a) => [a, twoT.find((b) => b.generation === a.generation)])
        .filter(([, b]) => b)
        .map(([a, b]) => a.evaluateMs / b.evaluateMs),
    );
  const ms = (t) => Math.round(median(t.map((r) => r.evaluateMs)));
  const oneOff = await evaluate(1, 'off');
  const twoOff = await evaluate(2, 'off');
  const speedup = speedupOf(oneOff, twoOff);
  info(`view off: one helper ${ms(oneOff)} ms, two helpers ${ms(twoOff)} ms per generation: ×${speedup.toFixed(2)}`);
  // Where two helpers lose against one: idle helpers (busy < 100 %) or
  // dearer creatures (more evaluator time for the same genomes).
  const busyShare = median(twoOff.map((r) => r.busyMs / (r.workers * r.evaluateMs)));
  const costRatio = median(
    oneOff
      .map((a) => [a, twoOff.find((b) => b.generation === a.generation)])
      .filter(([, b]) => b)
      .map(([a, b]) => b.busyMs / a.busyMs),
  );
  info(
    `two helpers busy ${(busyShare * 100).toFixed(1)} % of the generation; evaluator time for the same creatures ×${costRatio.toFixed(2)} of one helper's`,
  );
  details.two_helpers_busy_share = round(busyShare, 3);
  details.two_helpers_evaluator_time_ratio = round(costRatio, 2);
  const oneOn = await evaluate(1, 'on');
  const twoOn = await evaluate(2, 'on');
  const speedupOn = speedupOf(oneOn, twoOn);
  info(
    `view on (champion replaying): one helper ${ms(oneOn)} ms, two helpers ${ms(twoOn)} ms per generation: ×${speedupOn.toFixed(2)}`,
  );
  figures.two_workers_speedup = round(speedup, 2);
  details.two_workers_speedup_view_on = round(speedupOn, 2);
  details.one_worker_creature_steps_per_second = Math.round(soloRate);
  return soloT;
}

/**
 * One full generation of the paper's setups with a helper per core, report
 * to report. With the 3D view off (every core evaluates, as turbo means);
 * the same with the champion replaying on screen is a detail, since with
 * software WebGL the view's frames cost a good part of a core here.
 */
async function benchPaper(browser, url, generations, repeat, cores, figures, details) {
  section(`paper setups with ${cores} helpers: quadbot-stand 77 × 5 s, spider-walk 84 × 10 s`);
  const wall = {};
  const wallOn = {};
  for (const task of ['quadbot-stand', 'spider-walk']) {
    for (const view of ['off', 'on']) {
      let seconds = Infinity;
      for (let k = 0; k < repeat; k += 1) {
        const run = await runFarm(
          browser,
          url,
          `task=${task}&mode=turbo&seed=1&start=1&helpers=${cores}&view=${view}`,
          generations,
        );
        const r = run.envs[0].recent;
        const gaps = r.slice(1).map((x, i) => (x.at - r[i].at) / 1000);
        seconds = Math.min(seconds, median(gaps));
        await run.page.close();
      }
      if (view === 'off') wall[task] = round(seconds, 2);
      else wallOn[task] = round(seconds, 2);
      info(`${task}, view ${view}: ${seconds.toFixed(2)} s per generation (report to report, best of ${repeat} runs)`);
    }
  }
  figures.generation_wall_seconds = wall;
  details.generation_wall_seconds_view_on = JSON.stringify(wallOn);
}

/** The quad bot on @dimforge/rapier3d-compat stepped from JS (bench/index.html), against ours in one worker. */
async function benchBaseline(browser, url, oursRate, repeat, figures, details) {
  section(
    `baseline: the quad bot in @dimforge/rapier3d-compat, stepped from JS, network in JS (best of ${repeat} runs)`,
  );
  const page = await browser.newPage();
  await page.goto(`${url}bench/index.html`);
  await page.waitForFunction(() => window.__bench !== undefined, undefined, { timeout: 30_000 });
  const creatureJson = readFileSync(join(ROOT, 'web', 'public', 'creatures', 'quadbot.creature.json'), 'utf8');
  const task = JSON.parse(readFileSync(join(ROOT, 'web', 'public', 'creatures', 'quadbot-stand.task.json'), 'utf8'));
  const dt = task.dt_seconds ?? 1 / 60;
  const request = {
    creatureJson,
    neatConfigJson: JSON.stringify({
      ...task.neat,
      population_size: task.population,
      initial_hidden: task.initial_hidden_nodes ?? 1,
    }),
    inputs: 1,
    outputs: 48,
    seed: 1,
    frames: Math.round(task.episode_seconds / dt),
    dtSeconds: dt,
    solverIterations: 2,
    pgsIterations: 8,
    gravity: 9.81,
    fitnessPart: 0,
  };
  let baseline = null;
  for (let k = 0; k < repeat; k += 1) {
    const r = await page.evaluate((req) => window.__bench.baseline(req), request);
    if (!r.ok) throw new StepError(`baseline failed: ${r.message}`);
    if (!baseline || r.ms < baseline.ms) baseline = r;
  }
  await page.close();
  const baseRate = baseline.steps / (baseline.ms / 1000);
  info(
    `rapier3d-compat ${baseline.version}: ${Math.round(baseRate)} creature-steps/s (${baseline.steps} steps in ${formatSeconds(baseline.ms)}; joints hold the rest pose to ${(baseline.settleError * 1000).toFixed(2)} mm)`,
  );
  figures.rapier_compat_baseline_ratio = round(oursRate / baseRate, 2);
  details.rapier_compat_creature_steps_per_second = Math.round(baseRate);
  details.rapier_compat_settle_error_m = baseline.settleError;
}

/** The longest main-thread task while two environments evolve in turbo. */
async function benchMainThread(browser, url, generations, figures, details) {
  section('main thread: two environments in turbo');
  // Three measures of the page's thread, each kept from `window.__measureFrom` on:
  // - 'longtask' entries: tasks of 50 ms or more (script, style, layout, paint);
  // - 'long-animation-frame' entries (Chrome 123+): frames of 50 ms or more from
  //   the first task to the frame's paint. A frame's duration also counts time the
  //   thread was free (waiting for its turn to render), so the task measured from
  //   it is its longest piece of work: the rendering update (from renderStart:
  //   rAF callbacks, style, layout, paint) or its longest script;
  // - an event-loop probe: the longest gap between two consecutive tasks it
  //   queues (a lower bound of the longest task between them, also below 50 ms).
  const probe = () => {
    window.__longTasks = [];
    window.__loafs = [];
    window.__maxGap = 0;
    const from = () => window.__measureFrom !== undefined;
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) window.__longTasks.push({ start: e.startTime, duration: e.duration });
    }).observe({ type: 'longtask', buffered: true });
    window.__loafSupported = PerformanceObserver.supportedEntryTypes.includes('long-animation-frame');
    if (window.__loafSupported) {
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) {
          const render =
            e.renderStart > 0
              ? {
                  what: 'rendering update (rAF callbacks, style, layout, paint)',
                  duration: e.startTime + e.duration - e.renderStart,
                }
              : null;
          const scripts = (e.scripts ?? []).map((s) => ({
            what: `${s.invokerType} ${s.invoker}`,
            duration: s.duration,
          }));
          const task = [render, ...scripts].filter(Boolean).sort((x, y) => y.duration - x.duration)[0] ?? {
            what: 'unattributed',
            duration: 0,
          };
          window.__loafs.push({ start: e.startTime, duration: e.duration, blocking: e.blockingDuration, task });
        }
      }).observe({ type: 'long-animation-frame', buffered: true });
    }
    const ch = new MessageChannel();
    let last = performance.now();
    ch.port1.onmessage = () => {
      const now = performance.now();
      if (from() && last >= window.__measureFrom) window.__maxGap = Math.max(window.__maxGap, now - last);
      last = now;
      setTimeout(() => ch.port2.postMessage(null), 0);
    };
    ch.port2.postMessage(null);
  };
  const dual = await runFarm(browser, url, 'task=quadbot-stand&mode=turbo&envs=2&start=1', 1, { init: probe });
  // Measured from the first finished generations on: start-up (module, worlds) is not evolution.
  await dual.page.evaluate(() => (window.__measureFrom = performance.now()));
  const target = Math.max(...dual.envs.map((e) => e.generationsDone)) + generations;
  for (;;) {
    const envs = await dual.page.evaluate(() => window.__farm.envs);
    const bad = envs.find((e) => e.error);
    if (bad) throw new StepError(`two environments: ${bad.error}`);
    if (envs.every((e) => e.generationsDone >= target)) break;
    await dual.page.waitForTimeout(200);
  }
  const main = await dual.page.evaluate(() => ({
    long: window.__longTasks.filter((t) => t.start >= window.__measureFrom).map((t) => t.duration),
    loafSupported: window.__loafSupported,
    loafs: window.__loafs.filter((f) => f.start >= window.__measureFrom),
    gap: window.__maxGap,
    seconds: (performance.now() - window.__measureFrom) / 1000,
  }));
  await dual.page.close();
  const longestTask = main.long.length > 0 ? Math.max(...main.long) : null;
  const longestLoaf = main.loafs.length > 0 ? main.loafs.reduce((a, b) => (b.duration > a.duration ? b : a)) : null;
  const loafTask =
    main.loafs.length > 0 ? main.loafs.reduce((a, b) => (b.task.duration > a.task.duration ? b : a)).task : null;
  // The figure: the longest 'longtask' if there was one; else the longest task
  // the long animation frames show (rendering included); else the probe's longest gap.
  const [longest, source] =
    longestTask !== null
      ? [longestTask, 'longtask']
      : loafTask !== null
        ? [loafTask.duration, 'long-animation-frame']
        : [main.gap, 'event-loop probe'];
  info(`over ${main.seconds.toFixed(1)} s, ${generations} generations of each environment:`);
  info(
    `  'longtask' entries (≥ 50 ms): ${main.long.length}${longestTask !== null ? `, longest ${longestTask.toFixed(0)} ms` : ''}`,
  );
  if (main.loafSupported) {
    const frames = longestLoaf
      ? `, longest frame ${longestLoaf.duration.toFixed(0)} ms (blocking ${longestLoaf.blocking.toFixed(0)} ms)`
      : '';
    const task = loafTask ? `; longest task in them ${loafTask.duration.toFixed(0)} ms (${loafTask.what})` : '';
    info(`  'long-animation-frame' entries (≥ 50 ms, rendering included): ${main.loafs.length}${frames}${task}`);
  } else info(`  'long-animation-frame' entries: not supported by this browser`);
  info(`  event-loop probe's longest gap: ${main.gap.toFixed(1)} ms`);
  info(`main_thread_longest_task_ms = ${longest.toFixed(1)} ms (from the ${source})`);
  figures.main_thread_longest_task_ms = round(longest, 1);
  details.main_thread_figure_source = source;
  details.main_thread_long_tasks = main.long.length;
  details.main_thread_longest_longtask_ms = longestTask === null ? null : round(longestTask, 1);
  details.main_thread_long_animation_frames = main.loafSupported ? main.loafs.length : null;
  details.main_thread_longest_animation_frame_ms = longestLoaf ? round(longestLoaf.duration, 1) : null;
  details.main_thread_longest_animation_frame_task_ms = loafTask ? round(loafTask.duration, 1) : null;
  details.main_thread_probe_longest_gap_ms = round(main.gap, 1);
}

/**
 * One native run of the quad bot (sim-wasm's `evolve` on one thread, same
 * task and seed as the browser's one-worker runs, so the same genomes), kept
 * per generation as the best rate seen in `native` ({ perGeneration, source }).
 */
function collectNative(generations, native) {
  try {
    const run = nativeEvolve('quadbot-stand', 1, generations);
    native.source = run.source;
    for (const [g, v] of run.perGeneration) native.perGeneration.set(g, Math.max(v, native.perGeneration.get(g) ?? 0));
  } catch (err) {
    warn(err instanceof Error ? err.message : String(err));
  }
}

/** WASM in one worker against native on one thread, generation by generation (same genomes). */
function benchNative(soloTimings, native, figures, details) {
  section('native: sim-wasm evolve on one thread, same task and seed (run after each one-worker run, best kept)');
  const matched = soloTimings.filter((r) => native.perGeneration.has(r.generation));
  if (matched.length === 0) {
    warn('no native figure: wasm_vs_native is null');
    return;
  }
  // Both sides over evaluation + reproduction, as `evolve` reports its wall time.
  const ratios = matched.map(
    (r) => ((r.creatureSteps / (r.evaluateMs + r.advanceMs)) * 1000) / native.perGeneration.get(r.generation),
  );
  const nativeRate = median(matched.map((r) => native.perGeneration.get(r.generation)));
  info(
    `native: ${Math.round(nativeRate)} creature-steps/s (${native.source}); WASM/native per generation: ${ratios.map((x) => x.toFixed(2)).join(', ')}`,
  );
  figures.wasm_vs_native = round(median(ratios), 2);
  details.native_creature_steps_per_second = Math.round(nativeRate);
  details.native_source = native.source;
}

await runMain('bench-browser', async () => {
  const generations = intArg('--generations', 3, 2, 50);
  const repeat = intArg('--repeat', 2, 1, 10);
  const jsonOut = stringArg('--json');
  const PARTS = ['workers', 'paper', 'baseline', 'main', 'native'];
  const onlyArg = stringArg('--only');
  const only = onlyArg ? onlyArg.split(',') : PARTS;
  for (const p of only)
    if (!PARTS.includes(p)) throw new StepError(`--only: unknown part "${p}" (parts: ${PARTS.join(', ')})`);
  const want = (p) => only.includes(p) && !(p === 'native' && process.argv.includes('--skip-native'));
  if (
    !existsSync(join(ROOT, 'web', 'dist-test', 'index.html')) ||
    !existsSync(join(ROOT, 'web', 'dist-test', 'bench', 'index.html'))
  ) {
    throw new StepError('web/dist-test is missing or has no bench/index.html; run `npm run build:test` first');
  }
  if (!existsSync(CHROMIUM)) throw new StepError(`${CHROMIUM} is missing; run \`node scripts/setup.mjs --test\``);
  const cores = availableParallelism();
  const figures = {};
  const details = {};

  const wasmFile = readdirSync(join(ROOT, 'web', 'dist-test', 'assets')).find(
    (f) => f.startsWith('creature_farm_bg') && f.endsWith('.wasm'),
  );
  if (!wasmFile) throw new StepError('web/dist-test/assets has no creature_farm_bg*.wasm');
  figures.wasm_gzip_bytes = gzipSync(readFileSync(join(ROOT, 'web', 'dist-test', 'assets', wasmFile)), {
    level: 9,
  }).length;

  const server = await preview({
    configFile: join(ROOT, 'web', 'vite.config.ts'),
    mode: 'test',
    logLevel: 'warn',
    preview: { port: 4175, strictPort: false, host: 'localhost', open: false },
  });
  const url = server.resolvedUrls?.local?.[0];
  if (!url) throw new StepError('vite preview did not report a URL');
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
  let soloTimings = [];
  const native = { perGeneration: new Map(), source: '' };
  try {
    if (want('workers') || want('baseline') || want('native')) {
      soloTimings = await benchWorkers(browser, url, generations, repeat, figures, details, want('native'), native);
    }
    if (want('paper')) await benchPaper(browser, url, generations, repeat, cores, figures, details);
    if (want('baseline'))
      await benchBaseline(browser, url, details.one_worker_creature_steps_per_second, repeat, figures, details);
    if (want('main')) await benchMainThread(browser, url, generations, figures, details);
  } finally {
    await browser.close();
    await server.close();
  }
  if (want('native')) benchNative(soloTimings, native, figures, details);

  const result = {
    wasm_vs_native: figures.wasm_vs_native ?? null,
    two_workers_speedup: figures.two_workers_speedup ?? null,
    generation_wall_seconds: figures.generation_wall_seconds ?? null,
    rapier_compat_baseline_ratio: figures.rapier_compat_baseline_ratio ?? null,
    wasm_gzip_bytes: figures.wasm_gzip_bytes,
    main_thread_longest_task_ms: figures.main_thread_longest_task_ms ?? null,
  };
  section('Details');
  for (const [k, v] of Object.entries(details)) info(`${k}: ${v}`);
  if (jsonOut) writeFileSync(jsonOut, `${JSON.stringify({ ...result, details }, null, 2)}\n`);
  console.log(JSON.stringify(result));
});
