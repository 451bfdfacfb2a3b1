/**
 * What leaves an environment worker for good (issue 9, "Take it home"):
 * the share-link payload and the `.glb` animation of the last evaluated
 * generation's champion, both written by Rust (`shareLink`,
 * `exportAnimation`), and the checkpoint the page saves after every
 * generation (resume after reload), the run file (*Download run*) and
 * continuing one (*Open run*). Kept apart from `environment.ts`, which runs the
 * generations; a refusal becomes the answer's `error`, a trap is thrown on
 * so the worker reports it as fatal.
 */
import type { ClipChoice, EnvInit, EnvToMain, ExportFps, FromLink, OpenedRun } from '../../protocol/env';
import { EXPORT_TOLERANCE, exportNoteOf } from '../../protocol/env';
import { describeRunFile, linkChampionBytes, SimEnvironment } from '../sim-binding';
import { describeFailure } from '../worker-kit';
import { parseSimGenerationStats } from './sim-stats';

type Post = (msg: EnvToMain, transfer?: Transferable[]) => void;

/** The generation whose champion is shared (the last evaluated one). */
function lastEvaluated(env: SimEnvironment): number {
  return Math.max(0, env.generation() - 1);
}

/** Runs `make`: a refusal becomes `error` (and `empty` the value), a trap is thrown on. */
function attempt<T>(make: () => T, empty: T): { value: T; error: string } {
  try {
    return { value: make(), error: '' };
  } catch (err) {
    const d = describeFailure(err);
    if (d.fatal) throw err;
    return { value: empty, error: d.message };
  }
}

/** Answers `env/share`. */
export function answerShare(
  env: SimEnvironment,
  init: EnvInit,
  post: Post,
  requestId: number,
  taskBuiltin: string,
  creatureBuiltin: string,
): void {
  const { value: payload, error } = attempt(
    () => env.shareLink(init.task.taskJson, init.task.creatureJson, taskBuiltin, creatureBuiltin),
    '',
  );
  post({ type: 'env/share-result', envId: init.envId, requestId, payload, generation: lastEvaluated(env), error });
}

/** Answers `env/export` (the bytes are transferred): on `model`'s rig when given, else the shapes; `clip` as chosen. */
export function answerExport(
  env: SimEnvironment,
  init: EnvInit,
  post: Post,
  requestId: number,
  fps: ExportFps,
  model?: ArrayBuffer,
  clip?: ClipChoice,
): void {
  const { mm, deg } = EXPORT_TOLERANCE;
  const c = clip ? JSON.stringify(clip) : undefined;
  const { value: bytes, error } = attempt(
    () =>
      model ? env.exportRigAnimation(new Uint8Array(model), fps, mm, deg, c) : env.exportAnimation(fps, mm, deg, c),
    new Uint8Array(0),
  );
  const note = error ? '' : exportNoteOf(env.exportReport());
  post(
    { type: 'env/export-result', envId: init.envId, requestId, bytes, generation: lastEvaluated(env), note, error },
    [bytes.buffer],
  );
}

/**
 * Posts the run's checkpoint (the bytes are transferred). A refusal is said
 * in `error` and evolution goes on; a trap is thrown on.
 */
export function postCheckpoint(env: SimEnvironment, envId: number, post: Post): void {
  const { value: bytes, error } = attempt(() => env.checkpoint(), new Uint8Array(0));
  post({ type: 'env/checkpoint', envId, generation: env.generation(), bytes, error }, [bytes.buffer]);
}

/** Answers `env/run-file`: the run as `.run.json` text. */
export function answerRunFile(env: SimEnvironment, init: EnvInit, post: Post, requestId: number): void {
  const { value: text, error } = attempt(() => env.runFile(), '');
  post({ type: 'env/run-file-result', envId: init.envId, requestId, text, generation: env.generation(), error });
}

/** The fields of `describeRunFile`'s JSON the page uses. */
interface RunDescription {
  taskJson: string;
  creatureJson: string;
  evaluatorSource: string;
  neatOverrides: string;
  populationSize: number;
  canContinue: boolean;
  cannotContinueReason: string | null;
}

function readDescription(json: string): RunDescription {
  const v = JSON.parse(json) as Partial<RunDescription>;
  const text = (k: keyof RunDescription): string => {
    const x = v[k];
    if (typeof x !== 'string') throw new Error(`describeRunFile: "${k}" is not text`);
    return x;
  };
  return {
    taskJson: text('taskJson'),
    creatureJson: text('creatureJson'),
    evaluatorSource: text('evaluatorSource'),
    neatOverrides: text('neatOverrides'),
    populationSize: typeof v.populationSize === 'number' ? v.populationSize : 0,
    canContinue: v.canContinue === true,
    cannotContinueReason: typeof v.cannotContinueReason === 'string' ? v.cannotContinueReason : null,
  };
}

/**
 * *Open run*: the environment continuing `text` from its last generation,
 * the start settings with the file's own texts and evaluator (the helpers
 * evaluate with them), and what the page shows of it. Throws an Error with
 * the decoder's message (file, field, line:column), or why a version 1
 * file cannot continue.
 */
export function environmentFromRunFile(
  init: EnvInit,
  text: string,
): { env: SimEnvironment; init: EnvInit; opened: OpenedRun } {
  const d = readDescription(describeRunFile(text));
  if (!d.canContinue) throw new Error(d.cannotContinueReason ?? 'this run file cannot be continued');
  const env = SimEnvironment.fromRunFile(text);
  const history: OpenedRun['history'] = { generations: [], best: [], mean: [], species: [], solvedAt: null };
  const reports: unknown = JSON.parse(env.historyJson());
  for (const r of Array.isArray(reports) ? reports : []) {
    const s = parseSimGenerationStats(JSON.stringify(r));
    history.generations.push(s.generation);
    history.best.push(s.best);
    history.mean.push(s.mean);
    history.species.push({ generation: s.generation, sizes: s.species.map((x) => [x.id, x.size]) });
    if (history.solvedAt === null && s.firstSolvedGeneration !== null) history.solvedAt = s.firstSolvedGeneration;
  }
  const opened: OpenedRun = {
    taskJson: d.taskJson,
    creatureJson: d.creatureJson,
    evaluator: d.evaluatorSource,
    neatOverrides: d.neatOverrides,
    populationSize: d.populationSize || env.populationSize(),
    generation: env.generation(),
    history,
  };
  return {
    env,
    init: {
      ...init,
      task: { ...init.task, taskJson: d.taskJson, creatureJson: d.creatureJson },
      evaluator: d.evaluatorSource,
    },
    opened,
  };
}

/**
 * *Evolve from this*: a new environment whose first population is the
 * shared champion and mutated copies of it, on the farm's task texts (with
 * its overrides), which may be another task than the link's: the stand
 * champion seeding `quadbot-wave` is the paper's evolving on top of old
 * behaviour. The engine refuses a genome whose inputs or outputs do not fit.
 */
export function environmentFromLink(init: EnvInit, from: FromLink): SimEnvironment {
  return SimEnvironment.fromChampion(
    init.task.taskJson,
    init.task.creatureJson,
    linkChampionBytes(from.payload),
    init.seed,
    init.neatOverridesJson,
  );
}
