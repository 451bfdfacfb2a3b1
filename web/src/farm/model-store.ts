/**
 * The models the user imported in this page, by the FNV-1a hash their
 * creature files record (`source.hash`), so the 3D view can draw an
 * imported creature as its original mesh whenever an environment runs it
 * (after *Evolve*, and also for a saved run or a run file of that creature
 * once the model was imported again), and *Export animation* can write its
 * clip on the original rig (the creature file names the model, it does not
 * carry it). Nothing is stored beyond the page's life, and only the last
 * few models are kept (each may be up to 64 MiB).
 */
import { readSkinSource } from './skin-binding';

/** Most models kept; the oldest goes first. */
export const MAX_STORED_MODELS = 4;

/** One imported model. */
export interface StoredModel {
  /** The file name the user gave. */
  file: string;
  bytes: ArrayBuffer;
}

export class ModelStore {
  private readonly models = new Map<string, StoredModel>();
  private readonly listeners = new Set<(hash: string) => void>();

  /** Keeps `bytes` under `hash` (the importer's hash of exactly these bytes) and tells the listeners. */
  put(hash: string, file: string, bytes: ArrayBuffer): void {
    this.models.delete(hash);
    this.models.set(hash, { file, bytes });
    while (this.models.size > MAX_STORED_MODELS) {
      const oldest = this.models.keys().next().value;
      if (oldest === undefined) break;
      this.models.delete(oldest);
    }
    for (const fn of this.listeners) fn(hash);
  }

  get(hash: string): StoredModel | null {
    return this.models.get(hash) ?? null;
  }

  /** Calls `fn` with the hash of every model put from now on. */
  listen(fn: (hash: string) => void): void {
    this.listeners.add(fn);
  }
}

/**
 * The `source.hash` of a creature file's text, or null for a creature not
 * imported from a model or whose model binding does not read (the skinned
 * view's own reader, so export and view agree on which creatures have a rig).
 */
export function creatureModelHash(creatureJson: string): string | null {
  try {
    return readSkinSource(creatureJson)?.hash ?? null;
  } catch {
    return null;
  }
}
