/**
 * One environment as the page holds it: its settings (task files, seed,
 * population, episode length, NEAT values, evaluator), its worker client,
 * its model (`EnvModel`), and the latest things to draw (poses, champion
 * replay, network). Commands go to the worker; messages update the model and
 * notify the page, which redraws what changed. Reset replaces the worker
 * with a fresh one built from the current settings (the way task parameters
 * are applied).
 */
import { EnvClient } from '../workers/env-client';
import type { ChampionReplay, ClipChoice, EnvInit, EnvToMain, ExportFps, MainToEnv, OpenedRun } from '../protocol/env';
import { PendingRequests } from '../protocol/rpc';
import type { ChampionGait } from '../protocol/gait';
import { MAX_HELPERS, type EvaluatorDiagnostic, type NetworkView, type SpeedMode } from '../protocol/views';
import { EnvModel, type RunHistory } from './env-model';
import { neatOverridesJson, taskNeatDefaults } from './neat-params';
import { parsePartShapes, type PartShape } from '../creature/part-shapes';
import { parseWorldShapes, type WorldBox } from '../creature/world-shapes';
import { openedRunSettings } from './run-files';
import { newRunId } from './saved-runs';
import { clampTaskOverrides, taskTextWithOverrides, type TaskOverrides } from '../creature/task-file';
import type { LoadedTaskFiles } from '../creature/tasks';

/** What changed, so the page redraws only that. */
export type EnvEvent =
  | 'status'
  | 'progress'
  | 'generation'
  | 'watch-begin'
  | 'poses'
  | 'initial'
  | 'replay'
  | 'evaluator'
  | 'neat'
  | 'error'
  | 'ready'
  /** A new checkpoint (after every generation), for the page to save. */
  | 'checkpoint'
  /** An opened run file's own settings replaced the page's (the panels show them). */
  | 'opened';

/** Settings an environment is (re)started with (replaced whole, never changed in place). */
export interface EnvSettings {
  readonly files: Readonly<LoadedTaskFiles>;
  readonly seed: number;
  readonly task: Readonly<TaskOverrides>;
  readonly neat: Readonly<Record<string, number>>;
  readonly evaluator: string;
  readonly helpers: number;
  readonly mode: SpeedMode;
  /** *Evolve from this*: a share-link payload seeding the first population ('' for none). */
  readonly fromLink: string;
  /** *Resume run*: a saved run to continue instead of starting from the seed (null for none). */
  readonly resume: ResumeFrom | null;
  /** *Open run*: a `.run.json` text to continue from its last generation (null for none). */
  readonly runFile: string | null;
}

/** What the environment last received to show, as the panels read it (`EnvController.snapshot`). */
export interface EnvSnapshot {
  readonly shapes: readonly PartShape[] | null;
  /** The task world's static boxes (steps, slopes) for the 3D view; [] for flat ground. */
  readonly world: readonly WorldBox[];
  /** Latest farm poses (watch mode), until the 3D view takes them (`takePoses`). */
  readonly poses: Float32Array | null;
  readonly posesReceived: number;
  /** The watch generation's species per creature, and its creature count. */
  readonly watchSpecies: Uint32Array;
  readonly watchCreatures: number;
  /**
   * The generation awaiting evaluation at rest, as the worker sent it after
   * starting (shown before Start and after Reset); the page copies its poses
   * to the 3D view, so this stays whole.
   */
  readonly initial: { readonly generation: number; readonly species: Uint32Array; readonly poses: Float32Array } | null;
  readonly replay: ChampionReplay | null;
  readonly network: NetworkView | null;
  /** The last finished generation's champion's gait (null before the first, or when it could not be measured). */
  readonly gait: ChampionGait | null;
  /**
   * The run's id in the saved runs: new for every start from the seed, the
   * saved one's when resumed, so its saves overwrite the same record.
   */
  readonly runId: string;
  /**
   * What an opened run file holds (its texts, evaluator, settings), once
   * the worker has read it; null for other runs.
   */
  readonly opened: OpenedRun | null;
  /** The last checkpoint (awaiting `generation`); `error` when the worker could not write it. */
  readonly checkpoint: { readonly generation: number; readonly bytes: Uint8Array; readonly error: string } | null;
  /** The last NEAT answer: '' accepted, else the engine's message; and from which generation. */
  readonly neatStatus: { readonly error: string; readonly fromGeneration: number } | null;
}

/** A snapshot before the worker said anything. */
function emptySnapshot(runId: string): EnvSnapshot {
  return {
    shapes: null,
    world: [],
    poses: null,
    posesReceived: 0,
    watchSpecies: new Uint32Array(0),
    watchCreatures: 0,
    initial: null,
    replay: null,
    network: null,
    gait: null,
    runId,
    opened: null,
    checkpoint: null,
    neatStatus: null,
  };
}

/** A saved run to continue: its checkpoint, the texts it ran on, its charts' history. */
export interface ResumeFrom {
  runId: string;
  checkpoint: Uint8Array;
  taskJson: string;
  creatureJson: string;
  history: RunHistory;
}

/** A finished Share or Export request. */
export interface TakeHomeAnswer<T> {
  value: T;
  /** The generation whose champion it is. */
  generation: number;
  /** What an exported clip holds (the engine's sentence; '' for the others). */
  note?: string;
}

/** What the controller needs of its worker's client (an `EnvClient`; a fake in the unit tests). */
export type EnvConnection = Pick<EnvClient, 'send' | 'terminate'>;

/** Starts an environment worker with `init`, handing its messages to `onMessage`. */
export type EnvConnect = (init: EnvInit, onMessage: (msg: EnvToMain) => void) => EnvConnection;

const connectWorker: EnvConnect = (init, onMessage) => new EnvClient(init, onMessage);

/**
 * The page's environment: its state is read through `settings`, `model` and
 * `snapshot` (read-only) and changed only by its commands and its worker's
 * messages, which notify the page (`notify`) of what changed.
 */
export class EnvController {
  private current: EnvSettings;
  private state: EnvModel;
  private view: EnvSnapshot = emptySnapshot('');
  private client: EnvConnection | null = null;
  private visible = false;
  private activeHelpers = 0;
  /** Share, Export and run-file requests awaiting the worker's answer. */
  private readonly pending = new PendingRequests<TakeHomeAnswer<string | Uint8Array>>();

  constructor(
    readonly id: number,
    settings: EnvSettings,
    private readonly module: WebAssembly.Module,
    private readonly notify: (env: EnvController, what: EnvEvent) => void,
    private readonly connect: EnvConnect = connectWorker,
  ) {
    this.current = settings;
    this.state = this.newModel();
  }

  /** The settings of the next start (and, until then, of the run under way). */
  get settings(): EnvSettings {
    return this.current;
  }

  /** The run as the panels show it (status, history, evaluator, error). */
  get model(): Readonly<EnvModel> {
    return this.state;
  }

  /** What the worker last sent to show. */
  get snapshot(): EnvSnapshot {
    return this.view;
  }

  private show(changes: Partial<EnvSnapshot>): void {
    this.view = { ...this.view, ...changes };
  }

  // ------------------------------------------------------------ settings (applied on the next start)

  /** The settings of the next start, whole (a new task, a resumed or opened run, Reset). */
  useSettings(settings: EnvSettings): void {
    this.current = settings;
  }

  /** The population's seed for the next start (0 to 2^32 − 1). */
  setSeed(seed: number): void {
    this.current = { ...this.current, seed: Math.max(0, Math.min(0xffff_ffff, Math.round(Number(seed) || 0))) };
  }

  /** Population and episode length for the next start (clamped to their ranges). */
  setTaskOverrides(task: TaskOverrides): void {
    this.current = { ...this.current, task: clampTaskOverrides(task) };
  }

  /** Helper workers for the next start. */
  setHelpers(helpers: number): void {
    this.current = { ...this.current, helpers: Math.max(0, Math.min(MAX_HELPERS, Math.round(Number(helpers) || 0))) };
  }

  /** The text in the evaluator editor, as typed (checked later, `noteDraft`). */
  editDraft(source: string): void {
    this.state.evaluatorDraft = source;
  }

  /** Hands over the latest farm poses once (their buffer moves on to the 3D view's worker). */
  takePoses(): Float32Array | null {
    const poses = this.view.poses;
    if (poses) this.show({ poses: null });
    return poses;
  }

  private newModel(): EnvModel {
    const s = this.settings;
    return new EnvModel(
      this.id,
      {
        task: s.files.id,
        seed: s.seed,
        population: s.task.population,
        episodeSeconds: s.task.episodeSeconds,
        helpers: s.helpers,
      },
      s.mode,
      s.evaluator,
    );
  }

  /** The task text handed to the engine (with the population and episode overrides written in). */
  get taskJson(): string {
    const f = this.settings.files;
    return taskTextWithOverrides(f.taskJson, f.defaults, this.settings.task, `${f.id}.task.json`);
  }

  /** Starts the worker (from scratch: a new population from the seed). */
  start(visible: boolean): void {
    this.stop();
    this.visible = visible;
    this.activeHelpers = 0;
    this.state = this.newModel();
    const s = this.current;
    this.view = emptySnapshot(s.resume?.runId ?? newRunId());
    if (s.resume) this.state.restoreHistory(s.resume.history);
    let taskJson: string;
    try {
      taskJson = s.resume ? s.resume.taskJson : this.taskJson;
    } catch (err) {
      this.state.applyError('preparing the task file', err instanceof Error ? err.message : String(err), true);
      this.notify(this, 'error');
      return;
    }
    this.client = this.connect(
      {
        envId: this.id,
        module: this.module,
        task: { name: s.files.id, taskJson, creatureJson: s.resume ? s.resume.creatureJson : s.files.creatureJson },
        seed: s.seed,
        evaluator: s.evaluator,
        neatOverridesJson: neatOverridesJson(s.files.defaults.neat, s.neat),
        helpers: s.helpers,
        mode: s.mode,
        visible,
        from: s.fromLink && !s.resume ? { payload: s.fromLink } : null,
        restore: s.resume ? s.resume.checkpoint : null,
        runFile: s.resume ? null : s.runFile,
      },
      (msg) => this.receive(msg),
    );
    this.notify(this, 'status');
  }

  /**
   * The task and creature texts the engine runs on: a resumed or opened
   * run's own, else the task's files with the page's overrides written in.
   */
  get engineTexts(): { taskJson: string; creatureJson: string } {
    const s = this.settings;
    const opened = this.view.opened;
    if (opened) return { taskJson: opened.taskJson, creatureJson: opened.creatureJson };
    if (s.resume) return { taskJson: s.resume.taskJson, creatureJson: s.resume.creatureJson };
    return { taskJson: this.taskJson, creatureJson: s.files.creatureJson };
  }

  /** Stops the worker; the model keeps what it showed. */
  stop(): void {
    this.client?.terminate();
    this.client = null;
    this.pending.rejectAll(new Error('the environment was stopped'));
  }

  /**
   * The share-link payload of the last evaluated generation's champion. The
   * texts the engine runs on name the built-in files only while they are
   * the unchanged fetched files (population or episode overrides rewrite
   * the task; an opened or resumed run brings its own); else the link
   * embeds them.
   */
  share(): Promise<TakeHomeAnswer<string>> {
    const f = this.settings.files;
    const texts = this.engineTexts;
    const taskBuiltin = f.builtin && texts.taskJson === f.taskJson ? f.id : '';
    const creatureBuiltin = f.builtin && texts.creatureJson === f.creatureJson ? f.defaults.creature : '';
    return this.request((requestId) => ({ type: 'env/share', requestId, taskBuiltin, creatureBuiltin }), text);
  }

  /**
   * The last evaluated generation's champion replay as `.glb` bytes; with
   * `model` (an imported creature's original model) the clip is written on
   * that model's rig. The worker gets its own copy of the model.
   */
  exportAnimation(fps: ExportFps, model?: ArrayBuffer, clip?: ClipChoice): Promise<TakeHomeAnswer<Uint8Array>> {
    const copy = model?.slice(0);
    const bytes = (a: TakeHomeAnswer<string | Uint8Array>) =>
      a.value instanceof Uint8Array ? { ...a, value: a.value } : undefined;
    return this.request(
      (requestId) => ({
        type: 'env/export',
        requestId,
        fps,
        ...(copy ? { model: copy } : {}),
        ...(clip ? { clip } : {}),
      }),
      bytes,
      copy ? [copy] : [],
    );
  }

  /** The whole run as `.run.json` text; `generation`: the one it continues from. */
  runFile(): Promise<TakeHomeAnswer<string>> {
    return this.request((requestId) => ({ type: 'env/run-file', requestId }), text);
  }

  private request<T>(
    message: (requestId: number) => MainToEnv,
    pick: (a: TakeHomeAnswer<string | Uint8Array>) => T | undefined,
    transfer: Transferable[] = [],
  ): Promise<T> {
    const client = this.client;
    if (!client) return Promise.reject(new Error('the environment is not running'));
    return this.pending.request((requestId) => client.send(message(requestId), transfer), pick);
  }

  private settle(requestId: number, error: string, answer: TakeHomeAnswer<string | Uint8Array>): void {
    if (error) this.pending.reject(requestId, new Error(error));
    else this.pending.resolve(requestId, answer);
  }

  run(): void {
    this.client?.send({ type: 'env/run' });
  }

  pause(): void {
    this.client?.send({ type: 'env/pause' });
  }

  step(): void {
    this.client?.send({ type: 'env/step' });
  }

  setMode(mode: SpeedMode): void {
    this.current = { ...this.current, mode };
    this.state.mode = mode;
    this.client?.send({ type: 'env/mode', mode });
    this.notify(this, 'status');
  }

  /** How many helpers this environment may keep busy at once. */
  setActiveHelpers(active: number): void {
    if (active === this.activeHelpers) return;
    this.activeHelpers = active;
    this.client?.send({ type: 'env/helpers', active });
  }

  setVisible(visible: boolean): void {
    this.visible = visible;
    this.client?.send({ type: 'env/view', visible });
  }

  /** Hands a (checked) evaluator to the environment; its answer comes back as an 'evaluator' event. */
  applyEvaluator(source: string): void {
    this.state.evaluatorDraft = source;
    if (!this.client || this.state.status === 'loading' || this.state.status === 'failed') {
      // Not running yet: it becomes the evaluator of the next start.
      return;
    }
    this.client.send({ type: 'env/evaluator', source });
  }

  /** Sends the NEAT values (all tunable keys) to the environment. */
  applyNeat(values: Record<string, number>): void {
    this.current = { ...this.current, neat: { ...values } };
    this.client?.send({
      type: 'env/neat',
      overridesJson: neatOverridesJson(this.settings.files.defaults.neat, values),
    });
  }

  /** The task file's NEAT values for the panel's "restore defaults". */
  neatDefaults(): Record<string, number> {
    return taskNeatDefaults(this.settings.files.defaults.neat);
  }

  /** Records the checker's verdict on the text being edited (for the status line). */
  noteDraft(source: string, diagnostics: EvaluatorDiagnostic[]): void {
    this.state.evaluatorDraft = source;
    this.state.evaluatorProblems = diagnostics;
    if (
      diagnostics.length === 0 &&
      (!this.client || this.state.status === 'loading' || this.state.status === 'failed')
    ) {
      this.current = { ...this.current, evaluator: source };
      this.state.evaluatorInForce = source;
    }
  }

  private receive(msg: EnvToMain): void {
    const m = this.state;
    switch (msg.type) {
      case 'env/ready':
        try {
          this.show({
            shapes: parsePartShapes(msg.info.partShapesJson),
            world: parseWorldShapes(msg.info.worldShapesJson),
          });
        } catch (err) {
          m.applyError(
            'reading the creature’s part shapes and world',
            err instanceof Error ? err.message : String(err),
            false,
          );
          this.notify(this, 'error');
        }
        m.applyReady(msg.info);
        this.notify(this, 'ready');
        // The page may have been edited meanwhile: bring the environment up to date.
        if (m.evaluatorDraft !== this.current.evaluator && m.evaluatorProblems.length === 0)
          this.applyEvaluator(m.evaluatorDraft);
        if (this.visible) this.client?.send({ type: 'env/view', visible: true });
        break;
      case 'env/state':
        // A counter-only change is drawn with the other per-generation views.
        this.notify(this, m.applyState(msg.running, msg.mode, msg.generation, msg.finishing) ? 'status' : 'generation');
        break;
      case 'env/progress':
        m.applyProgress(msg.phase, msg.done, msg.total);
        this.notify(this, 'progress');
        break;
      case 'env/generation':
        m.applyGeneration(msg.report, performance.now());
        this.show({ network: msg.network ?? this.view.network, gait: msg.gait });
        this.notify(this, 'generation');
        break;
      case 'env/watch-begin':
        this.show({ watchSpecies: msg.species, watchCreatures: msg.creatures, poses: null });
        this.notify(this, 'watch-begin');
        break;
      case 'env/poses':
        this.show({ poses: msg.poses, posesReceived: this.view.posesReceived + 1 });
        this.notify(this, 'poses');
        break;
      case 'env/initial':
        this.show({ initial: { generation: msg.generation, species: msg.species, poses: msg.poses } });
        this.notify(this, 'initial');
        break;
      case 'env/replay':
        this.show({ replay: msg.replay, network: msg.replay.network ?? this.view.network });
        this.notify(this, 'replay');
        break;
      case 'env/evaluator-result':
        // When it applies is the environment's answer (Rust's rule), not worked out here.
        m.applyEvaluatorResult(msg.source, msg.diagnostics, msg.fromGeneration);
        if (msg.diagnostics.length === 0) this.current = { ...this.current, evaluator: msg.source };
        this.notify(this, 'evaluator');
        break;
      case 'env/neat-result':
        this.show({ neatStatus: { error: msg.error, fromGeneration: msg.fromGeneration } });
        this.notify(this, 'neat');
        break;
      case 'env/share-result':
        this.settle(msg.requestId, msg.error, { value: msg.payload, generation: msg.generation });
        break;
      case 'env/export-result':
        this.settle(msg.requestId, msg.error, { value: msg.bytes, generation: msg.generation, note: msg.note });
        break;
      case 'env/run-file-result':
        this.settle(msg.requestId, msg.error, { value: msg.text, generation: msg.generation });
        break;
      case 'env/run-opened': {
        // The file's own settings are what runs: the page shows them and saves them.
        const r = msg.run;
        this.show({ opened: r });
        m.restoreHistory({
          fitness: { generations: r.history.generations, best: r.history.best, mean: r.history.mean },
          species: r.history.species,
          solvedAt: r.history.solvedAt,
          last: null,
        });
        m.generation = r.generation;
        this.current = { ...this.current, evaluator: r.evaluator };
        m.evaluatorInForce = r.evaluator;
        m.evaluatorDraft = r.evaluator;
        const ran = openedRunSettings(r, `${this.current.files.id}.run.json`);
        if (ran) {
          this.current = { ...this.current, task: ran.task, neat: ran.neat };
          m.setup = { ...m.setup, population: ran.task.population, episodeSeconds: ran.task.episodeSeconds };
        }
        this.notify(this, 'opened');
        break;
      }
      case 'env/checkpoint':
        this.show({ checkpoint: { generation: msg.generation, bytes: msg.bytes, error: msg.error } });
        this.notify(this, 'checkpoint');
        break;
      case 'env/error':
        m.applyError(msg.during, msg.message, msg.fatal);
        if (msg.fatal) this.stop();
        this.notify(this, 'error');
        break;
    }
  }
}

/** `pick` for the requests answered with text. */
function text(a: TakeHomeAnswer<string | Uint8Array>): TakeHomeAnswer<string> | undefined {
  return typeof a.value === 'string' ? { ...a, value: a.value } : undefined;
}
