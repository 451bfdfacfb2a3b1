#!/usr/bin/env node
// Benchmarks the production build in headless Chromium (Debian's
// /usr/bin/chromium): for each seed it runs the XOR proof page to the end
// and records the generation it solved at, wall time and generations per
// second as the page reports them. This measures the whole browser path
// (WASM in a module worker, one activateBatch per genome, one advance per
// generation), not the Rust engine alone (`npm run bench:neat` does that).
//
// `npm run bench:browser` builds first; run directly it expects web/dist.
// Usage: node scripts/bench-browser.mjs [--seeds N] [--max-generations G] [--overrides JSON] [--json FILE]
//   --overrides: NEAT config keys merged over the page's XOR settings, e.g.
//   '{"add_node_prob": 0}' (XOR then cannot be solved: a pure speed run).

import { existsSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { chromium } from '@playwright/test';
import { preview } from 'vite';
import { ROOT, StepError, formatSeconds, info, runMain, section } from './lib/run.mjs';

const CHROMIUM = '/usr/bin/chromium';

function intArg(name, fallback, min, max) {
  const i = process.argv.indexOf(name);
  if (i < 0) return fallback;
  const v = Number(process.argv[i + 1]);
  if (!Number.isInteger(v) || v < min || v > max) {
    throw new StepError(`${name} wants a whole number from ${min} to ${max}, got ${process.argv[i + 1]}`);
  }
  return v;
}

function stringArg(name) {
  const i = process.argv.indexOf(name);
  if (i < 0) return null;
  const v = process.argv[i + 1];
  if (!v || v.startsWith('--')) throw new StepError(`${name} wants a file name`);
  return v;
}

function median(values) {
  const s = [...values].sort((a, b) => a - b);
  const m = Math.floor(s.length / 2);
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

await runMain('bench-browser', async () => {
  const seeds = intArg('--seeds', 10, 1, 1000);
  const maxGenerations = intArg('--max-generations', 300, 1, 100_000);
  const jsonOut = stringArg('--json');
  const overridesText = stringArg('--overrides');
  let overrides = null;
  if (overridesText !== null) {
    try {
      overrides = JSON.parse(overridesText);
    } catch (err) {
      throw new StepError(`--overrides is not JSON: ${err.message}`);
    }
    if (typeof overrides !== 'object' || overrides === null || Array.isArray(overrides)) {
      throw new StepError('--overrides wants a JSON object of NEAT config keys');
    }
  }
  if (!existsSync(join(ROOT, 'web', 'dist', 'index.html'))) throw new StepError('web/dist is missing; run `npm run build` first');
  if (!existsSync(CHROMIUM)) throw new StepError(`${CHROMIUM} is missing; run \`node scripts/setup.mjs --test\``);

  section(`Browser benchmark: XOR, ${seeds} seeds, limit ${maxGenerations} generations${overrides ? `, overrides ${JSON.stringify(overrides)}` : ''}`);
  const server = await preview({
    configFile: join(ROOT, 'web', 'vite.config.ts'),
    logLevel: 'warn',
    preview: { port: 4175, strictPort: false, host: 'localhost', open: false },
  });
  const url = server.resolvedUrls?.local?.[0];
  if (!url) throw new StepError('vite preview did not report a URL');
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ['--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  const results = [];
  try {
    const page = await browser.newPage();
    const problems = [];
    page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
    page.on('pageerror', (e) => problems.push(e.message));
    await page.goto(`${url}#/xor`);
    await page.getByTestId('xor-status').filter({ hasText: 'Ready' }).waitFor({ timeout: 30_000 });
    await page.getByTestId('xor-max-generations').fill(String(maxGenerations));
    if (overrides) {
      const box = page.getByTestId('xor-config');
      const merged = { ...JSON.parse(await box.inputValue()), ...overrides };
      await page.locator('details.config summary').click();
      await box.fill(JSON.stringify(merged));
    }
    for (let seed = 1; seed <= seeds; seed += 1) {
      await page.getByTestId('xor-seed').fill(String(seed));
      const t0 = Date.now();
      await page.getByTestId('xor-start').click();
      await page.waitForFunction(
        () => {
          const s = document.querySelector('[data-testid="xor-status"]')?.getAttribute('data-state');
          return s === 'solved' || s === 'limit' || s === 'failed';
        },
        undefined,
        { timeout: 300_000, polling: 20 },
      );
      const ms = Date.now() - t0;
      const state = await page.getByTestId('xor-status').getAttribute('data-state');
      const generation = Number(((await page.getByTestId('xor-generation').textContent()) ?? '').replace(/\s/g, ''));
      const solvedText = (await page.getByTestId('xor-solved').textContent()) ?? '';
      const solvedAt = state === 'solved' ? Number(/generation (\d+)/.exec(solvedText)?.[1]) : null;
      if (state === 'failed') throw new StepError(`seed ${seed}: the run failed: ${await page.getByTestId('error-message').textContent()}`);
      const generationsRun = generation + 1;
      results.push({ seed, solvedAt, generationsRun, ms, generationsPerSecond: (generationsRun * 1000) / ms });
      info(
        `seed ${String(seed).padStart(3)}: ${solvedAt === null ? 'not solved' : `solved at generation ${solvedAt}`}, ` +
          `${generationsRun} generations in ${formatSeconds(ms)} (${((generationsRun * 1000) / ms).toFixed(0)} gen/s incl. page overhead)`,
      );
    }
    if (problems.length > 0) throw new StepError(`browser errors during the benchmark:\n${problems.join('\n')}`);
  } finally {
    await browser.close();
    await server.close();
  }

  const solved = results.filter((r) => r.solvedAt !== null);
  section('Summary');
  info(`solved ${solved.length}/${results.length} seeds within ${maxGenerations} generations`);
  if (solved.length > 0) info(`median solve generation ${median(solved.map((r) => r.solvedAt))}, median time ${formatSeconds(median(solved.map((r) => r.ms)))}`);
  info(`median speed ${median(results.map((r) => r.generationsPerSecond)).toFixed(0)} gen/s`);
  if (jsonOut) {
    writeFileSync(jsonOut, `${JSON.stringify({ bench: 'browser-xor', maxGenerations, overrides, results }, null, 2)}\n`);
    info(`results written to ${jsonOut}`);
  }
});
