import { describe, expect, it } from 'vitest';
import {
  isChampionReplay,
  isEnvInit,
  isEnvToMain,
  isMainToEnv,
  type ChampionReplay,
  type EnvInit,
  type GenerationReport,
} from '../web/src/protocol/env';
import { isEnvToHelper, isHelperToEnv } from '../web/src/protocol/helper';
import { isLintToMain, isMainToLint } from '../web/src/protocol/lint';
import { MAX_EVALUATOR_CHARS } from '../web/src/protocol/views';

/** The smallest valid WASM module: magic and version. */
const module = new WebAssembly.Module(new Uint8Array([0x00, 0x61, 0x73, 0x6d, 0x01, 0x00, 0x00, 0x00]));

const init: EnvInit = {
  envId: 1,
  module,
  task: { name: 'quadbot-stand', taskJson: '{}', creatureJson: '{}' },
  seed: 7,
  evaluator: 'fitness += body.y * time',
  neatOverridesJson: '{}',
  helpers: 2,
  mode: 'turbo',
  visible: true,
  from: null,
  restore: null,
  runFile: null,
};

const report: GenerationReport = {
  generation: 3,
  best: 10,
  mean: Number.NaN,
  species: [{ id: 1, size: 77, best: 10 }],
  solvedCount: 0,
  firstSolvedGeneration: null,
  evaluateMs: 812.5,
  busyMs: 1600,
  advanceMs: 1.2,
  creatureSteps: 23_100,
  workers: 2,
  mode: 'turbo',
};

const replay: ChampionReplay = {
  generation: 3,
  species: 1,
  frameCount: 2,
  partCount: 3,
  poses: new Float32Array(2 * 3 * 7),
  activations: new Float32Array(2 * 4),
  activationNodes: [0, 1, 2, 3],
  network: null,
};

describe('main ↔ environment messages', () => {
  it('accepts well-formed commands', () => {
    expect(isEnvInit(init)).toBe(true);
    expect(isMainToEnv({ type: 'env/init', init })).toBe(true);
    for (const type of ['env/run', 'env/pause', 'env/step']) expect(isMainToEnv({ type })).toBe(true);
    expect(isMainToEnv({ type: 'env/mode', mode: 'watch' })).toBe(true);
    expect(isMainToEnv({ type: 'env/evaluator', source: 'fitness += 1' })).toBe(true);
    expect(isMainToEnv({ type: 'env/neat', overridesJson: '{"add_node_prob":0.1}' })).toBe(true);
    expect(isMainToEnv({ type: 'env/view', visible: false })).toBe(true);
    expect(
      isMainToEnv({ type: 'env/share', requestId: 1, taskBuiltin: 'quadbot-stand', creatureBuiltin: 'quadbot' }),
    ).toBe(true);
    expect(isMainToEnv({ type: 'env/export', requestId: 2, fps: 30 })).toBe(true);
    expect(isMainToEnv({ type: 'env/export', requestId: 2, fps: 24 })).toBe(false);
    // An imported creature's model rides along for the clip on its rig; bounded like an import.
    expect(isMainToEnv({ type: 'env/export', requestId: 2, fps: 0, model: new ArrayBuffer(8) })).toBe(true);
    expect(isMainToEnv({ type: 'env/export', requestId: 2, fps: 0, model: 'model.glb' })).toBe(false);
    expect(isMainToEnv({ type: 'env/export', requestId: 2, fps: 0, model: { byteLength: 8 } })).toBe(false);
    expect(isEnvInit({ ...init, from: { payload: 7 } })).toBe(false);
    expect(isEnvInit({ ...init, from: { payload: 'AAAA' } })).toBe(true);
    expect(isEnvInit({ ...init, restore: new Uint8Array([67, 70, 83, 69]) })).toBe(true);
    expect(isEnvInit({ ...init, restore: [67, 70, 83, 69] })).toBe(false);
    expect(isEnvInit({ ...init, restore: undefined })).toBe(false);
    expect(isEnvInit({ ...init, runFile: '{"format":"creature-farm/run"}' })).toBe(true);
    expect(isEnvInit({ ...init, runFile: 7 })).toBe(false);
    expect(
      isEnvToMain({ type: 'env/share-result', envId: 1, requestId: 1, payload: 'abc', generation: 0, error: '' }),
    ).toBe(true);
    expect(
      isEnvToMain({
        type: 'env/export-result',
        envId: 1,
        requestId: 1,
        bytes: new Uint8Array(4),
        generation: 0,
        note: 'a loop',
        error: '',
      }),
    ).toBe(true);
    expect(
      isEnvToMain({
        type: 'env/export-result',
        envId: 1,
        requestId: 1,
        bytes: new Uint8Array(4),
        generation: 0,
        error: '',
      }),
    ).toBe(false);
    expect(
      isEnvToMain({
        type: 'env/export-result',
        envId: 1,
        requestId: 1,
        bytes: [1],
        generation: 0,
        note: '',
        error: '',
      }),
    ).toBe(false);
    expect(isEnvToMain({ type: 'env/checkpoint', envId: 1, generation: 5, bytes: new Uint8Array(4), error: '' })).toBe(
      true,
    );
    expect(isEnvToMain({ type: 'env/checkpoint', envId: 1, generation: -1, bytes: new Uint8Array(4), error: '' })).toBe(
      false,
    );
    expect(isEnvToMain({ type: 'env/checkpoint', envId: 1, generation: 5, bytes: 'AAAA', error: '' })).toBe(false);
    expect(
      isEnvToMain({ type: 'env/run-file-result', envId: 1, requestId: 2, text: '{}', generation: 3, error: '' }),
    ).toBe(true);
    const opened = {
      taskJson: '{}',
      creatureJson: '{}',
      evaluator: 'e',
      neatOverrides: '',
      populationSize: 8,
      generation: 3,
      history: {
        generations: [0, 1, 2],
        best: [1, 2, 3],
        mean: [0, 1, 1],
        species: [{ generation: 0, sizes: [[1, 8]] }],
        solvedAt: null,
      },
    };
    expect(isEnvToMain({ type: 'env/run-opened', envId: 1, run: opened })).toBe(true);
    expect(
      isEnvToMain({ type: 'env/run-opened', envId: 1, run: { ...opened, history: { ...opened.history, best: [1] } } }),
    ).toBe(false);
    expect(
      isEnvToMain({
        type: 'env/run-opened',
        envId: 1,
        run: { ...opened, history: { ...opened.history, species: [{ generation: 0, sizes: [[1]] }] } },
      }),
    ).toBe(false);
    expect(isMainToEnv({ type: 'env/run-file', requestId: 1 })).toBe(true);
    expect(isMainToEnv({ type: 'env/run-file' })).toBe(false);
  });

  it('bounds what an environment starts from', () => {
    expect(isEnvInit({ ...init, module: {} })).toBe(false);
    expect(isEnvInit({ ...init, seed: 2 ** 32 })).toBe(false);
    expect(isEnvInit({ ...init, helpers: 17 })).toBe(false);
    expect(isEnvInit({ ...init, mode: 'fast' })).toBe(false);
    expect(isEnvInit({ ...init, evaluator: 'x'.repeat(MAX_EVALUATOR_CHARS + 1) })).toBe(false);
    expect(isMainToEnv({ type: 'env/evaluator', source: 5 })).toBe(false);
    expect(isMainToEnv({ type: 'env/evaluator', source: 'x'.repeat(MAX_EVALUATOR_CHARS + 1) })).toBe(false);
    expect(isMainToEnv({ type: 'env/launch' })).toBe(false);
  });

  it('accepts every environment event', () => {
    const envId = 1;
    const info = {
      populationSize: 77,
      partShapesJson: '[]',
      worldShapesJson: '[]',
      dtSeconds: 1 / 60,
      helpers: 2,
      generation: 0,
    };
    expect(isEnvToMain({ type: 'env/ready', envId, info })).toBe(true);
    expect(
      isEnvToMain({ type: 'env/state', envId, running: true, mode: 'turbo', generation: 3, finishing: false }),
    ).toBe(true);
    expect(
      isEnvToMain({ type: 'env/state', envId, running: false, mode: 'turbo', generation: 3, finishing: true }),
    ).toBe(true);
    expect(isEnvToMain({ type: 'env/state', envId, running: true, mode: 'turbo', generation: 3 })).toBe(false);
    expect(isEnvToMain({ type: 'env/progress', envId, phase: 'evaluate', done: 40, total: 77 })).toBe(true);
    expect(isEnvToMain({ type: 'env/generation', envId, report, network: null, gait: null })).toBe(true);
    const gait = {
      generation: 3,
      feet: [{ part: 'shin_fr', stepFrequencyHz: 1.2, dutyFactor: 0.6 }],
      stepFrequencyHz: 1.2,
      dutyFactor: 0.6,
      distanceM: 3.1,
      meanSpeedMS: 0.31,
      effortJ: 812.5,
      costOfTransport: 2.4,
    };
    expect(isEnvToMain({ type: 'env/generation', envId, report, network: null, gait })).toBe(true);
    expect(
      isEnvToMain({ type: 'env/generation', envId, report, network: null, gait: { ...gait, costOfTransport: null } }),
    ).toBe(true);
    expect(
      isEnvToMain({ type: 'env/generation', envId, report, network: null, gait: { ...gait, effortJ: Number.NaN } }),
    ).toBe(false);
    expect(
      isEnvToMain({
        type: 'env/generation',
        envId,
        report,
        network: null,
        gait: { ...gait, feet: [{ part: 'shin_fr' }] },
      }),
    ).toBe(false);
    expect(isEnvToMain({ type: 'env/generation', envId, report, network: null })).toBe(false);
    expect(isEnvToMain({ type: 'env/watch-begin', envId, creatures: 2, species: new Uint32Array([1, 2]) })).toBe(true);
    expect(isEnvToMain({ type: 'env/poses', envId, poses: new Float32Array(14) })).toBe(true);
    expect(isEnvToMain({ type: 'env/replay', envId, replay })).toBe(true);
    expect(
      isEnvToMain({
        type: 'env/evaluator-result',
        envId,
        source: 'fitness += 1',
        diagnostics: [{ line: 1, column: 2, endLine: 1, endColumn: 5, message: 'm' }],
        fromGeneration: 4,
      }),
    ).toBe(true);
    expect(isEnvToMain({ type: 'env/neat-result', envId, error: '', fromGeneration: 4 })).toBe(true);
    expect(isEnvToMain({ type: 'env/error', envId, during: 'advance', message: 'Rust panic: x', fatal: true })).toBe(
      true,
    );
  });

  it('rejects malformed events', () => {
    const envId = 1;
    expect(isEnvToMain({ type: 'env/state', running: true, mode: 'turbo', generation: 3 })).toBe(false);
    expect(isEnvToMain({ type: 'env/progress', envId, phase: 'evaluate', done: 80, total: 77 })).toBe(false);
    expect(
      isEnvToMain({ type: 'env/generation', envId, report: { ...report, workers: 0 }, network: null, gait: null }),
    ).toBe(false);
    expect(
      isEnvToMain({
        type: 'env/generation',
        envId,
        report: { ...report, species: [{ id: 1 }] },
        network: null,
        gait: null,
      }),
    ).toBe(false);
    expect(isEnvToMain({ type: 'env/watch-begin', envId, creatures: 3, species: new Uint32Array(2) })).toBe(false);
    expect(isEnvToMain({ type: 'env/poses', envId, poses: new Float32Array(10) })).toBe(false);
    expect(isEnvToMain({ type: 'env/evaluator-result', envId, diagnostics: [], fromGeneration: 4 })).toBe(false);
    expect(isEnvToMain({ type: 'env/poses', envId, poses: [0, 0, 0, 0, 0, 0, 1] })).toBe(false);
    expect(
      isEnvToMain({
        type: 'env/evaluator-result',
        envId,
        source: 'fitness += 1',
        diagnostics: [{ line: 2, column: 5, endLine: 1, endColumn: 1, message: 'm' }],
        fromGeneration: 4,
      }),
    ).toBe(false);
  });

  it('checks the farm at rest against its counts', () => {
    const initial = {
      type: 'env/initial',
      envId: 1,
      generation: 0,
      creatures: 2,
      species: new Uint32Array([1, 1]),
      poses: new Float32Array(2 * 3 * 7),
    };
    expect(isEnvToMain(initial)).toBe(true);
    expect(isEnvToMain({ ...initial, creatures: 0, species: new Uint32Array(0), poses: new Float32Array(0) })).toBe(
      true,
    );
    expect(isEnvToMain({ ...initial, species: new Uint32Array([1]) })).toBe(false);
    expect(isEnvToMain({ ...initial, poses: new Float32Array(2 * 3 * 7 + 7) })).toBe(false);
    expect(isEnvToMain({ ...initial, poses: new Float32Array(20) })).toBe(false);
    expect(isEnvToMain({ ...initial, poses: [0, 0, 0] })).toBe(false);
  });

  it('checks replay sizes against their counts', () => {
    expect(isChampionReplay(replay)).toBe(true);
    expect(isChampionReplay({ ...replay, poses: new Float32Array(41) })).toBe(false);
    expect(isChampionReplay({ ...replay, activations: new Float32Array(7) })).toBe(false);
    expect(isChampionReplay({ ...replay, activations: new Float32Array(0), activationNodes: [] })).toBe(true);
  });
});

describe('environment ↔ helper and page ↔ checker messages', () => {
  it('accept well-formed messages', () => {
    expect(
      isEnvToHelper({
        type: 'helper/init',
        module,
        taskJson: '{}',
        creatureJson: '{}',
        evaluator: 'fitness += 1',
        index: 0,
      }),
    ).toBe(true);
    expect(
      isEnvToHelper({ type: 'helper/evaluate', job: 1, start: 40, count: 37, genomes: new Uint8Array(10), seed: 99 }),
    ).toBe(true);
    expect(isEnvToHelper({ type: 'helper/evaluator', source: 'fitness += 2' })).toBe(true);
    expect(isHelperToEnv({ type: 'helper/ready', index: 1 })).toBe(true);
    expect(
      isHelperToEnv({
        type: 'helper/result',
        job: 1,
        start: 40,
        fitness: new Float64Array(3),
        flags: new Uint8Array(3),
        ms: 12,
      }),
    ).toBe(true);
    expect(isHelperToEnv({ type: 'helper/error', job: null, during: 'init', message: 'x', fatal: true })).toBe(true);
    expect(isMainToLint({ type: 'lint/init', module })).toBe(true);
    expect(isMainToLint({ type: 'lint/check', id: 1, source: 'x', taskJson: '{}', creatureJson: '{}' })).toBe(true);
    expect(isMainToLint({ type: 'lint/names', id: 1, taskJson: '{}', creatureJson: '{}' })).toBe(true);
    expect(isLintToMain({ type: 'lint/ready', functions: [{ name: 'abs', help: 'abs(x)' }] })).toBe(true);
    expect(isLintToMain({ type: 'lint/result', id: 1, diagnostics: [] })).toBe(true);
    expect(isLintToMain({ type: 'lint/names-result', id: 1, names: ['time', 'body.y'] })).toBe(true);
  });

  it('reject malformed ones', () => {
    expect(isEnvToHelper({ type: 'helper/evaluate', job: 1, start: 0, count: 3, genomes: [1, 2], seed: 1 })).toBe(
      false,
    );
    expect(
      isHelperToEnv({
        type: 'helper/result',
        job: 1,
        start: 0,
        fitness: new Float64Array(3),
        flags: new Uint8Array(2),
        ms: 1,
      }),
    ).toBe(false);
    expect(
      isHelperToEnv({ type: 'helper/result', job: 1, start: 0, fitness: [1, 2], flags: new Uint8Array(2), ms: 1 }),
    ).toBe(false);
    expect(isLintToMain({ type: 'lint/names-result', id: 1, names: [1] })).toBe(false);
    expect(isMainToLint({ type: 'lint/check', id: 1, source: 5, taskJson: '{}', creatureJson: '{}' })).toBe(false);
  });
});
