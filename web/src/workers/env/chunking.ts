/**
 * How one generation is split across helper workers and put back together.
 *
 * Genome evaluation is pure (same genome, task and seed give the same
 * fitness), so the only thing that could make results depend on the number
 * of workers is the bookkeeping: which genome's fitness lands where. Chunks
 * are contiguous index ranges, and results are written back by their start
 * index, never by arrival order; `FitnessAssembler` refuses overlaps, gaps
 * and wrong lengths, so a mix-up fails loudly instead of scoring the wrong
 * genome. Pure data, no workers here: unit-tested in tests/chunking.test.ts.
 */

/** A contiguous range of genome indices, `start` inclusive, `end` exclusive. */
export interface Chunk {
  start: number;
  end: number;
}

/**
 * Splits a generation into chunks for `workers` helpers, largest first
 * (guided self-scheduling): each chunk takes `1 / (2 × workers)` of the
 * genomes still unassigned, never fewer than `minChunk` (the last one may be
 * smaller). Helpers take the next chunk from the queue when they finish one,
 * so the big chunks keep messages few while the small ones at the end even
 * out creatures of different cost (one that falls into many contacts, one
 * whose episode ends early): no core waits long for the last chunk (the
 * helpers' busy share is a detail of `npm run bench:browser`).
 */
export function scheduleChunks(total: number, workers: number, minChunk = 1): Chunk[] {
  if (!Number.isInteger(total) || total < 0)
    throw new Error(`scheduleChunks: total must be a whole number ≥ 0, got ${total}`);
  if (!Number.isInteger(workers) || workers < 1)
    throw new Error(`scheduleChunks: workers must be a whole number ≥ 1, got ${workers}`);
  const least = Math.max(1, Math.floor(minChunk));
  const chunks: Chunk[] = [];
  let start = 0;
  while (start < total) {
    const left = total - start;
    const size = Math.min(left, Math.max(least, Math.ceil(left / (2 * workers))));
    chunks.push({ start, end: start + size });
    start += size;
  }
  return chunks;
}

/** Collects chunk results into one fitness vector (and flags) in genome order. */
export class FitnessAssembler {
  readonly fitness: Float64Array;
  readonly flags: Uint8Array;
  private readonly filled: Uint8Array;
  private count = 0;
  /** Evaluator time of the chunks put so far (ms), summed over the workers that ran them. */
  busyMs = 0;

  constructor(readonly total: number) {
    if (!Number.isInteger(total) || total < 0)
      throw new Error(`FitnessAssembler: total must be a whole number ≥ 0, got ${total}`);
    this.fitness = new Float64Array(total);
    this.flags = new Uint8Array(total);
    this.filled = new Uint8Array(total);
  }

  /**
   * Writes one chunk's results at `start`, which took `ms` of evaluator time;
   * throws on a range outside the generation or already filled.
   */
  put(start: number, fitness: Float64Array, flags: Uint8Array, ms = 0): void {
    const n = fitness.length;
    if (flags.length !== n) throw new Error(`chunk at ${start}: ${n} fitness values but ${flags.length} flags`);
    if (!Number.isInteger(start) || start < 0 || start + n > this.total) {
      throw new Error(`chunk ${start}..${start + n} lies outside the generation of ${this.total} genomes`);
    }
    for (let i = start; i < start + n; i += 1) {
      if (this.filled[i]) throw new Error(`genome ${i} was evaluated twice`);
    }
    this.fitness.set(fitness, start);
    this.flags.set(flags, start);
    this.filled.fill(1, start, start + n);
    this.count += n;
    this.busyMs += ms;
  }

  /** Genomes with a result so far. */
  get done(): number {
    return this.count;
  }

  /** True once every genome has exactly one result. */
  get complete(): boolean {
    return this.count === this.total;
  }
}
