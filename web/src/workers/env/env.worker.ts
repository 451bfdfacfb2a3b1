/**
 * An evolution environment worker, one per environment (tab): start-up (the
 * WASM instance, the `SimEnvironment` from the task files, seed, NEAT
 * overrides and evaluator) and the message loop that hands the page's
 * commands to the `Environment` (`environment.ts`). Messages are in
 * `protocol/env.ts`.
 */
import { isMainToEnv, type EnvInit, type EnvToMain } from '../../protocol/env';
import { parseDiagnosticsJson } from '../diagnostics-json';
import { instantiate, SimEnvironment } from '../sim-binding';
import { describeFailure } from '../worker-kit';
import { Environment } from './environment';
import {
  answerExport,
  answerRunFile,
  answerShare,
  environmentFromLink,
  environmentFromRunFile,
  postCheckpoint,
} from './take-home';

declare const self: DedicatedWorkerGlobalScope;

function post(msg: EnvToMain, transfer: Transferable[] = []): void {
  self.postMessage(msg, transfer);
}

// ------------------------------------------------------------ message loop

let environment: Environment | null = null;
/** The engine and its start settings, for Share and Export (`take-home.ts`). */
let sim: { env: SimEnvironment; init: EnvInit } | null = null;
let envId = 0;
let dead = false;

function reportFatal(during: string, err: unknown): void {
  dead = true;
  const d = describeFailure(err);
  post({ type: 'env/error', envId, during, message: d.message, fatal: true });
}

async function boot(given: EnvInit): Promise<void> {
  let init = given;
  envId = init.envId;
  try {
    await instantiate(init.module);
  } catch (err) {
    reportFatal('loading the WASM module', err);
    return;
  }
  let env: SimEnvironment;
  let frames: number;
  let dtSeconds: number;
  try {
    if (init.restore) env = SimEnvironment.restore(init.restore, init.task.taskJson, init.task.creatureJson);
    else if (init.runFile) {
      const r = environmentFromRunFile(init, init.runFile);
      env = r.env;
      init = r.init;
      post({ type: 'env/run-opened', envId: init.envId, run: r.opened });
    } else if (init.from) env = environmentFromLink(init, init.from);
    else env = new SimEnvironment(init.task.taskJson, init.task.creatureJson, init.seed, init.neatOverridesJson);
    // The episode's timing is the loaded task's (Rust's), not re-read here.
    frames = env.frames();
    dtSeconds = env.dtSeconds();
    const diagnostics = parseDiagnosticsJson(env.setEvaluator(init.evaluator));
    if (diagnostics.length > 0) {
      const d = diagnostics[0];
      throw new Error(`the evaluator does not compile: ${d ? `${d.line}:${d.column} ${d.message}` : ''}`);
    }
  } catch (err) {
    // The files or settings were refused: nothing to run, the page says why.
    reportFatal(
      `${init.restore ? 'restoring' : init.runFile ? 'opening the run file of' : 'creating'} the ${init.task.name} environment`,
      err,
    );
    return;
  }
  const made = env;
  environment = new Environment(made, init, post, frames, dtSeconds, () => postCheckpoint(made, init.envId, post));
  sim = { env, init };
  try {
    await environment.start();
  } catch (err) {
    reportFatal('starting the environment', err);
  }
}

self.onmessage = (event: MessageEvent<unknown>) => {
  const msg = event.data;
  if (dead) return;
  if (!isMainToEnv(msg)) {
    post({
      type: 'env/error',
      envId,
      during: 'reading a message',
      message: `unknown message: ${JSON.stringify(msg)?.slice(0, 200)}`,
      fatal: false,
    });
    return;
  }
  if (msg.type === 'env/init') {
    if (environment) return;
    void boot(msg.init);
    return;
  }
  const e = environment;
  if (!e) return;
  try {
    switch (msg.type) {
      case 'env/run':
        e.run();
        break;
      case 'env/pause':
        e.pause();
        break;
      case 'env/step':
        e.step();
        break;
      case 'env/mode':
        e.setMode(msg.mode);
        break;
      case 'env/evaluator':
        e.setEvaluator(msg.source);
        break;
      case 'env/neat':
        e.setNeat(msg.overridesJson);
        break;
      case 'env/view':
        e.setVisible(msg.visible);
        break;
      case 'env/helpers':
        e.setActiveHelpers(msg.active);
        break;
      case 'env/share':
        if (sim) answerShare(sim.env, sim.init, post, msg.requestId, msg.taskBuiltin, msg.creatureBuiltin);
        break;
      case 'env/export':
        if (sim) answerExport(sim.env, sim.init, post, msg.requestId, msg.fps, msg.model, msg.clip);
        break;
      case 'env/run-file':
        if (sim) answerRunFile(sim.env, sim.init, post, msg.requestId);
        break;
    }
  } catch (err) {
    const d = describeFailure(err);
    if (d.fatal) {
      e.dispose();
      dead = true;
    }
    post({ type: 'env/error', envId, during: msg.type, message: d.message, fatal: d.fatal });
  }
};
