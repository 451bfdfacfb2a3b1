/**
 * The farm page's environments and what the panels may ask of them: it
 * builds the shared `FarmContext` (with itself as its `actions`), adds,
 * selects, resets and removes environments, shares the cores among the
 * running ones, restarts one on another task, a saved run or an opened run
 * file, and turns each environment's events into the context's signals,
 * which the panels subscribe to. `farm-page.ts` assembles the panels around it.
 */
import { clampTaskOverrides, readTaskDefaults } from '../../creature/task-file';
import {
  CREATURE_TASK_IDS,
  isCreatureTaskId,
  loadTaskFiles,
  type CreatureTaskId,
  type LoadedTaskFiles,
} from '../../creature/tasks';
import type { SpeedMode } from '../../protocol/views';
import { LintClient } from '../../workers/lint-client';
import { compiledModule } from '../../workers/wasm-module';
import { EnvController, type EnvEvent, type EnvSettings } from '../env-controller';
import { ModelStore } from '../model-store';
import { taskNeatDefaults } from '../neat-params';
import { MAX_RUN_FILE_BYTES, peekRunFile } from '../run-files';
import type { SavedRun } from '../saved-runs';
import { MAX_URL_ENVS, type FarmUrlOptions } from '../url-options';
import type { FarmActions, FarmContext, SelectionChange } from './context';
import { DrawScheduler } from './draw-scheduler';
import { MAX_ENVS } from './env-tabs';
import type { ErrorBanner } from './error-banner';
import { Signal } from './signal';

/** What start-up needs of the 3D view panel. */
export interface StartingView {
  setOverlayText(text: string): void;
  /** Creates the view; false when it could not (the panel says why). */
  create(): Promise<boolean>;
}

export class FarmEnvironments implements FarmActions {
  readonly ctx: FarmContext;
  /** True once an environment has reported ready (the test hooks wait for it). */
  ready = false;
  private nextEnvId = 1;
  private readonly fileCache = new Map<CreatureTaskId, Promise<LoadedTaskFiles>>();
  /** Environments reset while running: they start again once ready. */
  private readonly pendingAutostart = new Set<EnvController>();
  private readonly defaultHelpers: number;

  constructor(
    private readonly url: FarmUrlOptions,
    cores: number,
    private readonly banner: ErrorBanner,
  ) {
    this.defaultHelpers = url.helpers ?? cores;
    this.ctx = {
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
      actions: this,
    };
  }

  /** Compiles the module, loads the first task, creates the 3D view and the checker, and adds the URL's environments. */
  async startUp(view: StartingView): Promise<void> {
    const { ctx, url } = this;
    const firstTask: CreatureTaskId = url.task ?? 'quadbot-stand';
    try {
      const [m, f] = await Promise.all([compiledModule(), this.files(firstTask)]);
      if (ctx.disposed) return;
      ctx.module = m;
      view.setOverlayText(`Starting ${firstTask}…`);
      if (!(await view.create())) return;
      ctx.lint = new LintClient(m);
      ctx.signals.started.dispatch({ evaluator: f.defaults.evaluator });
      const count = Math.max(1, Math.min(MAX_URL_ENVS, url.envs ?? 1));
      const seed0 = url.seed ?? 1;
      for (let i = 0; i < count; i += 1)
        this.add({ ...this.defaultSettings(f, (seed0 + i) % 0x1_0000_0000), fromLink: url.from ?? '' }, i === 0);
      if (ctx.selected) this.selectEnv(ctx.selected);
    } catch (err) {
      view.setOverlayText('Could not start');
      this.banner.show('Could not start the farm', err instanceof Error ? err.message : String(err));
    }
  }

  /** Stops every environment and the checker. */
  dispose(): void {
    this.ctx.disposed = true;
    this.ctx.draw.dispose();
    for (const e of this.ctx.envs) e.stop();
    this.ctx.lint?.terminate();
  }

  private files(id: CreatureTaskId): Promise<LoadedTaskFiles> {
    let p = this.fileCache.get(id);
    if (!p) {
      p = loadTaskFiles(id);
      this.fileCache.set(id, p);
      p.catch(() => this.fileCache.delete(id));
    }
    return p;
  }

  // ------------------------------------------------------------ environments

  private defaultSettings(f: LoadedTaskFiles, seed: number): EnvSettings {
    const { url } = this;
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
      helpers: this.defaultHelpers,
      mode: url.mode ?? 'watch',
      fromLink: '',
      resume: null,
      runFile: null,
    };
  }

  /** Shows the selected environment afresh: the panels react, then every view is drawn. */
  private showSelected(why: SelectionChange): void {
    this.ctx.draw.drawNow('tabs');
    this.ctx.signals.selection.dispatch(why);
    this.ctx.draw.drawAll();
  }

  private add(settings: EnvSettings, select: boolean): EnvController | null {
    const { ctx } = this;
    if (!ctx.module || ctx.envs.length >= MAX_ENVS) return null;
    const env = new EnvController(this.nextEnvId++, settings, ctx.module, (e, what) => this.onEnvEvent(e, what));
    ctx.envs.push(env);
    if (this.url.start && !this.ready) this.pendingAutostart.add(env);
    env.start(false);
    if (select || !ctx.selected) this.selectEnv(env);
    ctx.draw.drawNow('tabs');
    return env;
  }

  /** Another environment like the selected one, with the next seed. */
  addEnv(): void {
    const base = this.ctx.selected;
    if (!base) return;
    const maxSeed = Math.max(...this.ctx.envs.map((e) => e.settings.seed));
    const s = base.settings;
    this.add(
      {
        ...s,
        task: { ...s.task },
        neat: { ...s.neat },
        seed: (maxSeed + 1) % 0x1_0000_0000,
        evaluator: s.evaluator,
        resume: null,
        runFile: null,
      },
      true,
    );
  }

  removeEnv(env: EnvController): void {
    const { envs } = this.ctx;
    if (envs.length <= 1) return;
    env.stop();
    envs.splice(envs.indexOf(env), 1);
    if (this.ctx.selected === env) this.selectEnv(envs[envs.length - 1] as EnvController);
    this.ctx.draw.drawNow('tabs');
  }

  selectEnv(env: EnvController): void {
    const before = this.ctx.selected;
    if (before && before !== env) before.setVisible(false);
    this.ctx.selected = env;
    env.setVisible(true);
    this.showSelected('select');
  }

  /**
   * Shares the cores among the running environments: each may keep
   * cores ÷ running helpers busy (at least one), so adding environments does
   * not oversubscribe the machine and starve the page.
   */
  private shareCores(): void {
    const { envs, cores } = this.ctx;
    // A pausing environment still finishes its generation on its helpers.
    const running = envs.filter((e) => e.model.status === 'running' || e.model.status === 'pausing').length;
    const share = Math.max(1, Math.floor(cores / Math.max(1, running)));
    for (const e of envs) e.setActiveHelpers(share);
  }

  private onEnvEvent(env: EnvController, what: EnvEvent): void {
    const { ctx, banner } = this;
    if (ctx.disposed) return;
    if (what === 'checkpoint') {
      ctx.signals.checkpoint.dispatch(env);
      return;
    }
    if (what === 'status' || what === 'ready' || what === 'error') this.shareCores();
    if (what === 'status' || what === 'generation' || what === 'error' || what === 'ready') ctx.draw.invalidate('tabs');
    if (what === 'ready') {
      this.ready = true;
      if (this.pendingAutostart.delete(env)) env.run();
    }
    const e = env.model.error;
    if (env !== ctx.selected) {
      if (what === 'error' && e)
        banner.show(`Environment ${env.id} (${env.settings.files.id}): error while ${e.during}`, e.message);
      return;
    }
    if (what === 'error' && e)
      banner.show(
        `Error while ${e.during}${e.fatal ? ' — this environment stopped; Reset starts it again' : ''}`,
        e.message,
      );
    ctx.signals.selectedEvent.dispatch(what);
  }

  // ------------------------------------------------------------ controls

  toggleRun(): void {
    const env = this.ctx.selected;
    if (!env) return;
    if (env.model.status === 'running') env.pause();
    else if (env.model.status === 'ready' || env.model.status === 'paused' || env.model.status === 'pausing') env.run();
  }

  step(): void {
    const env = this.ctx.selected;
    if (env && env.model.status !== 'running' && env.model.status !== 'pausing') env.step();
  }

  setMode(mode: SpeedMode): void {
    const env = this.ctx.selected;
    if (!env) return;
    // The environment's 'status' event redraws the 3D view's panel.
    env.setMode(mode);
    this.ctx.draw.drawNow('controls');
  }

  reset(): void {
    const env = this.ctx.selected;
    if (!env) return;
    const wasRunning = env.model.status === 'running';
    this.banner.hide();
    // Reset is a new run from the seed, also after *Resume run*.
    env.useSettings({ ...env.settings, resume: null, runFile: null });
    env.start(true);
    if (wasRunning) this.pendingAutostart.add(env);
    this.showSelected('reset');
  }

  changeTask(id: CreatureTaskId): void {
    const env = this.ctx.selected;
    if (!env) return;
    void this.files(id).then(
      (f) => {
        if (this.ctx.disposed) return;
        this.evolveFiles(f, env);
      },
      (err: unknown) =>
        this.banner.show(`Could not load the task ${id}`, err instanceof Error ? err.message : String(err)),
    );
  }

  /** Restarts `env` on `f` with `f`'s defaults and `seed`, keeping its helpers and speed unless `changes` say otherwise. */
  private restart(env: EnvController, f: LoadedTaskFiles, seed: number, changes: Partial<EnvSettings> = {}): void {
    env.useSettings({
      ...this.defaultSettings(f, seed),
      helpers: env.settings.helpers,
      mode: env.settings.mode,
      ...changes,
    });
    this.banner.hide();
    env.start(true);
    this.showSelected('task');
  }

  /** Restarts `env` (the selected one) from scratch on `f`: its defaults, the same seed, helpers and speed. */
  evolveFiles(f: LoadedTaskFiles, env = this.ctx.selected): void {
    if (!env || this.ctx.disposed) return;
    this.restart(env, f, env.settings.seed);
  }

  showError(title: string, message: string): void {
    this.banner.show(title, message);
  }

  resumeRun(run: SavedRun): Promise<void> {
    const env = this.ctx.selected;
    if (!env) return Promise.resolve();
    // A built-in task shows its own files' panels; an imported creature's run carries its files.
    const loaded = isCreatureTaskId(run.task)
      ? this.files(run.task)
      : Promise.resolve<LoadedTaskFiles>({
          id: run.task,
          builtin: false,
          taskJson: run.taskJson,
          creatureJson: run.creatureJson,
          defaults: readTaskDefaults(run.taskJson, `${run.task}.task.json`),
        });
    return loaded.then(
      (f) => {
        if (this.ctx.disposed) return;
        const resume = {
          runId: run.id,
          checkpoint: run.checkpoint,
          taskJson: run.taskJson,
          creatureJson: run.creatureJson,
          history: run.history,
        };
        this.restart(env, f, run.seed, {
          task: { ...run.overrides },
          neat: { ...run.neat },
          evaluator: run.evaluator,
          mode: run.mode,
          resume,
        });
      },
      (err: unknown) =>
        this.banner.show(`Could not load the task ${run.task}`, err instanceof Error ? err.message : String(err)),
    );
  }

  async openRunFile(file: File): Promise<void> {
    const env = this.ctx.selected;
    if (!env) return;
    const refuse = (why: string): void => this.banner.show(`Could not open ${file.name}`, why);
    if (file.size > MAX_RUN_FILE_BYTES)
      return refuse(
        `it is ${(file.size / 2 ** 20).toFixed(1)} MiB; run files of at most ${MAX_RUN_FILE_BYTES / 2 ** 20} MiB are opened.`,
      );
    let peek: { task: string; seed: number };
    let text: string;
    let f: LoadedTaskFiles;
    try {
      text = await file.text();
      peek = peekRunFile(file.name, text);
      if (!isCreatureTaskId(peek.task))
        return refuse(
          `it is a run of "${peek.task.slice(0, 40)}"; the farm continues runs of ${CREATURE_TASK_IDS.join(', ')}.`,
        );
      f = await this.files(peek.task);
    } catch (err) {
      return refuse(err instanceof Error ? err.message : String(err));
    }
    if (this.ctx.disposed) return;
    // The engine reads the whole file (and says what is wrong with it); the page shows its task's panels.
    this.restart(env, f, peek.seed, { runFile: text });
  }
}
