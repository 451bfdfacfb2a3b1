/**
 * The pages' charts (uPlot: small, fast, canvas-based): best and mean
 * fitness per generation with a marker at the generation where the task was
 * first solved (the farm and the XOR demo), and species
 * sizes over time as stacked bands in the species' own colours (the same
 * colours as the creatures in the 3D view). Sized to their containers.
 */
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { speciesCss } from './colours';
import type { FitnessHistory } from '../protocol/views';

/** One band of the stacked chart. */
export interface StackedBand {
  /** Species id, or null for the band of all other species. */
  id: number | null;
  /** Members per kept generation. */
  size: number[];
  /** Top edge of the band: this band plus all bands below it. */
  top: number[];
}

/** The chart's data: x values and bands, bottom band first. */
export interface StackedSpecies {
  generations: number[];
  bands: StackedBand[];
}

/** Tick steps of the generation axis: whole generations only. */
const GENERATION_STEPS = [1, 2, 5, 10, 20, 25, 50, 100, 200, 250, 500, 1000, 2000, 5000, 10_000, 20_000, 50_000];

function cssVar(name: string, fallback: string): string {
  const v = getComputedStyle(document.documentElement).getPropertyValue(name).trim();
  return v || fallback;
}

function axisStyle(): Pick<uPlot.Axis, 'stroke' | 'grid' | 'ticks' | 'font'> {
  const grid = cssVar('--grid', '#262c3a');
  return {
    stroke: cssVar('--text-dim', '#8b93a7'),
    grid: { stroke: grid, width: 1 },
    ticks: { stroke: grid, width: 1 },
    font: '11px system-ui, sans-serif',
  };
}

/** A uPlot chart that follows its container's width. */
abstract class SizedChart {
  protected plot: uPlot | null = null;
  private readonly observer: ResizeObserver;

  constructor(
    protected readonly container: HTMLElement,
    protected readonly height: number,
  ) {
    this.observer = new ResizeObserver(() => {
      const width = Math.max(160, Math.floor(this.container.clientWidth));
      if (this.plot && width !== this.plot.width) this.plot.setSize({ width, height: this.height });
    });
    this.observer.observe(container);
  }

  protected width(): number {
    return Math.max(160, Math.floor(this.container.clientWidth));
  }

  destroy(): void {
    this.observer.disconnect();
    this.plot?.destroy();
    this.plot = null;
  }
}

/** How a fitness chart is drawn. */
export interface FitnessChartOptions {
  /** Height in CSS pixels. */
  height?: number;
  /** A fixed top of the fitness axis (XOR's maximum of 4); by default the axis follows the data. */
  maxFitness?: number;
}

/** Best and mean fitness, and the solved marker. */
export class FitnessChart extends SizedChart {
  private solvedAt: number | null = null;
  private points = 0;

  constructor(container: HTMLElement, { height = 170, maxFitness }: FitnessChartOptions = {}) {
    super(container, height);
    const good = cssVar('--good', '#5fd38d');
    const opts: uPlot.Options = {
      width: this.width(),
      height,
      legend: { show: true, live: false },
      cursor: { drag: { x: false, y: false } },
      scales: {
        x: { time: false, range: (_u, min, max) => [min, Math.max(min + 1, max)] },
        ...(maxFitness === undefined ? {} : { y: { range: [0, maxFitness] as uPlot.Range.MinMax } }),
      },
      axes: [
        {
          ...axisStyle(),
          label: 'generation',
          labelSize: 16,
          labelFont: '11px system-ui, sans-serif',
          incrs: GENERATION_STEPS,
        },
        { ...axisStyle(), size: 52 },
      ],
      series: [
        { label: 'gen' },
        { label: 'best', stroke: cssVar('--accent', '#f0a04b'), width: 2 },
        { label: 'mean', stroke: cssVar('--accent-2', '#4b9ff0'), width: 1.5 },
      ],
      hooks: {
        draw: [
          (u: uPlot) => {
            if (this.solvedAt === null) return;
            const x = u.valToPos(this.solvedAt, 'x', true);
            if (!Number.isFinite(x)) return;
            const ctx = u.ctx;
            const { top, height: h } = u.bbox;
            ctx.save();
            ctx.strokeStyle = good;
            ctx.fillStyle = good;
            ctx.lineWidth = 1.5 * devicePixelRatio;
            ctx.setLineDash([5 * devicePixelRatio, 4 * devicePixelRatio]);
            ctx.beginPath();
            ctx.moveTo(x, top);
            ctx.lineTo(x, top + h);
            ctx.stroke();
            ctx.setLineDash([]);
            ctx.font = `${11 * devicePixelRatio}px system-ui, sans-serif`;
            ctx.textAlign = 'left';
            ctx.textBaseline = 'top';
            ctx.fillText(`solved (gen ${this.solvedAt})`, x + 4 * devicePixelRatio, top + 2 * devicePixelRatio);
            ctx.restore();
          },
        ],
      },
    };
    this.plot = new uPlot(opts, [[], [], []], container);
  }

  /** Points drawn (one per kept generation); the browser tests read it. */
  get pointCount(): number {
    return this.points;
  }

  update(history: FitnessHistory, solvedAt: number | null): void {
    this.solvedAt = solvedAt;
    this.points = history.generations.length;
    this.plot?.setData([[...history.generations], [...history.best], [...history.mean]]);
  }

  clear(): void {
    this.solvedAt = null;
    this.points = 0;
    this.plot?.setData([[], [], []]);
  }
}

/** Bands the species chart has room for without being rebuilt (the page's 12 species plus "other"). */
const SPECIES_SLOTS = 13;

/**
 * Species sizes over time, stacked. The chart has a fixed number of series
 * slots whose colours follow the bands shown, so a change in the set of
 * species (frequent early in a run) is a redraw, not a new uPlot (which
 * would rebuild its DOM and cost the page a long task); only more bands
 * than slots rebuild it.
 */
export class SpeciesChart extends SizedChart {
  private slots = 0;
  /** Stroke and fill of each series (index 0 is x). */
  private strokes: string[] = [];
  private fills: string[] = [];
  /** The "other" band's colour (read once: reading a CSS variable forces a style recalculation). */
  private readonly otherColour = cssVar('--text-dim', '#8b93a7');

  constructor(container: HTMLElement, height = 150) {
    super(container, height);
    this.build(SPECIES_SLOTS);
  }

  private build(slots: number): void {
    this.plot?.destroy();
    this.slots = slots;
    // uPlot paints series in order; each band is filled down to zero, so the
    // tallest (topmost) band goes first and the lower ones paint over it.
    const series: uPlot.Series[] = [{ label: 'gen' }];
    for (let i = 1; i <= slots; i += 1) {
      series.push({
        label: `band ${i}`,
        stroke: (_u, si) => this.strokes[si] ?? 'transparent',
        fill: (_u, si) => this.fills[si] ?? 'transparent',
        width: 1,
        points: { show: false },
      });
    }
    const opts: uPlot.Options = {
      width: this.width(),
      height: this.height,
      legend: { show: false },
      cursor: { drag: { x: false, y: false } },
      scales: {
        x: { time: false, range: (_u, min, max) => [min, Math.max(min + 1, max)] },
        y: { range: (_u, _min, max) => [0, Math.max(1, max)] },
      },
      axes: [
        {
          ...axisStyle(),
          label: 'generation',
          labelSize: 16,
          labelFont: '11px system-ui, sans-serif',
          incrs: GENERATION_STEPS,
        },
        { ...axisStyle(), size: 52 },
      ],
      series,
    };
    this.plot = new uPlot(opts, [[], ...Array.from({ length: slots }, () => [])], this.container);
  }

  update(stacked: StackedSpecies): void {
    if (stacked.bands.length > this.slots) this.build(stacked.bands.length);
    const other = this.otherColour;
    const top = [...stacked.bands].reverse();
    this.strokes = [''];
    this.fills = [''];
    const data: uPlot.AlignedData = [[...stacked.generations]];
    for (let i = 0; i < this.slots; i += 1) {
      const band = top[i];
      if (band) {
        this.strokes.push(band.id === null ? other : speciesCss(band.id));
        this.fills.push(band.id === null ? 'rgba(139,147,167,0.35)' : speciesCss(band.id, 0.55));
        data.push([...band.top]);
      } else {
        this.strokes.push('transparent');
        this.fills.push('transparent');
        data.push(stacked.generations.map(() => null));
      }
    }
    this.plot?.setData(data);
  }

  clear(): void {
    this.strokes = [];
    this.fills = [];
    this.plot?.setData([[], ...Array.from({ length: this.slots }, () => [])]);
  }
}
