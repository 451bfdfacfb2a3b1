/**
 * The helper workers of one environment (`../eval.worker.ts`, one per core):
 * each loads the task and the evaluator in force, and `run` hands a
 * generation's genome chunks out one at a time to whichever helper is free
 * (so a slow chunk does not hold the others), reporting each result with its
 * start index. Messages are in `protocol/helper.ts`.
 */
import { isHelperToEnv, type EnvToHelper } from '../../protocol/helper';
import type { Chunk } from './chunking';

/** What the pool needs of a helper worker (a `Worker`; a fake in the unit tests). */
export interface HelperWorker {
  postMessage(msg: EnvToHelper, transfer: Transferable[]): void;
  terminate(): void;
  onmessage: ((e: MessageEvent<unknown>) => void) | null;
  onerror: ((e: ErrorEvent) => void) | null;
}

/** Starts helper `index` (the module worker `../eval.worker.ts`). */
function spawnHelper(index: number): HelperWorker {
  return new Worker(new URL('../eval.worker.ts', import.meta.url), { type: 'module', name: `helper-${index}` });
}

/** A helper worker and its state. */
interface HelperSlot {
  worker: HelperWorker;
  /** Chunks sent to it and not answered yet (at most PIPELINE_DEPTH). */
  pending: number;
}

/**
 * Chunks a helper holds at once: the one it evaluates and the next, already
 * in its message queue. Without the second, each chunk ended with the helper
 * idle until this worker (sharing two cores with the helpers, the page and
 * the browser) got scheduled to answer: one helper ran 10 % slower than the
 * same evaluation done here, and two reached only 1.64× of one.
 */
const PIPELINE_DEPTH = 2;

/** A chunk of genomes with its bytes, ready to send. */
export interface GenomeChunk extends Chunk {
  genomes: Uint8Array;
}

/**
 * The helper workers of this environment. `run` hands the chunks out one at
 * a time to whichever helper is free (so a slow chunk does not hold the
 * others), and reports each result with its start index.
 */
export class HelperPool {
  private readonly slots: HelperSlot[] = [];
  private job = 0;
  private current: {
    queue: GenomeChunk[];
    seed: number;
    outstanding: number;
    onResult: (start: number, fitness: Float64Array, flags: Uint8Array, ms: number) => void;
    resolve: () => void;
    reject: (err: Error) => void;
    jobs: Set<number>;
  } | null = null;
  private readyCount = 0;
  /** Helpers that may be busy at once (the page's share of the cores for this environment). */
  private active = Number.MAX_SAFE_INTEGER;
  private readyWaiters: Array<{ resolve: () => void; reject: (err: Error) => void }> = [];
  private failed: Error | null = null;

  constructor(
    count: number,
    module: WebAssembly.Module,
    taskJson: string,
    creatureJson: string,
    evaluator: string,
    spawn: (index: number) => HelperWorker = spawnHelper,
  ) {
    for (let i = 0; i < count; i += 1) {
      const worker = spawn(i);
      const slot: HelperSlot = { worker, pending: 0 };
      worker.onmessage = (e: MessageEvent<unknown>) => this.receive(slot, e.data);
      worker.onerror = (e: ErrorEvent) => {
        e.preventDefault();
        this.fail(new Error(`helper worker ${i} failed: ${e.message || 'it could not start'}`));
      };
      this.slots.push(slot);
      this.send(slot, { type: 'helper/init', module, taskJson, creatureJson, evaluator, index: i });
    }
  }

  get size(): number {
    return this.slots.length;
  }

  /** True once a helper failed for good (the pool must be replaced). */
  get broken(): boolean {
    return this.failed !== null;
  }

  /** Resolves once every helper has loaded the task. */
  ready(): Promise<void> {
    if (this.failed) return Promise.reject(this.failed);
    if (this.readyCount === this.slots.length) return Promise.resolve();
    return new Promise((resolve, reject) => this.readyWaiters.push({ resolve, reject }));
  }

  /** Limits how many helpers work at once (at least one). */
  setActive(n: number): void {
    this.active = Math.max(1, Math.floor(n));
    for (const s of this.slots) this.dispatch(s);
  }

  /** Helpers that will work on the next generation. */
  get activeCount(): number {
    return Math.min(this.active, this.slots.length);
  }

  /** The evaluator for the next chunks sent (call between generations only). */
  setEvaluator(source: string): void {
    for (const s of this.slots) this.send(s, { type: 'helper/evaluator', source });
  }

  /** Evaluates `chunks`; resolves when every one has a result. */
  run(
    chunks: GenomeChunk[],
    seed: number,
    onResult: (start: number, fitness: Float64Array, flags: Uint8Array, ms: number) => void,
  ): Promise<void> {
    if (this.failed) return Promise.reject(this.failed);
    if (this.current) return Promise.reject(new Error('a generation is already being evaluated'));
    return new Promise((resolve, reject) => {
      this.current = {
        queue: [...chunks],
        seed,
        outstanding: chunks.length,
        onResult,
        resolve,
        reject,
        jobs: new Set(),
      };
      if (chunks.length === 0) {
        this.current = null;
        resolve();
        return;
      }
      for (const s of this.slots) this.dispatch(s);
    });
  }

  terminate(): void {
    for (const s of this.slots) s.worker.terminate();
    this.slots.length = 0;
    this.fail(new Error('the helper workers were stopped'));
  }

  private send(slot: HelperSlot, msg: EnvToHelper, transfer: Transferable[] = []): void {
    slot.worker.postMessage(msg, transfer);
  }

  /** Tops `slot` up to PIPELINE_DEPTH chunks, if it is one of the `active` helpers allowed to work. */
  private dispatch(slot: HelperSlot): void {
    const c = this.current;
    if (!c) return;
    if (slot.pending === 0 && this.slots.filter((s) => s.pending > 0).length >= this.active) return;
    while (slot.pending < PIPELINE_DEPTH) {
      // At the tail a second chunk held here could leave another helper idle.
      if (slot.pending > 0 && c.queue.length < this.slots.length) return;
      const chunk = c.queue.shift();
      if (!chunk) return;
      slot.pending += 1;
      const job = (this.job += 1);
      c.jobs.add(job);
      this.send(
        slot,
        {
          type: 'helper/evaluate',
          job,
          start: chunk.start,
          count: chunk.end - chunk.start,
          genomes: chunk.genomes,
          seed: c.seed,
        },
        [chunk.genomes.buffer],
      );
    }
  }

  private receive(slot: HelperSlot, data: unknown): void {
    if (!isHelperToEnv(data)) {
      this.fail(new Error('a helper sent a message of unknown shape'));
      return;
    }
    switch (data.type) {
      case 'helper/ready':
        this.readyCount += 1;
        if (this.readyCount === this.slots.length) {
          for (const w of this.readyWaiters) w.resolve();
          this.readyWaiters = [];
        }
        break;
      case 'helper/result': {
        slot.pending = Math.max(0, slot.pending - 1);
        const c = this.current;
        if (!c || !c.jobs.delete(data.job)) return;
        try {
          c.onResult(data.start, data.fitness, data.flags, data.ms);
        } catch (err) {
          this.finish(err instanceof Error ? err : new Error(String(err)));
          return;
        }
        c.outstanding -= 1;
        if (c.outstanding === 0) this.finish(null);
        else for (const s of this.slots) this.dispatch(s);
        break;
      }
      case 'helper/error':
        slot.pending = 0;
        this.fail(new Error(`${data.during}: ${data.message}`), data.fatal);
        break;
    }
  }

  private finish(err: Error | null): void {
    const c = this.current;
    this.current = null;
    if (!c) return;
    if (err) c.reject(err);
    else c.resolve();
  }

  private fail(err: Error, permanent = true): void {
    if (permanent) this.failed = err;
    for (const w of this.readyWaiters) w.reject(err);
    this.readyWaiters = [];
    this.finish(err);
  }
}
