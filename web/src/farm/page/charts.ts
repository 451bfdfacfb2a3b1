/**
 * The charts card: best and mean fitness with the solved marker, the task's
 * solved criterion, species sizes stacked in the species' colours, and the
 * champion's gait table under them (`gait-table.ts`). Draws 'fitness',
 * 'species' and its share of 'head'.
 */
import { FitnessChart, SpeciesChart } from '../../ui/charts';
import { h } from '../../ui/dom';
import type { FarmContext } from './context';
import { gaitTable } from './gait-table';

/** Species drawn as bands of their own in the species chart (the rest are one "other" band). */
const SPECIES_BANDS = 12;

export interface ChartsPanel {
  element: HTMLElement;
  /** Points of the fitness chart (the browser tests read it). */
  readonly chartPoints: number;
  /** Builds the charts: call once the element is in the document (they measure it). */
  attached(): void;
  destroy(): void;
}

export function chartsPanel(ctx: FarmContext): ChartsPanel {
  const fitnessHost = h('div', { class: 'chart', testid: 'fitness-chart' });
  const speciesHost = h('div', { class: 'chart', testid: 'species-chart' });
  const solvedCriterion = h('p', { class: 'caption', testid: 'farm-solved-criterion' });
  const element = h(
    'div',
    { class: 'card farm-charts' },
    h(
      'div',
      { class: 'chart-head' },
      h('h2', {}, 'Fitness'),
      h('span', { class: 'legend-inline' }, 'best and mean per generation'),
    ),
    fitnessHost,
    solvedCriterion,
    h(
      'div',
      { class: 'chart-head' },
      h('h2', {}, 'Species'),
      h('span', { class: 'legend-inline' }, 'members per species, stacked; colours as in the view'),
    ),
    speciesHost,
    gaitTable(ctx),
  );
  // The charts measure their container: they are made once it is in the page.
  let fitnessChart: FitnessChart | null = null;
  let speciesChart: SpeciesChart | null = null;

  ctx.draw.register('head', () => {
    const f = ctx.selected?.settings.files.defaults;
    if (f) solvedCriterion.textContent = f.solvedDescription ? `Solved when: ${f.solvedDescription}` : '';
  });
  ctx.draw.register('fitness', () => {
    const m = ctx.selected?.model;
    if (m) fitnessChart?.update(m.fitness.snapshot(), m.solvedAt);
    else fitnessChart?.clear();
  });
  ctx.draw.register('species', () => {
    const m = ctx.selected?.model;
    if (m) speciesChart?.update(m.species.stacked(SPECIES_BANDS));
    else speciesChart?.clear();
  });
  ctx.signals.selectedEvent.add((what) => {
    if (what === 'ready' || what === 'generation') ctx.draw.invalidate('fitness', 'species');
  });

  return {
    element,
    get chartPoints() {
      return fitnessChart?.pointCount ?? 0;
    },
    attached() {
      fitnessChart = new FitnessChart(fitnessHost);
      speciesChart = new SpeciesChart(speciesHost);
    },
    destroy() {
      fitnessChart?.destroy();
      speciesChart?.destroy();
    },
  };
}
