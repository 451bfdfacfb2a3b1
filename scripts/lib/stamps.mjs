// Build stamps: a digest of a step's inputs kept beside its output, so the
// step is skipped when nothing it reads has changed (the Python bindings in
// lib/python-env.mjs, the web build section of scripts/test.mjs).
//
// Node built-ins only (setup.mjs imports python-env.mjs before node_modules exists).

import { createHash } from 'node:crypto';
import { existsSync, mkdirSync, readFileSync, readdirSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { ROOT } from './run.mjs';

/**
 * Files under `dir` whose name `keep` accepts, sorted; folders whose name
 * `skipDir` accepts are not entered (nor are hidden ones). A missing `dir`
 * gives none.
 */
export function listFiles(dir, keep = () => true, skipDir = () => false) {
  const files = [];
  const walk = (d) => {
    for (const name of readdirSync(d)) {
      if (name.startsWith('.')) continue;
      const path = join(d, name);
      if (statSync(path).isDirectory()) {
        if (!skipDir(name, path)) walk(path);
      } else if (keep(name, path)) {
        files.push(path);
      }
    }
  };
  if (existsSync(dir)) walk(dir);
  return files.sort();
}

/** SHA-256 over the files' paths (relative to the repository) and contents. */
export function digestFiles(files) {
  const hash = createHash('sha256');
  for (const f of files) {
    hash.update(relative(ROOT, f));
    hash.update('\0');
    hash.update(readFileSync(f));
  }
  return hash.digest('hex');
}

/** The JSON object in `path`, or `{}` when it is missing or unreadable. */
export function readStamp(path) {
  try {
    return JSON.parse(readFileSync(path, 'utf8'));
  } catch {
    return {};
  }
}

/** Writes `value` as pretty JSON to `path` (its folder made if missing). */
export function writeStamp(path, value) {
  mkdirSync(dirname(path), { recursive: true });
  writeFileSync(path, `${JSON.stringify(value, null, 2)}\n`);
}

/** Where the stamps of steps without an output folder of their own live (git-ignored). */
const STAMP_DIR = join(ROOT, 'node_modules', '.cache', 'creature-farm');

/**
 * A stamp for commands that turn `inputs()` into the files of `outputs()`
 * (both functions, listing files now): up to date when the commands, their
 * inputs (plus any file a command names, such as a script) and their outputs
 * are all as they were when the commands last succeeded. The output digest
 * means anything else that rewrote the outputs (`npm run build` after a
 * test-mode build, a hand edit) makes the commands run again.
 */
export function commandStamp(name, commands, { inputs, outputs }) {
  const path = join(STAMP_DIR, `${name}.json`);
  const shown = (arg) => (arg.startsWith(`${ROOT}/`) ? relative(ROOT, arg) : arg);
  // Files of the repository a command names (a script); not node_modules,
  // which package-lock.json stands for, nor the node binary.
  const named = commands
    .flatMap(([cmd, args]) => [cmd, ...args])
    .map((arg) => resolve(ROOT, arg))
    .filter((file) => file.startsWith(`${ROOT}/`) && !relative(ROOT, file).startsWith('node_modules/') && isFile(file));
  const key = () => ({
    commands: commands.map(([cmd, args]) => [shown(cmd), ...args.map(shown)]),
    inputs: digestFiles([...inputs(), ...named].sort()),
  });
  return {
    upToDate() {
      const files = outputs();
      const stamp = readStamp(path);
      return (
        files.length > 0 && JSON.stringify(stamp.key) === JSON.stringify(key()) && stamp.output === digestFiles(files)
      );
    },
    record() {
      writeStamp(path, { key: key(), output: digestFiles(outputs()) });
    },
  };
}

/** Whether `path` is an existing file (not a folder). */
function isFile(path) {
  return existsSync(path) && statSync(path).isFile();
}

/** web/dist and any other `web/dist*` folder a build writes (a test-mode build's). */
function webOutputDirs() {
  const web = join(ROOT, 'web');
  return readdirSync(web)
    .filter((name) => name.startsWith('dist'))
    .map((name) => join(web, name));
}

/**
 * The stamp of the web build section: its inputs are everything under web/
 * but the build outputs (sources, public files, the WASM module in the
 * git-ignored web/src/wasm/pkg, the Vite config), package.json and
 * package-lock.json; its outputs every file of the web/dist* folders.
 */
export function webBuildStamp(commands) {
  const web = join(ROOT, 'web');
  const outputs = () => webOutputDirs().flatMap((dir) => listFiles(dir));
  const inputs = () => [
    ...listFiles(
      web,
      () => true,
      (_name, path) => webOutputDirs().includes(path),
    ),
    join(ROOT, 'package.json'),
    join(ROOT, 'package-lock.json'),
  ];
  return commandStamp('web-build', commands, { inputs, outputs });
}
