/**
 * The XOR evolution worker: a module Web Worker that owns one
 * `NeatPopulation` from the WASM module and evolves it on XOR.
 *
 * Per generation: one `activateBatch` call per genome on the four cases
 * (one row each), fitness 4 − Σ error² in JS (rounded as the Rust experiment
 * does), then one `advance(Float64Array)` with every fitness. Generations run in slices of about SLICE_MS so pause
 * messages are handled promptly; progress goes to the page at most every
 * PROGRESS_MS (plus always on stop). Messages are in `protocol/xor.ts`.
 */
import init, { NeatPopulation, xorConfigJson } from '../wasm/pkg/creature_farm.js';
import { FitnessHistoryRecorder } from '../neat/fitness-history';
import { networkViewFromJson } from '../neat/genome-view';
import { parseGenerationStats } from '../neat/stats';
import { isXorSolved, XOR_CASES, XOR_INPUTS, XOR_OUTPUTS, xorFitness, xorInputBatch } from './xor-task';
import type { NetworkView } from '../protocol/views';
import {
  isMainToWorker,
  type StopReason,
  type WorkerToMain,
  type XorProgress,
  type XorRunSettings,
} from '../protocol/xor';
import { describeFailure, Yielder } from '../workers/worker-kit';

declare const self: DedicatedWorkerGlobalScope;

/** Milliseconds of evolution between two looks at the message queue. */
const SLICE_MS = 30;
/** Least milliseconds between two progress messages. */
const PROGRESS_MS = 100;
/** Fitness history entries kept for the chart; older ones are thinned out beyond this. */
const MAX_HISTORY = 2_000;

/** Set after a WASM trap: this worker's instance must not run again. */
let poisoned = false;

function post(msg: WorkerToMain): void {
  self.postMessage(msg);
}

function reportError(during: string, err: unknown): void {
  const described = describeFailure(err);
  if (described.fatal) poisoned = true;
  post({ type: 'error', during, message: described.message, fatal: described.fatal });
}

/** One evolution run; a new `xor/start` replaces it. */
class XorRun {
  private readonly batch = xorInputBatch();
  private readonly history = new FitnessHistoryRecorder(MAX_HISTORY);
  private solvedAt: number | null = null;
  private last: Omit<XorProgress, 'generationsPerSecond' | 'history'> | null = null;
  private running = false;
  private finished = false;
  private lastPostAt = 0;
  private generationsSincePost = 0;
  private disposed = false;
  private diagramErrorReported = false;
  /** Generations evaluated and milliseconds spent evaluating them (pauses and yields excluded). */
  private generationsRun = 0;
  private activeMs = 0;

  constructor(
    private readonly pop: NeatPopulation,
    private readonly settings: XorRunSettings,
  ) {}

  /**
   * Evaluates the current generation and advances the population. Mirrors
   * `neat::experiments::xor::run`: the run is solved at the first generation
   * holding a genome that solves XOR (the first such in index order). That
   * genome (else the generation's best) is the one shown; its JSON is read
   * before `advance` replaces the generation. `advance` still runs on the
   * solving generation, for its species statistics.
   */
  private step(): void {
    const size = this.pop.size();
    const generation = this.pop.generation();
    const fitness = new Float64Array(size);
    let bestIndex = 0;
    let solver = -1;
    let sum = 0;
    const outputs: Float32Array[] = [];
    for (let i = 0; i < size; i += 1) {
      const out = this.pop.activateBatch(i, this.batch, XOR_CASES.length);
      if (out.length !== XOR_CASES.length * XOR_OUTPUTS) {
        throw new Error(
          `activateBatch(${i}) returned ${out.length} values, expected ${XOR_CASES.length * XOR_OUTPUTS}`,
        );
      }
      outputs.push(out);
      const f = xorFitness(out);
      fitness[i] = f;
      sum += f;
      if (f > (fitness[bestIndex] as number)) bestIndex = i;
      if (solver < 0 && isXorSolved(out)) solver = i;
    }
    const shown = solver >= 0 ? solver : bestIndex;
    const shownJson = this.pop.genomeJson(shown);
    const stats = parseGenerationStats(this.pop.advance(fitness));
    let network: NetworkView | null = null;
    try {
      network = networkViewFromJson(shownJson);
    } catch (err) {
      // A genome the diagram cannot read is not a reason to stop evolving;
      // say so once per run.
      if (!this.diagramErrorReported) reportError('reading the genome for the diagram', err);
      this.diagramErrorReported = true;
    }
    if (solver >= 0 && this.solvedAt === null) this.solvedAt = generation;
    const mean = size > 0 ? sum / size : 0;
    const best = size > 0 ? (fitness[bestIndex] as number) : Number.NaN;
    this.history.push(generation, best, mean);
    this.last = {
      generation,
      bestFitness: best,
      meanFitness: mean,
      species: stats.species ?? 0,
      populationSize: size,
      shownOutputs: Array.from(outputs[shown] ?? []),
      solvedAt: this.solvedAt,
      network,
    };
    this.generationsSincePost += 1;
  }

  /**
   * The progress to post. While running, the rate is over the interval since
   * the last post; when the run stops (`whole`), over all the run's compute
   * time, so a short run does not show a rate dominated by start-up.
   */
  private progress(now: number, whole = false): XorProgress {
    const elapsed = Math.max(1, now - this.lastPostAt);
    const rate = whole
      ? (this.generationsRun * 1000) / Math.max(1, this.activeMs)
      : (this.generationsSincePost * 1000) / elapsed;
    this.generationsSincePost = 0;
    this.lastPostAt = now;
    const last = this.last ?? {
      generation: this.pop.generation(),
      bestFitness: Number.NaN,
      meanFitness: Number.NaN,
      species: 0,
      populationSize: this.pop.size(),
      shownOutputs: [],
      solvedAt: null,
      network: null,
    };
    return {
      ...last,
      generationsPerSecond: rate,
      history: this.history.snapshot(),
    };
  }

  private stop(reason: StopReason): void {
    this.running = false;
    if (reason !== 'paused') this.finished = true;
    post({ type: 'xor/stopped', reason, progress: this.progress(performance.now(), true) });
  }

  /** Runs one slice of generations, then yields to the message queue. */
  private slice = (): void => {
    if (!this.running || this.disposed) return;
    const started = performance.now();
    let generation = -1;
    try {
      let more = true;
      do {
        generation = this.pop.generation();
        this.step();
        this.generationsRun += 1;
        if (this.solvedAt !== null || this.pop.generation() >= this.settings.maxGenerations) more = false;
      } while (more && performance.now() - started < SLICE_MS);
      this.activeMs += performance.now() - started;
      if (this.solvedAt !== null) return this.stop('solved');
      if (!more) return this.stop('generation-limit');
    } catch (err) {
      this.running = false;
      this.finished = true;
      // Not `this.pop.generation()`: after a trap the instance must not be called.
      reportError(`evolving generation ${generation}`, err);
      return;
    }
    const now = performance.now();
    if (now - this.lastPostAt >= PROGRESS_MS) post({ type: 'xor/progress', progress: this.progress(now) });
    yielder.then(this.slice);
  };

  start(): void {
    if (this.running || this.finished || this.disposed) return;
    this.running = true;
    this.lastPostAt = performance.now();
    this.generationsSincePost = 0;
    post({ type: 'xor/progress', progress: this.progress(this.lastPostAt) });
    yielder.then(this.slice);
  }

  pause(): void {
    if (this.running) this.stop('paused');
  }

  dispose(): void {
    this.disposed = true;
    this.running = false;
    // After a trap the worker is replaced instead; freeing then could trap again.
    if (!poisoned) this.pop.free();
  }
}

/** Continues a run after pending messages (pause, stop) have been handled. */
const yielder = new Yielder();

let run: XorRun | null = null;

function startRun(settings: XorRunSettings): void {
  run?.dispose();
  run = null;
  let pop: NeatPopulation;
  try {
    pop = new NeatPopulation(settings.configJson, XOR_INPUTS, XOR_OUTPUTS, settings.seed);
  } catch (err) {
    reportError('new NeatPopulation (check the NEAT config)', err);
    return;
  }
  run = new XorRun(pop, settings);
  run.start();
}

async function boot(): Promise<void> {
  try {
    await init();
  } catch (err) {
    // Without its module the worker is useless: fatal, so the page replaces it.
    poisoned = true;
    post({ type: 'error', during: 'loading the WASM module', message: describeFailure(err).message, fatal: true });
    return;
  }
  self.onmessage = (event: MessageEvent<unknown>) => {
    const msg = event.data;
    if (poisoned) {
      post({
        type: 'error',
        during: 'handling a message',
        message: 'this worker hit a WASM trap earlier and must be restarted',
        fatal: true,
      });
      return;
    }
    if (!isMainToWorker(msg)) {
      post({
        type: 'error',
        during: 'reading a message',
        message: `unknown message: ${JSON.stringify(msg)?.slice(0, 200)}`,
        fatal: false,
      });
      return;
    }
    try {
      switch (msg.type) {
        case 'xor/start':
          startRun(msg.settings);
          break;
        case 'xor/pause':
          run?.pause();
          break;
        case 'xor/resume':
          run?.start();
          break;
      }
    } catch (err) {
      reportError(msg.type, err);
    }
  };
  post({ type: 'ready', configJson: JSON.stringify(JSON.parse(xorConfigJson()), null, 2) });
}

void boot();
