#!/usr/bin/env node
// Benchmarks of the NEAT engine (rust/neat-wasm), side by side with neat-python.
//
// 1. Creates .venv-bench/ with `python3 -m venv` when missing and installs
//    neat-python into it, then times XOR with bench/neat-python/xor.py
//    (best of three runs, like ours).
// 2. Runs `cargo run --release -p neat-wasm --bin bench_neat` (XOR over 100
//    seeds, double-pole balancing, reproduction timing, XOR timing).
// 3. Prints, as its last line, one JSON object with the figures.
//
// Node built-ins only. Extra arguments are passed to bench_neat
// (e.g. `-- --dp-runs 20`).

import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

/** The neat-python release the comparison is made against. */
const NEAT_PYTHON = '2.0.0';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const venv = join(root, '.venv-bench');
const isWindows = process.platform === 'win32';
const venvPython = join(venv, isWindows ? 'Scripts' : 'bin', isWindows ? 'python.exe' : 'python');

function log(message) {
  process.stderr.write(`[bench-neat] ${message}\n`);
}

function run(cmd, args, { capture = false } = {}) {
  log(`${cmd} ${args.join(' ')}`);
  const r = spawnSync(cmd, args, {
    cwd: root,
    encoding: 'utf8',
    stdio: capture ? ['ignore', 'pipe', 'inherit'] : 'inherit',
    maxBuffer: 64 << 20,
  });
  if (r.error) throw new Error(`${cmd} could not start: ${r.error.message}`);
  if (r.status !== 0) throw new Error(`${cmd} ${args.join(' ')} exited with status ${r.status}`);
  return r.stdout ?? '';
}

function lastJsonLine(text, what) {
  const lines = text
    .trim()
    .split('\n')
    .filter((l) => l.trim().startsWith('{'));
  if (lines.length === 0) throw new Error(`${what} printed no JSON`);
  return JSON.parse(lines[lines.length - 1]);
}

function neatPython() {
  if (!existsSync(venvPython)) {
    const python = isWindows ? 'python' : 'python3';
    run(python, ['-m', 'venv', venv]);
  }
  // The version docs/benchmarks.md quotes; another one would be another comparison.
  const probe = spawnSync(
    venvPython,
    ['-c', `import importlib.metadata as m; assert m.version('neat-python') == '${NEAT_PYTHON}'`],
    { cwd: root },
  );
  if (probe.status !== 0) {
    run(venvPython, ['-m', 'pip', 'install', '--quiet', `neat-python==${NEAT_PYTHON}`]);
  }
  // Best of three, as bench_neat does for ours: the machine may be shared.
  let best = null;
  for (let i = 0; i < 3; i++) {
    const out = run(venvPython, [join(root, 'bench', 'neat-python', 'xor.py'), '300'], { capture: true });
    const r = lastJsonLine(out, 'bench/neat-python/xor.py');
    log(`neat-python run ${i + 1}: ${JSON.stringify(r)}`);
    if (best === null || r.ms_per_generation < best.ms_per_generation) best = r;
  }
  return best;
}

function ours(extra) {
  const out = run(
    'cargo',
    [
      'run',
      '--release',
      '--quiet',
      '--manifest-path',
      join(root, 'rust', 'Cargo.toml'),
      '-p',
      'neat-wasm',
      '--bin',
      'bench_neat',
      '--',
      ...extra,
    ],
    { capture: true },
  );
  for (const line of out.trim().split('\n').slice(0, -1)) log(line);
  return lastJsonLine(out, 'bench_neat');
}

const round = (x, digits = 4) => (typeof x === 'number' ? Number(x.toFixed(digits)) : x);

let failed = false;
let py = null;
let rs = {};
try {
  rs = ours(process.argv.slice(2).filter((a) => a !== '--'));
} catch (e) {
  failed = true;
  log(`bench_neat failed: ${e.message}`);
}
try {
  py = neatPython();
  log(`neat-python ${py.neat_python_version}: ${round(py.ms_per_generation)} ms/generation`);
} catch (e) {
  failed = true;
  log(`neat-python failed: ${e.message}`);
}

const x = rs.xor ?? {};
const d = rs.double_pole ?? {};
const p = rs.reproduce ?? {};
const oursMs = rs.xor_timing?.ms_per_generation ?? null;
const theirMs = py?.ms_per_generation ?? null;
const result = {
  xor: {
    runs: x.runs ?? null,
    solved: x.solved ?? null,
    mean_generations: round(x.mean_generations, 2),
    mean_evaluations: round(x.mean_evaluations, 1),
    max_evaluations: x.max_evaluations ?? null,
    mean_hidden_nodes: round(x.mean_hidden_nodes, 2),
  },
  double_pole: {
    runs: d.runs ?? null,
    solved: d.solved ?? null,
    mean_evaluations: round(d.mean_evaluations, 1),
  },
  reproduce: {
    population: p.population ?? null,
    inputs: p.inputs ?? null,
    outputs: p.outputs ?? null,
    median_ms: round(p.median_ms),
  },
  vs_neat_python: {
    ours_ms_per_generation: round(oursMs),
    neat_python_ms_per_generation: round(theirMs),
    speedup: oursMs && theirMs ? round(theirMs / oursMs, 1) : null,
  },
};
console.log(JSON.stringify(result));
process.exit(failed ? 1 : 0);
