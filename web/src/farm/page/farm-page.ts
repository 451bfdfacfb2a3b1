/**
 * The creature farm page: pick a task, press Start, and watch a farm of
 * creatures learn to stand or walk, with the numbers, the charts and the
 * champion's network in view. Each environment (tab) is its own worker with
 * its own population, task, evaluator, seed and parameters; the selected one
 * is drawn.
 *
 * This module assembles the page from panels (toolbar, environment tabs,
 * 3D view, stats, charts, network, evaluator, parameters), each taking the
 * shared `FarmContext` and returning its element, and nothing else: the
 * environments and the actions panels ask of them are `environments.ts`
 * (which turns the environments' events into the context's signals), the
 * shortcuts and dropped files `page-input.ts`. The state lives in
 * `EnvController`/`EnvModel`, the drawing in `scene/`, the charts and
 * network in `ui/`; redraws go through the `DrawScheduler`.
 */
import { MAX_HELPERS } from '../../protocol/views';
import { h, setChildren } from '../../ui/dom';
import type { PageDefinition } from '../../ui/page';
import { SHORTCUTS } from '../shortcuts';
import { installFarmHooks } from '../test-hooks';
import { parseFarmUrl } from '../url-options';
import { chartsPanel } from './charts';
import { envTabsPanel } from './env-tabs';
import { FarmEnvironments } from './environments';
import { errorBanner, urlProblemsNote } from './error-banner';
import { evaluatorPanel } from './evaluator';
import { importPanel } from './import-panel';
import { networkPanel } from './network';
import { installPageInput } from './page-input';
import { parametersPanel } from './parameters';
import { savedRunsPanel } from './saved-runs-panel';
import { scenePanel } from './scene-panel';
import { statsPanel } from './stats';
import { takeHomePanel } from './take-home';
import { toolbarPanel } from './toolbar';

function mount(container: HTMLElement): () => void {
  const { options: url, problems: urlProblems } = parseFarmUrl(location.hash);
  const cores = Math.max(1, Math.min(MAX_HELPERS, navigator.hardwareConcurrency || 2));
  const banner = errorBanner();
  const farm = new FarmEnvironments(url, cores, banner);
  const { ctx } = farm;

  const network = networkPanel(ctx);
  const scene = scenePanel(ctx, (frame) => network.showReplayFrame(frame));
  const toolbar = toolbarPanel(ctx, scene);
  const stats = statsPanel(ctx);
  const params = parametersPanel(ctx);
  const tabs = envTabsPanel(ctx);
  const charts = chartsPanel(ctx);
  const evaluator = evaluatorPanel(ctx);
  const takeHome = takeHomePanel(ctx);
  const byo = importPanel(ctx);
  const savedRuns = savedRunsPanel(ctx);

  const view = h(
    'section',
    { class: 'page page-farm' },
    banner.element,
    urlProblemsNote(urlProblems),
    url.from
      ? h(
          'p',
          { class: 'take-home-note', testid: 'farm-seeded' },
          'Evolve from this: the first population is the shared champion and mutated copies of it (Reset starts from it again; another task starts from scratch).',
        )
      : null,
    h(
      'div',
      { class: 'farm-grid' },
      h(
        'aside',
        { class: 'card farm-side' },
        toolbar.element,
        // The import card sits below the fold of this scrolling card: this says it exists (issue 19).
        h(
          'p',
          { class: 'byo-jump' },
          h(
            'button',
            {
              class: 'btn',
              testid: 'farm-byo-jump',
              attrs: { type: 'button', title: 'Import a rigged .glb / .gltf model (or an example) and evolve it' },
              on: { click: () => byo.reveal() },
            },
            'Bring your own creature (rigged glTF) ↓',
          ),
        ),
        stats,
        takeHome,
        byo.element,
        savedRuns.element,
        params.element,
        h('p', { class: 'shortcuts' }, ...SHORTCUTS.flatMap(([k, what]) => [h('kbd', {}, k), ` ${what}  `])),
      ),
      h('div', { class: 'card farm-view' }, tabs, scene.element),
      charts.element,
      network.element,
      evaluator.element,
    ),
  );
  setChildren(container, view);
  container.classList.add('content-wide');
  charts.attached();
  const removeInput = installPageInput(container, ctx, {
    toggleFollow: () => toolbar.toggleFollow(),
    frameView: () => scene.frameView(),
  });

  // `window.__farm`, in the test build only (production drops the call and the module).
  const removeHooks = __TEST_BUILD__
    ? installFarmHooks({
        ready: () => farm.ready,
        selected: () => ctx.selected,
        envs: ctx.envs,
        chartPoints: () => charts.chartPoints,
        scene,
      })
    : null;

  ctx.draw.drawNow('controls');
  void farm.startUp(scene);

  return () => {
    farm.dispose();
    removeInput();
    evaluator.destroy();
    params.destroy();
    byo.destroy();
    savedRuns.dispose();
    scene.dispose();
    charts.destroy();
    container.classList.remove('content-wide');
    removeHooks?.();
  };
}

/** The page's entry in the app's page list. */
export const farmPage: PageDefinition = {
  path: 'farm',
  title: 'Creature farm',
  mount,
};
