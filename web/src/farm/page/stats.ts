/**
 * The selected environment's numbers: generation, best fitness, species,
 * evaluations and creature-steps per second, workers. Draws 'stats'.
 */
import { h, statTile } from '../../ui/dom';
import { formatCount, formatRate } from '../../ui/format';
import { setText, type FarmContext } from './context';

/** A rate as "8 584/s" (formatRate's digits, no unit word: the tile's label says what). */
function perSecond(v: number): string {
  const t = formatRate(v, 'x');
  return t === '–' ? t : t.replace(' x/s', '/s');
}

/** Fitness with 3 significant decimals at any scale. */
function formatFitnessValue(v: number): string {
  if (!Number.isFinite(v)) return '–';
  const a = Math.abs(v);
  return a >= 1000 ? v.toFixed(0) : a >= 10 ? v.toFixed(2) : v.toFixed(3);
}

export function statsPanel(ctx: FarmContext): HTMLElement {
  const tiles = {
    // Generations count from 0: after 23 the champion shown is of generation 22 (share/share-url.ts `championOfGeneration`).
    gen: statTile('Generations evaluated', 'farm-generation'),
    best: statTile('Best fitness', 'farm-best'),
    species: statTile('Species', 'farm-species'),
    evals: statTile('Evaluations', 'farm-evals'),
    steps: statTile('Creature-steps', 'farm-steps'),
    workers: statTile('Workers', 'farm-workers'),
  };
  ctx.draw.register('stats', () => {
    const m = ctx.selected?.model;
    setText(tiles.gen.value, m ? formatCount(m.generation) : '–');
    setText(tiles.best.value, m?.last ? formatFitnessValue(m.last.best) : '–');
    setText(tiles.species.value, m?.last ? formatCount(m.last.species.length) : '–');
    setText(tiles.evals.value, m?.throughput ? perSecond(m.throughput.evaluationsPerSecond) : '–');
    setText(tiles.steps.value, m?.throughput ? perSecond(m.throughput.creatureStepsPerSecond) : '–');
    const helpers = m?.info?.helpers ?? 0;
    setText(
      tiles.workers.value,
      m?.info ? (m.throughput ? String(m.throughput.workers) : String(Math.max(1, helpers))) : '–',
    );
    tiles.workers.tile.title = m?.info
      ? `${helpers} helper worker${helpers === 1 ? '' : 's'} (${ctx.cores} cores); watch mode steps every creature in the environment worker`
      : '';
  });
  ctx.signals.selectedEvent.add((what) => {
    if (what === 'ready' || what === 'status' || what === 'generation' || what === 'error')
      ctx.draw.invalidate('stats');
  });
  return h('div', { class: 'stats stats-farm' }, ...Object.values(tiles).map((t) => t.tile));
}
