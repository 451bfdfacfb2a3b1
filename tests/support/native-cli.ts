/**
 * The native command-line tools for tests that compare them with the WASM
 * build: `evolve` and `export` (what `npm run evolve` and `npm run export`
 * run), built by cargo when missing or out of date. The tests use the dev
 * profile: `npm test`'s Rust section has built it already (cargo test builds
 * the binaries for tests/evolve_cli.rs), while the release profile's fat LTO
 * would cost minutes of CI for the same bits (results do not depend on the
 * optimisation level: no fast-math, no float contraction in Rust).
 */
import { spawnSync } from 'node:child_process';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

/** The repository root. */
export const ROOT = fileURLToPath(new URL('../..', import.meta.url));
/** A build of the tools from scratch takes minutes on a loaded machine. */
export const NATIVE_BUILD_TIMEOUT_MS = 30 * 60_000;

const TOOLS = ['evolve', 'export'] as const;
type Tool = (typeof TOOLS)[number];

/** Builds the binaries (cargo's own up-to-date check makes this quick when built). */
export function buildNativeTools(): void {
  const args = ['build', '--quiet', '--manifest-path', join(ROOT, 'rust', 'Cargo.toml'), '-p', 'sim-wasm'];
  for (const t of TOOLS) args.push('--bin', t);
  const r = spawnSync('cargo', args, { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'ignore', 'pipe'] });
  if (r.status !== 0) throw new Error(`cargo ${args.join(' ')} failed:\n${r.stderr}`);
}

/** Runs a tool with `args`; throws with its output when it fails, returns its stdout. */
export function runNative(tool: Tool, args: string[]): string {
  const exe = join(ROOT, 'rust', 'target', 'debug', process.platform === 'win32' ? `${tool}.exe` : tool);
  const r = spawnSync(exe, args, { cwd: ROOT, encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`${tool} ${args.join(' ')} failed (exit ${r.status}):\n${r.stdout}${r.stderr}`);
  return r.stdout;
}
