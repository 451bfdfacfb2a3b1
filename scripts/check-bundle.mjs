#!/usr/bin/env node
// Checks that the production bundle carries no test or benchmark code: no
// file of web/dist (`npm run build`) may contain the test hooks
// (`window.__farm`, `window.__play`), the render worker's probe messages or
// the benchmark page's code (web/bench/: `window.__bench`, the Rapier-in-JS
// baseline worker, its body plan), and there is no bench/ folder. Those come
// in only with `__TEST_BUILD__` (web/vite.config.ts), i.e. in the test build
// (`vite build --mode test` → web/dist-test).
//
// So that a marker that no longer matches anything (renamed code) cannot
// make the check pass by itself, every marker must be found in the test
// build: the check fails when web/dist-test lacks one (or is missing, unless
// --no-test-build).
//
// Usage: node scripts/check-bundle.mjs [--dist DIR] [--test-dist DIR] [--no-test-build]

import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { ROOT, StepError, info, runMain } from './lib/run.mjs';

/** Texts only test or benchmark code puts in the bundle, and whose they are. */
export const MARKERS = [
  { text: '__farm', what: 'the farm page’s test hooks (web/src/farm/test-hooks.ts)' },
  { text: '__play', what: 'the shared view’s test hooks (web/src/play/play-hooks.ts)' },
  { text: 'render/probe', what: 'the render worker’s probe messages (web/src/protocol/render-probes.ts)' },
  { text: 'render/skin-probe', what: 'the render worker’s skin probe (web/src/protocol/render-probes.ts)' },
  { text: '__bench', what: 'the benchmark page (web/bench/bench-page.ts)' },
  { text: 'rapier-baseline', what: 'the Rapier-in-JS baseline worker (web/bench/rapier-baseline.worker.ts)' },
  {
    text: 'secondary axis is (nearly) parallel to the axis',
    what: 'the benchmark’s body plan (web/bench/body-plan.ts)',
  },
];

/** The benchmark page's folder in a build. */
const BENCH_DIR = 'bench';

function filesUnder(dir) {
  const out = [];
  for (const name of readdirSync(dir)) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) out.push(...filesUnder(p));
    else if (/\.(m?js|html)$/.test(name)) out.push(p);
  }
  return out;
}

/**
 * Scans a build folder's scripts and pages: per marker text, the files
 * (relative to `dir`) holding it; and whether it has the bench/ folder.
 */
export function scanBuild(dir) {
  const found = new Map(MARKERS.map((m) => [m.text, []]));
  const files = filesUnder(dir);
  for (const file of files) {
    const text = readFileSync(file, 'utf8');
    for (const m of MARKERS) if (text.includes(m.text)) found.get(m.text).push(relative(dir, file));
  }
  return { files: files.length, found, benchPage: existsSync(join(dir, BENCH_DIR)) };
}

/** Problems of a production build: every marker found, and the bench/ folder. */
export function productionProblems(scan) {
  const problems = MARKERS.filter((m) => scan.found.get(m.text).length > 0).map(
    (m) => `"${m.text}" (${m.what}) is in ${scan.found.get(m.text).join(', ')}`,
  );
  if (scan.benchPage) problems.push(`the benchmark page's folder ${BENCH_DIR}/ is in the build`);
  return problems;
}

/** Problems of a test build: every marker missing (the check would not see that code), and a missing bench/ page. */
export function testBuildProblems(scan) {
  const problems = MARKERS.filter((m) => scan.found.get(m.text).length === 0).map(
    (m) => `"${m.text}" (${m.what}) is not in the test build, so this check cannot see it: update MARKERS`,
  );
  if (!scan.benchPage) problems.push(`the test build has no ${BENCH_DIR}/ page`);
  return problems;
}

function arg(name, fallback) {
  const i = process.argv.indexOf(name);
  return i < 0 ? fallback : resolve(process.argv[i + 1] ?? '');
}

async function main() {
  const dist = arg('--dist', join(ROOT, 'web', 'dist'));
  const testDist = arg('--test-dist', join(ROOT, 'web', 'dist-test'));
  if (!existsSync(join(dist, 'index.html')))
    throw new StepError(`${dist} has no index.html: run \`npm run build\` first`);
  const prod = scanBuild(dist);
  const problems = productionProblems(prod).map((p) => `production build ${relative(ROOT, dist) || dist}: ${p}`);
  const withTest = !process.argv.includes('--no-test-build');
  if (withTest) {
    if (!existsSync(join(testDist, 'index.html')))
      throw new StepError(
        `${testDist} has no index.html: run \`vite build --config web/vite.config.ts --mode test\` first (or pass --no-test-build)`,
      );
    problems.push(
      ...testBuildProblems(scanBuild(testDist)).map((p) => `test build ${relative(ROOT, testDist) || testDist}: ${p}`),
    );
  }
  if (problems.length > 0)
    throw new StepError(`test or benchmark code in the wrong build:\n  ${problems.join('\n  ')}`);
  info(
    `${relative(ROOT, dist) || dist}: ${prod.files} scripts and pages, none with test hooks, probes or benchmark code (${MARKERS.length} markers${withTest ? ', each found in the test build' : ''})`,
  );
}

if (process.argv[1] && import.meta.url === pathToFileURL(resolve(process.argv[1])).href)
  await runMain('check-bundle', main);
