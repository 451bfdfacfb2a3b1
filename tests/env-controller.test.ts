import { describe, expect, it } from 'vitest';
import { EnvController, type EnvEvent, type EnvSettings } from '../web/src/farm/env-controller';
import type { EnvInit, EnvToMain, MainToEnv } from '../web/src/protocol/env';

const TASK = JSON.stringify({ name: 'fake', creature: 'blob', population: 10, episode_seconds: 5, evaluator: 'x' });
const SHAPES = JSON.stringify([{ name: 'body', type: 'sphere', radius: 0.15, colour: '#8c9bab' }]);

function settings(): EnvSettings {
  return {
    files: {
      id: 'fake',
      builtin: true,
      taskJson: TASK,
      creatureJson: '{"creature":1}',
      defaults: {
        name: 'fake',
        description: '',
        creature: 'blob',
        episodeSeconds: 5,
        population: 10,
        evaluator: 'x',
        neat: {},
        solvedDescription: '',
        group: 'paper',
        travels: false,
      } as unknown as EnvSettings['files']['defaults'],
    },
    seed: 7,
    task: { population: 10, episodeSeconds: 5 },
    neat: {},
    evaluator: 'evaluator 0',
    helpers: 1,
    mode: 'turbo',
    fromLink: '',
    resume: null,
    runFile: null,
  };
}

/** A controller on a fake worker connection: what it sent, what it notified, and a way to answer. */
function makeController() {
  const sent: MainToEnv[] = [];
  const events: EnvEvent[] = [];
  const inits: EnvInit[] = [];
  let receive: (msg: EnvToMain) => void = () => {};
  let terminated = 0;
  const env = new EnvController(
    3,
    settings(),
    {} as WebAssembly.Module,
    (_, what) => events.push(what),
    (init, onMessage) => {
      inits.push(init);
      receive = onMessage;
      return { send: (msg: MainToEnv) => void sent.push(msg), terminate: () => void (terminated += 1) };
    },
  );
  return { env, sent, events, inits, reply: (msg: EnvToMain) => receive(msg), terminated: () => terminated };
}

const ready = (generation = 0): EnvToMain => ({
  type: 'env/ready',
  envId: 3,
  info: {
    populationSize: 10,
    partShapesJson: SHAPES,
    worldShapesJson: '[]',
    dtSeconds: 1 / 60,
    helpers: 1,
    generation,
  },
});

describe('the environment controller', () => {
  it('starts a worker from its settings and reads its shapes when it is ready', () => {
    const { env, inits, events, reply, sent } = makeController();
    env.start(true);
    expect(inits[0]).toMatchObject({
      envId: 3,
      seed: 7,
      evaluator: 'evaluator 0',
      helpers: 1,
      mode: 'turbo',
      visible: true,
      from: null,
      restore: null,
      runFile: null,
    });
    expect(inits[0]?.task).toEqual({ name: 'fake', taskJson: TASK, creatureJson: '{"creature":1}' });
    expect(env.model.status).toBe('loading');
    reply(ready());
    expect(events).toEqual(['status', 'ready']);
    expect(env.snapshot.shapes).toEqual([{ name: 'body', colour: '#8c9bab', kind: 'sphere', radius: 0.15 }]);
    expect(env.snapshot.world).toEqual([]);
    // Shown: the worker is told so once it is ready.
    expect(sent).toEqual([{ type: 'env/view', visible: true }]);
  });

  it('sends commands and takes the worker state and reports into its model', () => {
    const { env, sent, events, reply } = makeController();
    env.start(false);
    reply(ready());
    env.run();
    env.setMode('watch');
    env.setActiveHelpers(1);
    env.setActiveHelpers(1);
    expect(sent).toEqual([
      { type: 'env/run' },
      { type: 'env/mode', mode: 'watch' },
      { type: 'env/helpers', active: 1 },
    ]);
    expect(env.settings.mode).toBe('watch');
    reply({ type: 'env/state', envId: 3, running: true, mode: 'watch', generation: 0, finishing: false });
    expect(env.model.status).toBe('running');
    reply({ type: 'env/poses', envId: 3, poses: new Float32Array(7) });
    expect(env.snapshot.posesReceived).toBe(1);
    expect(events.slice(-2)).toEqual(['status', 'poses']);
  });

  it('applies an evaluator once the worker accepted it, and before start keeps it for the next one', () => {
    const { env, sent, reply } = makeController();
    env.noteDraft('before start', []);
    expect(env.settings.evaluator).toBe('before start');
    env.start(false);
    reply(ready());
    env.applyEvaluator('evaluator 1');
    expect(sent.at(-1)).toEqual({ type: 'env/evaluator', source: 'evaluator 1' });
    expect(env.settings.evaluator).toBe('before start');
    reply({ type: 'env/evaluator-result', envId: 3, source: 'evaluator 1', diagnostics: [], fromGeneration: 4 });
    expect(env.settings.evaluator).toBe('evaluator 1');
    expect(env.model.evaluatorInForce).toBe('evaluator 1');
    expect(env.model.evaluatorFrom).toBe(4);
  });

  it('answers Share from the worker and rejects what is pending when stopped', async () => {
    const { env, sent, reply } = makeController();
    env.start(false);
    reply(ready());
    const shared = env.share();
    const asked = sent.at(-1);
    // Unchanged built-in files: the link names them.
    expect(asked).toMatchObject({ type: 'env/share', taskBuiltin: 'fake', creatureBuiltin: 'blob' });
    const requestId = asked?.type === 'env/share' ? asked.requestId : -1;
    // An answer to another request changes nothing.
    reply({
      type: 'env/share-result',
      envId: 3,
      requestId: requestId + 100,
      payload: 'other',
      generation: 1,
      error: '',
    });
    reply({ type: 'env/share-result', envId: 3, requestId, payload: 'LINK', generation: 2, error: '' });
    await expect(shared).resolves.toEqual({ value: 'LINK', generation: 2 });
    const refused = env.runFile();
    const id = sent.at(-1)?.type === 'env/run-file' ? (sent.at(-1) as { requestId: number }).requestId : -1;
    reply({
      type: 'env/run-file-result',
      envId: 3,
      requestId: id,
      text: '',
      generation: 0,
      error: 'no generation yet',
    });
    await expect(refused).rejects.toThrow('no generation yet');
    const pending = env.share();
    env.stop();
    await expect(pending).rejects.toThrow('the environment was stopped');
    await expect(env.share()).rejects.toThrow('the environment is not running');
  });

  it('stops the worker on a fatal error and keeps what the model showed', () => {
    const { env, events, reply, terminated } = makeController();
    env.start(false);
    reply(ready());
    reply({ type: 'env/error', envId: 3, during: 'evaluating generation 2', message: 'unreachable', fatal: true });
    expect(terminated()).toBe(1);
    expect(env.model.status).toBe('failed');
    expect(events.at(-1)).toBe('error');
    // Not running any more: commands go nowhere, and an evaluator waits for the next start.
    env.applyEvaluator('later');
    expect(env.model.evaluatorDraft).toBe('later');
  });

  it('changes its settings only by command, for the next start, clamped to their ranges', () => {
    const { env, inits } = makeController();
    const before = env.settings;
    env.setSeed(-5);
    env.setTaskOverrides({ population: 100_000, episodeSeconds: 7 });
    env.setHelpers(2.6);
    // A new settings object each time: a holder of the old one sees no change.
    expect(before.seed).toBe(7);
    expect(env.settings.seed).toBe(0);
    expect(env.settings.task.population).toBeLessThan(100_000);
    expect(env.settings.task.episodeSeconds).toBe(7);
    expect(env.settings.helpers).toBe(3);
    env.setSeed(2 ** 40);
    expect(env.settings.seed).toBe(0xffff_ffff);
    env.useSettings({ ...env.settings, seed: 11 });
    env.start(false);
    expect(inits[0]).toMatchObject({ seed: 11, helpers: 3 });
  });

  it('hands the latest poses over once, and starts every run with an empty snapshot', () => {
    const { env, reply } = makeController();
    env.start(false);
    reply(ready());
    const poses = new Float32Array(7);
    reply({ type: 'env/poses', envId: 3, poses });
    reply({ type: 'env/neat-result', envId: 3, error: '', fromGeneration: 2 });
    const shown = env.snapshot;
    expect(env.takePoses()).toBe(poses);
    expect(env.takePoses()).toBeNull();
    // A snapshot already read does not change under its reader.
    expect(shown.poses).toBe(poses);
    expect(env.snapshot.neatStatus).toEqual({ error: '', fromGeneration: 2 });
    const runId = env.snapshot.runId;
    env.start(false);
    expect(env.snapshot).toMatchObject({ shapes: null, poses: null, posesReceived: 0, neatStatus: null, replay: null });
    expect(env.snapshot.runId).not.toBe(runId);
  });
});
