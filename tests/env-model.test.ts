import { describe, expect, it } from 'vitest';
import { EnvModel } from '../web/src/farm/env-model';
import type { EnvInfo, GenerationReport } from '../web/src/protocol/env';

const info: EnvInfo = {
  populationSize: 10,
  partShapesJson: '[]',
  worldShapesJson: '[]',
  dtSeconds: 1 / 60,
  helpers: 2,
  generation: 0,
};

function report(generation: number, solvedCount = 0): GenerationReport {
  return {
    generation,
    best: 1 + generation,
    mean: 0.5 + generation / 2,
    species: [
      { id: 1, size: 6, best: 1 },
      { id: 2, size: 4, best: 0.5 },
    ],
    solvedCount,
    firstSolvedGeneration: solvedCount > 0 ? 1 : null,
    evaluateMs: 500,
    busyMs: 950,
    advanceMs: 2,
    creatureSteps: 3000,
    workers: 2,
    mode: 'turbo',
  };
}

const setup = { task: 'quadbot-stand' as const, seed: 1, population: 10, episodeSeconds: 5, helpers: 2 };

describe('environment model', () => {
  it('goes loading → ready → running → paused', () => {
    const m = new EnvModel(1, setup, 'turbo', 'fitness += body.y * time');
    expect(m.status).toBe('loading');
    m.applyReady(info);
    expect(m.status).toBe('ready');
    m.applyState(true, 'turbo', 0);
    expect(m.status).toBe('running');
    m.applyState(false, 'turbo', 3);
    expect(m.status).toBe('paused');
    expect(m.generation).toBe(3);
  });

  it('says pausing while a paused turbo generation runs to its end', () => {
    const m = new EnvModel(1, setup, 'turbo', 'e');
    m.applyReady(info);
    m.applyState(true, 'turbo', 2);
    m.applyState(false, 'turbo', 2, true);
    expect(m.status).toBe('pausing');
    expect(m.applyState(false, 'turbo', 3, false)).toBe(true);
    expect(m.status).toBe('paused');
    expect(m.generation).toBe(3);
    // Only the counter moving is not a status change.
    expect(m.applyState(false, 'turbo', 4, false)).toBe(false);
    expect(m.generation).toBe(4);
    m.applyState(true, 'turbo', 3);
    expect(m.status).toBe('running');
  });

  it('records histories, the first solved generation and throughput', () => {
    const m = new EnvModel(1, setup, 'turbo', 'e');
    m.applyReady(info);
    m.applyGeneration(report(0));
    m.applyGeneration(report(1, 2));
    m.applyGeneration(report(2, 5));
    expect(m.generation).toBe(3);
    expect(m.generationsDone).toBe(3);
    expect(m.solvedAt).toBe(1);
    expect(m.fitness.snapshot().best).toEqual([1, 2, 3]);
    expect(m.species.stacked().bands).toHaveLength(2);
    expect(m.throughput).toEqual({
      evaluationsPerSecond: 20,
      creatureStepsPerSecond: 6000,
      generationSeconds: 0.502,
      workers: 2,
    });
  });

  it('keeps the last valid evaluator in force when a new one is refused', () => {
    const m = new EnvModel(1, setup, 'watch', 'fitness += body.y * time');
    m.applyEvaluatorResult(
      'fitness += bodyy.y',
      [{ line: 1, column: 12, endLine: 1, endColumn: 19, message: 'unknown name' }],
      4,
    );
    expect(m.evaluatorInForce).toBe('fitness += body.y * time');
    expect(m.evaluatorProblems).toHaveLength(1);
    m.applyEvaluatorResult('fitness += body.y', [], 5);
    expect(m.evaluatorInForce).toBe('fitness += body.y');
    expect(m.evaluatorFrom).toBe(5);
    expect(m.evaluatorProblems).toEqual([]);
  });

  it('fails for good on a fatal error only', () => {
    const m = new EnvModel(1, setup, 'watch', 'e');
    m.applyReady(info);
    m.applyError('advance', 'oops', false);
    expect(m.status).toBe('ready');
    m.applyError('advance', 'Rust panic: index out of bounds', true);
    expect(m.status).toBe('failed');
    m.applyState(true, 'watch', 1);
    expect(m.status).toBe('failed');
  });
});

function modelWith(generations: number): EnvModel {
  const m = new EnvModel(1, setup, 'turbo', 'e');
  for (let g = 0; g < generations; g += 1) m.applyGeneration(report(g, g === 2 ? 1 : 0));
  return m;
}

describe('saved run history', () => {
  it('a restored history draws the same series and numbers as the run it was saved from', () => {
    const original = modelWith(5);
    const resumed = new EnvModel(2, setup, 'turbo', 'e');
    resumed.restoreHistory(structuredClone(original.history()));
    expect(resumed.fitness.snapshot()).toEqual(original.fitness.snapshot());
    expect(resumed.species.stacked(12)).toEqual(original.species.stacked(12));
    expect(resumed.solvedAt).toBe(1);
    expect(resumed.last).toEqual(original.last);
    expect(resumed.generation).toBe(5);
    expect(resumed.generationsDone).toBe(0);
    // Continuing both gives the same series.
    for (const m of [original, resumed]) m.applyGeneration(report(5));
    expect(resumed.fitness.snapshot()).toEqual(original.fitness.snapshot());
    expect(resumed.species.stacked(12)).toEqual(original.species.stacked(12));
  });
});
