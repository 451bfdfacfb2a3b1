/**
 * The creature farm page: pick a task, press Start, and watch a farm of
 * creatures learn to stand or walk, with the numbers, the charts and the
 * champion's network in view. Each environment (tab) is its own worker with
 * its own population, task, evaluator, seed and parameters; the selected one
 * is drawn. This module wires the views to the environment controllers; the
 * state lives in `EnvModel`, the drawing in `scene/`, the charts and network
 * in `ui/`.
 */
import GUI from 'lil-gui';
import type { PageDefinition } from '../ui/page';
import { h, setChildren, statTile } from '../ui/dom';
import { EvaluatorEditor } from '../ui/evaluator-editor';
import { FitnessChart, SpeciesChart } from '../ui/farm-charts';
import { formatCount, formatRate } from '../ui/format';
import { networkSignature, renderNetworkDiagram, setNodeActivations } from '../ui/network-diagram';
import { SceneView } from '../scene/scene-view';
import { LintClient } from '../workers/lint-client';
import { MAX_HELPERS, type NetworkView, type SpeedMode } from '../workers/protocol';
import { compiledModule } from '../workers/wasm-module';
import { formatDiagnostic } from './diagnostics';
import { EnvController, type EnvEvent, type EnvSettings } from './env-controller';
import type { EnvStatus } from './env-model';
import { NEAT_PARAMS, clampNeatValue, taskNeatDefaults } from './neat-params';
import { shortcutFor, SHORTCUTS } from './shortcuts';
import { clampTaskOverrides, EPISODE_SECONDS_RANGE, POPULATION_RANGE } from './task-file';
import { isCreatureTaskId, loadTaskFiles, TASKS, type CreatureTaskId, type LoadedTaskFiles } from './tasks';
import type { FarmHooks } from './test-hooks';
import { MAX_URL_ENVS, parseFarmUrl } from './url-options';

const STATUS_TEXT: Record<EnvStatus, string> = {
  loading: 'Starting…',
  ready: 'Ready',
  running: 'Evolving',
  pausing: 'Pausing…',
  paused: 'Paused',
  failed: 'Stopped by an error',
};

/** Most environments side by side (each is a worker plus its helpers). */
const MAX_ENVS = 6;
/**
 * Least time between two redraws of a view (ms). Every redraw costs the page
 * a rendering update (style, layout, paint), and while evolution keeps every
 * core busy each of those takes many times its CPU time in wall time, so
 * the numbers change a few times a second, not at the frame rate.
 */
const VIEW_MIN_MS: Partial<Record<string, number>> = { tabs: 250, fitness: 300, species: 300, network: 700, stats: 250, progress: 200, activations: 100 };
/** Least time between two frames that redraw the views evolution updates by itself (ms). */
const PERIODIC_FRAME_MS = 100;
/** Species drawn as bands of their own in the species chart (the rest are one "other" band). */
const SPECIES_BANDS = 12;
/** Debounce of NEAT slider changes before they are sent (ms). */
const NEAT_APPLY_DELAY_MS = 300;

/** Sets an element's text only when it differs (rewriting equal text still costs style and layout work). */
function setText(el: Node, text: string): void {
  if (el.textContent !== text) el.textContent = text;
}

function mount(container: HTMLElement): () => void {
  const { options: url, problems: urlProblems } = parseFarmUrl(location.hash);
  const cores = Math.max(1, Math.min(MAX_HELPERS, navigator.hardwareConcurrency || 2));
  const defaultHelpers = url.helpers ?? cores;

  // ------------------------------------------------------------------ DOM
  const taskSelect = h('select', { testid: 'farm-task', attrs: { 'aria-label': 'Task' } });
  for (const t of TASKS) {
    const o = h('option', { attrs: { value: t.id } }, t.title);
    taskSelect.append(o);
  }
  const taskBlurb = h('p', { class: 'task-blurb', testid: 'farm-task-blurb' });
  const startBtn = h('button', { class: 'btn btn-primary', testid: 'farm-start', attrs: { type: 'button', title: 'Start or pause (Space)' } }, 'Start');
  const stepBtn = h('button', { class: 'btn', testid: 'farm-step', attrs: { type: 'button', title: 'Run one generation as fast as possible, then pause (N)' } }, 'Step');
  const resetBtn = h('button', { class: 'btn', testid: 'farm-reset', attrs: { type: 'button', title: 'A new population from the seed, with the run parameters' } }, 'Reset');
  const watchBtn = h('button', { class: 'seg', testid: 'farm-speed-watch', attrs: { type: 'button', 'aria-pressed': 'false', title: 'Every creature simulated at real time and drawn (T)' } }, 'Watch');
  const turboBtn = h('button', { class: 'seg', testid: 'farm-speed-turbo', attrs: { type: 'button', 'aria-pressed': 'false', title: 'As fast as the cores allow; the last champion replays (T)' } }, 'Turbo');
  const followBox = h('input', { testid: 'farm-follow', attrs: { type: 'checkbox' } });
  const viewBox = h('input', { testid: 'farm-view-on', attrs: { type: 'checkbox' } });
  viewBox.checked = url.view;
  const progressFill = h('div', { class: 'progress-fill' });
  const progressBar = h('div', { class: 'progress', testid: 'farm-progress', attrs: { role: 'progressbar', 'aria-valuemin': '0', 'aria-valuemax': '100', 'aria-valuenow': '0' } }, progressFill);
  const progressText = h('span', { class: 'progress-text', testid: 'farm-progress-text' });
  const statePill = h('span', { class: 'pill', testid: 'farm-status' }, 'Loading…');
  const solvedNote = h('span', { class: 'solved-note', testid: 'farm-solved', hidden: true });
  const tiles = {
    gen: statTile('Generation', 'farm-generation'),
    best: statTile('Best fitness', 'farm-best'),
    species: statTile('Species', 'farm-species'),
    evals: statTile('Evaluations', 'farm-evals'),
    steps: statTile('Creature-steps', 'farm-steps'),
    workers: statTile('Workers', 'farm-workers'),
  };
  const paramsHost = h('div', { class: 'params', testid: 'farm-params' });
  const paramsNote = h('p', { class: 'params-note', testid: 'farm-params-note' });

  const errorTitle = h('strong', {});
  const errorText = h('pre', { class: 'error-text', testid: 'error-message' });
  const errorBanner = h(
    'div',
    { class: 'error-banner', testid: 'error-banner', hidden: true, attrs: { role: 'alert' } },
    h('div', { class: 'error-body' }, errorTitle, errorText),
    h('button', { class: 'btn btn-small', attrs: { type: 'button' }, on: { click: () => (errorBanner.hidden = true) } }, 'Dismiss'),
  );
  const urlNote = h('p', { class: 'field-error', testid: 'farm-url-problems', hidden: urlProblems.length === 0 }, urlProblems.join('; '));

  const tabs = h('div', { class: 'env-tabs', testid: 'env-tabs', attrs: { role: 'tablist' } });
  const addEnvBtn = h('button', { class: 'env-add', testid: 'env-add', attrs: { type: 'button', title: 'Another environment side by side: same task, next seed' } }, '+ Environment');
  const sceneHost = h('div', { class: 'scene-host', testid: 'scene' });
  const overlayText = h('span', {}, 'Compiling WebAssembly…');
  const overlay = h('div', { class: 'scene-overlay', testid: 'scene-overlay' }, h('span', { class: 'spinner', attrs: { 'aria-hidden': 'true' } }), overlayText);
  const caption = h('div', { class: 'scene-caption', testid: 'scene-caption' });
  const hint = h('div', { class: 'scene-hint' }, 'drag to orbit · wheel to zoom · right-drag to pan');
  const viewOff = h('div', { class: 'scene-off', testid: 'scene-off', hidden: true }, '3D view off — every core evolves. Tick “3D view” to draw again.');

  const editorHost = h('div', { class: 'editor-host' });
  const evalStatus = h('p', { class: 'evaluator-status', testid: 'evaluator-status' });
  const restoreEvalBtn = h('button', { class: 'btn btn-small', testid: 'evaluator-restore', attrs: { type: 'button' } }, 'Task’s evaluator');

  const fitnessHost = h('div', { class: 'chart', testid: 'fitness-chart' });
  const speciesHost = h('div', { class: 'chart', testid: 'species-chart' });
  const solvedCriterion = h('p', { class: 'caption', testid: 'farm-solved-criterion' });
  const networkHost = h('div', { class: 'diagram diagram-farm', testid: 'farm-network' }, h('p', { class: 'placeholder' }, 'The champion’s network appears after the first generation.'));
  const networkCaption = h('p', { class: 'caption', testid: 'farm-network-caption' });

  const view = h(
    'section',
    { class: 'page page-farm' },
    errorBanner,
    urlNote,
    h(
      'div',
      { class: 'farm-grid' },
      h(
        'aside',
        { class: 'card farm-side' },
        h('label', { class: 'field' }, h('span', { class: 'field-label' }, 'Task'), taskSelect),
        taskBlurb,
        h('div', { class: 'button-row' }, startBtn, stepBtn, resetBtn),
        h('div', { class: 'seg-row' }, h('span', { class: 'field-label' }, 'Speed'), h('div', { class: 'segmented', attrs: { role: 'group', 'aria-label': 'Speed' } }, watchBtn, turboBtn)),
        h('div', { class: 'check-row' }, h('label', { class: 'check' }, followBox, 'Follow the champion'), h('label', { class: 'check', title: 'Switch drawing off to give every core to evolution (slow machines)' }, viewBox, '3D view')),
        h('div', { class: 'status-row' }, statePill, solvedNote),
        progressBar,
        progressText,
        h('div', { class: 'stats stats-farm' }, ...Object.values(tiles).map((t) => t.tile)),
        paramsHost,
        paramsNote,
        h('p', { class: 'shortcuts' }, ...SHORTCUTS.flatMap(([k, what]) => [h('kbd', {}, k), ` ${what}  `])),
      ),
      h(
        'div',
        { class: 'card farm-view' },
        h('div', { class: 'env-bar' }, tabs, addEnvBtn),
        h('div', { class: 'scene-wrap' }, sceneHost, overlay, caption, hint, viewOff),
      ),
      h(
        'div',
        { class: 'card farm-charts' },
        h('div', { class: 'chart-head' }, h('h2', {}, 'Fitness'), h('span', { class: 'legend-inline' }, 'best and mean per generation')),
        fitnessHost,
        solvedCriterion,
        h('div', { class: 'chart-head' }, h('h2', {}, 'Species'), h('span', { class: 'legend-inline' }, 'members per species, stacked; colours as in the view')),
        speciesHost,
      ),
      h(
        'div',
        { class: 'card farm-network' },
        h('h2', {}, 'Champion network'),
        networkHost,
        h(
          'div',
          { class: 'legend' },
          h('span', { class: 'swatch swatch-pos' }),
          'positive',
          h('span', { class: 'swatch swatch-neg' }),
          'negative',
          h('span', { class: 'legend-note' }, 'width ∝ |weight| · node fill = activation in the replay'),
        ),
        networkCaption,
      ),
      h(
        'div',
        { class: 'card farm-editor' },
        h('div', { class: 'chart-head' }, h('h2', {}, 'Evaluator'), h('span', { class: 'legend-inline' }, 'scores each creature every frame; checked as you type'), restoreEvalBtn),
        editorHost,
        evalStatus,
      ),
    ),
  );
  setChildren(container, view);
  container.classList.add('content-wide');

  const fitnessChart = new FitnessChart(fitnessHost);
  const speciesChart = new SpeciesChart(speciesHost);
  let scene: SceneView | null = null;
  let lint: LintClient | null = null;
  let editor: EvaluatorEditor | null = null;
  let gui: GUI | null = null;
  let module: WebAssembly.Module | null = null;
  let disposed = false;
  const envs: EnvController[] = [];
  let selected: EnvController | null = null;
  let nextEnvId = 1;
  let ready = false;
  let networkSvg: SVGSVGElement | null = null;
  /** What the 3D view shows now, so the page hands it a replay or a farm once, not on every event. */
  let shown: { env: EnvController | null; kind: 'none' | 'initial' | 'farm' | 'replay'; replay: unknown; farmGeneration: number } = { env: null, kind: 'none', replay: null, farmGeneration: -1 };
  let shownNetwork: NetworkView | null = null;
  /** `networkSignature` of the diagram drawn: a new champion with the same network keeps the drawing. */
  let shownNetworkKey = '';
  /** The replay frame the 3D view showed last (the diagram's activations follow it). */
  let replayFrame = 0;
  let neatTimer: ReturnType<typeof setTimeout> | null = null;
  const fileCache = new Map<CreatureTaskId, Promise<LoadedTaskFiles>>();
  /** Environments reset while running: they start again once ready. */
  const pendingAutostart = new Set<EnvController>();

  // Views are redrawn once per animation frame at most, and the costly ones
  // (charts, network, tabs) at most every few hundred ms: small populations
  // finish dozens of generations a second, which must not flood the page.
  // The costly ones also go one per frame (uPlot's redraw, the diagram's SVG
  // and the tabs' DOM each bring their own style, layout and paint), so the
  // end of a generation never adds up to one long task on the page's thread.
  type ViewPart = 'tabs' | 'controls' | 'stats' | 'progress' | 'fitness' | 'species' | 'network' | 'activations' | 'evaluator' | 'params' | 'head';
  const HEAVY: ReadonlySet<ViewPart> = new Set<ViewPart>(['fitness', 'species', 'network', 'tabs']);
  // The views that change by themselves while evolution runs are drawn together,
  // on frames at least PERIODIC_FRAME_MS apart, so they cost the page ten
  // rendering updates a second at most instead of one per view; the ones that
  // answer the user (controls, editor status, parameters) are drawn at once.
  const PERIODIC: ReadonlySet<ViewPart> = new Set<ViewPart>(['tabs', 'stats', 'progress', 'fitness', 'species', 'network', 'activations']);
  let lastPeriodicFrame = -Infinity;
  const dirty = new Set<ViewPart>();
  const lastDrawn = new Map<ViewPart, number>();
  let drawFrame = 0;
  let drawTimer: ReturnType<typeof setTimeout> | null = null;
  function invalidate(...parts: ViewPart[]): void {
    for (const p of parts) dirty.add(p);
    // A view that answers the user is drawn on the next frame even while a
    // timer waits for the throttled ones.
    const urgent = parts.some((p) => !PERIODIC.has(p));
    if (drawFrame === 0 && (drawTimer === null || urgent) && !disposed) drawFrame = requestAnimationFrame(draw);
  }
  function draw(now: number): void {
    drawFrame = 0;
    let wait = Infinity;
    let heavyDrawn = false;
    let heavyLeft = false;
    const periodicLeft = lastPeriodicFrame + PERIODIC_FRAME_MS - now;
    let periodicDrawn = false;
    const due = (part: ViewPart): boolean => {
      if (!dirty.has(part)) return false;
      if (PERIODIC.has(part)) {
        if (periodicLeft > 1) {
          wait = Math.min(wait, periodicLeft);
          return false;
        }
      }
      const gap = VIEW_MIN_MS[part] ?? 0;
      const left = (lastDrawn.get(part) ?? -Infinity) + gap - now;
      if (left > 0) {
        wait = Math.min(wait, left);
        return false;
      }
      if (HEAVY.has(part)) {
        if (heavyDrawn) {
          heavyLeft = true;
          return false;
        }
        heavyDrawn = true;
      }
      if (PERIODIC.has(part)) periodicDrawn = true;
      dirty.delete(part);
      lastDrawn.set(part, now);
      return true;
    };
    if (due('head')) renderHead();
    if (due('controls')) {
      renderControls();
      // On a status change (the controller notifies 'status' only then) the
      // pill and the generation counter are drawn together: Paused means the
      // counter holds, so the stats skip their throttle here.
      if (dirty.delete('stats')) {
        lastDrawn.set('stats', now);
        renderStats();
      }
    }
    if (due('stats')) renderStats();
    if (due('progress')) renderProgress();
    if (due('evaluator')) renderEvaluatorStatus();
    if (due('params')) renderParamsNote();
    if (due('fitness')) renderFitnessChart();
    if (due('species')) renderSpeciesChart();
    if (due('network')) renderNetwork();
    if (due('activations')) renderActivations();
    if (due('tabs')) renderTabs();
    if (periodicDrawn) lastPeriodicFrame = now;
    // A costly view left for later is drawn with the next periodic frame.
    if (heavyLeft) wait = Math.min(wait, PERIODIC_FRAME_MS);
    if (wait < Infinity && drawTimer === null && !disposed) {
      drawTimer = setTimeout(() => {
        drawTimer = null;
        invalidate();
      }, wait);
    }
  }

  function files(id: CreatureTaskId): Promise<LoadedTaskFiles> {
    let p = fileCache.get(id);
    if (!p) {
      p = loadTaskFiles(id);
      fileCache.set(id, p);
      p.catch(() => fileCache.delete(id));
    }
    return p;
  }

  function showError(title: string, message: string): void {
    errorTitle.textContent = title;
    errorText.textContent = message;
    errorBanner.hidden = false;
  }

  // ------------------------------------------------------------ settings

  function defaultSettings(f: LoadedTaskFiles, seed: number): EnvSettings {
    const over = clampTaskOverrides({
      population: url.population ?? f.defaults.population,
      episodeSeconds: url.episodeSeconds ?? f.defaults.episodeSeconds,
    });
    return {
      files: f,
      seed,
      task: over,
      neat: taskNeatDefaults(f.defaults.neat),
      evaluator: f.defaults.evaluator,
      helpers: defaultHelpers,
      mode: url.mode ?? 'watch',
    };
  }

  // ------------------------------------------------------------ environments

  function addEnv(settings: EnvSettings, select: boolean): EnvController | null {
    if (!module || envs.length >= MAX_ENVS) return null;
    const env = new EnvController(nextEnvId++, settings, module, onEnvEvent);
    envs.push(env);
    if (url.start && !ready) pendingAutostart.add(env);
    env.start(false);
    if (select || !selected) selectEnv(env);
    renderTabs();
    return env;
  }

  function removeEnv(env: EnvController): void {
    if (envs.length <= 1) return;
    env.stop();
    envs.splice(envs.indexOf(env), 1);
    if (selected === env) selectEnv(envs[envs.length - 1] as EnvController);
    renderTabs();
  }

  function selectEnv(env: EnvController): void {
    if (selected && selected !== env) selected.setVisible(false);
    selected = env;
    env.setVisible(true);
    taskSelect.value = env.settings.files.id;
    shownNetwork = null;
    shown = { env, kind: 'none', replay: null, farmGeneration: -1 };
    if (scene && env.shapes) scene.setCreature(env.shapes, Math.max(env.model.info?.populationSize ?? 1, env.settings.task.population), env.settings.files.id === 'spider-walk');
    renderTabs();
    renderAll();
    buildGui();
    editor?.setText(env.model.evaluatorDraft);
    void loadNames(env);
    refreshScene();
  }

  async function loadNames(env: EnvController): Promise<void> {
    if (!lint || !editor) return;
    try {
      const names = await lint.names(env.taskJson, env.settings.files.creatureJson);
      if (selected === env) editor.setNames(names);
    } catch {
      // Completion without the task's names still offers functions and keywords.
    }
  }

  /**
   * Shares the cores among the running environments: each may keep
   * cores ÷ running helpers busy (at least one), so adding environments does
   * not oversubscribe the machine and starve the page.
   */
  function shareCores(): void {
    // A pausing environment still finishes its generation on its helpers.
    const running = envs.filter((e) => e.model.status === 'running' || e.model.status === 'pausing').length;
    const share = Math.max(1, Math.floor(cores / Math.max(1, running)));
    for (const e of envs) e.setActiveHelpers(share);
  }

  function onEnvEvent(env: EnvController, what: EnvEvent): void {
    if (disposed) return;
    if (what === 'status' || what === 'ready' || what === 'error') shareCores();
    if (what === 'status' || what === 'generation' || what === 'error' || what === 'ready') invalidate('tabs');
    if (what === 'ready') {
      ready = true;
      if (pendingAutostart.delete(env)) env.run();
    }
    if (env !== selected) {
      if (what === 'error' && env.model.error) showError(`Environment ${env.id} (${env.settings.files.id}): error while ${env.model.error.during}`, env.model.error.message);
      return;
    }
    switch (what) {
      case 'ready':
        shown = { env, kind: 'none', replay: null, farmGeneration: -1 };
        if (scene && env.shapes) scene.setCreature(env.shapes, Math.max(env.model.info?.populationSize ?? 1, env.settings.task.population), env.settings.files.id === 'spider-walk');
        overlay.hidden = true;
        invalidate('head', 'controls', 'stats', 'progress', 'fitness', 'species', 'network', 'evaluator', 'params');
        refreshScene();
        break;
      case 'status':
        invalidate('controls', 'stats');
        refreshScene();
        break;
      case 'progress':
        invalidate('progress');
        break;
      case 'generation':
        invalidate('stats', 'fitness', 'species', 'network', 'evaluator', 'params');
        break;
      case 'watch-begin':
        if (env.model.mode === 'watch') showFarm(env);
        break;
      case 'poses':
        if (scene && env.poses && env.poses.length > 0 && (env.model.mode === 'watch' || !env.replay)) {
          showFarm(env);
          // The buffer moves on to the 3D view's worker.
          scene.setPoses(env.poses);
          env.poses = null;
        }
        break;
      case 'initial':
        refreshScene();
        break;
      case 'replay':
        refreshScene();
        invalidate('network');
        break;
      case 'evaluator':
        invalidate('evaluator');
        break;
      case 'neat':
        invalidate('params');
        break;
      case 'error':
        if (env.model.error) {
          const e = env.model.error;
          showError(
            `Error while ${e.during}${e.fatal ? ' — this environment stopped; Reset starts it again' : ''}`,
            e.message,
          );
        }
        overlay.hidden = true;
        invalidate('controls', 'stats');
        break;
    }
  }

  /** Shows `env`'s generation on the farm grid (once per generation). */
  function showFarm(env: EnvController): void {
    if (!scene || env.watchCreatures === 0) return;
    const generation = env.model.generation;
    if (shown.env === env && shown.kind === 'farm' && shown.farmGeneration === generation) return;
    scene.showFarm(env.watchCreatures, env.watchSpecies);
    shown = { env, kind: 'farm', replay: null, farmGeneration: generation };
    setText(caption, env.model.mode === 'watch' ? `Generation ${generation} · ${env.watchCreatures} creatures at real time` : `Generation ${generation} · finishing at full speed`);
  }

  /**
   * Shows `env`'s generation awaiting evaluation at rest on the farm grid
   * (before Start, after Reset, and in turbo until the first champion's
   * replay arrives). The poses are copied: the controller keeps them for
   * when this environment is selected again.
   */
  function showInitial(env: EnvController): void {
    const initial = env.initial;
    if (!scene || !initial || initial.species.length === 0) return;
    if (shown.env !== env || shown.kind !== 'initial' || shown.replay !== initial) {
      scene.showFarm(initial.species.length, initial.species);
      scene.setPoses(initial.poses.slice());
      shown = { env, kind: 'initial', replay: initial, farmGeneration: initial.generation };
    }
    const n = initial.species.length;
    const rest = `Generation ${initial.generation} · ${n} creatures at rest`;
    if (env.model.status !== 'running') setText(caption, `${rest} · press Start`);
    else setText(caption, env.model.mode === 'turbo' ? `${rest} · evaluating; the champion replays here next` : rest);
  }

  /** Chooses what the 3D view shows for the selected environment. */
  function refreshScene(): void {
    const env = selected;
    if (!scene || !env || !env.shapes) return;
    scene.setBudget(env.model.mode);
    scene.setFollow(followBox.checked);
    if (env.model.mode === 'turbo' && env.replay) {
      const r = env.replay;
      if (shown.env !== env || shown.kind !== 'replay' || shown.replay !== r) {
        scene.playReplay({ poses: r.poses, frameCount: r.frameCount, partCount: r.partCount, dtSeconds: env.model.info?.dtSeconds ?? 1 / 60, species: r.species });
        shown = { env, kind: 'replay', replay: r, farmGeneration: -1 };
      }
      setText(caption, `Champion of generation ${r.generation} · replay`);
    } else if (env.model.mode === 'watch' && env.watchCreatures > 0) {
      showFarm(env);
    } else if (env.initial && env.model.generationsDone === 0 && env.watchCreatures === 0) {
      showInitial(env);
    } else if (shown.kind === 'none') {
      setText(caption, env.model.mode === 'watch' ? 'Watch mode: press Start to see the generation live' : 'Turbo: the champion replays here after each generation');
    }
  }

  // ------------------------------------------------------------ rendering

  /** The tabs' elements by environment, and which layout (environments, selection) they were built for. */
  let tabParts = new Map<EnvController, { dot: HTMLElement; tab: HTMLElement; label: Text; gen: HTMLElement }>();
  let tabsLayout = '';

  /** The tabs: rebuilt when environments come, go or the selection moves; otherwise only their texts change. */
  function renderTabs(): void {
    const layout = `${envs.map((e) => e.id).join(',')}|${selected?.id ?? 0}`;
    if (layout !== tabsLayout) {
      tabsLayout = layout;
      tabParts = new Map();
      setChildren(
        tabs,
        ...envs.map((env) => {
          const active = env === selected;
          const dot = h('span', {});
          const label = document.createTextNode('');
          const gen = h('span', { class: 'env-tab-gen', testid: `env-tab-gen-${env.id}` });
          const tab = h(
            'div',
            { class: `env-tab${active ? ' active' : ''}`, testid: `env-tab-${env.id}`, attrs: { role: 'tab', 'aria-selected': String(active) } },
            dot,
            h('button', { class: 'env-tab-label', attrs: { type: 'button' }, on: { click: () => selectEnv(env) } }, label, gen),
            envs.length > 1 ? h('button', { class: 'env-close', attrs: { type: 'button', 'aria-label': `Close environment ${env.id}`, title: 'Close this environment' }, on: { click: () => removeEnv(env) } }, '×') : null,
          );
          tabParts.set(env, { dot, tab, label, gen });
          return tab;
        }),
      );
    }
    for (const [env, p] of tabParts) {
      const m = env.model;
      if (p.tab.dataset.status !== m.status) p.tab.dataset.status = m.status;
      const dotClass = `dot dot-${m.status}`;
      if (p.dot.className !== dotClass) p.dot.className = dotClass;
      setText(p.label, `${env.id}. ${env.settings.files.id} · seed ${env.settings.seed}`);
      setText(p.gen, `gen ${m.generationsDone > 0 ? m.generation : 0}`);
    }
    addEnvBtn.disabled = envs.length >= MAX_ENVS || !module;
  }

  function renderControls(): void {
    const m = selected?.model;
    const status = m?.status ?? 'loading';
    setText(statePill, STATUS_TEXT[status]);
    statePill.dataset.state = status;
    setText(startBtn, status === 'running' ? 'Pause' : status === 'paused' || status === 'pausing' ? 'Resume' : 'Start');
    startBtn.disabled = status === 'loading' || status === 'failed';
    stepBtn.disabled = status === 'loading' || status === 'failed' || status === 'running' || status === 'pausing';
    resetBtn.disabled = !selected;
    const mode = m?.mode ?? 'watch';
    watchBtn.setAttribute('aria-pressed', String(mode === 'watch'));
    turboBtn.setAttribute('aria-pressed', String(mode === 'turbo'));
  }

  function renderProgress(): void {
    const m = selected?.model;
    const p = m ? m.progress : 0;
    progressFill.style.transform = `scaleX(${Math.max(0, Math.min(1, p)).toFixed(3)})`;
    progressBar.setAttribute('aria-valuenow', String(Math.round(p * 100)));
    if (!m || m.status === 'loading') setText(progressText, '');
    else setText(progressText, `Generation ${m.generation}: ${m.progressPhase === 'watch' ? 'episode' : 'evaluated'} ${Math.round(p * 100)} %`);
  }

  function renderStats(): void {
    const m = selected?.model;
    setText(tiles.gen.value, m ? formatCount(m.generation) : '–');
    setText(tiles.best.value, m?.last ? formatFitnessValue(m.last.best) : '–');
    setText(tiles.species.value, m?.last ? formatCount(m.last.species.length) : '–');
    setText(tiles.evals.value, m?.throughput ? perSecond(m.throughput.evaluationsPerSecond) : '–');
    setText(tiles.steps.value, m?.throughput ? perSecond(m.throughput.creatureStepsPerSecond) : '–');
    const helpers = m?.info?.helpers ?? 0;
    setText(tiles.workers.value, m?.info ? (m.throughput ? String(m.throughput.workers) : String(Math.max(1, helpers))) : '–');
    tiles.workers.tile.title = m?.info ? `${helpers} helper worker${helpers === 1 ? '' : 's'} (${cores} cores); watch mode steps every creature in the environment worker` : '';
    if (m && m.solvedAt !== null) {
      solvedNote.hidden = false;
      setText(solvedNote, `Solved at generation ${m.solvedAt}`);
    } else solvedNote.hidden = true;
  }

  function renderCharts(): void {
    renderFitnessChart();
    renderSpeciesChart();
  }

  function renderFitnessChart(): void {
    const m = selected?.model;
    if (m) fitnessChart.update(m.fitness.snapshot(), m.solvedAt);
    else fitnessChart.clear();
  }

  function renderSpeciesChart(): void {
    const m = selected?.model;
    if (m) speciesChart.update(m.species.stacked(SPECIES_BANDS));
    else speciesChart.clear();
  }

  function renderNetwork(): void {
    const env = selected;
    const net = env?.replay?.network ?? env?.network ?? null;
    if (!net) {
      networkSvg = null;
      shownNetwork = null;
      shownNetworkKey = '';
      setChildren(networkHost, h('p', { class: 'placeholder' }, 'The champion’s network appears after the first generation.'));
      networkCaption.textContent = '';
      return;
    }
    if (net === shownNetwork) return;
    shownNetwork = net;
    // Every generation brings a new object (in its report and in its replay);
    // rebuilding the SVG costs a frame, so only a network that differs is redrawn.
    const key = networkSignature(net);
    if (networkSvg && key === shownNetworkKey) return;
    shownNetworkKey = key;
    const columns = new Map<string, number>();
    for (const n of net.nodes) columns.set(n.kind, (columns.get(n.kind) ?? 0) + 1);
    const tallest = Math.max(columns.get('input') ?? 0, columns.get('output') ?? 0, (columns.get('hidden') ?? 0) / 2, 4);
    // Big networks (the spider bot has 96 outputs) get small nodes and a tall drawing, all of it in view.
    const radius = tallest > 60 ? 3 : tallest > 30 ? 4.5 : tallest > 14 ? 6.5 : 10;
    const height = Math.max(260, Math.min(1000, tallest * (2 * radius + 3) + 40));
    networkSvg = renderNetworkDiagram(net, { width: 560, height, nodeRadius: radius, labels: tallest <= 14 });
    setChildren(networkHost, networkSvg);
    const hidden = columns.get('hidden') ?? 0;
    const enabled = net.links.filter((l) => l.enabled).length;
    networkCaption.textContent = `${columns.get('input') ?? 0} inputs, ${hidden} hidden, ${columns.get('output') ?? 0} outputs; ${enabled} enabled links (of ${net.links.length}).`;
  }

  /** Lights up the diagram with the replay's node values at the frame the 3D view shows. */
  function renderActivations(): void {
    const r = selected?.replay;
    const frame = replayFrame;
    if (networkSvg && r && r.activationNodes.length > 0 && frame < r.frameCount) setNodeActivations(networkSvg, r.activationNodes, r.activations, frame * r.activationNodes.length);
  }

  function renderEvaluatorStatus(): void {
    const env = selected;
    if (!env) return;
    const m = env.model;
    evalStatus.classList.remove('bad', 'good', 'pending');
    if (m.evaluatorProblems.length > 0) {
      const first = m.evaluatorProblems[0];
      evalStatus.classList.add('bad');
      evalStatus.textContent = `Not applied — ${m.evaluatorProblems.length} problem${m.evaluatorProblems.length === 1 ? '' : 's'}, first at ${first ? formatDiagnostic(first) : ''}. The last valid evaluator stays in force; evolution continues.`;
    } else if (m.evaluatorPending) {
      evalStatus.classList.add('pending');
      evalStatus.textContent = 'Checking…';
    } else {
      evalStatus.classList.add('good');
      evalStatus.textContent =
        m.evaluatorFrom > 0 ? `Valid. In force from generation ${m.evaluatorFrom}.` : m.generationsDone > 0 ? 'Valid. In force since generation 0.' : 'Valid. Applies from generation 0.';
    }
  }

  function renderParamsNote(): void {
    const env = selected;
    if (!env) return;
    const parts: string[] = [];
    const s = env.settings;
    const started = env.model.setup;
    if (s.seed !== started.seed || s.task.population !== started.population || s.task.episodeSeconds !== started.episodeSeconds || s.helpers !== started.helpers) {
      parts.push('Run parameters changed: Reset to apply them.');
    }
    if (env.neatStatus) {
      parts.push(env.neatStatus.error ? `NEAT parameters refused: ${env.neatStatus.error}` : `NEAT parameters apply from generation ${env.neatStatus.fromGeneration}.`);
    }
    paramsNote.textContent = parts.join(' ');
    paramsNote.classList.toggle('bad', Boolean(env.neatStatus?.error));
  }

  function renderHead(): void {
    const env = selected;
    if (!env) return;
    const entry = TASKS.find((t) => t.id === env.settings.files.id);
    taskBlurb.textContent = `${entry?.blurb ?? ''} ${env.settings.files.defaults.description}`;
    solvedCriterion.textContent = env.settings.files.defaults.solvedDescription ? `Solved when: ${env.settings.files.defaults.solvedDescription}` : '';
  }

  /** Everything about the selected environment, now (after a selection, reset or task change). */
  function renderAll(): void {
    dirty.clear();
    renderHead();
    renderTabs();
    renderControls();
    renderStats();
    renderProgress();
    renderCharts();
    renderNetwork();
    renderEvaluatorStatus();
    renderParamsNote();
  }

  // ------------------------------------------------------------ parameters panel

  function buildGui(): void {
    gui?.destroy();
    const env = selected;
    if (!env) return;
    gui = new GUI({ container: paramsHost, title: 'Parameters', width: 268 });
    gui.domElement.dataset.testid = 'farm-gui';
    const run = gui.addFolder('Run (applied on Reset)');
    const runValues = { seed: env.settings.seed, population: env.settings.task.population, episode: env.settings.task.episodeSeconds, helpers: env.settings.helpers };
    const after = (): void => renderParamsNote();
    run
      .add(runValues, 'seed')
      .step(1)
      .name('seed')
      .onFinishChange((v: number) => {
        env.settings.seed = Math.max(0, Math.min(0xffff_ffff, Math.round(Number(v) || 0)));
        after();
      });
    run
      .add(runValues, 'population', POPULATION_RANGE.min, 500, 1)
      .name('population')
      .onFinishChange((v: number) => {
        env.settings.task = clampTaskOverrides({ ...env.settings.task, population: Number(v) });
        after();
      });
    run
      .add(runValues, 'episode', EPISODE_SECONDS_RANGE.min, 60, 0.5)
      .name('episode (s)')
      .onFinishChange((v: number) => {
        env.settings.task = clampTaskOverrides({ ...env.settings.task, episodeSeconds: Number(v) });
        after();
      });
    run
      .add(runValues, 'helpers', 0, Math.max(cores, 4), 1)
      .name('helper workers')
      .onFinishChange((v: number) => {
        env.settings.helpers = Math.max(0, Math.min(MAX_HELPERS, Math.round(Number(v) || 0)));
        after();
      });
    run.close();
    const values = { ...env.settings.neat };
    const folders = new Map<string, GUI>();
    for (const p of NEAT_PARAMS) {
      let folder = folders.get(p.group);
      if (!folder) {
        folder = gui.addFolder(`NEAT · ${p.group}`);
        folder.close();
        folders.set(p.group, folder);
      }
      const c = folder
        .add(values, p.key, p.min, p.max, p.step)
        .name(p.label)
        .onFinishChange(() => scheduleNeat(env, values));
      c.domElement.title = `${p.key}: ${p.help}`;
    }
    gui
      .add(
        {
          restore: () => {
            const d = env.neatDefaults();
            Object.assign(values, d);
            const f = env.settings.files.defaults;
            Object.assign(runValues, { population: f.population, episode: f.episodeSeconds });
            env.settings.task = clampTaskOverrides({ population: f.population, episodeSeconds: f.episodeSeconds });
            gui?.controllersRecursive().forEach((c) => c.updateDisplay());
            scheduleNeat(env, values);
            after();
          },
        },
        'restore',
      )
      .name('Restore defaults');
  }

  function scheduleNeat(env: EnvController, values: Record<string, number>): void {
    if (neatTimer !== null) clearTimeout(neatTimer);
    neatTimer = setTimeout(() => {
      neatTimer = null;
      const clean: Record<string, number> = {};
      for (const p of NEAT_PARAMS) {
        const r = clampNeatValue(p.key, values[p.key]);
        clean[p.key] = r.ok ? r.value : (env.settings.neat[p.key] as number);
      }
      env.applyNeat(clean);
    }, NEAT_APPLY_DELAY_MS);
  }

  // ------------------------------------------------------------ controls

  function toggleRun(): void {
    const env = selected;
    if (!env) return;
    if (env.model.status === 'running') env.pause();
    else if (env.model.status === 'ready' || env.model.status === 'paused' || env.model.status === 'pausing') env.run();
  }

  function setMode(mode: SpeedMode): void {
    const env = selected;
    if (!env) return;
    env.setMode(mode);
    renderControls();
    refreshScene();
  }

  startBtn.addEventListener('click', toggleRun);
  stepBtn.addEventListener('click', () => selected?.step());
  resetBtn.addEventListener('click', () => {
    const env = selected;
    if (!env) return;
    const wasRunning = env.model.status === 'running';
    errorBanner.hidden = true;
    env.start(true);
    if (wasRunning) pendingAutostart.add(env);
    shown = { env, kind: 'none', replay: null, farmGeneration: -1 };
    renderTabs();
    renderAll();
    buildGui();
    refreshScene();
  });
  watchBtn.addEventListener('click', () => setMode('watch'));
  turboBtn.addEventListener('click', () => setMode('turbo'));
  followBox.addEventListener('change', () => scene?.setFollow(followBox.checked));
  const applyView = (): void => {
    scene?.setEnabled(viewBox.checked);
    viewOff.hidden = viewBox.checked;
  };
  viewBox.addEventListener('change', applyView);
  addEnvBtn.addEventListener('click', () => {
    const base = selected;
    if (!base) return;
    const maxSeed = Math.max(...envs.map((e) => e.settings.seed));
    addEnv({ ...base.settings, task: { ...base.settings.task }, neat: { ...base.settings.neat }, seed: (maxSeed + 1) % 0x1_0000_0000, evaluator: base.settings.evaluator }, true);
  });
  taskSelect.addEventListener('change', () => {
    const id = taskSelect.value;
    if (id === 'xor') {
      location.hash = '#/xor';
      return;
    }
    if (!isCreatureTaskId(id) || !selected) return;
    const env = selected;
    void files(id).then(
      (f) => {
        if (disposed) return;
        env.settings = { ...defaultSettings(f, env.settings.seed), helpers: env.settings.helpers, mode: env.settings.mode };
        env.start(true);
        editor?.setText(env.settings.evaluator);
        renderTabs();
        renderAll();
        buildGui();
        void loadNames(env);
        refreshScene();
      },
      (err: unknown) => showError(`Could not load the task ${id}`, err instanceof Error ? err.message : String(err)),
    );
  });
  restoreEvalBtn.addEventListener('click', () => {
    if (selected) editor?.setText(selected.settings.files.defaults.evaluator);
  });

  const onKey = (e: KeyboardEvent): void => {
    const target = e.target instanceof HTMLElement ? e.target : null;
    const action = shortcutFor({
      key: e.key,
      ctrlKey: e.ctrlKey,
      metaKey: e.metaKey,
      altKey: e.altKey,
      targetTag: target?.tagName ?? '',
      targetEditable: Boolean(target?.isContentEditable || target?.closest('.cm-editor')),
    });
    if (!action) return;
    e.preventDefault();
    switch (action) {
      case 'toggle-run':
        toggleRun();
        break;
      case 'step':
        if (selected && selected.model.status !== 'running' && selected.model.status !== 'pausing') selected.step();
        break;
      case 'toggle-speed':
        setMode(selected?.model.mode === 'watch' ? 'turbo' : 'watch');
        break;
      case 'toggle-follow':
        followBox.checked = !followBox.checked;
        followBox.dispatchEvent(new Event('change'));
        break;
      case 'frame-view':
        scene?.frameView();
        break;
    }
  };
  window.addEventListener('keydown', onKey);

  // ------------------------------------------------------------ test hooks

  const hooks: FarmHooks = {
    get ready() {
      return ready;
    },
    get selected() {
      return selected?.id ?? 0;
    },
    get envs() {
      return envs.map((e) => ({
        id: e.id,
        task: e.settings.files.id,
        status: e.model.status,
        mode: e.model.mode,
        generation: e.model.generation,
        generationsDone: e.model.generationsDone,
        best: e.model.last ? e.model.last.best : null,
        solvedAt: e.model.solvedAt,
        helpers: e.model.info?.helpers ?? 0,
        posesReceived: e.posesReceived,
        replayGeneration: e.replay ? e.replay.generation : null,
        evaluatorInForce: e.model.evaluatorInForce,
        evaluatorFrom: e.model.evaluatorFrom,
        lastEvaluateMs: e.model.last ? e.model.last.evaluateMs : null,
        lastCreatureSteps: e.model.last ? e.model.last.creatureSteps : null,
        lastWorkers: e.model.last ? e.model.last.workers : null,
        recent: e.model.recent.map((r) => ({ ...r })),
        error: e.model.error ? `${e.model.error.during}: ${e.model.error.message}` : null,
      }));
    },
    get chartPoints() {
      return fitnessChart.pointCount;
    },
    get scene() {
      return scene ? scene.info : { content: 'empty' as const, creatures: 0, framesRendered: 0, poseUpdates: 0, renderMs: 0, software: false };
    },
    probe(n: number) {
      return scene ? scene.probe(n) : Promise.resolve([]);
    },
  };
  window.__farm = hooks;

  // ------------------------------------------------------------ start-up

  renderControls();
  const firstTask: CreatureTaskId = url.task ?? 'quadbot-stand';
  taskSelect.value = firstTask;
  void (async () => {
    try {
      const [m, f] = await Promise.all([compiledModule(), files(firstTask)]);
      if (disposed) return;
      module = m;
      overlayText.textContent = `Starting ${firstTask}…`;
      const view = await SceneView.create(sceneHost);
      if (disposed) {
        view.dispose();
        return;
      }
      scene = view;
      scene.onReplayFrame = (frame) => {
        replayFrame = frame;
        invalidate('activations');
      };
      scene.onError = (message) => showError('The 3D view failed', message);
      applyView();
      lint = new LintClient(m);
      editor = new EvaluatorEditor(editorHost, {
        initial: f.defaults.evaluator,
        check: (source) => {
          const env = selected;
          if (!env || !lint) return Promise.resolve([]);
          return lint.check(source, env.taskJson, env.settings.files.creatureJson);
        },
        onEdit: (source) => {
          if (selected) selected.model.evaluatorDraft = source;
          renderEvaluatorStatus();
        },
        onChecked: ({ source, diagnostics }) => {
          const env = selected;
          if (!env || source !== editor?.text) return;
          env.noteDraft(source, diagnostics);
          if (diagnostics.length === 0 && source !== env.model.evaluatorInForce) env.applyEvaluator(source);
          renderEvaluatorStatus();
        },
      });
      void lint.functions.then((fns) => editor?.setFunctions(fns));
      const count = Math.max(1, Math.min(MAX_URL_ENVS, url.envs ?? 1));
      const seed0 = url.seed ?? 1;
      for (let i = 0; i < count; i += 1) addEnv(defaultSettings(f, (seed0 + i) % 0x1_0000_0000), i === 0);
      if (selected) selectEnv(selected);
    } catch (err) {
      overlayText.textContent = 'Could not start';
      showError('Could not start the farm', err instanceof Error ? err.message : String(err));
    }
  })();

  return () => {
    disposed = true;
    cancelAnimationFrame(drawFrame);
    if (drawTimer !== null) clearTimeout(drawTimer);
    window.removeEventListener('keydown', onKey);
    if (neatTimer !== null) clearTimeout(neatTimer);
    for (const e of envs) e.stop();
    lint?.terminate();
    editor?.destroy();
    gui?.destroy();
    scene?.dispose();
    fitnessChart.destroy();
    speciesChart.destroy();
    container.classList.remove('content-wide');
    if (window.__farm === hooks) delete window.__farm;
  };
}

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

/** The page's entry in the app's page list. */
export const farmPage: PageDefinition = {
  path: 'farm',
  title: 'Creature farm',
  mount,
};
