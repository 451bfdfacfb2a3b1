import { describe, expect, it } from 'vitest';
import {
  isMainToWorker,
  isWorkerToMain,
  isXorRunSettings,
  MAX_GENERATIONS_LIMIT,
  type XorProgress,
} from '../web/src/protocol/xor';

const progress: XorProgress = {
  generation: 3,
  bestFitness: 3.2,
  meanFitness: 2.1,
  species: 4,
  populationSize: 150,
  shownOutputs: [0.1, 0.9, 0.8, 0.2],
  solvedAt: null,
  network: {
    nodes: [
      { id: 0, kind: 'input', activation: 'identity' },
      { id: 2, kind: 'bias', activation: 'identity' },
      { id: 3, kind: 'output', activation: 'sigmoid' },
    ],
    links: [{ from: 0, to: 3, weight: -1.5, enabled: true }],
  },
  generationsPerSecond: 250,
  history: { generations: [0, 1, 2], best: [2, 2.5, 3.2], mean: [1, 1.5, 2.1] },
};

describe('main → worker guards', () => {
  it('accepts the three commands', () => {
    expect(isMainToWorker({ type: 'xor/start', settings: { seed: 7, configJson: '{}', maxGenerations: 100 } })).toBe(
      true,
    );
    expect(isMainToWorker({ type: 'xor/pause' })).toBe(true);
    expect(isMainToWorker({ type: 'xor/resume' })).toBe(true);
  });

  it('rejects unknown types and non-objects', () => {
    expect(isMainToWorker({ type: 'xor/stop' })).toBe(false);
    expect(isMainToWorker(null)).toBe(false);
    expect(isMainToWorker('xor/pause')).toBe(false);
    expect(isMainToWorker({})).toBe(false);
  });

  it('bounds the run settings', () => {
    const ok = { seed: 0, configJson: '{}', maxGenerations: 1 };
    expect(isXorRunSettings(ok)).toBe(true);
    expect(isXorRunSettings({ ...ok, seed: 0xffff_ffff })).toBe(true);
    expect(isXorRunSettings({ ...ok, seed: 0x1_0000_0000 })).toBe(false);
    expect(isXorRunSettings({ ...ok, seed: -1 })).toBe(false);
    expect(isXorRunSettings({ ...ok, seed: 1.5 })).toBe(false);
    expect(isXorRunSettings({ ...ok, seed: Number.NaN })).toBe(false);
    expect(isXorRunSettings({ ...ok, maxGenerations: 0 })).toBe(false);
    expect(isXorRunSettings({ ...ok, maxGenerations: MAX_GENERATIONS_LIMIT + 1 })).toBe(false);
    expect(isXorRunSettings({ ...ok, configJson: 42 })).toBe(false);
    expect(isMainToWorker({ type: 'xor/start', settings: { ...ok, seed: '1' } })).toBe(false);
  });
});

describe('worker → main guards', () => {
  it('accepts well-formed messages', () => {
    expect(isWorkerToMain({ type: 'ready', configJson: '{}' })).toBe(true);
    expect(isWorkerToMain({ type: 'ready' })).toBe(false);
    expect(isWorkerToMain({ type: 'xor/progress', progress })).toBe(true);
    expect(isWorkerToMain({ type: 'xor/stopped', reason: 'solved', progress: { ...progress, solvedAt: 3 } })).toBe(
      true,
    );
    expect(isWorkerToMain({ type: 'error', during: 'advance', message: 'boom', fatal: true })).toBe(true);
    expect(isWorkerToMain({ type: 'xor/progress', progress: { ...progress, network: null } })).toBe(true);
  });

  it('rejects a bad stop reason or error fields', () => {
    expect(isWorkerToMain({ type: 'xor/stopped', reason: 'bored', progress })).toBe(false);
    expect(isWorkerToMain({ type: 'error', during: 'advance', message: 'boom' })).toBe(false);
    expect(isWorkerToMain({ type: 'error', during: 1, message: 'boom', fatal: false })).toBe(false);
  });

  it('rejects malformed progress', () => {
    expect(isWorkerToMain({ type: 'xor/progress', progress: { ...progress, generation: '3' } })).toBe(false);
    expect(isWorkerToMain({ type: 'xor/progress', progress: { ...progress, shownOutputs: ['a'] } })).toBe(false);
    const badNode = { ...progress, network: { nodes: [{ id: 0, kind: 'sensor', activation: 'x' }], links: [] } };
    expect(isWorkerToMain({ type: 'xor/progress', progress: badNode })).toBe(false);
    const ragged = { ...progress, history: { generations: [0, 1], best: [1], mean: [1, 2] } };
    expect(isWorkerToMain({ type: 'xor/progress', progress: ragged })).toBe(false);
    const { history: _, ...noHistory } = progress;
    expect(isWorkerToMain({ type: 'xor/progress', progress: noHistory })).toBe(false);
  });
});
