/**
 * Runs saved in the browser (issue 9 §3, resume after reload or crash):
 * after every generation the farm writes each environment's checkpoint
 * with what the page needs to show and continue it (task texts, seed,
 * parameters, evaluator, the charts' history) to IndexedDB, one record per
 * run, overwritten as it goes. On the next visit the farm offers them back.
 *
 * Storage is untrusted input like any file: a record another version of
 * the page wrote, or one damaged, is skipped (`isSavedRun`), never
 * half-read. Storage may be missing (private mode) or full; every failure is
 * an Error whose message says so, and the page goes on without saving.
 */
import { isCount, isInt, isObject, isText } from '../protocol/checks';
import { isGenerationReport, isSpeciesSizes, MAX_CHECKPOINT_BYTES } from '../protocol/env';
import { isFitnessHistory, isSpeedMode, MAX_EVALUATOR_CHARS, MAX_FILE_CHARS, type SpeedMode } from '../protocol/views';
import type { RunHistory } from './env-model';
import type { TaskOverrides } from '../creature/task-file';

/** Layout version of a saved record; records of another version are not offered. */
export const SAVED_RUN_VERSION = 1;
/** Runs kept; saving one more drops the least recently saved. */
export const MAX_SAVED_RUNS = 8;
const DB_NAME = 'creature-farm';
const DB_VERSION = 1;
const STORE = 'runs';
const BY_SAVED_AT = 'savedAt';

/** One saved run: enough to restore its environment and its charts. */
export interface SavedRun {
  version: typeof SAVED_RUN_VERSION;
  /** Stable for the run's life: each save of the run overwrites the last. */
  id: string;
  /** When it was last saved (ms since 1970). */
  savedAt: number;
  /** The task's name: a built-in id, or an imported creature's template (its files are the texts below). */
  task: string;
  /** The texts the run was made from (population and episode overrides written in). */
  taskJson: string;
  creatureJson: string;
  seed: number;
  overrides: TaskOverrides;
  /** The NEAT panel's values. */
  neat: Record<string, number>;
  /** The evaluator in force for the next generation. */
  evaluator: string;
  mode: SpeedMode;
  /** The generation awaiting evaluation (the checkpoint continues from it). */
  generation: number;
  /** `SimEnvironment.checkpoint()` bytes. */
  checkpoint: Uint8Array;
  history: RunHistory;
}

/** What the list of saved runs shows. */
export type SavedRunSummary = Pick<SavedRun, 'id' | 'savedAt' | 'task' | 'seed' | 'generation'>;

function isNumberRecord(v: unknown): v is Record<string, number> {
  return isObject(v) && !Array.isArray(v) && Object.values(v).every((x) => typeof x === 'number' && Number.isFinite(x));
}

function isRunHistory(v: unknown): v is RunHistory {
  return (
    isObject(v) &&
    isFitnessHistory(v.fitness) &&
    Array.isArray(v.species) &&
    v.species.every(isSpeciesSizes) &&
    (v.solvedAt === null || isCount(v.solvedAt)) &&
    (v.last === null || isGenerationReport(v.last))
  );
}

/**
 * A task name a saved run may carry: a creature task's file name (a built-in
 * id, or an imported creature's template such as `figure-stand`), never the
 * XOR demo, which has no environment to resume.
 */
function isTaskName(v: unknown): v is string {
  return typeof v === 'string' && /^[a-z0-9][a-z0-9_-]{0,63}$/.test(v) && v !== 'xor';
}

/** Checks a record read back from storage field by field. */
export function isSavedRun(v: unknown): v is SavedRun {
  return (
    isObject(v) &&
    v.version === SAVED_RUN_VERSION &&
    isText(v.id, 100) &&
    typeof v.savedAt === 'number' &&
    Number.isFinite(v.savedAt) &&
    isTaskName(v.task) &&
    isText(v.taskJson, MAX_FILE_CHARS) &&
    isText(v.creatureJson, MAX_FILE_CHARS) &&
    isInt(v.seed, 0, 0xffff_ffff) &&
    isObject(v.overrides) &&
    typeof v.overrides.population === 'number' &&
    typeof v.overrides.episodeSeconds === 'number' &&
    isNumberRecord(v.neat) &&
    isText(v.evaluator, MAX_EVALUATOR_CHARS) &&
    isSpeedMode(v.mode) &&
    isCount(v.generation) &&
    v.checkpoint instanceof Uint8Array &&
    v.checkpoint.length > 0 &&
    v.checkpoint.length <= MAX_CHECKPOINT_BYTES &&
    isRunHistory(v.history)
  );
}

/** A new run id: unique enough across the tabs of one browser. */
export function newRunId(): string {
  return `run-${Date.now().toString(36)}-${Math.random().toString(36).slice(2, 10)}`;
}

/** Says why storage failed in words a user can act on. */
export function describeStorageError(err: unknown): string {
  const name = err instanceof DOMException || err instanceof Error ? err.name : '';
  const message = err instanceof Error || err instanceof DOMException ? err.message : String(err);
  if (name === 'QuotaExceededError')
    return 'the browser’s storage for this site is full (delete old saved runs, or free space in the browser’s settings)';
  if (name === 'SecurityError' || name === 'InvalidStateError')
    return `the browser does not allow storage here (private mode or blocked site data): ${message}`;
  return message || name || 'unknown storage error';
}

function request<T>(r: IDBRequest<T>): Promise<T> {
  return new Promise((resolve, reject) => {
    r.onsuccess = () => resolve(r.result);
    r.onerror = () => reject(r.error ?? new Error('storage request failed'));
  });
}

function done(tx: IDBTransaction): Promise<void> {
  return new Promise((resolve, reject) => {
    tx.oncomplete = () => resolve();
    tx.onabort = () => reject(tx.error ?? new DOMException('the storage transaction was aborted', 'AbortError'));
    tx.onerror = () => reject(tx.error ?? new Error('storage transaction failed'));
  });
}

/** The saved runs of this browser (one IndexedDB object store). */
export class SavedRuns {
  private constructor(private readonly db: IDBDatabase) {}

  /** Opens the store; rejects with a describable error where storage is unavailable. */
  static async open(): Promise<SavedRuns> {
    if (typeof indexedDB === 'undefined') throw new Error('this browser has no IndexedDB');
    const open = indexedDB.open(DB_NAME, DB_VERSION);
    open.onupgradeneeded = () => {
      const store = open.result.createObjectStore(STORE, { keyPath: 'id' });
      store.createIndex(BY_SAVED_AT, 'savedAt');
    };
    const db = await request(open);
    return new SavedRuns(db);
  }

  /** The valid saved runs, most recently saved first. */
  async list(): Promise<SavedRunSummary[]> {
    const tx = this.db.transaction(STORE, 'readonly');
    const all = await request(tx.objectStore(STORE).getAll());
    return all
      .filter(isSavedRun)
      .map(({ id, savedAt, task, seed, generation }) => ({ id, savedAt, task, seed, generation }))
      .sort((a, b) => b.savedAt - a.savedAt);
  }

  /** One run, or null when it is gone or not readable by this version. */
  async get(id: string): Promise<SavedRun | null> {
    const tx = this.db.transaction(STORE, 'readonly');
    const v: unknown = await request(tx.objectStore(STORE).get(id));
    return isSavedRun(v) ? v : null;
  }

  /** Saves (or overwrites) a run, dropping the oldest beyond `MAX_SAVED_RUNS`, in one transaction. */
  async put(run: SavedRun): Promise<void> {
    const tx = this.db.transaction(STORE, 'readwrite');
    const finished = done(tx);
    const store = tx.objectStore(STORE);
    store.put(run);
    try {
      const keys = await request(store.index(BY_SAVED_AT).getAllKeys());
      for (const key of keys.slice(0, Math.max(0, keys.length - MAX_SAVED_RUNS))) store.delete(key);
    } catch {
      // A failed put aborts the transaction: its own error (quota, …) says why, below.
    }
    await finished;
  }

  async remove(id: string): Promise<void> {
    const tx = this.db.transaction(STORE, 'readwrite');
    const finished = done(tx);
    tx.objectStore(STORE).delete(id);
    await finished;
  }

  close(): void {
    this.db.close();
  }
}
