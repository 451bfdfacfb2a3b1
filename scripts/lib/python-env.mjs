// The project-local Python environment for the Ray bindings (python/):
// `.venv/` with the exact pins of python/requirements.txt, and the
// `creature_farm` package built into it by maturin. Each part is redone
// only when its inputs changed (digests kept in .venv/.creature-farm-setup.json),
// so a second run takes a fraction of a second.
//
// Node built-ins only (setup.mjs imports this before node_modules exists).

import { existsSync } from 'node:fs';
import { join, relative } from 'node:path';
import { ROOT, StepError, formatSeconds, info, probe, run } from './run.mjs';
import { digestFiles, listFiles, readStamp, writeStamp } from './stamps.mjs';

export const VENV = join(ROOT, '.venv');
export const VENV_PYTHON = join(VENV, 'bin', 'python');
const REQUIREMENTS = join(ROOT, 'python', 'requirements.txt');
const STAMP = join(VENV, '.creature-farm-setup.json');
/** Interpreters tried in order; the package is built for CPython 3.11+ (abi3). */
const PYTHONS = ['python3.11', 'python3.12', 'python3.13', 'python3'];

function pythonVersion(cmd) {
  const v = probe(cmd, ['-c', 'import sys; print("%d.%d" % sys.version_info[:2])']);
  if (!v) return null;
  const [major, minor] = v.split('.').map(Number);
  return major === 3 && minor >= 11 && minor <= 13 ? v : null;
}

function findPython(aptInstall) {
  for (const cmd of PYTHONS) if (pythonVersion(cmd)) return cmd;
  info('no Python 3.11-3.13 found: installing Debian python3 and python3-venv');
  aptInstall(['python3', 'python3-venv']);
  for (const cmd of PYTHONS) if (pythonVersion(cmd)) return cmd;
  throw new StepError('need Python 3.11, 3.12 or 3.13 (python3.11 on PATH) for the Ray bindings');
}

/**
 * Files whose change means the extension must be rebuilt: the Rust sources,
 * manifests and build scripts of python/ and rust/ (not the crates' tests,
 * benches, examples and binaries, nor the `cli` and `web` modules behind
 * features the module does not enable), and the built-in task and creature
 * files that sim-wasm's build script embeds.
 */
function buildInputs() {
  const rust = (name) => /\.(rs|toml|lock)$/.test(name);
  const notCode = (name) => ['target', 'tests', 'benches', 'examples', 'bin', 'cli', 'web'].includes(name);
  return [
    ...listFiles(join(ROOT, 'python'), rust, notCode),
    ...listFiles(join(ROOT, 'rust'), rust, notCode),
    ...listFiles(join(ROOT, 'web', 'public', 'creatures'), (name) => name.endsWith('.json')),
  ];
}

/**
 * Creates or updates .venv and builds the package into it when missing or
 * out of date. `aptInstall(packages)` is setup.mjs's Debian installer.
 */
export function ensurePythonEnv(aptInstall) {
  const started = Date.now();
  let stamp = readStamp(STAMP);
  if (!existsSync(VENV_PYTHON) || pythonVersion(VENV_PYTHON) === null) {
    const python = findPython(aptInstall);
    info(`Python venv: creating ${relative(ROOT, VENV)}/ with ${python}`);
    run(python, ['-m', 'venv', '--clear', VENV]);
    stamp = {};
  }
  const requirements = digestFiles([REQUIREMENTS]);
  if (stamp.requirements === requirements) {
    info('Python packages: up to date with python/requirements.txt');
  } else {
    info('Python packages: installing python/requirements.txt (pip)');
    run(VENV_PYTHON, ['-m', 'pip', 'install', '--quiet', '--disable-pip-version-check', '-r', REQUIREMENTS]);
    stamp = { requirements };
    writeStamp(STAMP, stamp);
  }
  const build = digestFiles(buildInputs());
  const imports = probe(VENV_PYTHON, ['-c', 'import creature_farm._core']) !== null;
  if (stamp.build === build && imports) {
    info('creature_farm (Python bindings): built and up to date');
  } else {
    info('creature_farm (Python bindings): building (maturin develop --release, a few minutes)');
    const env = { ...process.env, VIRTUAL_ENV: VENV, PATH: `${join(VENV, 'bin')}:${process.env.PATH}` };
    run(join(VENV, 'bin', 'maturin'), ['develop', '--release', '--quiet', '-m', join('python', 'Cargo.toml')], { env });
    if (probe(VENV_PYTHON, ['-c', 'import creature_farm._core']) === null) {
      throw new StepError('maturin built creature_farm but `import creature_farm._core` fails in .venv');
    }
    stamp.build = build;
    writeStamp(STAMP, stamp);
  }
  info(`Python environment ready in ${formatSeconds(Date.now() - started)}`);
}
