/**
 * A line chart of best and mean fitness per generation (uPlot: small, fast,
 * canvas-based, fine for tens of thousands of points). Sized to its
 * container with a ResizeObserver, coloured from the theme's CSS variables.
 */
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import type { FitnessHistory } from '../workers/protocol';

/** Chart height in CSS pixels. */
const HEIGHT_PX = 180;

function cssVar(name: string, fallback: string): string {
  const v = getComputedStyle(document.documentElement).getPropertyValue(name).trim();
  return v || fallback;
}

/** Best/mean fitness per generation. */
export class FitnessChart {
  private readonly plot: uPlot;
  private readonly observer: ResizeObserver;

  constructor(
    private readonly container: HTMLElement,
    maxFitness: number,
  ) {
    const axis = cssVar('--text-dim', '#8b93a7');
    const grid = cssVar('--grid', '#262c3a');
    const axisStyle = { stroke: axis, grid: { stroke: grid, width: 1 }, ticks: { stroke: grid, width: 1 } };
    const opts: uPlot.Options = {
      width: Math.max(200, container.clientWidth),
      height: HEIGHT_PX,
      legend: { show: true, live: false },
      cursor: { drag: { x: false, y: false } },
      scales: { x: { time: false }, y: { range: [0, maxFitness] } },
      axes: [
        { ...axisStyle, label: 'generation', labelSize: 18 },
        { ...axisStyle, size: 44 },
      ],
      series: [
        { label: 'gen' },
        { label: 'best', stroke: cssVar('--accent', '#f0a04b'), width: 2 },
        { label: 'mean', stroke: cssVar('--accent-2', '#4b9ff0'), width: 1.5 },
      ],
    };
    this.plot = new uPlot(opts, [[], [], []], container);
    this.observer = new ResizeObserver(() => {
      const width = Math.max(200, Math.floor(this.container.clientWidth));
      if (width !== this.plot.width) this.plot.setSize({ width, height: HEIGHT_PX });
    });
    this.observer.observe(container);
  }

  /** Shows a run's fitness history. */
  update(history: FitnessHistory): void {
    this.plot.setData([[...history.generations], [...history.best], [...history.mean]]);
  }

  /** Clears the chart. */
  clear(): void {
    this.plot.setData([[], [], []]);
  }

  destroy(): void {
    this.observer.disconnect();
    this.plot.destroy();
  }
}
