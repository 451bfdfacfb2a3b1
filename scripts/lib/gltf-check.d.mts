import type { GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';

/** A validator message of severity 0 (an error). */
export interface ValidatorMessage {
  code: string;
  message: string;
  severity: number;
  pointer?: string;
}

export function validatorErrors(bytes: Uint8Array): Promise<{ errors: ValidatorMessage[]; count: number }>;
export function rotationAngle(a: import('three').Quaternion, b: import('three').Quaternion): number;
export function loadGlb(bytes: Uint8Array): Promise<GLTF>;
export function poseErrors(
  gltf: GLTF,
  poses: Float32Array,
  parts: number,
  dt: number,
  stride: number,
): Promise<{ mm: number; deg: number; samples: number }>;
/** A creature file's part as `rigErrors` reads it (`bone` only on parts that follow one). */
export interface RigPart {
  bone?: { node: number; offset: { translation: number[]; rotation: number[] } };
}
export function rigErrors(
  gltf: GLTF,
  poses: Float32Array,
  creature: { parts: RigPart[]; source: { unit_scale: number; transform: { rotation: number[]; translation: number[] } } },
  dt: number,
  stride: number,
  clipName: string,
): Promise<{ deg: number; mm: number; samples: number; bones: number }>;
