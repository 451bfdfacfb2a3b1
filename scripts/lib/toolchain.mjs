// Where the Rust-side tools are and which versions the project pins.
//
// Node built-ins only (imported by setup.mjs before node_modules exists).

import { existsSync, readFileSync } from 'node:fs';
import { homedir } from 'node:os';
import { join } from 'node:path';
import { ROOT, StepError, probe } from './run.mjs';

/** The Cargo workspace manifest; every cargo call of ours passes it. */
export const WORKSPACE_MANIFEST = join(ROOT, 'rust', 'Cargo.toml');

/** The cargo install root's bin folder, where `cargo install` puts tools. */
export function cargoBinDir() {
  const cargoHome = process.env.CARGO_HOME || join(homedir(), '.cargo');
  return join(cargoHome, 'bin');
}

/**
 * Resolves a cargo-installed tool: the one on PATH if it runs, else the one
 * in the cargo bin folder (a fresh shell after rustup may lack it on PATH).
 * Returns null when neither runs.
 */
export function findCargoTool(name, versionArgs = ['--version']) {
  if (probe(name, versionArgs) !== null) return name;
  const inBin = join(cargoBinDir(), name);
  if (existsSync(inBin) && probe(inBin, versionArgs) !== null) return inBin;
  return null;
}

/**
 * Finds the exact wasm-bindgen version pinned (`"=X.Y.Z"`) in a manifest's
 * text: in `[workspace.dependencies]` or `[dependencies]`, as a plain string
 * or a `{ version = "=X" }` table. Returns null when the manifest names no
 * wasm-bindgen; throws when it names one that is not pinned exactly, because
 * the CLI and the crate must match to the patch version.
 *
 * A line scanner rather than a TOML parser: Node has none built in, and the
 * two shapes above are the ones Cargo documents for a dependency line.
 */
export function wasmBindgenPinFromManifest(text, fileName) {
  const lines = text.split(/\r?\n/);
  let table = '';
  for (let i = 0; i < lines.length; i += 1) {
    const line = lines[i].replace(/#.*$/, '').trim();
    const header = /^\[([^\]]+)\]$/.exec(line);
    if (header) {
      table = header[1].trim();
      continue;
    }
    if (table !== 'workspace.dependencies' && table !== 'dependencies') continue;
    const dep = /^wasm-bindgen\s*=\s*(.+)$/.exec(line);
    if (!dep) continue;
    const value = dep[1].trim();
    const plain = /^"([^"]*)"$/.exec(value);
    const inTable = /\bversion\s*=\s*"([^"]*)"/.exec(value);
    const requirement = plain ? plain[1] : inTable ? inTable[1] : null;
    if (requirement === null) {
      // `{ workspace = true }` defers to the workspace manifest.
      if (/\bworkspace\s*=\s*true\b/.test(value)) return null;
      throw new StepError(
        `${fileName}:${i + 1}: wasm-bindgen has no version string; pin it as wasm-bindgen = "=X.Y.Z"`,
      );
    }
    const exact = /^=\s*(\d+\.\d+\.\d+)$/.exec(requirement);
    if (!exact) {
      throw new StepError(
        `${fileName}:${i + 1}: wasm-bindgen is "${requirement}"; it must be pinned exactly ("=X.Y.Z") so the CLI matches`,
      );
    }
    return exact[1];
  }
  return null;
}

/**
 * The wasm-bindgen version the project pins: the workspace's
 * `[workspace.dependencies]` first, then the web crates' own manifests.
 */
export function pinnedWasmBindgenVersion() {
  const candidates = [
    WORKSPACE_MANIFEST,
    join(ROOT, 'rust', 'sim-wasm', 'Cargo.toml'),
    join(ROOT, 'rust', 'neat-wasm', 'Cargo.toml'),
  ];
  for (const file of candidates) {
    if (!existsSync(file)) continue;
    const version = wasmBindgenPinFromManifest(readFileSync(file, 'utf8'), file);
    if (version) return version;
  }
  throw new StepError(
    `no wasm-bindgen version pin found in ${candidates.join(', ')}; expected wasm-bindgen = "=X.Y.Z"`,
  );
}

/** Reads `wasm-bindgen X.Y.Z` from a `wasm-bindgen --version` output. */
export function parseWasmBindgenVersion(output) {
  const m = /wasm-bindgen\s+(\d+\.\d+\.\d+)/.exec(output ?? '');
  return m ? m[1] : null;
}
