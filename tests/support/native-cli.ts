/**
 * The native command-line tools for tests that compare them with the WASM
 * build: the release binaries of `evolve` and `export` (what `npm run evolve`
 * and `npm run export` run), built once by cargo when missing or out of date.
 */
import { spawnSync } from 'node:child_process';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

/** The repository root. */
export const ROOT = fileURLToPath(new URL('../..', import.meta.url));
/** A release build of the tools from scratch takes minutes on a loaded machine. */
export const NATIVE_BUILD_TIMEOUT_MS = 30 * 60_000;

const TOOLS = ['evolve', 'export'] as const;
type Tool = (typeof TOOLS)[number];

/** Builds the release binaries (cargo's own up-to-date check makes this quick when built). */
export function buildNativeTools(): void {
  const args = ['build', '--quiet', '--release', '--manifest-path', join(ROOT, 'rust', 'Cargo.toml'), '-p', 'sim-wasm'];
  for (const t of TOOLS) args.push('--bin', t);
  const r = spawnSync('cargo', args, { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'ignore', 'pipe'] });
  if (r.status !== 0) throw new Error(`cargo ${args.join(' ')} failed:\n${r.stderr}`);
}

/** Runs a tool with `args`; throws with its output when it fails, returns its stdout. */
export function runNative(tool: Tool, args: string[]): string {
  const exe = join(ROOT, 'rust', 'target', 'release', process.platform === 'win32' ? `${tool}.exe` : tool);
  const r = spawnSync(exe, args, { cwd: ROOT, encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`${tool} ${args.join(' ')} failed (exit ${r.status}):\n${r.stdout}${r.stderr}`);
  return r.stdout;
}
