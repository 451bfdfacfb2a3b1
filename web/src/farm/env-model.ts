/**
 * The page's record of one evolution environment: what it runs, where it
 * is (loading, ready, running, paused, failed), and what it has produced
 * (fitness and species histories, the generation the task was first solved
 * at, throughput). Messages from the environment worker are applied here and
 * the views render from it, so the views never keep state of their own and
 * this logic is unit-tested without a browser. Pure data, no DOM.
 */
import { FitnessHistoryRecorder } from '../neat/fitness-history';
import type { EnvInfo, GenerationReport } from '../protocol/env';
import type { EvaluatorDiagnostic, FitnessHistory, SpeedMode } from '../protocol/views';
import { SpeciesHistory, type SpeciesSizes } from './species-history';

/** Where an environment is. */
/** `pausing`: paused, but the generation under way still runs to its end (turbo). */
export type EnvStatus = 'loading' | 'ready' | 'running' | 'pausing' | 'paused' | 'failed';

/** What an environment was started with (shown on its tab). */
export interface EnvSetup {
  /** The task's name (a built-in id, or an imported creature's template). */
  task: string;
  seed: number;
  population: number;
  episodeSeconds: number;
  helpers: number;
}

/** Throughput of the last finished generation. */
export interface Throughput {
  evaluationsPerSecond: number;
  creatureStepsPerSecond: number;
  generationSeconds: number;
  workers: number;
}

/** Fitness history entries kept for the chart. */
const MAX_HISTORY = 2_000;
/** Recent generation timings kept. */
const MAX_RECENT = 64;

/** One finished generation's timing. */
export interface RecentGeneration {
  generation: number;
  best: number;
  mean: number;
  evaluateMs: number;
  /** Evaluator time summed over the workers (GenerationReport.busyMs). */
  busyMs: number;
  advanceMs: number;
  creatureSteps: number;
  workers: number;
  /** performance.now() when the report reached the page (ms). */
  at: number;
}

/**
 * What the charts and numbers of a run are drawn from, as saved with its
 * checkpoint: a resumed run shows its whole past, not only what follows.
 */
export interface RunHistory {
  fitness: FitnessHistory;
  species: SpeciesSizes[];
  solvedAt: number | null;
  /** The last finished generation's report (the stats tiles), null before the first. */
  last: GenerationReport | null;
}

export class EnvModel {
  status: EnvStatus = 'loading';
  mode: SpeedMode;
  info: EnvInfo | null = null;
  /** The generation under way (or next to run). */
  generation = 0;
  last: GenerationReport | null = null;
  readonly fitness = new FitnessHistoryRecorder(MAX_HISTORY);
  readonly species = new SpeciesHistory(MAX_HISTORY);
  /** First generation whose champion met the task's solved criterion (the engine's verdict). */
  solvedAt: number | null = null;
  throughput: Throughput | null = null;
  /** Progress of the generation under way, 0–1. */
  progress = 0;
  progressPhase: 'evaluate' | 'watch' = 'evaluate';
  /** The last error, shown on the page; `fatal` ones stopped the environment. */
  error: { during: string; message: string; fatal: boolean } | null = null;
  /** The evaluator text in force, and the one being edited if it is not valid. */
  evaluatorInForce: string;
  evaluatorDraft: string;
  evaluatorProblems: EvaluatorDiagnostic[] = [];
  /** Generation from which the evaluator in force applies. */
  evaluatorFrom = 0;
  /** Generations finished since the page started this environment. */
  generationsDone = 0;
  /** The last generations' timings and when (performance.now(), ms) their reports arrived, for the benchmark. */
  readonly recent: RecentGeneration[] = [];

  constructor(
    readonly id: number,
    /** What the run started with (an opened run file's own, once the worker has read it). */
    public setup: EnvSetup,
    mode: SpeedMode,
    evaluator: string,
  ) {
    this.mode = mode;
    this.evaluatorInForce = evaluator;
    this.evaluatorDraft = evaluator;
  }

  applyReady(info: EnvInfo): void {
    this.info = info;
    this.generation = info.generation;
    if (this.status === 'loading') this.status = 'ready';
  }

  /**
   * Takes the worker's state; returns whether the status or the mode changed
   * (the worker also sends its state after every generation, when often only
   * the counter moved).
   */
  applyState(running: boolean, mode: SpeedMode, generation: number, finishing = false): boolean {
    if (this.status === 'failed') return false;
    const before = `${this.status} ${this.mode}`;
    this.mode = mode;
    this.generation = generation;
    const started =
      this.generationsDone > 0 || this.status === 'running' || this.status === 'pausing' || this.status === 'paused';
    if (running) this.status = 'running';
    else if (!this.info) this.status = 'loading';
    else if (finishing) this.status = 'pausing';
    else this.status = started ? 'paused' : 'ready';
    return `${this.status} ${this.mode}` !== before;
  }

  applyProgress(phase: 'evaluate' | 'watch', done: number, total: number): void {
    this.progressPhase = phase;
    this.progress = total > 0 ? Math.min(1, done / total) : 0;
  }

  applyGeneration(r: GenerationReport, now = 0): void {
    this.recent.push({
      generation: r.generation,
      best: r.best,
      mean: r.mean,
      evaluateMs: r.evaluateMs,
      busyMs: r.busyMs,
      advanceMs: r.advanceMs,
      creatureSteps: r.creatureSteps,
      workers: r.workers,
      at: now,
    });
    if (this.recent.length > MAX_RECENT) this.recent.shift();
    this.last = r;
    this.generationsDone += 1;
    this.generation = r.generation + 1;
    this.fitness.push(r.generation, r.best, r.mean);
    this.species.push(r.generation, r.species);
    if (r.firstSolvedGeneration !== null && this.solvedAt === null) this.solvedAt = r.firstSolvedGeneration;
    const seconds = Math.max(1e-6, r.evaluateMs / 1000);
    const population = r.species.reduce((a, s) => a + s.size, 0);
    this.throughput = {
      evaluationsPerSecond: population / seconds,
      creatureStepsPerSecond: r.creatureSteps / seconds,
      generationSeconds: (r.evaluateMs + r.advanceMs) / 1000,
      workers: r.workers,
    };
    this.progress = 0;
  }

  /** The run's history, for saving it (copies of the series; reports are never changed once received). */
  history(): RunHistory {
    return {
      fitness: this.fitness.snapshot(),
      species: this.species.snapshot(),
      solvedAt: this.solvedAt,
      last: this.last,
    };
  }

  /**
   * Takes a saved run's history before its environment reports ready, so
   * the charts continue it; `generationsDone` stays at 0 (none were run by
   * this page).
   */
  restoreHistory(h: RunHistory): void {
    const { generations, best, mean } = h.fitness;
    generations.forEach((g, i) => this.fitness.push(g, best[i] as number, mean[i] as number));
    for (const e of h.species) this.species.pushSizes(e);
    this.solvedAt = h.solvedAt;
    this.last = h.last;
    if (h.last) this.generation = h.last.generation + 1;
  }

  /** The result of handing an evaluator to the environment. */
  applyEvaluatorResult(source: string, diagnostics: EvaluatorDiagnostic[], fromGeneration: number): void {
    if (diagnostics.length === 0) {
      this.evaluatorInForce = source;
      this.evaluatorFrom = fromGeneration;
      this.evaluatorProblems = [];
    } else {
      this.evaluatorProblems = diagnostics;
    }
  }

  applyError(during: string, message: string, fatal: boolean): void {
    this.error = { during, message, fatal };
    if (fatal) this.status = 'failed';
  }

  /** True while the evaluator being edited differs from the one in force. */
  get evaluatorPending(): boolean {
    return this.evaluatorDraft !== this.evaluatorInForce;
  }
}
