#!/usr/bin/env node
// Runs every test of the project, each under its own header, and ends with a
// summary of which sections passed. A failing section does not stop the
// others (one CI run shows every problem), except that sections which need
// the WASM module are skipped when it did not build. Exit code 1 if any
// section failed or was skipped.
//
// `npm test` runs `node scripts/setup.mjs --test` first; this script assumes
// the tools are in place.
//
// Every group builds what its sections need (`npm run test:unit` the WASM
// module, `test:browser` the module and the web app), and steps whose inputs
// did not change are skipped: the WASM module's wasm-bindgen and wasm-opt
// when cargo's output is unchanged (scripts/build-wasm.mjs), the web build
// when web/, the module and the packages are as at its last success (a
// section's `stamp`, scripts/lib/stamps.mjs), the Python bindings in setup.
//
// Usage: node scripts/test.mjs [group...]
//   groups: rust (fmt, clippy, cargo test), imports, typecheck (format check, tsc), unit, browser, python; default all.

import { join } from 'node:path';
import { ROOT, StepError, formatSeconds, run, section } from './lib/run.mjs';
import { webBuildStamp } from './lib/stamps.mjs';
import { WORKSPACE_MANIFEST } from './lib/toolchain.mjs';

const bin = (name) => join(ROOT, 'node_modules', '.bin', name);
/** What Prettier formats (as `npm run fmt`; .prettierignore leaves out the generated module). */
const PRETTIER_FILES = ['{web,tests,playwright,scripts}/**/*.{ts,mts,mjs}', '*.config.ts'];
const node = (script, args = []) => [process.execPath, [join(ROOT, script), ...args]];

/**
 * The sections in order. `needs` names sections that must have passed for
 * this one to be meaningful; `groups` says which command-line groups run it;
 * `stamp(commands)`, when given, says whether the commands can be skipped
 * (`upToDate()`) and records a success (`record()`).
 */
const SECTIONS = [
  {
    id: 'rust-fmt',
    title: 'Rust: cargo fmt --check',
    groups: ['rust'],
    cmd: ['cargo', ['fmt', '--manifest-path', WORKSPACE_MANIFEST, '--all', '--', '--check']],
  },
  {
    id: 'rust-clippy',
    title: 'Rust: cargo clippy --workspace --all-targets -- -D warnings',
    groups: ['rust'],
    cmd: [
      'cargo',
      ['clippy', '--manifest-path', WORKSPACE_MANIFEST, '--workspace', '--all-targets', '--', '-D', 'warnings'],
    ],
  },
  {
    id: 'rust-test',
    title: 'Rust: cargo test --workspace',
    groups: ['rust'],
    cmd: ['cargo', ['test', '--manifest-path', WORKSPACE_MANIFEST, '--workspace']],
  },
  {
    id: 'imports',
    title: 'Import check: no circles, web/src in its folder order, no unexplained long files (web/src, rust/*/src)',
    groups: ['imports'],
    cmd: node('scripts/check-imports.mjs', ['web', 'rust']),
  },
  {
    id: 'format',
    title: 'TypeScript format: prettier --check (web, tests, playwright, scripts; `npm run fmt` writes it)',
    groups: ['typecheck'],
    cmd: [bin('prettier'), ['--check', '--log-level', 'warn', ...PRETTIER_FILES]],
  },
  {
    id: 'wasm',
    title: 'WASM module build',
    groups: ['typecheck', 'unit', 'browser'],
    cmd: node('scripts/build-wasm.mjs'),
  },
  {
    id: 'typecheck',
    title: 'TypeScript: tsc --noEmit (strict; app, workers, tooling)',
    groups: ['typecheck'],
    needs: ['wasm'],
    cmds: [
      [bin('tsc'), ['--noEmit', '-p', 'web/tsconfig.json']],
      [bin('tsc'), ['--noEmit', '-p', 'web/tsconfig.worker.json']],
      [bin('tsc'), ['--noEmit', '-p', 'tsconfig.json']],
    ],
  },
  {
    id: 'unit',
    title: 'Unit tests: vitest run',
    groups: ['unit'],
    // Eleven test files import the module (web/src/wasm/pkg).
    needs: ['wasm'],
    cmd: [bin('vitest'), ['run']],
  },
  {
    id: 'web-build',
    title:
      'Web app builds: production (web/dist, checked free of test code) and test (web/dist-test, served to the browser tests)',
    groups: ['browser'],
    needs: ['wasm'],
    cmds: [
      [bin('vite'), ['build', '--config', 'web/vite.config.ts']],
      [bin('vite'), ['build', '--config', 'web/vite.config.ts', '--mode', 'test']],
      node('scripts/check-bundle.mjs'),
    ],
    stamp: webBuildStamp,
  },
  {
    id: 'browser',
    title: 'Browser tests: Playwright in Chromium',
    groups: ['browser'],
    needs: ['web-build'],
    cmd: [bin('playwright'), ['test']],
  },
  {
    id: 'python',
    title: 'Python: pytest (creature_farm bindings, Ray)',
    groups: ['python'],
    cmd: node('scripts/pytest.mjs'),
  },
];

const wanted = process.argv.slice(2);
const known = new Set(SECTIONS.flatMap((s) => s.groups));
for (const g of wanted) {
  if (!known.has(g)) {
    console.error(`test: unknown group "${g}"; groups are ${[...known].join(', ')}`);
    process.exit(2);
  }
}
const selected = SECTIONS.filter((s) => wanted.length === 0 || s.groups.some((g) => wanted.includes(g)));

const results = new Map();
const startedAll = Date.now();
for (const s of selected) {
  section(s.title);
  const missing = (s.needs ?? []).filter((id) => results.has(id) && results.get(id).status !== 'passed');
  if (missing.length > 0) {
    console.log(`skipped: needs ${missing.join(', ')}, which did not pass`);
    results.set(s.id, { title: s.title, status: 'skipped', ms: 0 });
    continue;
  }
  const t0 = Date.now();
  const commands = s.cmds ?? [s.cmd];
  const stamp = s.stamp?.(commands);
  if (stamp?.upToDate()) {
    console.log('up to date: its inputs and outputs are as at its last success, so it is not run again');
    results.set(s.id, { title: s.title, status: 'passed', ms: Date.now() - t0 });
    continue;
  }
  try {
    for (const [cmd, args] of commands) run(cmd, args);
    stamp?.record();
    results.set(s.id, { title: s.title, status: 'passed', ms: Date.now() - t0 });
  } catch (err) {
    if (!(err instanceof StepError)) throw err;
    console.log(err.message);
    results.set(s.id, { title: s.title, status: 'FAILED', ms: Date.now() - t0 });
  }
}

section('Summary');
for (const r of results.values()) {
  console.log(`  ${r.status.padEnd(8)} ${r.title}${r.ms ? ` (${formatSeconds(r.ms)})` : ''}`);
}
const all = [...results.values()];
const passed = all.filter((r) => r.status === 'passed').length;
const failed = all.length - passed;
console.log(`  total time ${formatSeconds(Date.now() - startedAll)}`);
console.log(`sections: ${passed} passed, ${failed} failed`);
process.exitCode = failed === 0 ? 0 : 1;
