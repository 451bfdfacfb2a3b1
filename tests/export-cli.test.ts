/**
 * `npm run export` and the page's *Export animation* are one implementation:
 * the native `export` command's `.glb` for a run file (written by the WASM
 * build's `runFile()`) has exactly the bytes `SimEnvironment.exportAnimation`
 * and `SharedCreature.fromRunFile(...).exportAnimation` give for the same
 * champion and options, and the Khronos validator reports 0 errors on it.
 * Needs the WASM build; builds the release tools when missing.
 */
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { validateBytes } from 'gltf-validator';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import init, { SharedCreature, SimEnvironment } from '../web/src/wasm/pkg/creature_farm.js';
import { NATIVE_BUILD_TIMEOUT_MS, ROOT, buildNativeTools, runNative } from './support/native-cli';

const creatures = (file: string): string => readFileSync(join(ROOT, 'web', 'public', 'creatures', file), 'utf8');
let dir = '';

beforeAll(async () => {
  await init({
    module_or_path: readFileSync(fileURLToPath(new URL('../web/src/wasm/pkg/creature_farm_bg.wasm', import.meta.url))),
  });
  buildNativeTools();
  dir = mkdtempSync(join(tmpdir(), 'cf-export-cli-'));
}, NATIVE_BUILD_TIMEOUT_MS);

afterAll(() => {
  if (dir) rmSync(dir, { recursive: true, force: true });
});

describe('npm run export', () => {
  it('writes the bytes the page exports for the same champion', async () => {
    const taskJson = creatures('spiderbot-stand.task.json');
    const creature = (JSON.parse(taskJson) as { creature: string }).creature;
    const env = new SimEnvironment(taskJson, creatures(`${creature}.creature.json`), 2, '{"population_size": 8}');
    // One generation: its champion is the run's champion the file exports.
    env.beginGeneration();
    const batch = env.evaluateRange(0, env.populationSize());
    env.advance(batch.fitness, batch.flags, batch.creatureSteps);
    batch.free();
    const text = env.runFile();
    const runPath = join(dir, 'spider.run.json');
    writeFileSync(runPath, text);
    const shared = SharedCreature.fromRunFile(text);
    expect(shared.fitnessMatches).toBe(true);
    for (const [fps, mm, deg] of [
      [0, 1, 0.5],
      [30, 0, 0],
    ] as const) {
      const out = join(dir, `champion-${fps}.glb`);
      const flags = ['--run', runPath, '--out', out, '--fps', fps === 0 ? 'physics' : String(fps)];
      const log = runNative('export', [...flags, '--max-error-mm', String(mm), '--max-error-deg', String(deg)]);
      expect(log).toContain('bit for bit');
      const cli = new Uint8Array(readFileSync(out));
      expect(Buffer.from(cli).equals(Buffer.from(env.exportAnimation(fps, mm, deg)))).toBe(true);
      expect(Buffer.from(cli).equals(Buffer.from(shared.exportAnimation(fps, mm, deg)))).toBe(true);
      expect((await validateBytes(cli, { maxIssues: 50 })).issues.numErrors).toBe(0);
    }
    shared.free();
    env.free();
  }, 120_000);
});
