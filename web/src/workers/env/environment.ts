/**
 * One evolution environment inside its worker: the population with its task,
 * evaluator, seed and parameters (`SimEnvironment`), run at one of two
 * speeds:
 *
 * - turbo: the generation's genomes go in contiguous chunks to the helper
 *   workers (`helper-pool.ts`), which return fitness in chunk order; nothing
 *   is streamed, and after each generation the champion's episode is
 *   recorded and posted for the page to replay in a loop;
 * - watch: every creature of the generation is stepped here at real time and
 *   one Float32Array of all poses is posted per frame.
 *
 * What to do when (run, pause, step, a failure, a trap) is the session's
 * to decide (`session-state.ts`, a pure reducer); this class is its glue:
 * it hands the session every command and report, carries out the effects
 * it returns against the engine, the helpers, the timers and the page, and
 * keeps the watch clock. New evaluators and NEAT parameters apply from the
 * next generation. A WASM trap stops this environment and is reported; the
 * page replaces the worker.
 */
import type { ChampionReplay, EnvInit, EnvToMain } from '../../protocol/env';
import type { NetworkView, SpeedMode } from '../../protocol/views';
import { parseDiagnosticsJson } from '../diagnostics-json';
import type { SimEnvironment } from '../sim-binding';
import { describeFailure, Yielder } from '../worker-kit';
import { generationReport, readChampion, recordChampionReplay } from './champion';
import { FitnessAssembler, scheduleChunks, type Chunk } from './chunking';
import { HelperPool } from './helper-pool';
import {
  initialSession,
  sessionReducer,
  sessionStatus,
  type SessionEffect,
  type SessionEvent,
  type SessionState,
} from './session-state';
import { parseSimGenerationStats } from './sim-stats';

/** Posts a message to the page (the worker's `postMessage`). */
export type PostToMain = (msg: EnvToMain, transfer?: Transferable[]) => void;

/** Least milliseconds between two progress messages. */
const PROGRESS_MS = 80;
/**
 * Most frames one watch tick may catch up: if the machine cannot simulate
 * the whole generation at real time, watch mode slows down instead of
 * jumping.
 */
const WATCH_MAX_CATCHUP_FRAMES = 4;
/** Budget of one slice of work between two looks at the message queue (ms). */
const SLICE_MS = 25;

/** The clock of the watch generation under way (real time, so it is the glue's, not the session's). */
interface WatchClock {
  startedAt: number;
  framesDone: number;
  totalFrames: number;
  /** When pause froze it, null while it runs. */
  pausedAt: number | null;
}

export class Environment {
  /** What the environment is doing; changed only by `dispatch` (`session-state.ts`). */
  private session: SessionState;
  private readonly yielder = new Yielder();
  private watchTimer: ReturnType<typeof setTimeout> | null = null;
  private watch: WatchClock | null = null;
  private lastProgressAt = 0;
  /**
   * The evaluator source the helpers hold. Which evaluator is in force is
   * Rust's to say (`beginGeneration`); this only saves sending it again.
   */
  private helperEvaluator: string;
  private pool: HelperPool | null = null;
  private readonly frames: number;
  private readonly dtSeconds: number;
  /** The last finished generation's champion network (read once per generation, for the report and the replay). */
  private championNetwork: NetworkView | null = null;
  /** Species of the last finished generation's champion (the replay's colour). */
  private lastChampionSpecies = 0;

  constructor(
    private readonly env: SimEnvironment,
    private readonly init: EnvInit,
    private readonly post: PostToMain,
    frames: number,
    dtSeconds: number,
    /** Called after every finished generation's report (the worker posts the checkpoint). */
    private readonly afterGeneration: () => void = () => {},
  ) {
    this.session = initialSession(init.mode, init.visible, env.generation());
    this.helperEvaluator = init.evaluator;
    this.frames = frames;
    this.dtSeconds = dtSeconds;
  }

  /** Starts the helpers (if any) and reports the environment as ready. */
  async start(): Promise<void> {
    const { task, helpers, module } = this.init;
    if (helpers > 0) {
      const pool = new HelperPool(helpers, module, task.taskJson, task.creatureJson, this.helperEvaluator);
      try {
        await pool.ready();
        this.pool = pool;
      } catch (err) {
        pool.terminate();
        this.post({
          type: 'env/error',
          envId: this.init.envId,
          during: 'starting the helper workers',
          message: `${err instanceof Error ? err.message : String(err)}; this environment evaluates on its own worker instead`,
          fatal: false,
        });
      }
    }
    this.post({
      type: 'env/ready',
      envId: this.init.envId,
      info: {
        populationSize: this.env.populationSize(),
        partShapesJson: this.env.partShapesJson(),
        worldShapesJson: this.env.worldShapesJson(),
        dtSeconds: this.dtSeconds,
        helpers: this.pool?.size ?? 0,
        generation: this.env.generation(),
      },
    });
    this.postInitial();
    this.postState();
  }

  /**
   * Posts the generation awaiting evaluation at rest (before Start, after
   * Reset): `watchBegin` puts every creature at frame 0 of its episode and
   * `watchPoses` reads those poses without stepping. Nothing of the
   * population or its RNG changes (the watch state is dropped by the next
   * `watchBegin` or `advance`), so the run is the same as without it.
   */
  private postInitial(): void {
    let poses: Float32Array;
    let species: Uint32Array;
    const generation = this.env.generation();
    try {
      this.env.watchBegin();
      poses = this.env.watchPoses();
      species = this.env.speciesOfGenomes();
    } catch (err) {
      this.fail(`placing generation ${generation} at rest`, err, false);
      return;
    }
    this.post({ type: 'env/initial', envId: this.init.envId, generation, creatures: species.length, species, poses }, [
      species.buffer,
      poses.buffer,
    ]);
  }

  // ---------------------------------------------------------------- commands

  run(): void {
    this.dispatch({ type: 'run' });
  }

  pause(): void {
    this.dispatch({ type: 'pause' });
  }

  step(): void {
    this.dispatch({ type: 'step' });
  }

  setMode(mode: SpeedMode): void {
    this.dispatch({ type: 'mode', mode });
  }

  setVisible(visible: boolean): void {
    this.dispatch({ type: 'visible', visible });
  }

  setEvaluator(source: string): void {
    let diagnosticsJson: string;
    try {
      diagnosticsJson = this.env.setEvaluator(source);
    } catch (err) {
      this.fail('checking the new evaluator', err, false);
      return;
    }
    // Accepted, it applies from the next beginGeneration (Rust keeps it until then).
    const diagnostics = parseDiagnosticsJson(diagnosticsJson);
    this.post({
      type: 'env/evaluator-result',
      envId: this.init.envId,
      source,
      diagnostics,
      fromGeneration: this.nextGeneration(),
    });
  }

  setActiveHelpers(n: number): void {
    this.pool?.setActive(n);
  }

  setNeat(overridesJson: string): void {
    let error = '';
    try {
      this.env.setNeatOverrides(overridesJson);
    } catch (err) {
      // A refusal is an Error with the engine's message; a trap stops the environment.
      const d = describeFailure(err);
      if (d.fatal) {
        this.dispatch({
          type: 'failed',
          during: 'applying the NEAT parameters',
          message: d.message,
          fatal: true,
          endsGeneration: false,
        });
        return;
      }
      error = d.message;
    }
    // The new settings breed the offspring of the generation awaiting (or under) evaluation.
    this.post({ type: 'env/neat-result', envId: this.init.envId, error, fromGeneration: this.safeGeneration() + 1 });
  }

  dispose(): void {
    this.dispatch({ type: 'dispose' });
  }

  // ---------------------------------------------------------------- the session

  /** Hands `event` to the session and carries out its effects in order. */
  private dispatch(event: SessionEvent): void {
    const { state, effects } = sessionReducer(this.session, event);
    this.session = state;
    for (const effect of effects) this.perform(effect);
  }

  private perform(effect: SessionEffect): void {
    switch (effect.kind) {
      case 'post-state':
        this.postState();
        break;
      case 'begin-generation':
        this.startGeneration(effect.mode);
        break;
      case 'freeze-watch':
        if (this.watch) this.watch.pausedAt = performance.now();
        break;
      case 'resume-watch': {
        const w = this.watch;
        if (!w || w.pausedAt === null) break;
        // Shift the start so the creatures continue from where they froze.
        w.startedAt += performance.now() - w.pausedAt;
        w.pausedAt = null;
        this.scheduleWatch(0);
        break;
      }
      case 'fast-forward-watch':
        if (this.watch) this.watch.pausedAt = null;
        this.scheduleWatch(0);
        break;
      case 'post-replay':
        this.postReplay();
        break;
      case 'yield-then-pump':
        this.yielder.then(() => this.dispatch({ type: 'pump' }));
        break;
      case 'post-error':
        this.post({
          type: 'env/error',
          envId: this.init.envId,
          during: effect.during,
          message: effect.message,
          fatal: effect.fatal,
        });
        break;
      case 'stop-helpers':
        this.pool?.terminate();
        break;
      case 'release':
        if (this.watchTimer !== null) clearTimeout(this.watchTimer);
        this.yielder.cancel();
        this.pool?.terminate();
        break;
    }
  }

  /** True once nothing may touch the engine any more (disposed, or trapped). */
  private get stopped(): boolean {
    return this.session.disposed || this.session.poisoned;
  }

  // ---------------------------------------------------------------- generations

  /** The first generation a change made now applies to. */
  private nextGeneration(): number {
    const g = this.session.poisoned ? 0 : this.env.generation();
    return this.session.inFlight.kind === 'none' ? g : g + 1;
  }

  private startGeneration(mode: SpeedMode): void {
    try {
      // Rust switches to an evaluator accepted since the last generation here
      // and says which one is in force; the helpers get it only when it changed.
      const source = this.env.beginGeneration();
      if (this.pool && source !== this.helperEvaluator) this.pool.setEvaluator(source);
      this.helperEvaluator = source;
      if (mode === 'watch') this.beginWatch();
      else this.beginTurbo();
    } catch (err) {
      this.fail(`starting generation ${this.safeGeneration()}`, err, true);
    }
  }

  private safeGeneration(): number {
    if (this.session.poisoned) return 0;
    try {
      return this.env.generation();
    } catch {
      return 0;
    }
  }

  private progress(done: number, total: number, phase: 'evaluate' | 'watch', force = false): void {
    const now = performance.now();
    if (!force && now - this.lastProgressAt < PROGRESS_MS) return;
    this.lastProgressAt = now;
    this.post({ type: 'env/progress', envId: this.init.envId, phase, done, total });
  }

  /** Turbo: evaluates the generation on the helpers (or here), then advances. */
  private beginTurbo(): void {
    const generation = this.env.generation();
    this.dispatch({ type: 'began', kind: 'turbo', generation });
    const t0 = performance.now();
    const size = this.env.populationSize();
    const species = this.env.speciesOfGenomes();
    const assembler = new FitnessAssembler(size);
    this.progress(0, size, 'evaluate', true);
    const seed = this.env.evaluationSeed();
    const workers = this.pool?.activeCount ?? 1;
    const chunks = scheduleChunks(size, workers);
    void this.evaluateTurbo(generation, chunks, seed, assembler).then((ok) => {
      if (ok)
        this.finishGeneration(
          assembler.fitness,
          assembler.flags,
          species,
          performance.now() - t0,
          assembler.busyMs,
          workers,
          'turbo',
          size * this.frames,
        );
    });
  }

  /** Evaluates every chunk into `assembler`; false when it failed (reported) or the engine stopped meanwhile. */
  private async evaluateTurbo(
    generation: number,
    chunks: Chunk[],
    seed: number,
    assembler: FitnessAssembler,
  ): Promise<boolean> {
    try {
      if (this.pool) {
        const withBytes = chunks.map((c) => ({ ...c, genomes: this.env.genomesBinary(c.start, c.end) }));
        await this.pool.run(withBytes, seed, (start, fitness, flags, ms) => {
          assembler.put(start, fitness, flags, ms);
          this.progress(assembler.done, assembler.total, 'evaluate');
        });
      } else {
        await this.evaluateLocally(chunks, assembler);
      }
      if (this.stopped) return false;
      if (!assembler.complete) throw new Error(`only ${assembler.done} of ${assembler.total} genomes were evaluated`);
      return true;
    } catch (err) {
      if (this.pool?.broken) {
        // A helper died (its own trap or a crash): evaluate here from now on;
        // if the cause is in a genome, the same error comes back from here.
        this.pool.terminate();
        this.pool = null;
      }
      this.fail(`evaluating generation ${generation}`, err, true);
      return false;
    }
  }

  /**
   * Evaluates chunk after chunk in this worker with the environment's own
   * evaluator (`evaluateRange`), yielding between them so messages are handled.
   */
  private evaluateLocally(chunks: Chunk[], assembler: FitnessAssembler): Promise<void> {
    return new Promise((resolve, reject) => {
      let i = 0;
      const next = (): void => {
        if (this.stopped) return resolve();
        try {
          const started = performance.now();
          while (i < chunks.length && performance.now() - started < SLICE_MS) {
            const c = chunks[i] as Chunk;
            const t = performance.now();
            const batch = this.env.evaluateRange(c.start, c.end);
            try {
              assembler.put(c.start, batch.fitness, batch.flags, performance.now() - t);
            } finally {
              batch.free();
            }
            i += 1;
          }
          this.progress(assembler.done, assembler.total, 'evaluate');
        } catch (err) {
          // Passed on as thrown, so a trap is still recognised as one.
          reject(err);
          return;
        }
        if (i < chunks.length) this.yielder.then(next);
        else resolve();
      };
      next();
    });
  }

  /** Watch: starts stepping every creature of the generation at real time. */
  private beginWatch(): void {
    const generation = this.env.generation();
    this.env.watchBegin();
    this.dispatch({ type: 'began', kind: 'watch', generation });
    this.watch = { startedAt: performance.now(), framesDone: 0, totalFrames: this.frames, pausedAt: null };
    const species = this.env.speciesOfGenomes();
    const creatures = this.env.populationSize();
    this.post({ type: 'env/watch-begin', envId: this.init.envId, creatures, species }, [species.buffer]);
    this.progress(0, this.frames, 'watch', true);
    this.scheduleWatch(0);
  }

  private scheduleWatch(delayMs: number): void {
    if (this.watchTimer !== null) clearTimeout(this.watchTimer);
    this.watchTimer = setTimeout(
      () => {
        this.watchTimer = null;
        this.watchTick();
      },
      Math.max(0, delayMs),
    );
  }

  /** Posts every creature's current pose (copied out of the WASM memory only here, when it is shown). */
  private postPoses(): void {
    const poses = this.env.watchPoses();
    this.post({ type: 'env/poses', envId: this.init.envId, poses }, [poses.buffer]);
  }

  private watchTick(): void {
    const f = this.session.inFlight;
    const w = this.watch;
    if (f.kind !== 'watch' || !w || this.stopped) return;
    const fast = f.fast;
    if (!fast && !this.session.running) return; // paused: the clock resumes on run
    const dtMs = this.dtSeconds * 1000;
    const visible = this.session.visible;
    try {
      if (fast) {
        // As fast as possible, in slices; poses only every slice so the view follows.
        const started = performance.now();
        let stepped = false;
        while (w.framesDone < w.totalFrames && !this.env.watchDone() && performance.now() - started < SLICE_MS) {
          const n = Math.min(10, w.totalFrames - w.framesDone);
          this.env.watchStep(n);
          w.framesDone += n;
          stepped = true;
        }
        if (stepped && visible) this.postPoses();
      } else {
        const now = performance.now();
        const due = Math.min(w.totalFrames, Math.floor((now - w.startedAt) / dtMs) + 1);
        const n = Math.min(WATCH_MAX_CATCHUP_FRAMES, due - w.framesDone);
        if (n > 0) {
          this.env.watchStep(n);
          w.framesDone += n;
          if (visible) this.postPoses();
          // Fell behind (slow machine): move the clock so the view slows instead of skipping.
          if (due - w.framesDone > WATCH_MAX_CATCHUP_FRAMES) w.startedAt = now - w.framesDone * dtMs;
        }
      }
      this.progress(w.framesDone, w.totalFrames, 'watch');
      if (w.framesDone >= w.totalFrames || this.env.watchDone()) {
        const fitness = this.env.watchFitness();
        const flags = this.env.watchFlags();
        const species = this.env.speciesOfGenomes();
        const seconds = (performance.now() - w.startedAt) / 1000;
        this.watch = null;
        // Watch mode steps every creature here, between frames: its busy time is not measured apart.
        this.finishGeneration(
          fitness,
          flags,
          species,
          seconds * 1000,
          seconds * 1000,
          1,
          fast ? 'turbo' : 'watch',
          fitness.length * w.totalFrames,
        );
        return;
      }
    } catch (err) {
      this.watch = null;
      this.fail(`watching generation ${f.generation}`, err, true);
      return;
    }
    if (fast) this.yielder.then(() => this.watchTick());
    else this.scheduleWatch(w.startedAt + (w.framesDone + 1) * dtMs - performance.now());
  }

  /** Speciates and reproduces, reports the generation, records the champion, continues. */
  private finishGeneration(
    fitness: Float64Array,
    flags: Uint8Array,
    species: Uint32Array,
    evaluateMs: number,
    busyMs: number,
    workers: number,
    mode: SpeedMode,
    creatureSteps: number,
  ): void {
    let statsJson: string;
    const t0 = performance.now();
    try {
      statsJson = this.env.advance(fitness, flags, creatureSteps);
    } catch (err) {
      this.fail('speciating and reproducing', err, true);
      return;
    }
    const advanceMs = performance.now() - t0;
    try {
      const s = parseSimGenerationStats(statsJson);
      const { network, gait } = readChampion(this.env, s.generation);
      this.championNetwork = network;
      const report = generationReport(s, { evaluateMs, busyMs, advanceMs, workers, mode });
      this.post({ type: 'env/generation', envId: this.init.envId, report, network, gait });
      this.lastChampionSpecies = species[s.championIndex] ?? 0;
    } catch (err) {
      this.fail('reading the generation statistics', err, true);
      return;
    }
    try {
      this.afterGeneration();
    } catch (err) {
      this.fail('saving the checkpoint', err, true);
      return;
    }
    this.dispatch({ type: 'finished', ranAs: mode });
  }

  /** Records the champion's episode and posts it for the page to replay. */
  private postReplay(): void {
    if (!this.session.visible) return;
    let replay: ChampionReplay;
    try {
      replay = recordChampionReplay(this.env, this.championNetwork, this.lastChampionSpecies);
    } catch (err) {
      this.fail('recording the champion', err, false);
      return;
    }
    this.post({ type: 'env/replay', envId: this.init.envId, replay }, [replay.poses.buffer, replay.activations.buffer]);
  }

  private postState(): void {
    this.post({
      type: 'env/state',
      envId: this.init.envId,
      ...sessionStatus(this.session),
      generation: this.safeGeneration(),
    });
  }

  /**
   * Reports a failure (a trap also poisons this worker: the page replaces
   * it); `endsGeneration`: the generation under way is abandoned.
   */
  private fail(during: string, err: unknown, endsGeneration: boolean): void {
    const d = describeFailure(err);
    this.dispatch({ type: 'failed', during, message: d.message, fatal: d.fatal, endsGeneration });
  }
}
