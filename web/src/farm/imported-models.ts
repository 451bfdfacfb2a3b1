/**
 * The models the import panel has read this session, by the hash the
 * importer wrote into their creatures' `source.hash`: what *Export
 * animation* needs to write an imported creature's clip on its original
 * rig (the creature file names the model, it does not carry it). Bounded:
 * the last few models only, since each may be tens of MiB. Pure, no DOM.
 */

/** How many models are kept (the oldest goes first). */
export const MAX_KEPT_MODELS = 4;

/** One model as the user gave it. */
export interface KeptModel {
  name: string;
  bytes: ArrayBuffer;
}

/** The `source.hash` of a creature file's text, or null for a creature not imported from a model. */
export function creatureModelHash(creatureJson: string): string | null {
  try {
    const v: unknown = JSON.parse(creatureJson);
    if (typeof v !== 'object' || v === null) return null;
    const src = (v as { source?: unknown }).source;
    if (typeof src !== 'object' || src === null) return null;
    const hash = (src as { hash?: unknown }).hash;
    return typeof hash === 'string' && /^[0-9a-f]{16}$/.test(hash) ? hash : null;
  } catch {
    return null;
  }
}

/** Models by hash, newest last. */
export class ImportedModels {
  private readonly byHash = new Map<string, KeptModel>();

  /** Keeps `model` under `hash` (the importer's `source.hash` of its bytes). */
  add(hash: string, model: KeptModel): void {
    this.byHash.delete(hash);
    this.byHash.set(hash, model);
    while (this.byHash.size > MAX_KEPT_MODELS) {
      const oldest = this.byHash.keys().next().value;
      if (oldest === undefined) break;
      this.byHash.delete(oldest);
    }
  }

  /** The model with this hash, if the panel has read it. */
  get(hash: string): KeptModel | undefined {
    return this.byHash.get(hash);
  }
}
