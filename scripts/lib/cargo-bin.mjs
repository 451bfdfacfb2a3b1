// Runs one of sim-wasm's release binaries from a Node script (the
// benchmarks that drive the native tools), the command shown first.

import { spawnSync } from 'node:child_process';
import { ROOT, StepError, info } from './run.mjs';
import { WORKSPACE_MANIFEST } from './toolchain.mjs';

/**
 * `cargo run --release` of sim-wasm's binary `bin` with `args`. Returns its
 * stdout and stderr as text (`stderr` is shown as it comes when `showErr`);
 * throws a StepError when it fails, unless `allowFailure`.
 */
export function runSimBin(bin, args, { showErr = true, allowFailure = false } = {}) {
  const all = [
    'run',
    '--quiet',
    '--release',
    '--manifest-path',
    WORKSPACE_MANIFEST,
    '-p',
    'sim-wasm',
    '--bin',
    bin,
    '--',
    ...args,
  ];
  info(`$ cargo ${all.join(' ')}`);
  const r = spawnSync('cargo', all, {
    cwd: ROOT,
    encoding: 'utf8',
    stdio: ['ignore', 'pipe', showErr ? 'inherit' : 'pipe'],
    maxBuffer: 64 << 20,
  });
  const result = { status: r.status, stdout: r.stdout ?? '', stderr: r.stderr ?? '' };
  if (r.status !== 0 && !allowFailure) {
    throw new StepError(
      `${bin} failed (exit ${r.status})${showErr ? '' : `: ${result.stderr.trim().split('\n').pop()}`}`,
    );
  }
  return result;
}

/** The JSON object of the last stdout line of a run of `bin` (see runSimBin). */
export function simBinJson(bin, args) {
  const r = runSimBin(bin, args, { allowFailure: true });
  const last = r.stdout.trim().split('\n').pop() ?? '';
  if (r.status !== 0 && !last.startsWith('{')) throw new StepError(`${bin} failed (exit ${r.status})`);
  return JSON.parse(last);
}
