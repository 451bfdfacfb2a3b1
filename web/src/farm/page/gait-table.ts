/**
 * The gait table under the charts: how the selected environment's last
 * generation champion moves — per foot its step frequency and duty factor,
 * and for the creature its mean speed, effort and cost of transport — so a
 * scurry (many Hz), a sliding or planted foot (duty near 1, no steps) or a
 * costly lurch shows as numbers next to the fitness curve. The worker
 * measures it on the champion's episode after every generation
 * (`env/generation`'s `gait`). Draws 'gait'.
 */
import type { ChampionGait } from '../../protocol/gait';
import { championOfGeneration } from '../../share/share-url';
import { h, setChildren } from '../../ui/dom';
import { setText, type FarmContext } from './context';

/** A number with `digits` decimals, or a dash when there is none. */
function fixed(v: number | null, digits: number): string {
  return v === null || !Number.isFinite(v) ? '–' : v.toFixed(digits);
}

/** The rows of one gait: a row per foot, then the creature's summary line. */
function rows(g: ChampionGait): HTMLTableRowElement[] {
  const feet = g.feet.map((f) =>
    h(
      'tr',
      { testid: 'farm-gait-foot' },
      h('th', { attrs: { scope: 'row' } }, f.part),
      h('td', {}, fixed(f.stepFrequencyHz, 2)),
      h('td', {}, fixed(f.dutyFactor, 2)),
    ),
  );
  if (feet.length === 0) feet.push(h('tr', {}, h('td', { attrs: { colspan: '3' } }, 'no part touched the ground')));
  return feet;
}

export function gaitTable(ctx: FarmContext): HTMLElement {
  const caption = h('span', { class: 'legend-inline', testid: 'farm-gait-caption' }, 'after the first generation');
  const body = h('tbody', {});
  const summary = {
    speed: h('dd', { testid: 'farm-gait-speed' }, '–'),
    effort: h('dd', { testid: 'farm-gait-effort' }, '–'),
    cot: h('dd', { testid: 'farm-gait-cot' }, '–'),
    steps: h('dd', { testid: 'farm-gait-steps' }, '–'),
  };
  const element = h(
    'div',
    { class: 'gait-table', testid: 'farm-gait' },
    h('div', { class: 'chart-head' }, h('h2', {}, 'Gait'), caption),
    h(
      'table',
      { class: 'gait-feet' },
      h(
        'thead',
        {},
        h(
          'tr',
          {},
          h('th', { attrs: { scope: 'col' } }, 'foot'),
          h('th', { attrs: { scope: 'col' } }, 'steps/s (Hz)'),
          h('th', { attrs: { scope: 'col' } }, 'duty factor'),
        ),
      ),
      body,
    ),
    h(
      'dl',
      { class: 'gait-summary' },
      h('dt', { title: 'touch-downs per second, the fastest foot' }, 'fastest foot'),
      summary.steps,
      h('dt', { title: "the root's horizontal distance start to end over the episode's seconds" }, 'mean speed'),
      summary.speed,
      h('dt', { title: 'Σ |motor torque × joint angular velocity| × dt over the episode' }, 'effort'),
      summary.effort,
      h('dt', { title: 'effort / (mass × g × distance); none when the creature barely moved' }, 'cost of transport'),
      summary.cot,
    ),
  );
  let shown: ChampionGait | null = null;
  ctx.draw.register('gait', () => {
    const g = ctx.selected?.snapshot.gait ?? null;
    if (g === shown) return;
    shown = g;
    setText(caption, g ? championOfGeneration(g.generation) : 'after the first generation');
    setChildren(body, ...(g ? rows(g) : []));
    setText(summary.steps, g ? `${fixed(g.stepFrequencyHz, 2)} Hz` : '–');
    setText(summary.speed, g ? `${fixed(g.meanSpeedMS, 3)} m/s (${fixed(g.distanceM, 2)} m)` : '–');
    setText(summary.effort, g ? `${fixed(g.effortJ, 1)} J` : '–');
    setText(summary.cot, g ? fixed(g.costOfTransport, 2) : '–');
  });
  ctx.signals.selectedEvent.add((what) => {
    if (what === 'ready' || what === 'generation') ctx.draw.invalidate('gait');
  });
  return element;
}
