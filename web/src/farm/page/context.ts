/**
 * What every panel of the farm page shares: the page's options, its
 * environments and the selected one, the WASM module and the lint worker
 * once they exist, the draw scheduler (the one way to ask for a redraw), the
 * signals panels listen to, and the actions panels may ask of the page.
 * Panels take this and return their element; they do not import each other
 * (where one needs another, as the toolbar's check boxes need the 3D view,
 * the page hands it that panel's small interface).
 */
import type { SpeedMode } from '../../protocol/views';
import type { LintClient } from '../../workers/lint-client';
import type { EnvController, EnvEvent } from '../env-controller';
import type { ModelStore } from '../model-store';
import type { SavedRun } from '../saved-runs';
import type { CreatureTaskId, LoadedTaskFiles } from '../../creature/tasks';
import type { FarmUrlOptions } from '../url-options';
import type { DrawScheduler } from './draw-scheduler';
import type { Signal } from './signal';

/**
 * Why the selected environment is shown afresh: another tab was selected,
 * the selected environment was reset, or its task was changed (a reset with
 * new files).
 */
export type SelectionChange = 'select' | 'reset' | 'task';

/** What panels may ask of the page. */
export interface FarmActions {
  selectEnv(env: EnvController): void;
  /** Another environment like the selected one, with the next seed. */
  addEnv(): void;
  removeEnv(env: EnvController): void;
  toggleRun(): void;
  /** One generation as fast as possible, then pause (not while running). */
  step(): void;
  reset(): void;
  setMode(mode: SpeedMode): void;
  /** Loads `id`'s files and restarts the selected environment with them. */
  changeTask(id: CreatureTaskId): void;
  /** Restarts the selected environment with these files (an imported creature's template). */
  evolveFiles(files: LoadedTaskFiles): void;
  showError(title: string, message: string): void;
  /** Continues a saved run in the selected environment (its task, settings and history); settles once it is started. */
  resumeRun(run: SavedRun): Promise<void>;
  /** *Open run*: continues a `.run.json` in the selected environment from its last generation; settles once it is started (or refused, said in the banner). */
  openRunFile(file: File): Promise<void>;
}

export interface FarmContext {
  readonly url: FarmUrlOptions;
  /** Cores the page shares among the environments' helpers. */
  readonly cores: number;
  readonly envs: EnvController[];
  selected: EnvController | null;
  module: WebAssembly.Module | null;
  lint: LintClient | null;
  /** The models imported in this page: the 3D view draws their creatures as the model, *Export animation* writes their clips on its rig. */
  readonly models: ModelStore;
  disposed: boolean;
  readonly draw: DrawScheduler;
  readonly signals: {
    /** An event of the selected environment (others only update the tabs). */
    readonly selectedEvent: Signal<EnvEvent>;
    /** The selected environment is shown afresh. */
    readonly selection: Signal<SelectionChange>;
    /** The WASM module and the lint worker are there (the editor can start; `evaluator`: its first text). */
    readonly started: Signal<{ evaluator: string }>;
    /** Any environment (shown or not) has a new checkpoint to save. */
    readonly checkpoint: Signal<EnvController>;
  };
  readonly actions: FarmActions;
}

/** Sets an element's text only when it differs (rewriting equal text still costs style and layout work). */
export function setText(el: Node, text: string): void {
  if (el.textContent !== text) el.textContent = text;
}
