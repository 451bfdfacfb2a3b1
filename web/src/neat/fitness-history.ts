/**
 * Records best and mean fitness per generation with bounded memory: once it
 * holds more than `capacity` entries it drops every other one (keeping the
 * newest), so a run of any length costs O(capacity) to store and to post to
 * the page, while the chart keeps the curve's shape. Pure data, no DOM.
 */
import type { FitnessHistory } from '../protocol/views';

export class FitnessHistoryRecorder {
  private generations: number[] = [];
  private best: number[] = [];
  private mean: number[] = [];

  /** `capacity` ≥ 2: entries kept before thinning. */
  constructor(readonly capacity = 2_000) {
    if (!Number.isInteger(capacity) || capacity < 2)
      throw new Error(`FitnessHistoryRecorder: capacity must be an integer ≥ 2, got ${capacity}`);
  }

  /** Adds one generation's numbers. */
  push(generation: number, best: number, mean: number): void {
    this.generations.push(generation);
    this.best.push(best);
    this.mean.push(mean);
    if (this.generations.length > this.capacity) this.thin();
  }

  /** Number of entries held. */
  get length(): number {
    return this.generations.length;
  }

  /** A copy, safe to post to another thread. */
  snapshot(): FitnessHistory {
    return { generations: [...this.generations], best: [...this.best], mean: [...this.mean] };
  }

  private thin(): void {
    // Keep odd indices counted from the end, so the newest entry always stays.
    const n = this.generations.length;
    const keep = (_: number, i: number): boolean => (n - 1 - i) % 2 === 0;
    this.generations = this.generations.filter(keep);
    this.best = this.best.filter(keep);
    this.mean = this.mean.filter(keep);
  }
}
