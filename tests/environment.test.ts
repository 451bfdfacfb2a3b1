import { describe, expect, it } from 'vitest';
import type { EnvInit, EnvToMain } from '../web/src/protocol/env';
import type { SpeedMode } from '../web/src/protocol/views';
import type { SimEnvironment } from '../web/src/workers/sim-binding';
import { Environment } from '../web/src/workers/env/environment';

const POPULATION = 4;
const FRAMES = 3;
const PARTS = 2;

/**
 * A stand-in for the engine with the same rules as Rust's: an accepted
 * evaluator comes into force at the next `beginGeneration`, `advance` moves
 * to the next generation. `trapIn` makes `evaluateRange` trap (a panic).
 */
class FakeEngine {
  gen: number;
  inForce = 'evaluator 0';
  pending: string | null = null;
  /** The evaluator each generation began with. */
  readonly began: string[] = [];
  trapIn: number | null = null;
  private watchFrames = 0;

  constructor(generation = 0) {
    this.gen = generation;
  }

  generation(): number {
    return this.gen;
  }
  populationSize(): number {
    return POPULATION;
  }
  partCount(): number {
    return PARTS;
  }
  partShapesJson(): string {
    return '[]';
  }
  worldShapesJson(): string {
    return '[]';
  }
  speciesOfGenomes(): Uint32Array {
    return new Uint32Array(POPULATION).fill(1);
  }
  evaluationSeed(): number {
    return 42;
  }
  setEvaluator(source: string): string {
    this.pending = source;
    return '[]';
  }
  setNeatOverrides(json: string): void {
    if (json.includes('bad')) throw new Error('unknown NEAT key "bad"');
  }
  beginGeneration(): string {
    if (this.pending !== null) this.inForce = this.pending;
    this.pending = null;
    this.began.push(this.inForce);
    return this.inForce;
  }
  evaluateRange(start: number, end: number): { fitness: Float64Array; flags: Uint8Array; free(): void } {
    if (this.trapIn === this.gen) throw new WebAssembly.RuntimeError('unreachable');
    const fitness = new Float64Array(end - start).map((_, i) => start + i);
    return { fitness, flags: new Uint8Array(end - start), free: () => {} };
  }
  watchBegin(): void {
    this.watchFrames = 0;
  }
  watchPoses(): Float32Array {
    return new Float32Array(POPULATION * PARTS * 7);
  }
  watchStep(n: number): void {
    this.watchFrames += n;
  }
  watchDone(): boolean {
    return this.watchFrames >= FRAMES;
  }
  watchFitness(): Float64Array {
    return new Float64Array(POPULATION).fill(1);
  }
  watchFlags(): Uint8Array {
    return new Uint8Array(POPULATION);
  }
  advance(fitness: Float64Array, _flags: Uint8Array, creatureSteps: number): string {
    const best = Math.max(...fitness);
    const report = {
      generation: this.gen,
      best,
      mean: best / 2,
      bestEver: best,
      species: [{ id: 1, size: POPULATION, best, stagnation: 0 }],
      championIndex: 0,
      championNodes: 3,
      championHidden: 0,
      championConnections: 2,
      evaluations: POPULATION,
      solvedCount: 0,
      brokenCount: 0,
      energyFlaggedCount: 0,
      championSolved: false,
      firstSolvedGeneration: null,
      evaluationSeed: 42,
      creatureSteps,
    };
    this.gen += 1;
    return JSON.stringify(report);
  }
  championJson(): string {
    // Not a network the diagram reads: the report goes out without one.
    return '{}';
  }
  championGaitJson(): string {
    throw new Error('no gait in the fake');
  }
  recordChampion(): Float32Array {
    return new Float32Array((FRAMES + 1) * PARTS * 7);
  }
  championActivations(): Float32Array {
    return new Float32Array(0);
  }
}

function makeEnvironment(opts: { mode?: SpeedMode; visible?: boolean; generation?: number } = {}): {
  engine: FakeEngine;
  env: Environment;
  sent: EnvToMain[];
} {
  const engine = new FakeEngine(opts.generation);
  const sent: EnvToMain[] = [];
  const init = {
    envId: 5,
    task: { name: 'fake', taskJson: '{}', creatureJson: '{}' },
    evaluator: 'evaluator 0',
    helpers: 0,
    mode: opts.mode ?? 'turbo',
    visible: opts.visible ?? true,
  } as unknown as EnvInit;
  const env = new Environment(engine as unknown as SimEnvironment, init, (msg) => sent.push(msg), FRAMES, 0.001);
  return { engine, env, sent };
}

/** Waits (a few milliseconds at a time) until `done()`, failing after two seconds. */
async function until(done: () => boolean): Promise<void> {
  const t0 = Date.now();
  while (!done()) {
    if (Date.now() - t0 > 2000) throw new Error('timed out');
    await new Promise((r) => setTimeout(r, 2));
  }
}

const settle = (): Promise<void> => new Promise((r) => setTimeout(r, 30));
const types = (sent: EnvToMain[]): string[] => sent.map((m) => m.type);
const generations = (sent: EnvToMain[]): number[] =>
  sent.flatMap((m) => (m.type === 'env/generation' ? [m.report.generation] : []));
const states = (sent: EnvToMain[]) =>
  sent.flatMap((m) =>
    m.type === 'env/state' ? [{ running: m.running, finishing: m.finishing, generation: m.generation }] : [],
  );

describe('the environment worker glue', () => {
  it('reports itself ready with the generation at rest, then steps one generation and stops', async () => {
    const { env, sent } = makeEnvironment();
    await env.start();
    expect(types(sent)).toEqual(['env/ready', 'env/initial', 'env/state']);
    sent.length = 0;
    env.step();
    expect(states(sent)).toEqual([{ running: false, finishing: true, generation: 0 }]);
    await until(() => generations(sent).length === 1);
    await settle();
    expect(generations(sent)).toEqual([0]);
    expect(states(sent).at(-1)).toEqual({ running: false, finishing: false, generation: 1 });
    const report = sent.find((m) => m.type === 'env/generation');
    expect(report?.type === 'env/generation' && report.report.best).toBe(POPULATION - 1);
    // Shown and in turbo: the champion's replay follows the report.
    expect(types(sent)).toContain('env/replay');
  });

  it('runs until paused, finishing the generation in flight', async () => {
    const { env, sent } = makeEnvironment();
    await env.start();
    env.run();
    await until(() => generations(sent).length >= 2);
    env.pause();
    await settle();
    const count = generations(sent).length;
    await settle();
    expect(generations(sent).length).toBe(count);
    expect(generations(sent)).toEqual([...Array(count).keys()]);
    expect(states(sent).at(-1)?.running).toBe(false);
  });

  it('puts a new evaluator in force from the next generation', async () => {
    const { engine, env, sent } = makeEnvironment();
    await env.start();
    env.step();
    // Sent while generation 0 is under way: in force from generation 1.
    env.setEvaluator('evaluator 1');
    const result = sent.find((m) => m.type === 'env/evaluator-result');
    expect(result?.type === 'env/evaluator-result' && result.fromGeneration).toBe(1);
    await until(() => generations(sent).length === 1);
    env.step();
    await until(() => generations(sent).length === 2);
    expect(engine.began).toEqual(['evaluator 0', 'evaluator 1']);
    // Between generations it applies to the next one, the one awaiting evaluation.
    env.setEvaluator('evaluator 2');
    const last = sent.filter((m) => m.type === 'env/evaluator-result').at(-1);
    expect(last?.type === 'env/evaluator-result' && last.fromGeneration).toBe(2);
  });

  it('answers a refused NEAT setting without stopping', async () => {
    const { env, sent } = makeEnvironment();
    await env.start();
    env.setNeat('{"bad":1}');
    expect(sent.at(-1)).toMatchObject({ type: 'env/neat-result', error: 'unknown NEAT key "bad"', fromGeneration: 1 });
  });

  it('reports a trap as fatal and runs nothing after it', async () => {
    const { engine, env, sent } = makeEnvironment();
    engine.trapIn = 1;
    await env.start();
    env.run();
    await until(() => sent.some((m) => m.type === 'env/error'));
    await settle();
    const error = sent.find((m) => m.type === 'env/error');
    expect(error).toMatchObject({ type: 'env/error', during: 'evaluating generation 1', fatal: true });
    expect(generations(sent)).toEqual([0]);
    // No state after a trap: the page replaces the worker.
    expect(sent.at(-1)?.type).toBe('env/error');
    const before = sent.length;
    env.run();
    env.step();
    await settle();
    expect(sent.length).toBe(before);
  });

  it('posts nothing more once disposed', async () => {
    const { env, sent } = makeEnvironment();
    await env.start();
    env.run();
    await until(() => generations(sent).length >= 1);
    env.dispose();
    const before = sent.length;
    await settle();
    expect(sent.length).toBe(before);
  });

  it('replays the champion when shown again between generations, and watches at real time', async () => {
    const hidden = makeEnvironment({ visible: false });
    await hidden.env.start();
    hidden.env.step();
    await until(() => generations(hidden.sent).length === 1);
    await settle();
    expect(types(hidden.sent)).not.toContain('env/replay');
    hidden.env.setVisible(true);
    expect(hidden.sent.at(-1)?.type).toBe('env/replay');

    const watch = makeEnvironment({ mode: 'watch' });
    await watch.env.start();
    watch.env.run();
    await until(() => generations(watch.sent).length >= 1);
    watch.env.pause();
    const t = types(watch.sent);
    expect(t.indexOf('env/watch-begin')).toBeLessThan(t.indexOf('env/poses'));
    const report = watch.sent.find((m) => m.type === 'env/generation');
    expect(report?.type === 'env/generation' && report.report.mode).toBe('watch');
    expect(report?.type === 'env/generation' && report.report.creatureSteps).toBe(POPULATION * FRAMES);
  });
});
