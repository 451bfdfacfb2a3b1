#!/usr/bin/env node
// Builds the single WASM module the browser loads and puts its wasm-bindgen
// output where the web app imports it: web/src/wasm/pkg/creature_farm.js
// (+ creature_farm_bg.wasm and .d.ts). Steps:
//   1. cargo build --profile wasm-release --target wasm32-unknown-unknown of the web crate
//      (+simd128 comes from .cargo/config.toml at the root, so cargo runs here;
//      RUSTC_BOOTSTRAP=libm, see CARGO_ENV),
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
import { ROOT, StepError, formatBytes, formatSeconds, info, probe, run, runMain, section, warn } from './lib/run.mjs';
import { WORKSPACE_MANIFEST, findCargoTool, parseWasmBindgenVersion } from './lib/toolchain.mjs';

/**
 * The crate whose `web` feature is the browser's WASM module: sim-wasm (lib
 * name `sim`), whose `web` feature also enables `neat-wasm/web`, so the one
 * module holds the simulation classes (SimEnvironment, SimEvaluator,
 * checkEvaluator, …) and NEAT's NeatPopulation (the XOR page). The import
 * path web/src/wasm/pkg/creature_farm.js is the same for both.
 */
const WEB_CRATE = { pkg: 'sim-wasm', lib: 'sim', features: 'web' };
// Not the default features: `cli` (clap, indicatif, the command-line tools'
// shared code) is for native builds only.

const TARGET = 'wasm32-unknown-unknown';
const OUT_NAME = 'creature_farm';
const OUT_DIR = join(ROOT, 'web', 'src', 'wasm', 'pkg');
const STAMP = join(OUT_DIR, '.build-stamp.json');
const CARGO_OUTPUT = join(ROOT, 'rust', 'target', TARGET, 'wasm-release', `${WEB_CRATE.lib}.wasm`);

/**
 * wasm-opt settings. -O1: measured on the full module (simulation + NEAT +
 * evaluator language), it gives the same gzipped size as -O3 (999 kB against
 * 1,006 kB; 1,074 kB without wasm-opt) in 13 s instead of about 6.5 minutes
 * (binaryen from npm is itself WebAssembly, single-threaded), and quad-bot
 * generations ran equally fast with -O1, -O3 or no wasm-opt at all (within
 * noise, in Node): LLVM has optimised the code already, and V8 compiles it
 * again. So the cheap level keeps builds quick and the module small. The
 * features are the ones rustc emits for wasm32-unknown-unknown by default
 * plus our +simd128; wasm-opt must be told, since wasm-bindgen drops the
 * target_features section.
 */
const WASM_OPT_ARGS = [
  '-O1',
  '--enable-simd',
  '--enable-bulk-memory',
  '--enable-nontrapping-float-to-int',
  '--enable-sign-ext',
  '--enable-mutable-globals',
  '--enable-reference-types',
  '--enable-multivalue',
];

/**
 * Lets the `libm` crate (only it) use its `unstable-intrinsics` feature on a
 * stable compiler. sim-wasm turns that feature on for wasm32 (see its
 * Cargo.toml) so that libm's exactly rounded operations (sqrt, floor, ceil,
 * trunc, rint, fabs) become single WebAssembly instructions instead of
 * software loops: quad-bot generations ran about 5 % faster in Node, with
 * bit-identical fitness (the same values, by IEEE 754; tests/sim-golden.test.ts
 * checks WASM against the native golden run). Native builds do not need it:
 * libm uses the SSE instructions there already.
 */
const CARGO_ENV = { RUSTC_BOOTSTRAP: 'libm' };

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
  section(`WASM build (${WEB_CRATE.pkg} --no-default-features --features ${WEB_CRATE.features})`);

  run(
    'cargo',
    [
      'build',
      // Fat LTO, one codegen unit (rust/Cargo.toml [profile.wasm-release]).
      '--profile',
      'wasm-release',
      // Only the cdylib: the crate's native bins (evolve, benches) are not for the web.
      '--lib',
      '--target',
      TARGET,
      '--manifest-path',
      WORKSPACE_MANIFEST,
      '-p',
      WEB_CRATE.pkg,
      '--no-default-features',
      '--features',
      WEB_CRATE.features,
    ],
    { env: { ...process.env, ...CARGO_ENV } },
  );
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
      info(
        `wasm-opt ${WASM_OPT_ARGS[0]}: ${formatBytes(before)} -> ${formatBytes(after)} in ${formatSeconds(Date.now() - t0)}`,
      );
    }
    writeFileSync(STAMP, `${JSON.stringify({ key: wanted, output: sha256(finalWasm) }, null, 2)}\n`);
  }

  const bytes = readFileSync(finalWasm);
  const gz = gzipSync(bytes, { level: 9 }).length;
  info(`${relative(ROOT, finalWasm)}: ${formatBytes(bytes.length)} raw, ${formatBytes(gz)} gzipped (${gz} bytes)`);
  info(`WASM ready in ${formatSeconds(Date.now() - started)}`);
});
