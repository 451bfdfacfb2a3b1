/**
 * What leaves an environment worker for good (issue 9, "Take it home"):
 * the share-link payload and the `.glb` animation of the last evaluated
 * generation's champion, both written by Rust (`shareLink`,
 * `exportAnimation`), and the checkpoint the page saves after every
 * generation (resume after reload). Kept apart from `environment.ts`, which runs the
 * generations; a refusal becomes the answer's `error`, a trap is thrown on
 * so the worker reports it as fatal.
 */
import type { EnvInit, EnvToMain, ExportFps, FromLink } from '../../protocol/env';
import { EXPORT_TOLERANCE } from '../../protocol/env';
import { describeShareLink, SharedCreature, SimEnvironment } from '../sim-binding';
import { describeFailure } from '../worker-kit';

type Post = (msg: EnvToMain, transfer?: Transferable[]) => void;

/** The generation whose champion is shared (the last evaluated one). */
function lastEvaluated(env: SimEnvironment): number {
  return Math.max(0, env.generation() - 1);
}

/** Answers `env/share`. */
export function answerShare(env: SimEnvironment, init: EnvInit, post: Post, requestId: number, taskBuiltin: string, creatureBuiltin: string): void {
  let payload = '';
  let error = '';
  try {
    payload = env.shareLink(init.task.taskJson, init.task.creatureJson, taskBuiltin, creatureBuiltin);
  } catch (err) {
    const d = describeFailure(err);
    if (d.fatal) throw err;
    error = d.message;
  }
  post({ type: 'env/share-result', envId: init.envId, requestId, payload, generation: lastEvaluated(env), error });
}

/** Answers `env/export` (the bytes are transferred). */
export function answerExport(env: SimEnvironment, init: EnvInit, post: Post, requestId: number, fps: ExportFps): void {
  let bytes: Uint8Array = new Uint8Array(0);
  let error = '';
  try {
    bytes = env.exportAnimation(fps, EXPORT_TOLERANCE.mm, EXPORT_TOLERANCE.deg);
  } catch (err) {
    const d = describeFailure(err);
    if (d.fatal) throw err;
    error = d.message;
  }
  post({ type: 'env/export-result', envId: init.envId, requestId, bytes, generation: lastEvaluated(env), error }, [bytes.buffer]);
}

/**
 * Posts the run's checkpoint (the bytes are transferred). A refusal is said
 * in `error` and evolution goes on; a trap is thrown on.
 */
export function postCheckpoint(env: SimEnvironment, envId: number, post: Post): void {
  let bytes: Uint8Array = new Uint8Array(0);
  let error = '';
  try {
    bytes = env.checkpoint();
  } catch (err) {
    const d = describeFailure(err);
    if (d.fatal) throw err;
    error = d.message;
  }
  post({ type: 'env/checkpoint', envId, generation: env.generation(), bytes, error }, [bytes.buffer]);
}

/**
 * *Evolve from this*: a new environment whose first population is the
 * shared champion and mutated copies of it. The link is opened as the play
 * page opens it (`SharedCreature`, one recorded episode) to get the genome
 * bytes; the run then uses the farm's task texts (with its overrides).
 */
export function environmentFromLink(init: EnvInit, from: FromLink): SimEnvironment {
  const described = JSON.parse(describeShareLink(from.payload)) as { task?: { builtin?: string }; creature?: { builtin?: string } };
  const shared = new SharedCreature(
    from.payload,
    described.task?.builtin ? from.builtinTaskJson : '',
    described.creature?.builtin ? from.builtinCreatureJson : '',
  );
  try {
    return SimEnvironment.fromChampion(init.task.taskJson, init.task.creatureJson, shared.championBytes(), init.seed, init.neatOverridesJson);
  } finally {
    shared.free();
  }
}
