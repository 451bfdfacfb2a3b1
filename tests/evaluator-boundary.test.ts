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

/** Evaluates the current generation in two chunks the way the worker does, with `between` called after the first. */
function evaluateInChunks(env: SimEnvironment, helper: SimEvaluator, between: () => void): void {
  env.beginGeneration();
  const seed = env.evaluationSeed();
  const first = helper.evaluate(env.genomesBinary(0, POP / 2), seed);
  const firstFlags = helper.lastFlags();
  between();
  const second = helper.evaluate(env.genomesBinary(POP / 2, POP), seed);
  const secondFlags = helper.lastFlags();
  const fitness = new Float64Array([...first, ...second]);
  const flags = new Uint8Array([...firstFlags, ...secondFlags]);
  env.advance(fitness, flags);
}

describe('evaluator switch at the generation boundary', () => {
  it('an evaluator accepted mid-generation applies from the next beginGeneration, replays included', () => {
    const env = new SimEnvironment(TASK, CREATURE, 5, `{"population_size": ${POP}}`);
    const oldHelper = new SimEvaluator(TASK, CREATURE, '');
    evaluateInChunks(env, oldHelper, () => {
      expect(env.setEvaluator(SHORT)).toBe('[]');
    });
    // Generation 0 was scored by the task's evaluator: its replay runs the full 5 s.
    const full = replayFrames(env);
    expect(full).toBeGreaterThan(250);

    const newHelper = new SimEvaluator(TASK, CREATURE, SHORT);
    evaluateInChunks(env, newHelper, () => {});
    // Generation 1 began with the new evaluator in force: its replay ends after 0.5 s.
    const short = replayFrames(env);
    expect(short).toBeLessThan(full / 4);
    env.free();
    oldHelper.free();
    newHelper.free();
  });
});
