/**
 * Every message between the app's threads, in one file: both sides of each
 * channel import these types, so a message one side sends is a message the
 * other side knows, and the guards check what arrives, because `postMessage`
 * data is untyped at run time. Two families:
 *
 * 1. The XOR teaching demo (`xor.worker.ts`), first part of this file.
 * 2. The creature farm (`env.worker.ts`, `eval.worker.ts`, `lint.worker.ts`),
 *    second part, from "Creature farm" on; its flow is described there.
 *
 * XOR flow:
 *   main → worker  `xor/start` (a fresh population from seed + config),
 *                  `xor/pause`, `xor/resume`
 *   worker → main  `ready` once the WASM module is instantiated,
 *                  `xor/progress` while generations run (throttled),
 *                  `xor/stopped` when the run ends or pauses (always carries
 *                  the latest progress, so the UI never misses the last one),
 *                  `error` for any failure (WASM errors and panics included).
 *
 * A worker that reported `fatal: true` must be terminated and replaced: its
 * WASM instance may be left inconsistent by a panic.
 */

/** Settings of one XOR run, chosen on the page. */
export interface XorRunSettings {
  /** Seed of the population's RNG; same seed and config give the same run. */
  seed: number;
  /** NEAT config overrides as JSON text (`{}` for the defaults). */
  configJson: string;
  /** The run stops after this many generations if it has not solved XOR. */
  maxGenerations: number;
}

/** Main thread → worker. */
export type MainToWorker =
  | { type: 'xor/start'; settings: XorRunSettings }
  | { type: 'xor/pause' }
  | { type: 'xor/resume' };

/** One node of a network as the diagram draws it. */
export interface DiagramNode {
  id: number;
  kind: 'input' | 'bias' | 'hidden' | 'output';
  /** Activation function name, shown as a tooltip. */
  activation: string;
}

/** One connection of a network as the diagram draws it. */
export interface DiagramLink {
  from: number;
  to: number;
  weight: number;
  enabled: boolean;
}

/** A genome reduced to what the diagram needs (see `neat/genome-view.ts`). */
export interface NetworkView {
  nodes: DiagramNode[];
  links: DiagramLink[];
}

/** The state of an XOR run after one generation, for the page. */
export interface XorProgress {
  /** Index of the generation just evaluated; the initial population is generation 0. */
  generation: number;
  /** Best fitness of the generation just evaluated (max 4). */
  bestFitness: number;
  /** Mean fitness of that generation. */
  meanFitness: number;
  /** Number of species after speciation. */
  species: number;
  /** Number of genomes in the population. */
  populationSize: number;
  /**
   * Outputs on the 4 XOR cases (in `XOR_CASES` order) of the genome shown:
   * the generation's first solver when it has one, else its best genome.
   */
  shownOutputs: number[];
  /** Generation at which XOR was first solved, or null while unsolved. */
  solvedAt: number | null;
  /** The shown genome's network, for the diagram; null if its JSON could not be read. */
  network: NetworkView | null;
  /** Generations per second: over the last interval while running; in `xor/stopped`, over the whole run's compute time. */
  generationsPerSecond: number;
  /** Best and mean fitness per generation so far, for the chart. */
  history: FitnessHistory;
}

/**
 * Fitness over the run, oldest first; the three arrays have one entry per
 * kept generation. Long runs keep every other old entry (bounded size), so
 * `generations` says which generation each entry is.
 */
export interface FitnessHistory {
  generations: number[];
  best: number[];
  mean: number[];
}

/** Why a run stopped. */
export type StopReason = 'paused' | 'solved' | 'generation-limit';

/** Worker → main thread. */
export type WorkerToMain =
  | { type: 'ready' }
  | { type: 'xor/progress'; progress: XorProgress }
  | { type: 'xor/stopped'; reason: StopReason; progress: XorProgress }
  | {
      type: 'error';
      /** What the worker was doing, e.g. `new NeatPopulation` or `advance`. */
      during: string;
      /** The error's message; for a Rust panic the panic message when it was captured. */
      message: string;
      /** True for a WASM trap (a Rust panic ends in one); the worker must then be replaced. */
      fatal: boolean;
    };

const isObject = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null;
const isFiniteNumber = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);
const isNumberArray = (v: unknown): v is number[] => Array.isArray(v) && v.every((x) => typeof x === 'number');

/** Checks settings sent to the worker: bounded, integer seed and limit. */
export function isXorRunSettings(v: unknown): v is XorRunSettings {
  return (
    isObject(v) &&
    isFiniteNumber(v.seed) &&
    Number.isInteger(v.seed) &&
    v.seed >= 0 &&
    v.seed <= 0xffff_ffff &&
    typeof v.configJson === 'string' &&
    isFiniteNumber(v.maxGenerations) &&
    Number.isInteger(v.maxGenerations) &&
    v.maxGenerations >= 1 &&
    v.maxGenerations <= MAX_GENERATIONS_LIMIT
  );
}

/** The largest generation limit the page accepts (keeps a run bounded). */
export const MAX_GENERATIONS_LIMIT = 100_000;

/** Is `v` a message the worker understands? */
export function isMainToWorker(v: unknown): v is MainToWorker {
  if (!isObject(v)) return false;
  switch (v.type) {
    case 'xor/start':
      return isXorRunSettings(v.settings);
    case 'xor/pause':
    case 'xor/resume':
      return true;
    default:
      return false;
  }
}

function isNetworkView(v: unknown): v is NetworkView {
  if (!isObject(v) || !Array.isArray(v.nodes) || !Array.isArray(v.links)) return false;
  const kinds = ['input', 'bias', 'hidden', 'output'];
  return (
    v.nodes.every(
      (n) => isObject(n) && isFiniteNumber(n.id) && kinds.includes(n.kind as string) && typeof n.activation === 'string',
    ) &&
    v.links.every(
      (l) =>
        isObject(l) &&
        isFiniteNumber(l.from) &&
        isFiniteNumber(l.to) &&
        typeof l.weight === 'number' &&
        typeof l.enabled === 'boolean',
    )
  );
}

function isFitnessHistory(v: unknown): v is FitnessHistory {
  return (
    isObject(v) &&
    isNumberArray(v.generations) &&
    isNumberArray(v.best) &&
    isNumberArray(v.mean) &&
    v.best.length === v.generations.length &&
    v.mean.length === v.generations.length
  );
}

/** Checks a progress report field by field. */
export function isXorProgress(v: unknown): v is XorProgress {
  return (
    isObject(v) &&
    isFiniteNumber(v.generation) &&
    typeof v.bestFitness === 'number' &&
    typeof v.meanFitness === 'number' &&
    isFiniteNumber(v.species) &&
    isFiniteNumber(v.populationSize) &&
    isNumberArray(v.shownOutputs) &&
    (v.solvedAt === null || isFiniteNumber(v.solvedAt)) &&
    (v.network === null || isNetworkView(v.network)) &&
    typeof v.generationsPerSecond === 'number' &&
    isFitnessHistory(v.history)
  );
}

const STOP_REASONS: readonly string[] = ['paused', 'solved', 'generation-limit'];

/** Is `v` a message the main thread understands? */
export function isWorkerToMain(v: unknown): v is WorkerToMain {
  if (!isObject(v)) return false;
  switch (v.type) {
    case 'ready':
      return true;
    case 'xor/progress':
      return isXorProgress(v.progress);
    case 'xor/stopped':
      return typeof v.reason === 'string' && STOP_REASONS.includes(v.reason) && isXorProgress(v.progress);
    case 'error':
      return typeof v.during === 'string' && typeof v.message === 'string' && typeof v.fatal === 'boolean';
    default:
      return false;
  }
}

// ================================================================ Creature farm
//
// Threads (docs/playground-design.md):
//
//   main thread ──► environment worker (`env.worker.ts`), one per environment:
//                   its population, task, evaluator, seed and parameters
//                      └─► helper workers (`eval.worker.ts`): evaluate contiguous
//                          chunks of a generation's genomes
//              ──► lint worker (`lint.worker.ts`): checks evaluator text as the user types
//
// main → env     `env/init` (first, once), then `env/run`, `env/pause`,
//                `env/step` (one generation as fast as possible, then pause),
//                `env/mode` (watch / turbo), `env/evaluator`, `env/neat`, `env/view`,
//                `env/helpers` (how many helpers may run at once).
// env → main     `env/ready` once the population exists, then `env/initial` (the
//                generation awaiting evaluation at rest: every creature's start pose,
//                drawn before Start and after Reset), `env/state` after every
//                change of running/mode, `env/progress` while a generation is under
//                way, `env/generation` when one is finished, `env/watch-begin` and
//                `env/poses` (watch mode: one transferable Float32Array per frame
//                holding every creature's parts), `env/replay` (turbo: the last
//                finished generation's champion, recorded frames), the answers
//                `env/evaluator-result` and `env/neat-result`, and `env/error`.
// env → helper   `helper/init`, `helper/evaluate`, `helper/evaluator`.
// helper → env   `helper/ready`, `helper/result`, `helper/error`.
// main → lint    `lint/init`, `lint/check`, `lint/names`;
// lint → main    `lint/ready`, `lint/result`, `lint/names-result`, `lint/error`.
//
// Poses are 7 floats per part (x, y, z, qx, qy, qz, qw; metres, unit quaternion),
// parts in creature order, creatures in genome order. Resetting an
// environment terminates its worker (and so its helpers) and starts a new one.
// Any `*error` with `fatal: true` means that worker's WASM instance trapped
// (a Rust panic): the worker stops and must be replaced; nothing else is affected.

/** Most helper workers one environment starts (also bounded by the cores). */
export const MAX_HELPERS = 16;
/** Longest evaluator text accepted (fitness-lang's own limit is 16 KiB of UTF-8). */
export const MAX_EVALUATOR_CHARS = 16 * 1024;
/** Longest task or creature file text accepted (the Rust loader's limit is 512 KiB). */
export const MAX_FILE_CHARS = 512 * 1024;

/** How an environment runs: every creature drawn at real time, or as fast as the cores allow. */
export type SpeedMode = 'watch' | 'turbo';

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
}

/** Main thread → environment worker. */
export type MainToEnv =
  | { type: 'env/init'; init: EnvInit }
  | { type: 'env/run' }
  | { type: 'env/pause' }
  | { type: 'env/step' }
  | { type: 'env/mode'; mode: SpeedMode }
  | { type: 'env/evaluator'; id: number; source: string }
  | { type: 'env/neat'; id: number; overridesJson: string }
  | { type: 'env/view'; visible: boolean }
  /**
   * How many of its helpers the environment may keep busy at once: the page
   * shares the cores among the environments running, so two environments
   * on two cores do not fight over them (and over the page's own thread).
   */
  | { type: 'env/helpers'; active: number };

/** What the environment reports once its population exists. */
export interface EnvInfo {
  inputCount: number;
  outputCount: number;
  populationSize: number;
  partCount: number;
  /** `partShapesJson()` as given, read on the main thread by `farm/part-shapes.ts`. */
  partShapesJson: string;
  /** Physics frames per episode. */
  frames: number;
  /** Physics step in seconds (replays and watch mode run at this rate). */
  dtSeconds: number;
  /** Helper workers actually running. */
  helpers: number;
  /** The generation awaiting evaluation (0 for a fresh population). */
  generation: number;
}

/** One species in one generation's report. */
export interface SpeciesReport {
  /** Stable id, never reused in a run (the charts stack by it). */
  id: number;
  size: number;
  best: number;
}

/** One finished generation, as the page shows it. */
export interface GenerationReport {
  generation: number;
  best: number;
  mean: number;
  bestEver: number;
  species: SpeciesReport[];
  /** Genomes of this generation that met the task's solved criterion. */
  solvedCount: number;
  /** First generation whose champion met the solved criterion, so far (null: not yet). */
  firstSolvedGeneration: number | null;
  /** Creatures of this generation whose physics broke (scored worst). */
  brokenCount: number;
  championNodes: number;
  championHidden: number;
  championConnections: number;
  /** Genomes evaluated in the run so far. */
  evaluations: number;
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
  | { type: 'env/progress'; envId: number; generation: number; phase: ProgressPhase; done: number; total: number }
  /** A finished generation; `network` is the run's champion so far, for the diagram (null if unreadable). */
  | { type: 'env/generation'; envId: number; report: GenerationReport; network: NetworkView | null }
  | {
      type: 'env/watch-begin';
      envId: number;
      generation: number;
      creatures: number;
      totalFrames: number;
      /** Species id of each genome, for colours. */
      species: Uint32Array;
    }
  | { type: 'env/poses'; envId: number; generation: number; frame: number; poses: Float32Array }
  /**
   * The generation awaiting evaluation at rest, sent once after `env/ready`
   * (so a fresh or reset environment shows its farm before Start): every
   * creature's start pose (frame 0 of its episode) and its species.
   */
  | { type: 'env/initial'; envId: number; generation: number; creatures: number; species: Uint32Array; poses: Float32Array }
  | { type: 'env/replay'; envId: number; replay: ChampionReplay }
  | { type: 'env/evaluator-result'; envId: number; id: number; diagnostics: EvaluatorDiagnostic[]; fromGeneration: number }
  | { type: 'env/neat-result'; envId: number; id: number; error: string; fromGeneration: number }
  | { type: 'env/error'; envId: number; during: string; message: string; fatal: boolean };

/** A champion's recorded episode, replayed in a loop by the page. */
export interface ChampionReplay {
  /** The generation it won. */
  generation: number;
  fitness: number;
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

/** One evaluator problem: 1-based lines, columns in Unicode characters, end exclusive. */
export interface EvaluatorDiagnostic {
  line: number;
  column: number;
  endLine: number;
  endColumn: number;
  message: string;
}

/** Environment worker → helper worker. */
export type EnvToHelper =
  | { type: 'helper/init'; module: WebAssembly.Module; taskJson: string; creatureJson: string; evaluator: string; index: number }
  | { type: 'helper/evaluate'; job: number; start: number; count: number; genomes: Uint8Array; seed: number }
  | { type: 'helper/evaluator'; source: string };

/** Helper worker → environment worker. */
export type HelperToEnv =
  | { type: 'helper/ready'; index: number }
  | { type: 'helper/result'; job: number; start: number; fitness: Float64Array; flags: Uint8Array; ms: number }
  | { type: 'helper/error'; job: number | null; during: string; message: string; fatal: boolean };

/** Main thread → lint worker. */
export type MainToLint =
  | { type: 'lint/init'; module: WebAssembly.Module }
  | { type: 'lint/check'; id: number; source: string; taskJson: string; creatureJson: string }
  | { type: 'lint/names'; id: number; taskJson: string; creatureJson: string };

/** Lint worker → main thread. */
export type LintToMain =
  | { type: 'lint/ready'; functions: Array<{ name: string; help: string }> }
  | { type: 'lint/result'; id: number; diagnostics: EvaluatorDiagnostic[] }
  /** The names an evaluator of this task may read (`body.y`, `time`, …), for autocomplete. */
  | { type: 'lint/names-result'; id: number; names: string[] }
  | { type: 'lint/error'; id: number | null; during: string; message: string; fatal: boolean };

// ---------------------------------------------------------------- farm guards

const isInt = (v: unknown, min: number, max: number): v is number =>
  typeof v === 'number' && Number.isInteger(v) && v >= min && v <= max;
const isText = (v: unknown, maxChars: number): v is string => typeof v === 'string' && v.length <= maxChars;
const isNumber = (v: unknown): v is number => typeof v === 'number';
const isModule = (v: unknown): v is WebAssembly.Module => typeof WebAssembly !== 'undefined' && v instanceof WebAssembly.Module;
const SPEED_MODES: readonly string[] = ['watch', 'turbo'];
const isSpeedMode = (v: unknown): v is SpeedMode => typeof v === 'string' && SPEED_MODES.includes(v);
/** Ids, counts, generations and frame numbers: whole numbers JS holds exactly. */
const isCount = (v: unknown): v is number => isInt(v, 0, Number.MAX_SAFE_INTEGER);

/** Checks the files of a task (sizes only; the Rust side checks their content). */
export function isTaskFiles(v: unknown): v is TaskFiles {
  return (
    isObject(v) &&
    isText(v.name, 200) &&
    isText(v.taskJson, MAX_FILE_CHARS) &&
    isText(v.creatureJson, MAX_FILE_CHARS)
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
    typeof v.visible === 'boolean'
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
      return isCount(v.id) && isText(v.source, MAX_EVALUATOR_CHARS);
    case 'env/neat':
      return isCount(v.id) && isText(v.overridesJson, MAX_FILE_CHARS);
    case 'env/view':
      return typeof v.visible === 'boolean';
    case 'env/helpers':
      return isInt(v.active, 1, MAX_HELPERS);
    default:
      return false;
  }
}

function isEnvInfo(v: unknown): v is EnvInfo {
  return (
    isObject(v) &&
    isCount(v.inputCount) &&
    isCount(v.outputCount) &&
    isCount(v.populationSize) &&
    isCount(v.partCount) &&
    typeof v.partShapesJson === 'string' &&
    isCount(v.frames) &&
    isFiniteNumber(v.dtSeconds) &&
    v.dtSeconds > 0 &&
    isInt(v.helpers, 0, MAX_HELPERS) &&
    isCount(v.generation)
  );
}

function isSpeciesReport(v: unknown): v is SpeciesReport {
  return isObject(v) && isCount(v.id) && isCount(v.size) && isNumber(v.best);
}

/** Checks a generation report field by field (fitness may be any number, NaN included). */
export function isGenerationReport(v: unknown): v is GenerationReport {
  return (
    isObject(v) &&
    isCount(v.generation) &&
    isNumber(v.best) &&
    isNumber(v.mean) &&
    isNumber(v.bestEver) &&
    Array.isArray(v.species) &&
    v.species.every(isSpeciesReport) &&
    isCount(v.solvedCount) &&
    (v.firstSolvedGeneration === null || isCount(v.firstSolvedGeneration)) &&
    isCount(v.brokenCount) &&
    isCount(v.championNodes) &&
    isCount(v.championHidden) &&
    isCount(v.championConnections) &&
    isCount(v.evaluations) &&
    isFiniteNumber(v.evaluateMs) &&
    isFiniteNumber(v.busyMs) &&
    isFiniteNumber(v.advanceMs) &&
    isCount(v.creatureSteps) &&
    isInt(v.workers, 1, MAX_HELPERS + 1) &&
    isSpeedMode(v.mode)
  );
}

/** Checks a diagnostic: positions ≥ 1, end not before start. */
export function isEvaluatorDiagnostic(v: unknown): v is EvaluatorDiagnostic {
  return (
    isObject(v) &&
    isInt(v.line, 1, Number.MAX_SAFE_INTEGER) &&
    isInt(v.column, 1, Number.MAX_SAFE_INTEGER) &&
    isInt(v.endLine, 1, Number.MAX_SAFE_INTEGER) &&
    isInt(v.endColumn, 1, Number.MAX_SAFE_INTEGER) &&
    (v.endLine > v.line || (v.endLine === v.line && v.endColumn >= v.column)) &&
    typeof v.message === 'string'
  );
}

const isDiagnostics = (v: unknown): v is EvaluatorDiagnostic[] => Array.isArray(v) && v.every(isEvaluatorDiagnostic);

/** Checks a replay: array sizes agree with the counts. */
export function isChampionReplay(v: unknown): v is ChampionReplay {
  if (
    !(
      isObject(v) &&
      isCount(v.generation) &&
      isNumber(v.fitness) &&
      isCount(v.species) &&
      isCount(v.frameCount) &&
      isCount(v.partCount) &&
      v.poses instanceof Float32Array &&
      v.activations instanceof Float32Array &&
      Array.isArray(v.activationNodes) &&
      v.activationNodes.every(isCount) &&
      (v.network === null || isNetworkView(v.network))
    )
  ) {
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
      return typeof v.running === 'boolean' && isSpeedMode(v.mode) && isCount(v.generation) && typeof v.finishing === 'boolean';
    case 'env/progress':
      return (
        isCount(v.generation) &&
        (v.phase === 'evaluate' || v.phase === 'watch') &&
        isCount(v.done) &&
        isCount(v.total) &&
        (v.done as number) <= (v.total as number)
      );
    case 'env/generation':
      return isGenerationReport(v.report) && (v.network === null || isNetworkView(v.network));
    case 'env/watch-begin':
      return (
        isCount(v.generation) &&
        isCount(v.creatures) &&
        isCount(v.totalFrames) &&
        v.species instanceof Uint32Array &&
        v.species.length === v.creatures
      );
    case 'env/poses':
      return isCount(v.generation) && isCount(v.frame) && v.poses instanceof Float32Array && v.poses.length % 7 === 0;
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
      return isCount(v.id) && isDiagnostics(v.diagnostics) && isCount(v.fromGeneration);
    case 'env/neat-result':
      return isCount(v.id) && typeof v.error === 'string' && isCount(v.fromGeneration);
    case 'env/error':
      return typeof v.during === 'string' && typeof v.message === 'string' && typeof v.fatal === 'boolean';
    default:
      return false;
  }
}

/** Is `v` a message a helper worker understands? */
export function isEnvToHelper(v: unknown): v is EnvToHelper {
  if (!isObject(v)) return false;
  switch (v.type) {
    case 'helper/init':
      return (
        isModule(v.module) &&
        isText(v.taskJson, MAX_FILE_CHARS) &&
        isText(v.creatureJson, MAX_FILE_CHARS) &&
        isText(v.evaluator, MAX_EVALUATOR_CHARS) &&
        isInt(v.index, 0, MAX_HELPERS)
      );
    case 'helper/evaluate':
      return isCount(v.job) && isCount(v.start) && isCount(v.count) && v.genomes instanceof Uint8Array && isInt(v.seed, 0, Number.MAX_SAFE_INTEGER);
    case 'helper/evaluator':
      return isText(v.source, MAX_EVALUATOR_CHARS);
    default:
      return false;
  }
}

/** Is `v` a message the environment worker understands from a helper? */
export function isHelperToEnv(v: unknown): v is HelperToEnv {
  if (!isObject(v)) return false;
  switch (v.type) {
    case 'helper/ready':
      return isInt(v.index, 0, MAX_HELPERS);
    case 'helper/result':
      return (
        isCount(v.job) &&
        isCount(v.start) &&
        v.fitness instanceof Float64Array &&
        v.flags instanceof Uint8Array &&
        v.flags.length === v.fitness.length &&
        isFiniteNumber(v.ms)
      );
    case 'helper/error':
      return (v.job === null || isCount(v.job)) && typeof v.during === 'string' && typeof v.message === 'string' && typeof v.fatal === 'boolean';
    default:
      return false;
  }
}

/** Is `v` a message the lint worker understands? */
export function isMainToLint(v: unknown): v is MainToLint {
  if (!isObject(v)) return false;
  switch (v.type) {
    case 'lint/init':
      return isModule(v.module);
    case 'lint/check':
      return isCount(v.id) && isText(v.source, MAX_EVALUATOR_CHARS) && isText(v.taskJson, MAX_FILE_CHARS) && isText(v.creatureJson, MAX_FILE_CHARS);
    case 'lint/names':
      return isCount(v.id) && isText(v.taskJson, MAX_FILE_CHARS) && isText(v.creatureJson, MAX_FILE_CHARS);
    default:
      return false;
  }
}

/** Is `v` a message the main thread understands from the lint worker? */
export function isLintToMain(v: unknown): v is LintToMain {
  if (!isObject(v)) return false;
  switch (v.type) {
    case 'lint/ready':
      return Array.isArray(v.functions) && v.functions.every((f) => isObject(f) && typeof f.name === 'string' && typeof f.help === 'string');
    case 'lint/result':
      return isCount(v.id) && isDiagnostics(v.diagnostics);
    case 'lint/names-result':
      return isCount(v.id) && Array.isArray(v.names) && v.names.length <= 100_000 && v.names.every((n) => typeof n === 'string');
    case 'lint/error':
      return (v.id === null || isCount(v.id)) && typeof v.during === 'string' && typeof v.message === 'string' && typeof v.fatal === 'boolean';
    default:
      return false;
  }
}

// ================================================================ 3D view
//
// The farm's 3D view renders in its own worker (`scene/render.worker.ts`) on
// an OffscreenCanvas, so WebGL (and, with software rendering, every
// rasterised frame) never blocks the page's thread. The page forwards the
// canvas's pointer and wheel events and its size, and what to show; the
// worker answers with statistics, replay frames (to light up the network)
// and probes (screen positions, for tests).
//
// main → render  `render/init` (first, with the canvas), `render/size`, `render/event`,
//                `render/creature`, `render/farm`, `render/poses`, `render/replay`,
//                `render/follow`, `render/frame-view`, `render/budget`, `render/enabled`, `render/probe`.
// render → main  `render/ready`, `render/stats`, `render/replay-frame`,
//                `render/probe-result`, `render/cursor`, `render/error`.

/** What the view shows, as it reports it. */
export type SceneContent = 'empty' | 'farm' | 'single';

/** Read-only numbers of the 3D view for the status line and the tests. */
export interface SceneStats {
  content: SceneContent;
  creatures: number;
  framesRendered: number;
  poseUpdates: number;
  /** Mean time of one `render` call (ms): the CPU side of a frame. */
  renderMs: number;
  /** Whether WebGL runs on the CPU (fewer pixels, lower frame rate, see scene/farm-scene.ts). */
  software: boolean;
}

/** A pointer or wheel event of the canvas, coordinates relative to the canvas (CSS px). */
export interface ForwardedEvent {
  kind: 'pointerdown' | 'pointermove' | 'pointerup' | 'pointercancel' | 'wheel' | 'contextmenu';
  pointerId: number;
  pointerType: string;
  button: number;
  buttons: number;
  clientX: number;
  clientY: number;
  deltaX: number;
  deltaY: number;
  deltaMode: number;
  ctrlKey: boolean;
  metaKey: boolean;
  shiftKey: boolean;
  altKey: boolean;
}

/** One creature part as the renderer draws it (see farm/part-shapes.ts). */
export type RenderPart =
  | { name: string; colour: string; kind: 'box'; size: [number, number, number] }
  | { name: string; colour: string; kind: 'capsule'; radius: number; length: number }
  | { name: string; colour: string; kind: 'sphere'; radius: number };

/** Main thread → render worker. */
export type MainToRender =
  | { type: 'render/init'; canvas: OffscreenCanvas; width: number; height: number; pixelRatio: number }
  | { type: 'render/size'; width: number; height: number; pixelRatio: number }
  | { type: 'render/event'; event: ForwardedEvent }
  | { type: 'render/creature'; parts: RenderPart[]; capacity: number; walking: boolean }
  | { type: 'render/farm'; count: number; species: Uint32Array }
  | { type: 'render/poses'; poses: Float32Array }
  | { type: 'render/replay'; poses: Float32Array; frameCount: number; partCount: number; dtSeconds: number; species: number }
  | { type: 'render/follow'; on: boolean }
  | { type: 'render/frame-view' }
  | { type: 'render/budget'; mode: SpeedMode }
  /** Switches drawing on or off (off: no frames at all, for slow machines and for measuring evaluation alone). */
  | { type: 'render/enabled'; on: boolean }
  | { type: 'render/probe'; id: number; n: number };

/** Render worker → main thread. */
export type RenderToMain =
  | { type: 'render/ready'; software: boolean }
  | { type: 'render/stats'; stats: SceneStats }
  | { type: 'render/replay-frame'; frame: number }
  | { type: 'render/probe-result'; id: number; points: Array<[number, number]> }
  | { type: 'render/cursor'; cursor: string }
  | { type: 'render/error'; message: string };

const EVENT_KINDS: readonly string[] = ['pointerdown', 'pointermove', 'pointerup', 'pointercancel', 'wheel', 'contextmenu'];
const isFinite3 = (v: unknown): boolean => Array.isArray(v) && v.length === 3 && v.every(isFiniteNumber);

function isRenderPart(v: unknown): v is RenderPart {
  if (!isObject(v) || typeof v.name !== 'string' || typeof v.colour !== 'string') return false;
  switch (v.kind) {
    case 'box':
      return isFinite3(v.size);
    case 'capsule':
      return isFiniteNumber(v.radius) && isFiniteNumber(v.length);
    case 'sphere':
      return isFiniteNumber(v.radius);
    default:
      return false;
  }
}

function isForwardedEvent(v: unknown): v is ForwardedEvent {
  return (
    isObject(v) &&
    typeof v.kind === 'string' &&
    EVENT_KINDS.includes(v.kind) &&
    [v.pointerId, v.button, v.buttons, v.clientX, v.clientY, v.deltaX, v.deltaY, v.deltaMode].every(isFiniteNumber) &&
    typeof v.pointerType === 'string' &&
    [v.ctrlKey, v.metaKey, v.shiftKey, v.altKey].every((b) => typeof b === 'boolean')
  );
}

const isSize = (v: Record<string, unknown>): boolean =>
  isFiniteNumber(v.width) && isFiniteNumber(v.height) && isFiniteNumber(v.pixelRatio) && (v.width as number) >= 0 && (v.height as number) >= 0 && (v.pixelRatio as number) > 0;

/** Is `v` a message the render worker understands? */
export function isMainToRender(v: unknown): v is MainToRender {
  if (!isObject(v)) return false;
  switch (v.type) {
    case 'render/init':
      return typeof OffscreenCanvas !== 'undefined' && v.canvas instanceof OffscreenCanvas && isSize(v);
    case 'render/size':
      return isSize(v);
    case 'render/event':
      return isForwardedEvent(v.event);
    case 'render/creature':
      return Array.isArray(v.parts) && v.parts.length > 0 && v.parts.length <= 64 && v.parts.every(isRenderPart) && isInt(v.capacity, 1, 10_000) && typeof v.walking === 'boolean';
    case 'render/farm':
      return isInt(v.count, 0, 10_000) && v.species instanceof Uint32Array;
    case 'render/poses':
      return v.poses instanceof Float32Array;
    case 'render/replay':
      return v.poses instanceof Float32Array && isCount(v.frameCount) && isInt(v.partCount, 1, 64) && isFiniteNumber(v.dtSeconds) && (v.dtSeconds as number) > 0 && isCount(v.species) && v.poses.length >= (v.frameCount as number) * (v.partCount as number) * 7;
    case 'render/follow':
      return typeof v.on === 'boolean';
    case 'render/frame-view':
      return true;
    case 'render/budget':
      return isSpeedMode(v.mode);
    case 'render/enabled':
      return typeof v.on === 'boolean';
    case 'render/probe':
      return isCount(v.id) && isInt(v.n, 0, 10_000);
    default:
      return false;
  }
}

function isSceneStats(v: unknown): v is SceneStats {
  return (
    isObject(v) &&
    (v.content === 'empty' || v.content === 'farm' || v.content === 'single') &&
    isCount(v.creatures) &&
    isCount(v.framesRendered) &&
    isCount(v.poseUpdates) &&
    isFiniteNumber(v.renderMs) &&
    typeof v.software === 'boolean'
  );
}

/** Is `v` a message the main thread understands from the render worker? */
export function isRenderToMain(v: unknown): v is RenderToMain {
  if (!isObject(v)) return false;
  switch (v.type) {
    case 'render/ready':
      return typeof v.software === 'boolean';
    case 'render/stats':
      return isSceneStats(v.stats);
    case 'render/replay-frame':
      return isCount(v.frame);
    case 'render/probe-result':
      return isCount(v.id) && Array.isArray(v.points) && v.points.every((p) => Array.isArray(p) && p.length === 2 && p.every(isFiniteNumber));
    case 'render/cursor':
      return typeof v.cursor === 'string' && v.cursor.length < 40;
    case 'render/error':
      return typeof v.message === 'string';
    default:
      return false;
  }
}
