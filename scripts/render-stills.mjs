#!/usr/bin/env node
// Renders PNG stills of run files' champions as the shared creature view
// shows them (issue 12 §4: what a champion of each challenge task looks
// like, for the docs). The real page in web/dist-test (the test build), its real 3D view
// (three.js in its render worker; on a machine without a GPU that is
// Chromium's software WebGL, slow but the same picture the page draws
// there) in headless Chromium (Debian's /usr/bin/chromium, as the browser
// tests and the bench:* scripts).
//
// Each run file is served by the same `vite preview` server as the page, on
// an extra route (`/__stills/<n>/<name>`, in memory, nothing written into
// web/dist-test), and opened as `#/play?src=/__stills/<n>/<name>&t=<seconds>`:
// the page recomputes the champion's episode and holds both replays at the
// recorded frame nearest to that episode time (no screenshot timing: the
// page says which frame it holds and the 3D view reports showing it). Only
// the 3D view (testid `scene`) is saved, as <out>/<run file stem>-t<seconds>.png,
// with the caption the page lays over its top (task, generation, the frame
// held) unless `--caption off` hides it (it can cover a jumper's apex).
// The page's layout is its own: the default window, 700x960, is narrow
// enough for the page's one-column layout (the view 642x593 CSS pixels);
// a software-WebGL view renders at half resolution (farm-scene.ts), as the
// page does on such a machine.
//
// Refused with a message, before or instead of any picture: a missing or
// unreadable run file, a file that is not a run file, a bad --at, a time
// past the task's episode length (checked here first) or past an episode
// that ended early (the page's own message, with the episode's last frame).
//
// `npm run stills -- --run FILE --at 0,0.3` builds first; run directly it expects the test build
// web/dist-test (`npm run build:test`), whose page has `window.__play`.
// Usage: node scripts/render-stills.mjs --run FILE [--run FILE…] --at T[,T…] [--out DIR] [--viewport WxH] [--caption on|off]
//   e.g. node scripts/render-stills.mjs --run /work/cal/jump/quadbot-jump-seed1.run.json --at 0,0.3,0.6,3 --out docs/stills

import { existsSync, mkdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { basename, join, relative, resolve } from 'node:path';
import { chromium } from '@playwright/test';
import { preview } from 'vite';
import { ROOT, StepError, info, runMain, section, warn } from './lib/run.mjs';

const CHROMIUM = '/usr/bin/chromium';
/** The browser tests' launch arguments (playwright.config.ts). */
const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];
/** The page's own limits: `t=` (share/share-url.ts MAX_HOLD_SECONDS) and a fetched file (share/fetch-file.ts MAX_SRC_BYTES). */
const MAX_SECONDS = 600;
const MAX_RUN_BYTES = 16 * 1024 * 1024;
/** The run format's `format` field (docs/run-files.md). */
const RUN_FORMAT = 'creature-farm/run';
/** The route the run files are served on, beside the page. */
const ROUTE = '/__stills/';
const DEFAULT_VIEWPORT = '700x960';
/** How long the 3D view must draw nothing new before its picture is taken (ms), and the longest wait for one still. */
const SETTLE_MS = 800;
const STILL_TIMEOUT_MS = 240_000;

/** Every value of a repeatable option (`--run a --run b`). */
function allArgs(name) {
  const out = [];
  process.argv.forEach((a, i) => {
    if (a !== name) return;
    const v = process.argv[i + 1];
    if (v === undefined || v.startsWith('--')) throw new StepError(`${name} wants a value`);
    out.push(v);
  });
  return out;
}

function oneArg(name, fallback) {
  const v = allArgs(name);
  if (v.length > 1) throw new StepError(`${name} is given ${v.length} times; once is enough`);
  return v[0] ?? fallback;
}

/** `--at 0,0.3,3` → [{ text: '0', seconds: 0 }, …]: plain decimals from 0 to MAX_SECONDS, as the page's t= takes them. */
function timesArg() {
  const raw = oneArg('--at', null);
  if (raw === null)
    throw new StepError('--at is missing: the episode times to show, in seconds, e.g. --at 0,0.3,0.6,3');
  const times = [];
  for (const part of raw.split(',')) {
    const text = part.trim();
    if (!/^\d{1,4}(\.\d{1,6})?$/.test(text) || Number(text) > MAX_SECONDS) {
      throw new StepError(
        `--at: "${text}" is not an episode time: give seconds from 0 to ${MAX_SECONDS} (plain decimals, at most 6 places), comma-separated, e.g. --at 0,0.3,3`,
      );
    }
    const seconds = Number(text);
    if (!times.some((t) => t.seconds === seconds)) times.push({ text: String(seconds), seconds });
  }
  return times;
}

function viewportArg() {
  const text = oneArg('--viewport', DEFAULT_VIEWPORT);
  const m = /^(\d{3,4})x(\d{3,4})$/.exec(text);
  const width = Number(m?.[1]);
  const height = Number(m?.[2]);
  if (!m || width < 320 || height < 320 || width > 3840 || height > 2160)
    throw new StepError(`--viewport wants WIDTHxHEIGHT from 320x320 to 3840x2160, got "${text}"`);
  return { width, height };
}

function captionArg() {
  const v = oneArg('--caption', 'on');
  if (v !== 'on' && v !== 'off') throw new StepError(`--caption wants on or off, got "${v}"`);
  return v === 'on';
}

/** Reads and checks one run file: it exists, fits the page's cap, and is a run file. */
function loadRun(path, index) {
  const abs = resolve(path);
  let size;
  try {
    const st = statSync(abs);
    if (!st.isFile()) throw new StepError(`${path} is not a file`);
    size = st.size;
  } catch (err) {
    if (err instanceof StepError) throw err;
    throw new StepError(
      `the run file ${path} cannot be read: ${err.code === 'ENOENT' ? 'there is no such file' : err.message}`,
    );
  }
  if (size > MAX_RUN_BYTES)
    throw new StepError(`${path} is ${(size / 1048576).toFixed(1)} MiB; the page reads at most 16 MiB from a link`);
  const text = readFileSync(abs, 'utf8');
  let json;
  try {
    json = JSON.parse(text);
  } catch (err) {
    throw new StepError(`${path} is not JSON (${err.message}): expected a .run.json file`);
  }
  if (json?.format !== RUN_FORMAT)
    throw new StepError(`${path} is not a run file (its "format" is not "${RUN_FORMAT}")`);
  const name = basename(abs);
  const stem =
    name
      .replace(/\.run\.json$/i, '')
      .replace(/\.json$/i, '')
      .replace(/[^A-Za-z0-9._-]/g, '_') || 'run';
  const episode = Number(json.task_definition?.episode_seconds);
  const dt = Number(json.task_definition?.dt_seconds);
  return {
    path,
    name,
    stem,
    text,
    index,
    route: `${ROUTE}${index}/${encodeURIComponent(name)}`,
    task: String(json.task ?? '?'),
    episode,
    dt,
  };
}

/** Times past the task's episode length are refused before any browser starts (an episode that ended early, the page says). */
function checkTimes(run, times) {
  if (!(run.episode > 0) || !(run.dt > 0)) return;
  const past = times.filter((t) => Math.round(t.seconds / run.dt) > Math.round(run.episode / run.dt));
  if (past.length > 0)
    throw new StepError(
      `--at ${past.map((t) => t.text).join(',')}: past the episode of ${run.path}: ${run.task} lasts ${run.episode} s (its task_definition.episode_seconds)`,
    );
}

/** A preview-server plugin serving the run files from memory at their routes. */
function runFilesPlugin(runs) {
  return {
    name: 'render-stills-run-files',
    configurePreviewServer(server) {
      server.middlewares.use((req, res, next) => {
        const path = (req.url ?? '').split('?')[0];
        if (!path.startsWith(ROUTE)) return next();
        const run = runs.find((r) => r.route === path);
        if (!run) {
          res.statusCode = 404;
          res.end('not found');
          return;
        }
        res.setHeader('Content-Type', 'application/json; charset=utf-8');
        res.setHeader('Cache-Control', 'no-store');
        res.end(run.text);
      });
    },
  };
}

/** What the page says once it has opened the file (or failed to). */
function pageState() {
  const p = window.__play;
  const text = (id) => document.querySelector(`[data-testid="${id}"]`)?.textContent ?? '';
  return {
    state: p?.state ?? 'loading',
    problem: text('play-problem'),
    verdict: text('play-verdict'),
    verdictState: document.querySelector('[data-testid="play-verdict"]')?.getAttribute('data-state') ?? '',
    caption: text('scene-caption'),
    heldFrame: p?.heldFrame ?? null,
    shownFrame: p?.shownFrame ?? -1,
    dtSeconds: p?.dtSeconds ?? 0,
    kinematicState: p?.kinematicState ?? 'loading',
    framesRendered: p?.scene?.framesRendered ?? 0,
    software: p?.scene?.software ?? false,
  };
}

/** Opens `run` held at `time` and saves the 3D view's picture; returns what was saved. */
async function still(browser, url, run, time, viewport, caption, outDir) {
  const page = await browser.newPage({ viewport });
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  try {
    await page.goto(`${url}#/play?src=${encodeURIComponent(run.route)}&t=${time.text}`);
    const deadline = Date.now() + STILL_TIMEOUT_MS;
    let s = await page.evaluate(pageState);
    // Opened (or refused), the exported clip beside it placed (the layout is final), and the held frame shown.
    while (!(
      s.state === 'problem' ||
      (s.state === 'shown' && s.kinematicState !== 'loading' && s.heldFrame !== null && s.shownFrame === s.heldFrame)
    )) {
      if (errors.length > 0)
        throw new StepError(`${run.path} at t=${time.text}: the page failed: ${errors.join('; ')}`);
      if (Date.now() > deadline)
        throw new StepError(
          `${run.path} at t=${time.text}: the page did not show the held frame within ${STILL_TIMEOUT_MS / 1000} s (state ${s.state}, held ${s.heldFrame}, shown ${s.shownFrame})`,
        );
      await page.waitForTimeout(250);
      s = await page.evaluate(pageState);
    }
    if (s.state === 'problem') throw new StepError(`${run.path} at t=${time.text}: the page says: ${s.problem}`);
    // The view draws only when something changed: wait until it has drawn and then stopped.
    let drawn = s.framesRendered;
    let quietSince = Date.now();
    while (s.framesRendered === 0 || Date.now() - quietSince < SETTLE_MS) {
      if (Date.now() > deadline)
        throw new StepError(
          `${run.path} at t=${time.text}: the 3D view did not settle within ${STILL_TIMEOUT_MS / 1000} s`,
        );
      await page.waitForTimeout(200);
      s = await page.evaluate(pageState);
      if (s.framesRendered !== drawn) {
        drawn = s.framesRendered;
        quietSince = Date.now();
      }
    }
    if (errors.length > 0) throw new StepError(`${run.path} at t=${time.text}: the page failed: ${errors.join('; ')}`);
    if (!caption) await page.addStyleTag({ content: '[data-testid="scene-caption"] { display: none !important; }' });
    const scene = page.getByTestId('scene');
    const box = await scene.boundingBox();
    const file = join(outDir, `${run.stem}-t${time.text}.png`);
    writeFileSync(file, await scene.screenshot({ animations: 'disabled' }));
    return {
      file,
      frame: s.heldFrame,
      frameSeconds: s.heldFrame * s.dtSeconds,
      caption: s.caption,
      verdict: s.verdict,
      verdictState: s.verdictState,
      software: s.software,
      width: Math.round(box?.width ?? 0),
      height: Math.round(box?.height ?? 0),
    };
  } finally {
    await page.close();
  }
}

await runMain('render-stills', async () => {
  const paths = allArgs('--run');
  if (paths.length === 0)
    throw new StepError(
      '--run is missing: the run file(s) whose champion to show, e.g. --run runs/quadbot-jump-seed1.run.json',
    );
  const times = timesArg();
  const viewport = viewportArg();
  const caption = captionArg();
  const outDir = resolve(oneArg('--out', join(ROOT, 'docs', 'stills')));
  const runs = paths.map((p, i) => loadRun(p, i));
  for (const run of runs) checkTimes(run, times);
  if (!existsSync(join(ROOT, 'web', 'dist-test', 'index.html')))
    throw new StepError('web/dist-test is missing; run `npm run build:test` first (`npm run stills` does)');
  if (!existsSync(CHROMIUM)) throw new StepError(`${CHROMIUM} is missing; run \`node scripts/setup.mjs --test\``);
  const server = await preview({
    configFile: join(ROOT, 'web', 'vite.config.ts'),
    mode: 'test',
    logLevel: 'warn',
    plugins: [runFilesPlugin(runs)],
    preview: { port: 4177, strictPort: false, host: 'localhost', open: false },
  });
  const url = server.resolvedUrls?.local?.[0];
  if (!url) throw new StepError('vite preview did not report a URL');
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
  const made = [];
  try {
    mkdirSync(outDir, { recursive: true });
    for (const run of runs) {
      section(`${run.path} (${run.task}): ${times.length} still${times.length === 1 ? '' : 's'}`);
      for (const time of times) {
        const s = await still(browser, url, run, time, viewport, caption, outDir);
        made.push(s);
        info(
          `t=${time.text} s → ${relative(process.cwd(), s.file)} (${s.width}x${s.height}; frame ${s.frame}, ${Number(s.frameSeconds.toFixed(4))} s${s.software ? '; software WebGL' : ''})`,
        );
        info(`  caption${caption ? '' : ' (hidden in the picture)'}: ${s.caption}`);
        if (s.verdictState !== 'identical')
          warn(`  the page's verdict: ${s.verdict} (the still shows the replay recomputed here)`);
      }
    }
  } finally {
    await browser.close();
    await server.close();
  }
  console.log(
    JSON.stringify({
      stills: made.map((s) => ({
        file: relative(ROOT, s.file),
        frame: s.frame,
        seconds: Number(s.frameSeconds.toFixed(4)),
        width: s.width,
        height: s.height,
        verdict: s.verdictState,
        caption: s.caption,
      })),
    }),
  );
});
