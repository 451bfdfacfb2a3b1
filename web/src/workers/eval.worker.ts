/**
 * A helper evaluation worker: its own WASM instance with the environment's
 * task loaded (`SimEvaluator`), evaluating the contiguous genome chunks the
 * environment worker sends and returning one fitness (and flag byte) per
 * genome, in chunk order. It holds no population; evaluation is pure, so
 * the environment's results do not depend on how many helpers it has. The
 * environment sends the evaluator in force whenever it changes (it is Rust's
 * `beginGeneration` that says which one is). Messages are `EnvToHelper` /
 * `HelperToEnv` in `protocol/helper.ts`.
 */
import { isEnvToHelper, type HelperToEnv } from '../protocol/helper';
import { instantiate, SimEvaluator } from './sim-binding';
import { describeFailure } from './worker-kit';

declare const self: DedicatedWorkerGlobalScope;

let evaluator: SimEvaluator | null = null;
/** Set after a WASM trap: the instance must not run again. */
let poisoned = false;

function post(msg: HelperToEnv, transfer: Transferable[] = []): void {
  self.postMessage(msg, transfer);
}

function fail(job: number | null, during: string, err: unknown): void {
  const d = describeFailure(err);
  if (d.fatal) poisoned = true;
  post({ type: 'helper/error', job, during, message: d.message, fatal: d.fatal });
}

self.onmessage = async (event: MessageEvent<unknown>) => {
  const msg = event.data;
  if (poisoned) {
    post({
      type: 'helper/error',
      job: null,
      during: 'handling a message',
      message: 'this helper hit a WASM trap earlier and must be restarted',
      fatal: true,
    });
    return;
  }
  if (!isEnvToHelper(msg)) {
    post({
      type: 'helper/error',
      job: null,
      during: 'reading a message',
      message: `unknown message: ${JSON.stringify(msg)?.slice(0, 200)}`,
      fatal: false,
    });
    return;
  }
  switch (msg.type) {
    case 'helper/init':
      try {
        await instantiate(msg.module);
        evaluator = new SimEvaluator(msg.taskJson, msg.creatureJson, msg.evaluator);
        post({ type: 'helper/ready', index: msg.index });
      } catch (err) {
        // Without its evaluator the helper is useless: the environment replaces it.
        const d = describeFailure(err);
        poisoned = true;
        post({ type: 'helper/error', job: null, during: 'starting a helper worker', message: d.message, fatal: true });
      }
      break;
    case 'helper/evaluator':
      try {
        if (!evaluator) throw new Error('helper: evaluator update before init');
        // Replaces the program without reloading the task; a refused source keeps the last one.
        evaluator.setEvaluator(msg.source);
      } catch (err) {
        fail(null, 'loading the new evaluator in a helper', err);
      }
      break;
    case 'helper/evaluate': {
      if (!evaluator) {
        post({
          type: 'helper/error',
          job: msg.job,
          during: 'evaluating',
          message: 'helper not initialised',
          fatal: false,
        });
        return;
      }
      const t0 = performance.now();
      try {
        const batch = evaluator.evaluate(msg.genomes, msg.seed);
        let fitness: Float64Array;
        let flags: Uint8Array;
        try {
          fitness = batch.fitness;
          flags = batch.flags;
        } finally {
          batch.free();
        }
        if (fitness.length !== msg.count || flags.length !== msg.count) {
          throw new Error(
            `the evaluator returned ${fitness.length} fitness values and ${flags.length} flags for ${msg.count} genomes`,
          );
        }
        post({ type: 'helper/result', job: msg.job, start: msg.start, fitness, flags, ms: performance.now() - t0 }, [
          fitness.buffer,
          flags.buffer,
        ]);
      } catch (err) {
        fail(msg.job, `evaluating genomes ${msg.start}–${msg.start + msg.count - 1}`, err);
      }
      break;
    }
  }
};
