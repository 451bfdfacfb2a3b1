#!/usr/bin/env node
// Puts in place everything `npm start` (and, with --test, `npm test`) needs,
// skipping whatever is already there so the second run takes well under a
// second:
//   - the Rust wasm32-unknown-unknown target (rustup),
//   - rustfmt and clippy (--test or --rust; rustup's minimal profile lacks them),
//   - the wasm-bindgen CLI of exactly the version pinned in rust/Cargo.toml,
//   - npm packages (`npm ci` when node_modules is missing or older than the lock),
//   - Debian's Chromium for the browser tests (--test or --browser, apt-get),
//   - openssl for the browser tests' HTTPS server (--test or --browser, apt-get),
//   - the Python .venv with the Ray bindings (--test or --python; lib/python-env.mjs).
//
// npm runs this before node_modules exists, so it uses Node built-ins only.
// `--test` is all of `--rust`, `--browser` and `--python`: each `npm run
// test:*` group asks for what its sections need.
// Usage: node scripts/setup.mjs [--test] [--rust] [--browser] [--python]

import { createHash } from 'node:crypto';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { ROOT, StepError, formatSeconds, info, probe, run, runMain, section, warn } from './lib/run.mjs';
import { findCargoTool, parseWasmBindgenVersion, pinnedWasmBindgenVersion } from './lib/toolchain.mjs';
import { ensurePythonEnv } from './lib/python-env.mjs';

const WASM_TARGET = 'wasm32-unknown-unknown';
/** Where the browser tests expect Chromium (Debian's package puts it here). */
const CHROMIUM = '/usr/bin/chromium';
/** Written into node_modules after a successful `npm ci`; says which lock it matches. */
const NPM_STAMP = join(ROOT, 'node_modules', '.creature-farm-setup.json');

const forTests = process.argv.includes('--test');
const forRustLints = forTests || process.argv.includes('--rust');
const forBrowser = forTests || process.argv.includes('--browser');
const forPython = forTests || process.argv.includes('--python');

function ensureRust() {
  if (probe('cargo', ['--version']) === null) {
    throw new StepError(
      'cargo is not on PATH. Install Rust with rustup (https://rustup.rs), open a new shell, and run this again.',
    );
  }
  if (probe('rustup', ['--version']) === null) {
    throw new StepError('rustup is not on PATH; it is needed to add the wasm32 target.');
  }
  const installed = probe('rustup', ['target', 'list', '--installed']) ?? '';
  if (installed.split(/\s+/).includes(WASM_TARGET)) {
    info(`Rust target ${WASM_TARGET}: present`);
  } else {
    info(`Rust target ${WASM_TARGET}: adding`);
    run('rustup', ['target', 'add', WASM_TARGET]);
  }
  if (forRustLints) {
    const missing = [];
    if (probe('cargo', ['fmt', '--version']) === null) missing.push('rustfmt');
    if (probe('cargo', ['clippy', '--version']) === null) missing.push('clippy');
    if (missing.length === 0) {
      info('rustfmt and clippy: present');
    } else {
      info(`adding rustup components: ${missing.join(', ')}`);
      run('rustup', ['component', 'add', ...missing]);
    }
  }
}

/** Runs apt-get as root, or through sudo when we are not root. */
function aptGet(args) {
  const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
  const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
  if (isRoot) {
    run('apt-get', args, { env, stdio: ['ignore', 'inherit', 'inherit'] });
  } else if (probe('sudo', ['-n', 'true']) !== null) {
    run('sudo', ['-n', '-E', 'apt-get', ...args], { env, stdio: ['ignore', 'inherit', 'inherit'] });
  } else {
    throw new StepError(`need root to run apt-get ${args.join(' ')}; run it yourself or as root`);
  }
}

let aptUpdated = false;
function aptInstall(packages) {
  if (probe('apt-get', ['--version']) === null) {
    throw new StepError(`apt-get is not available; install ${packages.join(', ')} yourself`);
  }
  if (!aptUpdated) {
    aptGet(['update']);
    aptUpdated = true;
  }
  aptGet(['install', '-y', '--no-install-recommends', ...packages]);
}

function ensureLinker() {
  // cargo links build scripts and proc-macros for the host with `cc`.
  if (probe('cc', ['--version']) !== null) return;
  info('no C compiler/linker (cc) found: installing Debian build-essential');
  aptInstall(['build-essential']);
}

function ensureWasmBindgen() {
  const want = pinnedWasmBindgenVersion();
  const tool = findCargoTool('wasm-bindgen');
  const have = tool ? parseWasmBindgenVersion(probe(tool, ['--version'])) : null;
  if (have === want) {
    info(`wasm-bindgen CLI ${want}: present`);
    return;
  }
  info(
    `wasm-bindgen CLI ${want}: ${have ? `found ${have}, replacing` : 'missing'} ` +
      '(cargo install, takes a few minutes once)',
  );
  run('cargo', ['install', 'wasm-bindgen-cli', '--version', want]);
  const after = findCargoTool('wasm-bindgen');
  const got = after ? parseWasmBindgenVersion(probe(after, ['--version'])) : null;
  if (got !== want) {
    throw new StepError(`installed wasm-bindgen-cli ${want} but \`wasm-bindgen --version\` says ${got}`);
  }
}

function lockDigest() {
  const hash = createHash('sha256');
  for (const name of ['package.json', 'package-lock.json']) {
    hash.update(name);
    hash.update(readFileSync(join(ROOT, name)));
  }
  return hash.digest('hex');
}

/** The npm CLI that runs us (npm sets npm_execpath), else `npm` on PATH. */
function npmCommand() {
  const cli = process.env.npm_execpath;
  if (cli && /npm-cli\.js$/.test(cli) && existsSync(cli)) return [process.execPath, [cli]];
  return ['npm', []];
}

function ensureNodeModules() {
  if (!existsSync(join(ROOT, 'package-lock.json'))) {
    throw new StepError('package-lock.json is missing; it is part of the repository');
  }
  const digest = lockDigest();
  let stamp = null;
  try {
    stamp = JSON.parse(readFileSync(NPM_STAMP, 'utf8'));
  } catch {
    stamp = null;
  }
  if (stamp && stamp.lock === digest && existsSync(join(ROOT, 'node_modules', '.bin', 'vite'))) {
    info('npm packages: up to date with package-lock.json');
    return;
  }
  info(
    existsSync(join(ROOT, 'node_modules'))
      ? 'npm packages: stale, reinstalling (npm ci)'
      : 'npm packages: installing (npm ci)',
  );
  const [cmd, pre] = npmCommand();
  run(cmd, [...pre, 'ci', '--no-audit', '--no-fund'], { stdio: ['ignore', 'inherit', 'inherit'] });
  writeFileSync(NPM_STAMP, `${JSON.stringify({ lock: digest }, null, 2)}\n`);
}

function ensureChromium() {
  if (existsSync(CHROMIUM)) {
    info(`Chromium: ${CHROMIUM} present`);
    return;
  }
  info(`Chromium: ${CHROMIUM} missing, installing Debian's package`);
  aptInstall(['chromium']);
  if (!existsSync(CHROMIUM)) throw new StepError(`apt-get installed chromium but ${CHROMIUM} is still missing`);
}

/** openssl makes the throw-away TLS certificate of the cross-origin server in playwright/play-src.spec.ts. */
function ensureOpenssl() {
  if (probe('openssl', ['version']) !== null) {
    info('openssl: present');
    return;
  }
  info("openssl: missing, installing Debian's package");
  aptInstall(['openssl']);
}

await runMain('setup', async () => {
  const started = Date.now();
  section(forTests ? 'setup (for tests)' : 'setup');
  // Vite 8 needs Node 20.19 or newer (package.json "engines").
  const [major, minor] = process.versions.node.split('.').map(Number);
  if (major < 20 || (major === 20 && minor < 19)) {
    throw new StepError(`Node ${process.versions.node} is too old; Node 20.19 or newer is needed`);
  }
  ensureRust();
  ensureLinker();
  ensureWasmBindgen();
  ensureNodeModules();
  if (forBrowser) ensureChromium();
  if (forBrowser) ensureOpenssl();
  if (forPython) ensurePythonEnv(aptInstall);
  if (!findCargoTool('wasm-bindgen')) warn('wasm-bindgen is not runnable; the WASM build will fail');
  info(`setup done in ${formatSeconds(Date.now() - started)}`);
});
