/**
 * The XOR teaching demo's channel (`xor/xor-page.ts` ↔ `xor/xor.worker.ts`).
 * Both sides import these types and the guards check what arrives, because
 * `postMessage` data is untyped at run time.
 *
 *   main → worker  `xor/start` (a fresh population from seed + config),
 *                  `xor/pause`, `xor/resume`
 *   worker → main  `ready` once the WASM module is instantiated (with the
 *                  engine's XOR config, the page's starting settings),
 *                  `xor/progress` while generations run (throttled),
 *                  `xor/stopped` when the run ends or pauses (always carries
 *                  the latest progress, so the UI never misses the last one),
 *                  `error` for any failure (WASM errors and panics included).
 *
 * A worker that reported `fatal: true` must be terminated and replaced: its
 * WASM instance may be left inconsistent by a panic.
 */
import { isFailure, isFiniteNumber, isNumberArray, isObject } from './checks';
import { isFitnessHistory, isNetworkView, type FitnessHistory, type NetworkView } from './views';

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
  { type: 'xor/start'; settings: XorRunSettings } | { type: 'xor/pause' } | { type: 'xor/resume' };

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

/** Why a run stopped. */
export type StopReason = 'paused' | 'solved' | 'generation-limit';

/** Worker → main thread. */
export type WorkerToMain =
  /** `configJson`: the engine's XOR experiment config (`xorConfigJson()`), the config box's starting text. */
  | { type: 'ready'; configJson: string }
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
      return typeof v.configJson === 'string';
    case 'xor/progress':
      return isXorProgress(v.progress);
    case 'xor/stopped':
      return typeof v.reason === 'string' && STOP_REASONS.includes(v.reason) && isXorProgress(v.progress);
    case 'error':
      return isFailure(v);
    default:
      return false;
  }
}
