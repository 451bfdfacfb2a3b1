/**
 * An evaluator accepted while a generation's genomes are being handed out
 * must not switch the environment in the middle of that generation: the
 * helpers score the whole generation with the evaluator in force when it
 * began (`beginGeneration`), and the champion's replay must be recorded with
 * that same one. Checked against the WASM build in Node with an evaluator
 * whose `end if` cuts episodes short, so which one recorded the replay shows
 * in the number of frames. Needs `npm run build:wasm`.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import init, { SimEnvironment, SimEvaluator } from '../web/src/wasm/pkg/creature_farm.js';

const creatures = (file: string): string =>
  readFileSync(fileURLToPath(new URL(`../web/public/creatures/${file}`, import.meta.url)), 'utf8');

const TASK = creatures('quadbot-stand.task.json');
const CREATURE = creatures('quadbot.creature.json');
/** Ends every episode after half a second (the task's own runs 5 s). */
const SHORT = 'fitness += body.y\nend if time > 0.5';
const POP = 6;

beforeAll(async () => {
  const wasmPath = fileURLToPath(new URL('../web/src/wasm/pkg/creature_farm_bg.wasm', import.meta.url));
  await init({ module_or_path: readFileSync(wasmPath) });
});

/** Frames of the recorded champion replay (poses are frames × parts × 7 floats). */
function replayFrames(env: SimEnvironment): number {
  return env.recordChampion().length / (env.partCount() * 7);
}

/**
 * Evaluates the current generation in two chunks the way the worker does
 * (`beginGeneration` first; the helper gets the evaluator in force only when
 * it changed), with `between` called after the first chunk. Returns the
 * source `beginGeneration` said was in force.
 */
function evaluateInChunks(
  env: SimEnvironment,
  helper: SimEvaluator,
  held: { source: string },
  between: () => void,
): string {
  const source = env.beginGeneration();
  if (source !== held.source) {
    helper.setEvaluator(source);
    held.source = source;
  }
  const seed = env.evaluationSeed();
  const first = helper.evaluate(env.genomesBinary(0, POP / 2), seed);
  between();
  const second = helper.evaluate(env.genomesBinary(POP / 2, POP), seed);
  const fitness = new Float64Array([...first.fitness, ...second.fitness]);
  const flags = new Uint8Array([...first.flags, ...second.flags]);
  first.free();
  second.free();
  env.advance(fitness, flags, POP * env.frames());
  return source;
}

describe('evaluator switch at the generation boundary', () => {
  it('an evaluator accepted mid-generation applies from the next beginGeneration, replays included', () => {
    const env = new SimEnvironment(TASK, CREATURE, 5, `{"population_size": ${POP}}`);
    const taskEvaluator = (JSON.parse(TASK) as { evaluator: string }).evaluator;
    const helper = new SimEvaluator(TASK, CREATURE, taskEvaluator);
    const held = { source: taskEvaluator };
    const first = evaluateInChunks(env, helper, held, () => {
      expect(env.setEvaluator(SHORT)).toBe('[]');
    });
    // Generation 0 was scored by the task's evaluator: its replay runs the full 5 s.
    expect(first).toBe(taskEvaluator);
    const full = replayFrames(env);
    expect(full).toBeGreaterThan(250);

    const second = evaluateInChunks(env, helper, held, () => {});
    // Generation 1 began with the new evaluator in force: its replay ends after 0.5 s.
    expect(second).toBe(SHORT);
    const short = replayFrames(env);
    expect(short).toBeLessThan(full / 4);
    // And it stays in force (no switch back) until another is accepted.
    expect(env.beginGeneration()).toBe(SHORT);
    env.free();
    helper.free();
  });

  it('a helper refuses a source that does not compile with an Error and keeps its evaluator', () => {
    const env = new SimEnvironment(TASK, CREATURE, 5, `{"population_size": ${POP}}`);
    const helper = new SimEvaluator(TASK, CREATURE, SHORT);
    const before = helper.evaluate(env.genomesBinary(0, POP), env.evaluationSeed());
    expect(() => helper.setEvaluator('fitness += bodyy.y')).toThrow(Error);
    expect(() => helper.setEvaluator('fitness += bodyy.y')).toThrow(/bodyy/);
    const after = helper.evaluate(env.genomesBinary(0, POP), env.evaluationSeed());
    expect([...after.fitness]).toEqual([...before.fitness]);
    before.free();
    after.free();
    env.free();
    helper.free();
  });
});
