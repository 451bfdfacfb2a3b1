/**
 * Run files continue across machines bit for bit, both ways: a run evolved
 * 10 generations in the WASM build (`SimEnvironment`, as the page does it)
 * and written with `runFile()` is continued 5 generations by the native
 * `evolve --resume`; a native 10-generation run file is continued 5
 * generations in WASM (`SimEnvironment.fromRunFile`). Each gives the champion
 * fitness bits and the statistics (wall times aside) of 15 uninterrupted
 * native generations. Also the page's other run-file bindings:
 * `describeRunFile`, `SharedCreature.fromRunFile` / `fromGenome`, and the
 * errors of a version 1 or broken file.
 * Needs the WASM build (`npm run build:wasm`); builds the release `evolve`
 * binary when it is missing or out of date (cargo's own check).
 */
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import init, { SharedCreature, SimEnvironment, describeRunFile } from '../web/src/wasm/pkg/creature_farm.js';
import { comparableRun, evolveWasm } from '../scripts/lib/run-compare.mjs';
import { NATIVE_BUILD_TIMEOUT_MS, ROOT, buildNativeTools, runNative } from './support/native-cli';

const TASK = 'quadbot-stand';
const SEED = 4;
const OVERRIDES = '{"population_size": 12}';
const TEST_TIMEOUT_MS = 180_000;

interface Report {
  neat: { generation: number };
  wall_seconds: number;
  [key: string]: unknown;
}
interface Run {
  version: number;
  generations: number;
  champion: { fitness: number; generation: number; genome: unknown };
  statistics: Report[];
  resume?: { checkpoint: string; neat_overrides: string };
}

const creatures = (file: string): string => readFileSync(join(ROOT, 'web', 'public', 'creatures', file), 'utf8');
const taskJson = creatures(`${TASK}.task.json`);
const creatureJson = creatures(`${(JSON.parse(taskJson) as { creature: string }).creature}.creature.json`);
let dir = '';

function evolve(args: string[]): void {
  runNative('evolve', args);
}

const nativeRuns = new Map<number, string>();

/** A native run of `generations` from scratch (made once); its file's text. */
function nativeRun(generations: number): string {
  let text = nativeRuns.get(generations);
  if (text === undefined) {
    const out = join(dir, `native-${generations}.run.json`);
    evolve([
      '--task',
      TASK,
      '--neat',
      OVERRIDES,
      '--seed',
      String(SEED),
      '--generations',
      String(generations),
      '--out',
      out,
    ]);
    text = readFileSync(out, 'utf8');
    nativeRuns.set(generations, text);
  }
  return text;
}

function bits(x: number): string {
  const view = new DataView(new ArrayBuffer(8));
  view.setFloat64(0, x, true);
  return view.getBigUint64(0, true).toString(16);
}

function expectSameRun(continued: Run, whole: Run): void {
  expect(continued.generations).toBe(15);
  expect(bits(continued.champion.fitness)).toBe(bits(whole.champion.fitness));
  expect(comparableRun(continued)).toEqual(comparableRun(whole));
}

beforeAll(async () => {
  const wasmPath = fileURLToPath(new URL('../web/src/wasm/pkg/creature_farm_bg.wasm', import.meta.url));
  await init({ module_or_path: readFileSync(wasmPath) });
  buildNativeTools();
  dir = mkdtempSync(join(tmpdir(), 'cf-run-portability-'));
}, NATIVE_BUILD_TIMEOUT_MS);

afterAll(() => {
  if (dir) rmSync(dir, { recursive: true, force: true });
});

describe('run files continue across WASM and native bit for bit', () => {
  it(
    '10 generations in WASM, 5 more natively (evolve --resume) == 15 native',
    () => {
      const env = new SimEnvironment(taskJson, creatureJson, SEED, OVERRIDES);
      evolveWasm(env, 10);
      const browserFile = join(dir, 'browser-10.run.json');
      writeFileSync(browserFile, env.runFile());
      env.free();
      const resumed = join(dir, 'browser-10-native-5.run.json');
      evolve(['--resume', browserFile, '--generations', '5', '--out', resumed]);
      expectSameRun(JSON.parse(readFileSync(resumed, 'utf8')) as Run, JSON.parse(nativeRun(15)) as Run);
    },
    TEST_TIMEOUT_MS,
  );

  it(
    '10 generations natively, 5 more in WASM (fromRunFile) == 15 native',
    () => {
      const env = SimEnvironment.fromRunFile(nativeRun(10));
      expect(env.generation()).toBe(10);
      evolveWasm(env, 5);
      const continued = JSON.parse(env.runFile()) as Run;
      const history = JSON.parse(env.historyJson()) as { generation: number }[];
      env.free();
      expect(history.map((h) => h.generation)).toEqual([...Array(15).keys()]);
      expectSameRun(continued, JSON.parse(nativeRun(15)) as Run);
    },
    TEST_TIMEOUT_MS,
  );
});

describe('run-file bindings for the page', () => {
  it(
    'describes a run file, replays its champion, and opens a genome file',
    () => {
      const text = nativeRun(10);
      const run = JSON.parse(text) as Run;
      const d = JSON.parse(describeRunFile(text)) as Record<string, unknown>;
      expect(d).toMatchObject({
        taskName: TASK,
        generation: 10,
        seed: SEED,
        populationSize: 12,
        neatOverrides: OVERRIDES,
        canContinue: true,
        version: 2,
      });
      expect(d.bestFitness).toBe(run.champion.fitness);
      expect(JSON.parse(d.taskJson as string)).toMatchObject({ name: TASK });
      const shared = SharedCreature.fromRunFile(text);
      expect(shared.hasStoredFitness).toBe(true);
      expect(shared.fitnessMatches).toBe(true);
      expect(bits(shared.recomputedFitness)).toBe(bits(run.champion.fitness));
      expect(shared.verdict).toContain('bit for bit');
      shared.free();
      const seed = (run.statistics[run.champion.generation] as unknown as { evaluation_seed: number }).evaluation_seed;
      const genome = SharedCreature.fromGenome(JSON.stringify(run.champion.genome), taskJson, creatureJson, seed);
      expect(genome.hasStoredFitness).toBe(false);
      expect(genome.fitnessMatches).toBe(false);
      expect(Number.isNaN(genome.storedFitness)).toBe(true);
      expect(genome.verdict).toContain('stores no fitness');
      expect(bits(genome.recomputedFitness)).toBe(bits(run.champion.fitness));
      genome.free();
    },
    TEST_TIMEOUT_MS,
  );

  it(
    'says why a version 1 file cannot continue and where a broken file is wrong',
    () => {
      const run = JSON.parse(nativeRun(10)) as Run;
      delete run.resume;
      run.version = 1;
      const v1 = JSON.stringify(run, null, 2);
      const d = JSON.parse(describeRunFile(v1)) as { canContinue: boolean; cannotContinueReason: string };
      expect(d.canContinue).toBe(false);
      expect(d.cannotContinueReason).toContain('version 1');
      expect(() => SimEnvironment.fromRunFile(v1)).toThrow(/version 1 run file/);
      const shared = SharedCreature.fromRunFile(v1);
      expect(shared.fitnessMatches).toBe(true);
      shared.free();
      expect(() => SimEnvironment.fromRunFile('{"format": "creature-farm/run", "version": 2,')).toThrow(
        /run\.json:\d+:\d+/,
      );
      const tampered = v1.replace('"version": 1', '"version": 2');
      expect(() => describeRunFile(tampered)).toThrow(/needs `resume`/);
    },
    TEST_TIMEOUT_MS,
  );
});
