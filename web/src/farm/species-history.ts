/**
 * Species sizes over a run, for the stacked area chart. Each generation's
 * report lists its species by stable id; this keeps them with bounded memory
 * (past `capacity` generations every other old entry is dropped, as the
 * fitness history does) and turns them into stacked series: the largest
 * species of the run get a band each, the rest share one "other" band, so a
 * long run with hundreds of species stays readable. Pure data, no DOM.
 */
import type { SpeciesReport } from '../protocol/views';
import type { StackedBand, StackedSpecies } from '../ui/charts';

/** One generation's species sizes (what a saved run keeps of them). */
export interface SpeciesSizes {
  generation: number;
  /** [species id, size] pairs. */
  sizes: Array<[number, number]>;
}

type Entry = SpeciesSizes;

export class SpeciesHistory {
  private entries: Entry[] = [];

  constructor(readonly capacity = 2_000) {
    if (!Number.isInteger(capacity) || capacity < 2)
      throw new Error(`SpeciesHistory: capacity must be an integer ≥ 2, got ${capacity}`);
  }

  /** Adds one generation's species. */
  push(generation: number, species: readonly SpeciesReport[]): void {
    this.pushSizes({ generation, sizes: species.map((s) => [s.id, s.size]) });
  }

  /** Adds one generation's sizes as `snapshot` gave them (a resumed run's history). */
  pushSizes(entry: SpeciesSizes): void {
    this.entries.push({ generation: entry.generation, sizes: entry.sizes.map(([id, size]) => [id, size]) });
    if (this.entries.length > this.capacity) {
      const n = this.entries.length;
      this.entries = this.entries.filter((_, i) => (n - 1 - i) % 2 === 0);
    }
  }

  get length(): number {
    return this.entries.length;
  }

  /** A copy of what is kept, oldest first (for saving the run). */
  snapshot(): SpeciesSizes[] {
    return this.entries.map((e) => ({ generation: e.generation, sizes: e.sizes.map(([id, size]) => [id, size]) }));
  }

  /** Stacked bands with at most `maxBands` species of their own (by total members over the kept run). */
  stacked(maxBands = 12): StackedSpecies {
    const totals = new Map<number, number>();
    for (const e of this.entries) for (const [id, size] of e.sizes) totals.set(id, (totals.get(id) ?? 0) + size);
    const chosen = [...totals.entries()]
      .sort((a, b) => b[1] - a[1] || a[0] - b[0])
      .slice(0, Math.max(0, maxBands))
      .map(([id]) => id)
      .sort((a, b) => a - b);
    const chosenSet = new Set(chosen);
    const hasOther = totals.size > chosen.length;
    const bands: StackedBand[] = chosen.map((id) => ({ id, size: [], top: [] }));
    const other: StackedBand | null = hasOther ? { id: null, size: [], top: [] } : null;
    if (other) bands.push(other);
    const index = new Map(chosen.map((id, i) => [id, i]));
    for (const e of this.entries) {
      const row = new Array<number>(bands.length).fill(0);
      for (const [id, size] of e.sizes) {
        const k = chosenSet.has(id) ? (index.get(id) as number) : bands.length - 1;
        row[k] = (row[k] ?? 0) + size;
      }
      let sum = 0;
      bands.forEach((b, i) => {
        const v = row[i] as number;
        sum += v;
        b.size.push(v);
        b.top.push(sum);
      });
    }
    return { generations: this.entries.map((e) => e.generation), bands };
  }
}
