#!/usr/bin/env node
// Builds the single WASM module the browser loads and puts its wasm-bindgen
// output where the web app imports it: web/src/wasm/pkg/creature_farm.js
// (+ creature_farm_bg.wasm and .d.ts). Steps:
//   1. cargo build --release --target wasm32-unknown-unknown of the web crate
//      (+simd128 comes from .cargo/config.toml at the root, so cargo runs here),
//   2. wasm-bindgen --target web --out-name creature_farm --out-dir web/src/wasm/pkg,
//   3. wasm-opt (npm package binaryen) on the result,
//   4. prints raw and gzipped sizes.
// Steps 2 and 3 are skipped when cargo's output did not change since the last
// run (a stamp in the out dir records its hash), so a rebuild costs only
// cargo's own up-to-date check.
//
// Usage: node scripts/build-wasm.mjs [--no-opt]

import { createHash } from 'node:crypto';
import { existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { gzipSync } from 'node:zlib';
import {
  ROOT,
  StepError,
  formatBytes,
  formatSeconds,
  info,
  probe,
  run,
  runMain,
  section,
  warn,
} from './lib/run.mjs';
import { WORKSPACE_MANIFEST, findCargoTool, parseWasmBindgenVersion } from './lib/toolchain.mjs';

/**
 * The crate whose `web` feature is the browser's WASM module: sim-wasm (lib
 * name `sim`), whose `web` feature also enables `neat-wasm/web`, so the one
 * module holds the simulation classes (SimEnvironment, SimEvaluator,
 * checkEvaluator, …) and NEAT's NeatPopulation (the XOR page). The import
 * path web/src/wasm/pkg/creature_farm.js is the same for both.
 */
const WEB_CRATE = { pkg: 'sim-wasm', lib: 'sim', features: 'web' };

const TARGET = 'wasm32-unknown-unknown';
const OUT_NAME = 'creature_farm';
const OUT_DIR = join(ROOT, 'web', 'src', 'wasm', 'pkg');
const STAMP = join(OUT_DIR, '.build-stamp.json');
const CARGO_OUTPUT = join(ROOT, 'rust', 'target', TARGET, 'release', `${WEB_CRATE.lib}.wasm`);

/**
 * wasm-opt settings. -O3 rather than -Os/-Oz: the module runs physics and
 * networks in tight loops. Measured on the NEAT-only module (XOR generations
 * in Node): wasm-opt cut the gzipped size by about 8 % (138 → 127 kB); -O3,
 * -Os and -Oz came within 0.5 % of each other in size and within noise in
 * speed, so speed decides. The features are the ones rustc 1.95 emits for
 * wasm32-unknown-unknown by default plus our +simd128; wasm-opt must be told,
 * since wasm-bindgen drops the target_features section.
 */
const WASM_OPT_ARGS = [
  '-O3',
  '--enable-simd',
  '--enable-bulk-memory',
  '--enable-nontrapping-float-to-int',
  '--enable-sign-ext',
  '--enable-mutable-globals',
  '--enable-reference-types',
  '--enable-multivalue',
];

const skipOpt = process.argv.includes('--no-opt');

function sha256(file) {
  return createHash('sha256').update(readFileSync(file)).digest('hex');
}

function readStamp() {
  try {
    return JSON.parse(readFileSync(STAMP, 'utf8'));
  } catch {
    return null;
  }
}

function wasmOptTool() {
  const bin = join(ROOT, 'node_modules', '.bin', 'wasm-opt');
  return existsSync(bin) ? bin : null;
}

await runMain('build-wasm', async () => {
  const started = Date.now();
  section(`WASM build (${WEB_CRATE.pkg} --features ${WEB_CRATE.features})`);

  run('cargo', [
    'build',
    '--release',
    // Only the cdylib: the crate's native bins (evolve, benches) are not for the web.
    '--lib',
    '--target',
    TARGET,
    '--manifest-path',
    WORKSPACE_MANIFEST,
    '-p',
    WEB_CRATE.pkg,
    '--features',
    WEB_CRATE.features,
  ]);
  if (!existsSync(CARGO_OUTPUT)) {
    throw new StepError(`cargo finished but ${relative(ROOT, CARGO_OUTPUT)} is missing (is the lib a cdylib?)`);
  }

  const bindgen = findCargoTool('wasm-bindgen');
  if (!bindgen) throw new StepError('wasm-bindgen CLI not found; run `node scripts/setup.mjs` first');
  const bindgenVersion = parseWasmBindgenVersion(probe(bindgen, ['--version']));
  const optTool = skipOpt ? null : wasmOptTool();
  if (!skipOpt && !optTool) warn('wasm-opt (npm package binaryen) not installed: the module is left unoptimised');

  const wanted = {
    input: sha256(CARGO_OUTPUT),
    crate: WEB_CRATE,
    bindgen: bindgenVersion,
    wasmOpt: optTool ? WASM_OPT_ARGS : null,
  };
  const finalWasm = join(OUT_DIR, `${OUT_NAME}_bg.wasm`);
  const stamp = readStamp();
  const upToDate =
    stamp !== null &&
    JSON.stringify(stamp.key) === JSON.stringify(wanted) &&
    existsSync(finalWasm) &&
    existsSync(join(OUT_DIR, `${OUT_NAME}.js`)) &&
    stamp.output === sha256(finalWasm);

  if (upToDate) {
    info('cargo output unchanged: wasm-bindgen and wasm-opt skipped');
  } else {
    // A fresh folder, so files of a previous crate never linger.
    rmSync(OUT_DIR, { recursive: true, force: true });
    mkdirSync(OUT_DIR, { recursive: true });
    run(bindgen, ['--target', 'web', '--out-name', OUT_NAME, '--out-dir', OUT_DIR, CARGO_OUTPUT]);
    if (optTool) {
      const before = readFileSync(finalWasm).length;
      const t0 = Date.now();
      run(optTool, [...WASM_OPT_ARGS, finalWasm, '-o', finalWasm]);
      const after = readFileSync(finalWasm).length;
      info(`wasm-opt ${WASM_OPT_ARGS[0]}: ${formatBytes(before)} -> ${formatBytes(after)} in ${formatSeconds(Date.now() - t0)}`);
    }
    writeFileSync(STAMP, `${JSON.stringify({ key: wanted, output: sha256(finalWasm) }, null, 2)}\n`);
  }

  const bytes = readFileSync(finalWasm);
  const gz = gzipSync(bytes, { level: 9 }).length;
  info(`${relative(ROOT, finalWasm)}: ${formatBytes(bytes.length)} raw, ${formatBytes(gz)} gzipped (${gz} bytes)`);
  info(`WASM ready in ${formatSeconds(Date.now() - started)}`);
});
