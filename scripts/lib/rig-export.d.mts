import type { SimEnvironment } from '../../web/src/wasm/pkg/creature_farm.js';
import type { RigPart } from './gltf-check.mjs';

/** What `evolveImportedStand` returns. */
export interface ImportedStand {
  env: SimEnvironment;
  creatureJson: string;
  creature: {
    parts: RigPart[];
    source: { unit_scale: number; transform: { rotation: number[]; translation: number[] } };
  };
  report: { parts: number };
  stand: { kind: string; name: string; json: string };
  poses: Float32Array;
  dt: number;
}

/** Evolves `generations` generations, or until a champion solves the task with `untilSolved`. */
export function evolveHere(env: SimEnvironment, generations: number, untilSolved?: boolean): SimEnvironment;

export function evolveImported(
  wasm: { importGltf: (bytes: Uint8Array, options: string) => string; SimEnvironment: typeof SimEnvironment },
  bytes: Uint8Array,
  fileName: string,
  kind: string,
  options: { population: number; generations: number; seed: number; scale?: number; untilSolved?: boolean },
): ImportedStand;

export function evolveImportedStand(
  wasm: { importGltf: (bytes: Uint8Array, options: string) => string; SimEnvironment: typeof SimEnvironment },
  bytes: Uint8Array,
  fileName: string,
  options: { population: number; generations: number; seed: number },
): ImportedStand;
