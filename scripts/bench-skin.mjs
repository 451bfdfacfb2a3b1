#!/usr/bin/env node
// Benchmarks the farm's skinned rendering (issue 10 §4) in headless Chromium
// (Debian's /usr/bin/chromium) against the test build in web/dist-test (the app plus `window.__farm`), and
// prints, as its last line, one JSON object:
//
//   {"creatures": 64, "seconds": S, "load_average": [before, after], "runs": [{model, view, drawn,
//     main_frames, main_frames_over_50ms,
//     main_frame_ms_p50, main_frame_ms_p95, main_frame_ms_max,
//     main_longest_task_ms, main_long_tasks, render_fps, render_ms,
//     pose_updates_per_s, skin_ms}...],
//    "ratios": [{model, view, main_frame_p95_mesh_over_bodies, render_ms_mesh_over_bodies}...]}
//
// For each model (RiggedFigure.glb: 15 parts, 19 joints; spider-animations.glb:
// 27 parts, 56 joints, a texture) the real page imports it through the
// "Bring your own creature" panel, *Evolve*s the stand template with 64
// creatures in watch mode, and measures for S seconds once poses flow:
//
//   main_frame_ms_*      intervals between the page's animation frames (its
//                        main thread: a frame later than 50 ms is a frame the
//                        page could not draw in time); main_frames_over_50ms
//                        counts those among main_frames
//   main_longest_task_ms the longest 'longtask' entry (tasks ≥ 50 ms; 0: none)
//   render_fps, render_ms frames the 3D view drew per second and the mean CPU
//                        time of one render call (the view's own thread); it
//                        draws when poses arrive: pose_updates_per_s is that
//                        rate (64 creatures' physics on this machine's cores)
//   skin_ms              mean time of posing all 64 skeletons from one pose update
//
// `drawn` is `mesh` (the original model, skeletons following the bodies) or
// `bodies` (the same run with the "Model mesh" toggle off: skin=off); `view`
// is `worker` (the normal case: the 3D view renders in its own worker on an
// OffscreenCanvas) or `page` (OffscreenCanvas removed, as in browsers without
// it: the view renders on the main thread, the worst case for the page).
//
// `npm run bench:skin` builds first; run directly it expects web/dist-test (`npm run build:test`).
// Usage: node scripts/bench-skin.mjs [--seconds S] [--models figure,spider] [--views worker,page]

import { existsSync, readFileSync } from 'node:fs';
import { availableParallelism, loadavg } from 'node:os';
import { join } from 'node:path';
import { chromium } from '@playwright/test';
import { preview } from 'vite';
import { ROOT, StepError, info, runMain, section } from './lib/run.mjs';
import { MODELS_DIR } from './lib/models.mjs';

const CHROMIUM = '/usr/bin/chromium';
/** The browser tests' launch arguments (playwright.config.ts). */
const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];
const MODELS = { figure: 'RiggedFigure.glb', spider: 'spider-animations.glb' };
const CREATURES = 64;

function listArg(name, all) {
  const i = process.argv.indexOf(name);
  if (i < 0) return all;
  const v = (process.argv[i + 1] ?? '').split(',').filter(Boolean);
  for (const x of v) if (!all.includes(x)) throw new StepError(`${name}: unknown "${x}" (one of ${all.join(', ')})`);
  return v;
}

function numberArg(name, fallback, min, max) {
  const i = process.argv.indexOf(name);
  if (i < 0) return fallback;
  const v = Number(process.argv[i + 1]);
  if (!Number.isFinite(v) || v < min || v > max) throw new StepError(`${name} wants a number from ${min} to ${max}`);
  return v;
}

const round = (v, digits = 1) => (Number.isFinite(v) ? Number(v.toFixed(digits)) : null);

function quantile(values, q) {
  const s = [...values].sort((a, b) => a - b);
  if (s.length === 0) return Number.NaN;
  return s[Math.min(s.length - 1, Math.floor(q * s.length))];
}

/** Installed before the page loads: frame intervals and long tasks from `window.__measureFrom` on. */
function probe() {
  window.__frames = [];
  window.__longTasks = [];
  window.__loafs = [];
  // Long animation frames (Chrome 123+): what the longest script in each was, to say where a late frame went.
  if (PerformanceObserver.supportedEntryTypes.includes('long-animation-frame')) {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) {
        if (window.__measureFrom === undefined || e.startTime < window.__measureFrom) continue;
        const top = [...(e.scripts ?? [])].sort((a, b) => b.duration - a.duration)[0];
        window.__loafs.push({
          duration: e.duration,
          blocking: e.blockingDuration,
          script: top ? `${top.invokerType} ${top.invoker} ${Math.round(top.duration)} ms` : 'no script',
        });
      }
    }).observe({ type: 'long-animation-frame', buffered: true });
  }
  new PerformanceObserver((list) => {
    for (const e of list.getEntries())
      if (window.__measureFrom !== undefined && e.startTime >= window.__measureFrom)
        window.__longTasks.push(e.duration);
  }).observe({ type: 'longtask', buffered: true });
  let last = 0;
  const tick = (now) => {
    if (window.__measureFrom !== undefined && last >= window.__measureFrom) window.__frames.push(now - last);
    last = now;
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}

function noOffscreen() {
  delete HTMLCanvasElement.prototype.transferControlToOffscreen;
}

async function measure(browser, url, file, view, skin, seconds) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  const problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  await page.addInitScript(probe);
  if (view === 'page') await page.addInitScript(noOffscreen);
  await page.goto(`${url}#/farm?task=quadbot-stand&mode=watch&pop=${CREATURES}&episode=20&seed=1&skin=${skin}`);
  await page.waitForFunction(() => window.__farm?.ready === true || (window.__farm?.envs.length ?? 0) > 0, undefined, {
    timeout: 120_000,
  });
  await page
    .getByTestId('import-file')
    .setInputFiles({ name: file, mimeType: 'model/gltf-binary', buffer: readFileSync(join(MODELS_DIR, file)) });
  await page.waitForFunction(
    () => document.querySelector('[data-testid="import-note"]')?.getAttribute('data-state') === 'ok',
    undefined,
    { timeout: 120_000 },
  );
  await page.getByTestId('import-template').selectOption('stand');
  await page.getByTestId('import-evolve').click();
  const want = skin === 'on' ? 'shown' : 'hidden';
  await page.waitForFunction(
    (w) => {
      const e = window.__farm?.envs[0];
      return e?.status === 'ready' && e.task.endsWith('-stand') && window.__farm?.scene.skin === w;
    },
    want,
    { timeout: 180_000 },
  );
  await page.getByTestId('farm-start').click();
  await page.waitForFunction(() => (window.__farm?.envs[0]?.posesReceived ?? 0) > 30, undefined, { timeout: 180_000 });
  const before = await page.evaluate(() => ({ ...window.__farm.scene, at: performance.now() }));
  await page.evaluate(() => (window.__measureFrom = performance.now()));
  await page.waitForTimeout(seconds * 1000);
  const r = await page.evaluate(() => ({
    frames: window.__frames,
    long: window.__longTasks,
    loafs: window.__loafs,
    scene: { ...window.__farm.scene },
    at: performance.now(),
    env: window.__farm.envs[0],
  }));
  await page.close();
  if (r.env.error) throw new StepError(`${file} (${view}, skin=${skin}): ${r.env.error}`);
  if (problems.length > 0) throw new StepError(`${file} (${view}, skin=${skin}): page errors: ${problems.join('; ')}`);
  if (r.scene.creatures !== CREATURES)
    throw new StepError(`${file}: the view drew ${r.scene.creatures} creatures, not ${CREATURES}`);
  const run = {
    model: file,
    view,
    drawn: skin === 'on' ? 'mesh' : 'bodies',
    main_frames: r.frames.length,
    main_frames_over_50ms: r.frames.filter((f) => f > 50).length,
    main_frame_ms_p50: round(quantile(r.frames, 0.5)),
    main_frame_ms_p95: round(quantile(r.frames, 0.95)),
    main_frame_ms_max: round(Math.max(...r.frames)),
    main_longest_task_ms: round(r.long.length > 0 ? Math.max(...r.long) : 0),
    main_long_tasks: r.long.length,
    render_fps: round(((r.scene.framesRendered - before.framesRendered) * 1000) / (r.at - before.at)),
    render_ms: round(r.scene.renderMs, 2),
    pose_updates_per_s: round(((r.scene.poseUpdates - before.poseUpdates) * 1000) / (r.at - before.at)),
    skin_ms: round(r.scene.skinMs, 3),
  };
  info(
    `${file}, ${view}, ${run.drawn}: ${run.main_frames} main frames, ${run.main_frames_over_50ms} over 50 ms, p50 ${run.main_frame_ms_p50} ms, p95 ${run.main_frame_ms_p95} ms, max ${run.main_frame_ms_max} ms; ${run.main_long_tasks} long tasks (longest ${run.main_longest_task_ms} ms); view ${run.render_fps} fps, render ${run.render_ms} ms, skeletons ${run.skin_ms} ms`,
  );
  const worst = [...r.loafs].sort((a, b) => b.duration - a.duration)[0];
  if (worst)
    info(
      `  longest animation frame ${Math.round(worst.duration)} ms (blocking ${Math.round(worst.blocking)} ms), its longest script: ${worst.script}`,
    );
  return run;
}

await runMain('bench-skin', async () => {
  const seconds = numberArg('--seconds', 8, 2, 120);
  const models = listArg('--models', Object.keys(MODELS));
  const views = listArg('--views', ['worker', 'page']);
  if (!existsSync(join(ROOT, 'web', 'dist-test', 'index.html')))
    throw new StepError('web/dist-test is missing; run `npm run build:test` first');
  if (!existsSync(CHROMIUM)) throw new StepError(`${CHROMIUM} is missing; run \`node scripts/setup.mjs --test\``);
  for (const m of models)
    if (!existsSync(join(MODELS_DIR, MODELS[m]))) throw new StepError(`${join(MODELS_DIR, MODELS[m])} is missing`);
  const server = await preview({
    configFile: join(ROOT, 'web', 'vite.config.ts'),
    mode: 'test',
    logLevel: 'warn',
    preview: { port: 4176, strictPort: false, host: 'localhost', open: false },
  });
  const url = server.resolvedUrls?.local?.[0];
  if (!url) throw new StepError('vite preview did not report a URL');
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
  const runs = [];
  const ratios = [];
  // The machine is shared: its load says how much of a late frame is the page's doing.
  const loadBefore = round(loadavg()[0], 2);
  try {
    for (const m of models) {
      for (const view of views) {
        section(
          `${MODELS[m]}: ${CREATURES} creatures in watch mode, 3D view in the ${view === 'worker' ? 'render worker' : 'page (no OffscreenCanvas)'}`,
        );
        const mesh = await measure(browser, url, MODELS[m], view, 'on', seconds);
        const bodies = await measure(browser, url, MODELS[m], view, 'off', seconds);
        runs.push(mesh, bodies);
        ratios.push({
          model: MODELS[m],
          view,
          main_frame_p95_mesh_over_bodies: round(mesh.main_frame_ms_p95 / bodies.main_frame_ms_p95, 2),
          render_ms_mesh_over_bodies: round(mesh.render_ms / bodies.render_ms, 2),
        });
      }
    }
  } finally {
    await browser.close();
    await server.close();
  }
  const loadAfter = round(loadavg()[0], 2);
  info(`1-minute load average: ${loadBefore} before, ${loadAfter} after (${availableParallelism()} cores)`);
  console.log(JSON.stringify({ creatures: CREATURES, seconds, load_average: [loadBefore, loadAfter], runs, ratios }));
});
