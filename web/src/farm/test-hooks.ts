/**
 * The farm page's read-only test hooks (`window.__farm`): what the browser
 * tests and the benchmark read instead of scraping the page. Nothing here
 * can change the page's state. Installed in the test build only
 * (`__TEST_BUILD__`, web/vite.config.ts): the production bundle has neither
 * this module nor `window.__farm`.
 */
import type { SceneStats, SkinProbePart } from '../protocol/render';
import type { FitnessHistory, SpeedMode } from '../protocol/views';
import type { EnvController } from './env-controller';
import type { EnvStatus, RecentGeneration } from './env-model';

/** The browser tests' and the benchmark's read-only view of the page. */
export interface FarmHooks {
  readonly ready: boolean;
  readonly selected: number;
  readonly envs: ReadonlyArray<{
    id: number;
    task: string;
    status: EnvStatus;
    mode: SpeedMode;
    generation: number;
    generationsDone: number;
    best: number | null;
    solvedAt: number | null;
    helpers: number;
    posesReceived: number;
    replayGeneration: number | null;
    evaluatorInForce: string;
    evaluatorFrom: number;
    lastEvaluateMs: number | null;
    lastCreatureSteps: number | null;
    lastWorkers: number | null;
    /** The last generations' timings (evaluation, advance, arrival time). */
    recent: RecentGeneration[];
    error: string | null;
    /** Started from a shared champion (*Evolve from this*). */
    seeded: boolean;
    /** The run's id in the saved runs. */
    runId: string;
    /** Best and mean fitness per generation as the chart has them (a resumed run's past included). */
    history: FitnessHistory;
  }>;
  readonly chartPoints: number;
  readonly scene: SceneStats;
  /** Screen positions (canvas CSS px) of the first `n` drawn creatures. */
  probe(n: number): Promise<Array<[number, number]>>;
  /**
   * The first drawn creature's bodies against its skinned mesh (bone world
   * poses and one skinned vertex per bone, as three.js skins them); null
   * unless an imported creature is drawn as its model.
   */
  skinProbe(): Promise<SkinProbePart[] | null>;
}

declare global {
  interface Window {
    __farm?: FarmHooks;
  }
}

/** What the hooks read from the farm page. */
export interface FarmHookSources {
  ready(): boolean;
  selected(): EnvController | null;
  readonly envs: readonly EnvController[];
  chartPoints(): number;
  scene: {
    readonly info: SceneStats;
    probe(n: number): Promise<Array<[number, number]>>;
    skinProbe(): Promise<SkinProbePart[] | null>;
  };
}

/** Installs `window.__farm`; the returned function takes it down with the page. */
export function installFarmHooks(src: FarmHookSources): () => void {
  const { scene } = src;
  const hooks: FarmHooks = {
    get ready() {
      return src.ready();
    },
    get selected() {
      return src.selected()?.id ?? 0;
    },
    get envs() {
      return src.envs.map((e) => ({
        id: e.id,
        task: e.settings.files.id,
        status: e.model.status,
        mode: e.model.mode,
        generation: e.model.generation,
        generationsDone: e.model.generationsDone,
        best: e.model.last ? e.model.last.best : null,
        solvedAt: e.model.solvedAt,
        helpers: e.model.info?.helpers ?? 0,
        posesReceived: e.snapshot.posesReceived,
        replayGeneration: e.snapshot.replay ? e.snapshot.replay.generation : null,
        evaluatorInForce: e.model.evaluatorInForce,
        evaluatorFrom: e.model.evaluatorFrom,
        lastEvaluateMs: e.model.last ? e.model.last.evaluateMs : null,
        lastCreatureSteps: e.model.last ? e.model.last.creatureSteps : null,
        lastWorkers: e.model.last ? e.model.last.workers : null,
        recent: e.model.recent.map((r) => ({ ...r })),
        error: e.model.error ? `${e.model.error.during}: ${e.model.error.message}` : null,
        seeded: e.settings.fromLink !== '',
        runId: e.snapshot.runId,
        history: e.model.fitness.snapshot(),
      }));
    },
    get chartPoints() {
      return src.chartPoints();
    },
    get scene() {
      return scene.info;
    },
    probe: (n) => scene.probe(n),
    skinProbe: () => scene.skinProbe(),
  };
  window.__farm = hooks;
  return () => {
    if (window.__farm === hooks) delete window.__farm;
  };
}
