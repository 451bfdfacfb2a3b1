/**
 * The WASM API the workers use (docs/playground-design.md), checked against
 * the build in Node: the
 * episode's timing comes from the loaded task, the environment evaluates its
 * own genomes with `evaluateRange` (the same bits a helper gets), `advance`
 * returns the report in the shape `sim-stats.ts` checks strictly, errors are
 * thrown `Error`s with the engine's message, watch mode copies poses only
 * when asked, and a Rust panic reaches the page's error text through the
 * panic hook and `PanicCapture`. Needs `npm run build:wasm`.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import init, { panicForTests, SimEnvironment, SimEvaluator } from '../web/src/wasm/pkg/creature_farm.js';
import { parseSimGenerationStats } from '../web/src/workers/env/sim-stats';
import { describeWasmError, isWasmTrap, PanicCapture } from '../web/src/workers/wasm-errors';

const creatures = (file: string): string =>
  readFileSync(fileURLToPath(new URL(`../web/public/creatures/${file}`, import.meta.url)), 'utf8');

const QUAD_TASK = creatures('quadbot-stand.task.json');
const QUAD = creatures('quadbot.creature.json');
const POP = 6;
const OVERRIDES = `{"population_size": ${POP}}`;
/** Floats per part in a pose: position and unit quaternion. */
const POSE_FLOATS = 7;

/** Wraps console.error before the module installs its panic hook, as the workers do. */
const panics = new PanicCapture(console);

beforeAll(async () => {
  const wasmPath = fileURLToPath(new URL('../web/src/wasm/pkg/creature_farm_bg.wasm', import.meta.url));
  await init({ module_or_path: readFileSync(wasmPath) });
});

describe('the environment API', () => {
  it('gives the episode timing of the loaded task', () => {
    const quad = new SimEnvironment(QUAD_TASK, QUAD, 1, OVERRIDES);
    // quadbot-stand: 5 s at the default 1/60 s step, as the task file gives it
    // (f64, so frames × dt is the episode; the physics steps with its f32).
    expect(quad.dtSeconds()).toBe(1 / 60);
    expect(quad.frames()).toBe(300);
    quad.free();
    const spiderTask = creatures('spider-walk.task.json');
    const spiderFile = JSON.parse(spiderTask) as { creature: string; episode_seconds: number; dt_seconds: number };
    const spider = new SimEnvironment(spiderTask, creatures(`${spiderFile.creature}.creature.json`), 1, OVERRIDES);
    expect(spider.dtSeconds()).toBe(spiderFile.dt_seconds);
    expect(spider.frames()).toBe(Math.round(spiderFile.episode_seconds / spiderFile.dt_seconds));
    spider.free();
  });

  it('evaluates its own genomes in ranges, bit for bit as a helper does', () => {
    const env = new SimEnvironment(QUAD_TASK, QUAD, 4, OVERRIDES);
    const source = env.beginGeneration();
    const helper = new SimEvaluator(QUAD_TASK, QUAD, source);
    const seed = env.evaluationSeed();
    const whole = helper.evaluate(env.genomesBinary(0, POP), seed);
    const a = env.evaluateRange(0, 2);
    const b = env.evaluateRange(2, POP);
    expect(a.fitness).toBeInstanceOf(Float64Array);
    expect(a.flags).toBeInstanceOf(Uint8Array);
    expect([a.fitness.length, a.flags.length, b.fitness.length]).toEqual([2, 2, POP - 2]);
    expect([...a.fitness, ...b.fitness]).toEqual([...whole.fitness]);
    expect([...a.flags, ...b.flags]).toEqual([...whole.flags]);
    expect(() => env.evaluateRange(3, POP + 1)).toThrow(Error);
    expect(() => env.evaluateRange(4, 2)).toThrow(Error);
    for (const x of [a, b, whole]) x.free();
    helper.free();
    env.free();
  });

  it('advance takes the creature steps and returns the report sim-stats checks strictly', () => {
    const env = new SimEnvironment(QUAD_TASK, QUAD, 4, OVERRIDES);
    env.beginGeneration();
    const batch = env.evaluateRange(0, POP);
    const steps = 1234;
    const report = parseSimGenerationStats(env.advance(batch.fitness, batch.flags, steps));
    batch.free();
    expect(report.generation).toBe(0);
    expect(report.creatureSteps).toBe(steps);
    expect(report.species.reduce((n, s) => n + s.size, 0)).toBe(POP);
    expect(report.evaluations).toBe(POP);
    expect(report.championIndex).toBeLessThan(POP);
    expect(report.championSolved === true || report.firstSolvedGeneration === null).toBe(true);
    expect(env.generation()).toBe(1);
    env.free();
  });

  it('throws an Error with the engine’s message for refused NEAT overrides, and accepts good ones', () => {
    const env = new SimEnvironment(QUAD_TASK, QUAD, 4, OVERRIDES);
    expect(() => env.setNeatOverrides('{"population_size": 1}')).toThrow(Error);
    expect(() => env.setNeatOverrides('{"population_size": 1}')).toThrow(/population_size/);
    expect(() => env.setNeatOverrides('{"no_such_setting": 1}')).toThrow(/no_such_setting/);
    // The overrides replace the last ones (on top of the task's config), population included.
    expect(env.setNeatOverrides(`{"population_size": ${POP}, "add_node_prob": 0.1}`)).toBeUndefined();
    // Diagnostics are data, not errors.
    expect(env.setEvaluator('fitness += body.y')).toBe('[]');
    expect(JSON.parse(env.setEvaluator('fitness += bodyy.y')) as unknown[]).toHaveLength(1);
    env.free();
  });

  it('steps watch mode without copying poses, and copies them all when asked', () => {
    const env = new SimEnvironment(QUAD_TASK, QUAD, 4, OVERRIDES);
    const perCreature = env.partCount() * POSE_FLOATS;
    env.beginGeneration();
    env.watchBegin();
    const rest = env.watchPoses();
    expect(rest.length).toBe(POP * perCreature);
    expect(env.watchStep(5)).toBeUndefined();
    expect(env.watchFrame()).toBe(5);
    const moved = env.watchPoses();
    expect(moved.length).toBe(POP * perCreature);
    expect([...moved]).not.toEqual([...rest]);
    env.free();
  });
});

describe('a Rust panic', () => {
  it('traps, and the panic hook’s console.error carries its message to the described error', () => {
    panics.take();
    let caught: unknown = null;
    try {
      panicForTests();
    } catch (err) {
      caught = err;
    }
    expect(isWasmTrap(caught)).toBe(true);
    const d = describeWasmError(caught, panics.take());
    expect(d.fatal).toBe(true);
    expect(d.message).toMatch(/^Rust panic: .*panic requested by a test/s);
  });
});
