/**
 * The creature farm page: pick a task, press Start, and watch a farm of
 * creatures learn to stand or walk, with the numbers, the charts and the
 * champion's network in view. Each environment (tab) is its own worker with
 * its own population, task, evaluator, seed and parameters; the selected one
 * is drawn.
 *
 * This module assembles the page from panels (toolbar, environment tabs,
 * 3D view, stats, charts, network, evaluator, parameters), each taking the
 * shared `FarmContext` and returning its element; it owns the environments
 * (adding, selecting, resetting, sharing the cores) and turns their events
 * into the context's signals. The state lives in `EnvModel`, the drawing in
 * `scene/`, the charts and network in `ui/`; redraws go through the
 * `DrawScheduler`.
 */
import { MAX_HELPERS, type SpeedMode } from '../../protocol/views';
import { h, setChildren } from '../../ui/dom';
import type { PageDefinition } from '../../ui/page';
import { LintClient } from '../../workers/lint-client';
import { compiledModule } from '../../workers/wasm-module';
import { EnvController, type EnvEvent, type EnvSettings } from '../env-controller';
import { droppedKind, MAX_RUN_FILE_BYTES, peekRunFile } from '../run-files';
import type { SavedRun } from '../saved-runs';
import { taskNeatDefaults } from '../neat-params';
import { shortcutFor, SHORTCUTS } from '../shortcuts';
import { clampTaskOverrides, readTaskDefaults } from '../../creature/task-file';
import { CREATURE_TASK_IDS, isCreatureTaskId, loadTaskFiles, type CreatureTaskId, type LoadedTaskFiles } from '../../creature/tasks';
import { installFarmHooks } from '../test-hooks';
import { ModelStore } from '../model-store';
import { MAX_URL_ENVS, parseFarmUrl } from '../url-options';
import { chartsPanel } from './charts';
import type { FarmActions, FarmContext, SelectionChange } from './context';
import { DrawScheduler } from './draw-scheduler';
import { envTabsPanel, MAX_ENVS } from './env-tabs';
import { errorBanner, urlProblemsNote } from './error-banner';
import { evaluatorPanel } from './evaluator';
import { importPanel } from './import-panel';
import { networkPanel } from './network';
import { parametersPanel } from './parameters';
import { savedRunsPanel } from './saved-runs-panel';
import { scenePanel } from './scene-panel';
import { Signal } from './signal';
import { statsPanel } from './stats';
import { takeHomePanel } from './take-home';
import { toolbarPanel } from './toolbar';

function mount(container: HTMLElement): () => void {
  const { options: url, problems: urlProblems } = parseFarmUrl(location.hash);
  const cores = Math.max(1, Math.min(MAX_HELPERS, navigator.hardwareConcurrency || 2));
  const defaultHelpers = url.helpers ?? cores;
  let nextEnvId = 1;
  let ready = false;
  const fileCache = new Map<CreatureTaskId, Promise<LoadedTaskFiles>>();
  /** Environments reset while running: they start again once ready. */
  const pendingAutostart = new Set<EnvController>();
  const banner = errorBanner();

  const actions: FarmActions = {
    selectEnv,
    addEnv: addEnvLikeSelected,
    removeEnv,
    toggleRun,
    step: () => {
      const env = ctx.selected;
      if (env && env.model.status !== 'running' && env.model.status !== 'pausing') env.step();
    },
    reset,
    setMode,
    changeTask,
    evolveFiles: useFiles,
    showError: (title, message) => banner.show(title, message),
    resumeRun,
    openRunFile,
  };
  const ctx: FarmContext = {
    url,
    cores,
    envs: [],
    selected: null,
    module: null,
    lint: null,
    models: new ModelStore(),
    disposed: false,
    draw: new DrawScheduler(),
    signals: {
      selectedEvent: new Signal<EnvEvent>(),
      selection: new Signal<SelectionChange>(),
      started: new Signal<{ evaluator: string }>(),
      checkpoint: new Signal<EnvController>(),
    },
    actions,
  };
  const { envs } = ctx;

  // ------------------------------------------------------------------ panels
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
    url.from ? h('p', { class: 'take-home-note', testid: 'farm-seeded' }, 'Evolve from this: the first population is the shared champion and mutated copies of it (Reset starts from it again; another task starts from scratch).') : null,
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
          h('button', { class: 'btn', testid: 'farm-byo-jump', attrs: { type: 'button', title: 'Import a rigged .glb / .gltf model (or an example) and evolve it' }, on: { click: () => byo.reveal() } }, 'Bring your own creature (rigged glTF) ↓'),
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

  function files(id: CreatureTaskId): Promise<LoadedTaskFiles> {
    let p = fileCache.get(id);
    if (!p) {
      p = loadTaskFiles(id);
      fileCache.set(id, p);
      p.catch(() => fileCache.delete(id));
    }
    return p;
  }

  // ------------------------------------------------------------ environments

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
      fromLink: '',
      resume: null,
      runFile: null,
    };
  }

  /** Shows the selected environment afresh: the panels react, then every view is drawn. */
  function showSelected(why: SelectionChange): void {
    ctx.draw.drawNow('tabs');
    ctx.signals.selection.dispatch(why);
    ctx.draw.drawAll();
  }

  function addEnv(settings: EnvSettings, select: boolean): EnvController | null {
    if (!ctx.module || envs.length >= MAX_ENVS) return null;
    const env = new EnvController(nextEnvId++, settings, ctx.module, onEnvEvent);
    envs.push(env);
    if (url.start && !ready) pendingAutostart.add(env);
    env.start(false);
    if (select || !ctx.selected) selectEnv(env);
    ctx.draw.drawNow('tabs');
    return env;
  }

  function addEnvLikeSelected(): void {
    const base = ctx.selected;
    if (!base) return;
    const maxSeed = Math.max(...envs.map((e) => e.settings.seed));
    addEnv({ ...base.settings, task: { ...base.settings.task }, neat: { ...base.settings.neat }, seed: (maxSeed + 1) % 0x1_0000_0000, evaluator: base.settings.evaluator, resume: null, runFile: null }, true);
  }

  function removeEnv(env: EnvController): void {
    if (envs.length <= 1) return;
    env.stop();
    envs.splice(envs.indexOf(env), 1);
    if (ctx.selected === env) selectEnv(envs[envs.length - 1] as EnvController);
    ctx.draw.drawNow('tabs');
  }

  function selectEnv(env: EnvController): void {
    const before = ctx.selected;
    if (before && before !== env) before.setVisible(false);
    ctx.selected = env;
    env.setVisible(true);
    showSelected('select');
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
    if (ctx.disposed) return;
    if (what === 'checkpoint') {
      ctx.signals.checkpoint.dispatch(env);
      return;
    }
    if (what === 'status' || what === 'ready' || what === 'error') shareCores();
    if (what === 'status' || what === 'generation' || what === 'error' || what === 'ready') ctx.draw.invalidate('tabs');
    if (what === 'ready') {
      ready = true;
      if (pendingAutostart.delete(env)) env.run();
    }
    const e = env.model.error;
    if (env !== ctx.selected) {
      if (what === 'error' && e) banner.show(`Environment ${env.id} (${env.settings.files.id}): error while ${e.during}`, e.message);
      return;
    }
    if (what === 'error' && e) banner.show(`Error while ${e.during}${e.fatal ? ' — this environment stopped; Reset starts it again' : ''}`, e.message);
    ctx.signals.selectedEvent.dispatch(what);
  }

  // ------------------------------------------------------------ controls

  function toggleRun(): void {
    const env = ctx.selected;
    if (!env) return;
    if (env.model.status === 'running') env.pause();
    else if (env.model.status === 'ready' || env.model.status === 'paused' || env.model.status === 'pausing') env.run();
  }

  function setMode(mode: SpeedMode): void {
    const env = ctx.selected;
    if (!env) return;
    env.setMode(mode);
    ctx.draw.drawNow('controls');
    scene.refresh();
  }

  function reset(): void {
    const env = ctx.selected;
    if (!env) return;
    const wasRunning = env.model.status === 'running';
    banner.hide();
    // Reset is a new run from the seed, also after *Resume run*.
    env.settings = { ...env.settings, resume: null, runFile: null };
    env.start(true);
    if (wasRunning) pendingAutostart.add(env);
    showSelected('reset');
  }

  function changeTask(id: CreatureTaskId): void {
    const env = ctx.selected;
    if (!env) return;
    void files(id).then(
      (f) => {
        if (ctx.disposed) return;
        useFiles(f, env);
      },
      (err: unknown) => banner.show(`Could not load the task ${id}`, err instanceof Error ? err.message : String(err)),
    );
  }

  /** Restarts `env` on `f` with `f`'s defaults and `seed`, keeping its helpers and speed unless `changes` say otherwise. */
  function restart(env: EnvController, f: LoadedTaskFiles, seed: number, changes: Partial<EnvSettings> = {}): void {
    env.settings = { ...defaultSettings(f, seed), helpers: env.settings.helpers, mode: env.settings.mode, ...changes };
    banner.hide();
    env.start(true);
    showSelected('task');
  }

  /** Restarts `env` (the selected one) from scratch on `f`: its defaults, the same seed, helpers and speed. */
  function useFiles(f: LoadedTaskFiles, env = ctx.selected): void {
    if (!env || ctx.disposed) return;
    restart(env, f, env.settings.seed);
  }

  function resumeRun(run: SavedRun): Promise<void> {
    const env = ctx.selected;
    if (!env) return Promise.resolve();
    // A built-in task shows its own files' panels; an imported creature's run carries its files.
    const loaded = isCreatureTaskId(run.task)
      ? files(run.task)
      : Promise.resolve<LoadedTaskFiles>({ id: run.task, builtin: false, taskJson: run.taskJson, creatureJson: run.creatureJson, defaults: readTaskDefaults(run.taskJson, `${run.task}.task.json`) });
    return loaded.then(
      (f) => {
        if (ctx.disposed) return;
        const resume = { runId: run.id, checkpoint: run.checkpoint, taskJson: run.taskJson, creatureJson: run.creatureJson, history: run.history };
        restart(env, f, run.seed, { task: { ...run.overrides }, neat: { ...run.neat }, evaluator: run.evaluator, mode: run.mode, resume });
      },
      (err: unknown) => banner.show(`Could not load the task ${run.task}`, err instanceof Error ? err.message : String(err)),
    );
  }

  async function openRunFile(file: File): Promise<void> {
    const env = ctx.selected;
    if (!env) return;
    const refuse = (why: string): void => banner.show(`Could not open ${file.name}`, why);
    if (file.size > MAX_RUN_FILE_BYTES) return refuse(`it is ${(file.size / 2 ** 20).toFixed(1)} MiB; run files of at most ${MAX_RUN_FILE_BYTES / 2 ** 20} MiB are opened.`);
    let peek: { task: string; seed: number };
    let text: string;
    let f: LoadedTaskFiles;
    try {
      text = await file.text();
      peek = peekRunFile(file.name, text);
      if (!isCreatureTaskId(peek.task)) return refuse(`it is a run of "${peek.task.slice(0, 40)}"; the farm continues runs of ${CREATURE_TASK_IDS.join(', ')}.`);
      f = await files(peek.task);
    } catch (err) {
      return refuse(err instanceof Error ? err.message : String(err));
    }
    if (ctx.disposed) return;
    // The engine reads the whole file (and says what is wrong with it); the page shows its task's panels.
    restart(env, f, peek.seed, { runFile: text });
  }

  /** A file dropped anywhere on the page, unless a nested drop zone took it: a run continues here, a genome file replays in the play view. */
  const onDragOver = (e: DragEvent): void => {
    if (!e.defaultPrevented && e.dataTransfer?.types.includes('Files')) e.preventDefault();
  };
  const onDrop = (e: DragEvent): void => {
    if (e.defaultPrevented) return;
    const file = e.dataTransfer?.files[0];
    if (!file) return;
    e.preventDefault();
    const kind = droppedKind(file.name);
    if (kind === 'run') void openRunFile(file);
    else if (kind === 'genome') {
      const task = ctx.selected?.settings.files.id ?? 'quadbot-stand';
      location.hash = `#/play?src=${encodeURIComponent(URL.createObjectURL(file))}&task=${task}`;
    } else banner.show(`Could not open ${file.name}`, 'drop a .run.json (the run continues here) or a .genome.json (it replays in the shared creature view).');
  };
  container.addEventListener('dragover', onDragOver);
  container.addEventListener('drop', onDrop);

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
        actions.step();
        break;
      case 'toggle-speed':
        setMode(ctx.selected?.model.mode === 'watch' ? 'turbo' : 'watch');
        break;
      case 'toggle-follow':
        toolbar.toggleFollow();
        break;
      case 'frame-view':
        scene.frameView();
        break;
    }
  };
  window.addEventListener('keydown', onKey);

  // ------------------------------------------------------------ test hooks

  // `window.__farm`, in the test build only (production drops the call and the module).
  const removeHooks = __TEST_BUILD__
    ? installFarmHooks({ ready: () => ready, selected: () => ctx.selected, envs, chartPoints: () => charts.chartPoints, scene })
    : null;

  // ------------------------------------------------------------ start-up

  ctx.draw.drawNow('controls');
  const firstTask: CreatureTaskId = url.task ?? 'quadbot-stand';
  void (async () => {
    try {
      const [m, f] = await Promise.all([compiledModule(), files(firstTask)]);
      if (ctx.disposed) return;
      ctx.module = m;
      scene.setOverlayText(`Starting ${firstTask}…`);
      if (!(await scene.create())) return;
      ctx.lint = new LintClient(m);
      ctx.signals.started.dispatch({ evaluator: f.defaults.evaluator });
      const count = Math.max(1, Math.min(MAX_URL_ENVS, url.envs ?? 1));
      const seed0 = url.seed ?? 1;
      for (let i = 0; i < count; i += 1) addEnv({ ...defaultSettings(f, (seed0 + i) % 0x1_0000_0000), fromLink: url.from ?? '' }, i === 0);
      if (ctx.selected) selectEnv(ctx.selected);
    } catch (err) {
      scene.setOverlayText('Could not start');
      banner.show('Could not start the farm', err instanceof Error ? err.message : String(err));
    }
  })();

  return () => {
    ctx.disposed = true;
    ctx.draw.dispose();
    window.removeEventListener('keydown', onKey);
    container.removeEventListener('dragover', onDragOver);
    container.removeEventListener('drop', onDrop);
    for (const e of envs) e.stop();
    ctx.lint?.terminate();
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
