#!/usr/bin/env node
// Runs the Python tests (python/tests) with the project's .venv, which
// `node scripts/setup.mjs --test` (or --python) puts in place. pytest's exit
// code 5 ("no tests collected") is a failure here: it means a broken import
// or a moved folder, not a clean run.
//
// Usage: node scripts/pytest.mjs [pytest args...]

import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { ROOT } from './lib/run.mjs';
import { VENV_PYTHON } from './lib/python-env.mjs';

if (!existsSync(VENV_PYTHON)) {
  console.error(`pytest: ${VENV_PYTHON} is missing; run node scripts/setup.mjs --python first`);
  process.exit(1);
}
const args = ['-m', 'pytest', 'python/tests', ...process.argv.slice(2)];
console.log(`$ ${VENV_PYTHON} ${args.join(' ')}`);
const r = spawnSync(VENV_PYTHON, args, { cwd: ROOT, stdio: 'inherit' });
if (r.error) {
  console.error(`pytest: could not start ${VENV_PYTHON}: ${r.error.message}`);
  process.exit(1);
}
if (r.status === 5) {
  console.error('pytest collected no tests: python/tests should hold them (a broken import?)');
  process.exit(1);
}
process.exit(r.status ?? 1);
