// Small process and console helpers shared by the build scripts.
//
// Node built-ins only: `scripts/setup.mjs` imports this before node_modules
// exists, so nothing here may depend on an npm package.

import { spawnSync } from 'node:child_process';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

/** The repository root (this file lives in scripts/lib/). */
export const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..');

const useColour = process.stdout.isTTY && !process.env.NO_COLOR;
const paint = (code, text) => (useColour ? `\x1b[${code}m${text}\x1b[0m` : text);

/** Prints a section header, so long logs (CI) can be scanned by eye. */
export function section(title) {
  const bar = '='.repeat(Math.max(8, 72 - title.length - 4));
  console.log(`\n${paint('1;36', `== ${title} ${bar}`)}`);
}

/** Prints one progress line of a step. */
export function info(text) {
  console.log(`${paint('36', '•')} ${text}`);
}

/** Prints a warning line (things that work but deserve a look). */
export function warn(text) {
  console.log(`${paint('33', '!')} ${text}`);
}

/** An error raised by a failed step; its message is meant for the user as is. */
export class StepError extends Error {}

/**
 * Runs a command with inherited stdio from the repository root; throws a
 * StepError naming the command when it exits non-zero or cannot start.
 */
export function run(cmd, args, options = {}) {
  const shown = [cmd, ...args].join(' ');
  console.log(paint('2', `$ ${shown}`));
  const result = spawnSync(cmd, args, { cwd: ROOT, stdio: 'inherit', ...options });
  if (result.error) {
    throw new StepError(`could not start \`${shown}\`: ${result.error.message}`);
  }
  if (result.status !== 0) {
    const why = result.signal ? `signal ${result.signal}` : `exit code ${result.status}`;
    throw new StepError(`\`${shown}\` failed (${why})`);
  }
}

/**
 * Runs a command and returns its trimmed stdout, or null when it cannot start
 * or exits non-zero. For probes such as `wasm-bindgen --version`.
 */
export function probe(cmd, args, options = {}) {
  const result = spawnSync(cmd, args, {
    cwd: ROOT,
    encoding: 'utf8',
    stdio: ['ignore', 'pipe', 'pipe'],
    ...options,
  });
  if (result.error || result.status !== 0) return null;
  return result.stdout.trim();
}

/**
 * Runs `main` and turns a thrown StepError into a clear message and exit
 * code 1 (other errors keep their stack, since they are bugs of the script).
 */
export async function runMain(name, main) {
  try {
    await main();
  } catch (err) {
    if (err instanceof StepError) {
      console.error(`\n${paint('1;31', `${name}: ${err.message}`)}`);
    } else {
      console.error(`\n${paint('1;31', `${name}: unexpected error`)}`);
      console.error(err);
    }
    process.exitCode = 1;
  }
}

/** Formats a byte count as KiB/MiB with one decimal. */
export function formatBytes(bytes) {
  if (bytes < 1024) return `${bytes} B`;
  if (bytes < 1024 * 1024) return `${(bytes / 1024).toFixed(1)} KiB`;
  return `${(bytes / (1024 * 1024)).toFixed(2)} MiB`;
}

/** Formats a duration in milliseconds as seconds with one decimal. */
export function formatSeconds(ms) {
  return `${(ms / 1000).toFixed(1)} s`;
}
