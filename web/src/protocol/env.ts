/**
 * The creature farm's environment channel: the page (`farm/env-controller.ts`
 * through `workers/env-client.ts`) ↔ one environment worker
 * (`workers/env/env.worker.ts`). Threads (docs/playground-design.md):
 *
 *   main thread ──► environment worker, one per environment: its population,
 *                   task, evaluator, seed and parameters
 *                      └─► helper workers (`eval.worker.ts`, channel in `helper.ts`):
 *                          evaluate contiguous chunks of a generation's genomes
 *              ──► lint worker (`lint.ts`): checks evaluator text as the user types
 *              ──► render worker (`render.ts`): the 3D view
 *
 * main → env     `env/init` (first, once), then `env/run`, `env/pause`,
 *                `env/step` (one generation as fast as possible, then pause),
 *                `env/mode` (watch / turbo), `env/evaluator`, `env/neat`, `env/view`,
 *                `env/helpers` (how many helpers may run at once).
 * env → main     `env/ready` once the population exists, then `env/initial` (the
 *                generation awaiting evaluation at rest: every creature's start pose,
 *                drawn before Start and after Reset), `env/state` after every
 *                change of running/mode, `env/progress` while a generation is under
 *                way, `env/generation` when one is finished, `env/watch-begin` and
 *                `env/poses` (watch mode: one transferable Float32Array per frame
 *                holding every creature's parts), `env/replay` (turbo: the last
 *                finished generation's champion, recorded frames), the answers
 *                `env/evaluator-result` and `env/neat-result`, `env/checkpoint` (after
 *                every generation: the run's bytes, saved by the page), and `env/error`.
 *
 * Poses are 7 floats per part (x, y, z, qx, qy, qz, qw; metres, unit quaternion),
 * parts in creature order, creatures in genome order. Resetting an
 * environment terminates its worker (and so its helpers) and starts a new one.
 * Any `*error` with `fatal: true` means that worker's WASM instance trapped
 * (a Rust panic): the worker stops and must be replaced; nothing else is affected.
 */
import { MAX_MODEL_BYTES } from './import';
import {
  isCount,
  isFailure,
  isFiniteNumber,
  isInt,
  isModule,
  isNumber,
  isNumberArray,
  isObject,
  isText,
} from './checks';
import {
  isDiagnostics,
  isNetworkView,
  isSpeciesReport,
  isSpeedMode,
  MAX_EVALUATOR_CHARS,
  MAX_FILE_CHARS,
  MAX_HELPERS,
  type EvaluatorDiagnostic,
  type NetworkView,
  type SpeciesReport,
  type SpeedMode,
} from './views';
import { isChampionGait, type ChampionGait } from './gait';

/** The two files of a task, as text: the Rust side parses and validates them. */
export interface TaskFiles {
  /** Task name (`quadbot-stand`), for messages. */
  name: string;
  /** The task file, with the page's population and episode overrides already written in. */
  taskJson: string;
  /** The creature file the task names. */
  creatureJson: string;
}

/** Everything one environment worker starts from. */
export interface EnvInit {
  /** The page's id of this environment (tabs), echoed in every reply. */
  envId: number;
  /** The compiled WASM module, shared so each worker skips compiling it. */
  module: WebAssembly.Module;
  task: TaskFiles;
  /** Seed of the population's RNG (0 to 2^32 − 1). */
  seed: number;
  /** Evaluator text in force from generation 0 (the task's, or the user's). */
  evaluator: string;
  /** NEAT config overrides as a JSON object text (`{}` for the task's settings). */
  neatOverridesJson: string;
  /** Helper workers to evaluate with; 0 evaluates inside the environment worker. */
  helpers: number;
  mode: SpeedMode;
  /** Whether this environment is on screen (watch mode streams poses only then). */
  visible: boolean;
  /** *Evolve from this*: the shared champion seeding the first population, or null for a fresh run. */
  from: FromLink | null;
  /**
   * *Resume run*: `SimEnvironment.checkpoint()` bytes saved by an earlier
   * page (the run continues bit for bit with `task`'s texts), or null.
   */
  restore: Uint8Array | null;
  /** *Open run*: a `.run.json` text to continue from its last generation (`SimEnvironment.fromRunFile`), or null. */
  runFile: string | null;
}

/** A share link whose champion seeds a run (`SimEnvironment.fromChampion`) on the farm's task. */
export interface FromLink {
  payload: string;
}

function isFromLink(v: unknown): v is FromLink {
  return isObject(v) && isText(v.payload, MAX_LINK_CHARS);
}

/** Most bytes of an environment checkpoint any channel carries (a population of 10 000 large genomes fits). */
export const MAX_CHECKPOINT_BYTES = 256 << 20;

/** Most characters of a run file the page opens or writes (a 16 MiB file). */
export const MAX_RUN_FILE_CHARS = 16 * 1024 * 1024;

/** Most characters of a share-link payload any channel carries. */
export const MAX_LINK_CHARS = 1 << 20;
/** Frame rates *Export animation* offers: 0 = the physics rate. */
export type ExportFps = 0 | 30;
/** Keyframe reduction tolerances offered by default (mm, degrees). */
export const EXPORT_TOLERANCE = { mm: 1, deg: 0.5 } as const;
/** Longest clip name the page sends (the engine's limit too). */
export const MAX_CLIP_NAME_CHARS = 100;

/**
 * Which clip *Export animation* writes (issue 20): a loop cut from the
 * steady gait, the root's travel left out (in place), its name ('' = the
 * task's). Sent to the engine as the `clip` JSON of its export methods.
 */
export interface ClipChoice {
  loop: boolean;
  inPlace: boolean;
  name: string;
}

/** The sentence of an engine's `exportReport()` JSON ('' when it has none). */
export function exportNoteOf(reportJson: string): string {
  const r: unknown = JSON.parse(reportJson || '{}');
  return isObject(r) && typeof r.note === 'string' ? r.note : '';
}

export function isClipChoice(v: unknown): v is ClipChoice {
  return (
    isObject(v) && typeof v.loop === 'boolean' && typeof v.inPlace === 'boolean' && isText(v.name, MAX_CLIP_NAME_CHARS)
  );
}

/** Main thread → environment worker. */
export type MainToEnv =
  | { type: 'env/init'; init: EnvInit }
  | { type: 'env/run' }
  | { type: 'env/pause' }
  | { type: 'env/step' }
  | { type: 'env/mode'; mode: SpeedMode }
  | { type: 'env/evaluator'; source: string }
  | { type: 'env/neat'; overridesJson: string }
  | { type: 'env/view'; visible: boolean }
  /**
   * How many of its helpers the environment may keep busy at once: the page
   * shares the cores among the environments running, so two environments
   * on two cores do not fight over them (and over the page's own thread).
   */
  | { type: 'env/helpers'; active: number }
  /**
   * The link payload of the last evaluated generation's champion; the names
   * are the built-in files when the texts the environment runs are
   * unchanged built-ins, else '' (the link embeds the text).
   */
  | { type: 'env/share'; requestId: number; taskBuiltin: string; creatureBuiltin: string }
  /**
   * The last evaluated generation's champion replay as a `.glb`; with
   * `model` (an imported creature's original model, as the import panel
   * read it) the clip drives that model's bones instead of the shapes;
   * `clip` chooses a loop, in place, the name (absent: the whole episode).
   */
  | { type: 'env/export'; requestId: number; fps: ExportFps; model?: ArrayBuffer; clip?: ClipChoice }
  /** The whole run as a `.run.json` (the CLI's format, with the population checkpoint). */
  | { type: 'env/run-file'; requestId: number };

/** What the environment reports once its population exists. */
export interface EnvInfo {
  populationSize: number;
  /** `partShapesJson()` as given, read on the main thread by `creature/part-shapes.ts`. */
  partShapesJson: string;
  /** `worldShapesJson()` as given (the task world's static boxes), read by `creature/world-shapes.ts`. */
  worldShapesJson: string;
  /** Physics step in seconds (replays and watch mode run at this rate). */
  dtSeconds: number;
  /** Helper workers actually running. */
  helpers: number;
  /** The generation awaiting evaluation (0 for a fresh population). */
  generation: number;
}

/** One finished generation, as the page shows it. */
export interface GenerationReport {
  generation: number;
  best: number;
  mean: number;
  species: SpeciesReport[];
  /** Genomes of this generation that met the task's solved criterion. */
  solvedCount: number;
  /** First generation whose champion met the solved criterion, so far (null: not yet). */
  firstSolvedGeneration: number | null;
  /** Wall time of evaluating the generation (ms), helpers included. */
  evaluateMs: number;
  /**
   * Evaluator time summed over the workers (ms): each chunk's evaluate call,
   * in whichever worker ran it. `busyMs / (workers × evaluateMs)` is how busy
   * the workers were; `busyMs / genomes` what one creature cost. In watch
   * mode the environment worker steps everything between frames and this is
   * just `evaluateMs`.
   */
  busyMs: number;
  /** Wall time of speciation and reproduction (ms). */
  advanceMs: number;
  /** Creature physics steps taken to evaluate it (genomes × frames). */
  creatureSteps: number;
  /** Workers that evaluated it (1 when the environment worker did it alone). */
  workers: number;
  /** How it was evaluated. */
  mode: SpeedMode;
}

/** Why a generation is under way. */
export type ProgressPhase = 'evaluate' | 'watch';

/** Environment worker → main thread. */
export type EnvToMain =
  | { type: 'env/ready'; envId: number; info: EnvInfo }
  /**
   * `finishing`: paused (or stepping), but the turbo generation under way
   * still runs to its end, so the counter moves once more before it holds.
   */
  | { type: 'env/state'; envId: number; running: boolean; mode: SpeedMode; generation: number; finishing: boolean }
  | { type: 'env/progress'; envId: number; phase: ProgressPhase; done: number; total: number }
  /**
   * A finished generation; `network` is the run's champion so far, for the
   * diagram (null if unreadable); `gait` the generation champion's gait, for
   * the gait table (null if it could not be measured).
   */
  | {
      type: 'env/generation';
      envId: number;
      report: GenerationReport;
      network: NetworkView | null;
      gait: ChampionGait | null;
    }
  | {
      type: 'env/watch-begin';
      envId: number;
      creatures: number;
      /** Species id of each genome, for colours. */
      species: Uint32Array;
    }
  | { type: 'env/poses'; envId: number; poses: Float32Array }
  /**
   * The generation awaiting evaluation at rest, sent once after `env/ready`
   * (so a fresh or reset environment shows its farm before Start): every
   * creature's start pose (frame 0 of its episode) and its species.
   */
  | {
      type: 'env/initial';
      envId: number;
      generation: number;
      creatures: number;
      species: Uint32Array;
      poses: Float32Array;
    }
  | { type: 'env/replay'; envId: number; replay: ChampionReplay }
  /** The check of `source` (an `env/evaluator`'s): valid when `diagnostics` is empty, then in force from `fromGeneration`. */
  | {
      type: 'env/evaluator-result';
      envId: number;
      source: string;
      diagnostics: EvaluatorDiagnostic[];
      fromGeneration: number;
    }
  /** `error`: '' when the NEAT values were accepted (they apply from `fromGeneration`), else the engine's message. */
  | { type: 'env/neat-result'; envId: number; error: string; fromGeneration: number }
  | { type: 'env/error'; envId: number; during: string; message: string; fatal: boolean }
  /** Answer to `env/share`: `payload` ('' on failure, then `error` says why). */
  | { type: 'env/share-result'; envId: number; requestId: number; payload: string; generation: number; error: string }
  /** Answer to `env/export`: the `.glb` bytes (empty on failure, then `error` says why) and what the clip holds. */
  | {
      type: 'env/export-result';
      envId: number;
      requestId: number;
      bytes: Uint8Array;
      generation: number;
      note: string;
      error: string;
    }
  /**
   * After every finished generation (right after its `env/generation`): the
   * whole run as `checkpoint()` bytes, awaiting `generation`, for the page
   * to save (resume after reload). Empty bytes with `error` when it failed.
   */
  | { type: 'env/checkpoint'; envId: number; generation: number; bytes: Uint8Array; error: string }
  /** Answer to `env/run-file`: the text ('' on failure, then `error` says why), `generation` the one it continues from. */
  | { type: 'env/run-file-result'; envId: number; requestId: number; text: string; generation: number; error: string }
  /** Sent once before `env/ready` when the environment continues an opened run file: what the file holds. */
  | { type: 'env/run-opened'; envId: number; run: OpenedRun };

/** What an opened run file brings to the page: the texts it runs on, its evaluator and settings, and its charts. */
export interface OpenedRun {
  taskJson: string;
  creatureJson: string;
  evaluator: string;
  /** NEAT overrides JSON ('' for none). */
  neatOverrides: string;
  populationSize: number;
  /** The generation it continues from. */
  generation: number;
  /** Best and mean fitness and species sizes of every generation the file holds. */
  history: {
    generations: number[];
    best: number[];
    mean: number[];
    species: Array<{ generation: number; sizes: Array<[number, number]> }>;
    solvedAt: number | null;
  };
}

/** Checks one generation's species sizes ([id, size] pairs), as the charts' history keeps them. */
export function isSpeciesSizes(e: unknown): e is { generation: number; sizes: Array<[number, number]> } {
  return (
    isObject(e) &&
    isCount(e.generation) &&
    Array.isArray(e.sizes) &&
    e.sizes.every((p: unknown) => Array.isArray(p) && p.length === 2 && isCount(p[0]) && isCount(p[1]))
  );
}

function isOpenedRun(v: unknown): v is OpenedRun {
  if (!isObject(v) || !isObject(v.history)) return false;
  const h = v.history;
  return (
    isText(v.taskJson, MAX_FILE_CHARS) &&
    isText(v.creatureJson, MAX_FILE_CHARS) &&
    isText(v.evaluator, MAX_EVALUATOR_CHARS) &&
    isText(v.neatOverrides, MAX_FILE_CHARS) &&
    isCount(v.populationSize) &&
    isCount(v.generation) &&
    isNumberArray(h.generations) &&
    isNumberArray(h.best) &&
    isNumberArray(h.mean) &&
    h.best.length === h.generations.length &&
    h.mean.length === h.generations.length &&
    Array.isArray(h.species) &&
    h.species.every(isSpeciesSizes) &&
    (h.solvedAt === null || isCount(h.solvedAt))
  );
}

/** A champion's recorded episode, replayed in a loop by the page. */
export interface ChampionReplay {
  /** The generation it won. */
  generation: number;
  /** Species id of the champion (its colour). */
  species: number;
  frameCount: number;
  partCount: number;
  /** frameCount × partCount × 7 floats. */
  poses: Float32Array;
  /** frameCount × activationNodes floats (node values after each frame), or empty. */
  activations: Float32Array;
  /** Node ids in the order of each activation row. */
  activationNodes: number[];
  /** The champion's network for the diagram; null if its JSON could not be read. */
  network: NetworkView | null;
}

/** Checks the files of a task (sizes only; the Rust side checks their content). */
export function isTaskFiles(v: unknown): v is TaskFiles {
  return (
    isObject(v) && isText(v.name, 200) && isText(v.taskJson, MAX_FILE_CHARS) && isText(v.creatureJson, MAX_FILE_CHARS)
  );
}

/** Checks an environment's start settings. */
export function isEnvInit(v: unknown): v is EnvInit {
  return (
    isObject(v) &&
    isCount(v.envId) &&
    isModule(v.module) &&
    isTaskFiles(v.task) &&
    isInt(v.seed, 0, 0xffff_ffff) &&
    isText(v.evaluator, MAX_EVALUATOR_CHARS) &&
    isText(v.neatOverridesJson, MAX_FILE_CHARS) &&
    isInt(v.helpers, 0, MAX_HELPERS) &&
    isSpeedMode(v.mode) &&
    typeof v.visible === 'boolean' &&
    (v.from === null || isFromLink(v.from)) &&
    (v.restore === null || (v.restore instanceof Uint8Array && v.restore.length <= MAX_CHECKPOINT_BYTES)) &&
    (v.runFile === null || isText(v.runFile, MAX_RUN_FILE_CHARS))
  );
}

/** Is `v` a message the environment worker understands? */
export function isMainToEnv(v: unknown): v is MainToEnv {
  if (!isObject(v)) return false;
  switch (v.type) {
    case 'env/init':
      return isEnvInit(v.init);
    case 'env/run':
    case 'env/pause':
    case 'env/step':
      return true;
    case 'env/mode':
      return isSpeedMode(v.mode);
    case 'env/evaluator':
      return isText(v.source, MAX_EVALUATOR_CHARS);
    case 'env/neat':
      return isText(v.overridesJson, MAX_FILE_CHARS);
    case 'env/view':
      return typeof v.visible === 'boolean';
    case 'env/helpers':
      return isInt(v.active, 1, MAX_HELPERS);
    case 'env/share':
      return isCount(v.requestId) && isText(v.taskBuiltin, 40) && isText(v.creatureBuiltin, 40);
    case 'env/export':
      return (
        isCount(v.requestId) &&
        (v.fps === 0 || v.fps === 30) &&
        (v.model === undefined || (v.model instanceof ArrayBuffer && v.model.byteLength <= MAX_MODEL_BYTES)) &&
        (v.clip === undefined || isClipChoice(v.clip))
      );
    case 'env/run-file':
      return isCount(v.requestId);
    default:
      return false;
  }
}

function isEnvInfo(v: unknown): v is EnvInfo {
  return (
    isObject(v) &&
    isCount(v.populationSize) &&
    typeof v.partShapesJson === 'string' &&
    typeof v.worldShapesJson === 'string' &&
    isFiniteNumber(v.dtSeconds) &&
    v.dtSeconds > 0 &&
    isInt(v.helpers, 0, MAX_HELPERS) &&
    isCount(v.generation)
  );
}

/** Checks a generation report field by field (fitness may be any number, NaN included). */
export function isGenerationReport(v: unknown): v is GenerationReport {
  return (
    isObject(v) &&
    isCount(v.generation) &&
    isNumber(v.best) &&
    isNumber(v.mean) &&
    Array.isArray(v.species) &&
    v.species.every(isSpeciesReport) &&
    isCount(v.solvedCount) &&
    (v.firstSolvedGeneration === null || isCount(v.firstSolvedGeneration)) &&
    isFiniteNumber(v.evaluateMs) &&
    isFiniteNumber(v.busyMs) &&
    isFiniteNumber(v.advanceMs) &&
    isCount(v.creatureSteps) &&
    isInt(v.workers, 1, MAX_HELPERS + 1) &&
    isSpeedMode(v.mode)
  );
}

/** Checks a replay: array sizes agree with the counts. */
export function isChampionReplay(v: unknown): v is ChampionReplay {
  if (!(
    isObject(v) &&
    isCount(v.generation) &&
    isCount(v.species) &&
    isCount(v.frameCount) &&
    isCount(v.partCount) &&
    v.poses instanceof Float32Array &&
    v.activations instanceof Float32Array &&
    Array.isArray(v.activationNodes) &&
    v.activationNodes.every(isCount) &&
    (v.network === null || isNetworkView(v.network))
  )) {
    return false;
  }
  const frames = v.frameCount as number;
  const nodes = (v.activationNodes as number[]).length;
  return (
    (v.poses as Float32Array).length === frames * (v.partCount as number) * 7 &&
    (v.activations as Float32Array).length === (nodes === 0 ? 0 : frames * nodes)
  );
}

/** Is `v` a message the main thread understands from an environment worker? */
export function isEnvToMain(v: unknown): v is EnvToMain {
  if (!isObject(v) || !isCount(v.envId)) return false;
  switch (v.type) {
    case 'env/ready':
      return isEnvInfo(v.info);
    case 'env/state':
      return (
        typeof v.running === 'boolean' &&
        isSpeedMode(v.mode) &&
        isCount(v.generation) &&
        typeof v.finishing === 'boolean'
      );
    case 'env/progress':
      return (
        (v.phase === 'evaluate' || v.phase === 'watch') &&
        isCount(v.done) &&
        isCount(v.total) &&
        (v.done as number) <= (v.total as number)
      );
    case 'env/generation':
      return (
        isGenerationReport(v.report) &&
        (v.network === null || isNetworkView(v.network)) &&
        (v.gait === null || isChampionGait(v.gait))
      );
    case 'env/watch-begin':
      return isCount(v.creatures) && v.species instanceof Uint32Array && v.species.length === v.creatures;
    case 'env/poses':
      return v.poses instanceof Float32Array && v.poses.length % 7 === 0;
    case 'env/initial':
      return (
        isCount(v.generation) &&
        isCount(v.creatures) &&
        v.species instanceof Uint32Array &&
        v.species.length === v.creatures &&
        v.poses instanceof Float32Array &&
        v.poses.length % 7 === 0 &&
        (v.creatures === 0 ? v.poses.length === 0 : v.poses.length % v.creatures === 0)
      );
    case 'env/replay':
      return isChampionReplay(v.replay);
    case 'env/evaluator-result':
      return isText(v.source, MAX_EVALUATOR_CHARS) && isDiagnostics(v.diagnostics) && isCount(v.fromGeneration);
    case 'env/neat-result':
      return typeof v.error === 'string' && isCount(v.fromGeneration);
    case 'env/error':
      return isFailure(v);
    case 'env/share-result':
      return (
        isCount(v.requestId) &&
        isText(v.payload, MAX_LINK_CHARS) &&
        isCount(v.generation) &&
        typeof v.error === 'string'
      );
    case 'env/export-result':
      return (
        isCount(v.requestId) &&
        v.bytes instanceof Uint8Array &&
        isCount(v.generation) &&
        isText(v.note, 2000) &&
        typeof v.error === 'string'
      );
    case 'env/checkpoint':
      return (
        isCount(v.generation) &&
        v.bytes instanceof Uint8Array &&
        v.bytes.length <= MAX_CHECKPOINT_BYTES &&
        typeof v.error === 'string'
      );
    case 'env/run-file-result':
      return (
        isCount(v.requestId) &&
        isText(v.text, MAX_RUN_FILE_CHARS) &&
        isCount(v.generation) &&
        typeof v.error === 'string'
      );
    case 'env/run-opened':
      return isOpenedRun(v.run);
    default:
      return false;
  }
}
