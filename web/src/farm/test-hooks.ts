/**
 * The farm page's read-only test hooks (`window.__farm`): what the browser
 * tests and the benchmark read instead of scraping the page. Nothing here
 * can change the page's state.
 */
import type { SceneStats, SkinProbePart } from '../protocol/render';
import type { FitnessHistory, SpeedMode } from '../protocol/views';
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
