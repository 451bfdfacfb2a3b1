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
export function poseAt(
  mixer: import('three').AnimationMixer,
  clip: import('three').AnimationClip,
  t: number,
): import('three').AnimationAction;
/** Where one node should be at frame f: `p` in metres, `q` [x, y, z, w]. */
export interface ClipTarget {
  node: import('three').Object3D;
  scale: number;
  expect(f: number): { p: number[]; q: number[] };
}
export function clipErrors(
  root: import('three').Object3D,
  clip: import('three').AnimationClip,
  frames: number,
  dt: number,
  stride: number,
  targets: ClipTarget[],
): { mm: number; deg: number; samples: number };
export function poseErrors(
  gltf: GLTF,
  poses: Float32Array,
  parts: number,
  dt: number,
  stride: number,
): Promise<{ mm: number; deg: number; samples: number }>;
/** A creature file's part as `rigErrors` reads it (`bone` only on parts that follow one). */
export interface RigPart {
  name: string;
  bone?: { node: number; offset: { translation: number[]; rotation: number[] } };
}
export function rigErrors(
  gltf: GLTF,
  poses: Float32Array,
  creature: {
    parts: RigPart[];
    source: { unit_scale: number; transform: { rotation: number[]; translation: number[] } };
  },
  dt: number,
  stride: number,
  clipName: string,
): Promise<{ deg: number; mm: number; samples: number; bones: number }>;
/** A skin joint of a loaded model. */
export interface SkinJoint {
  index: number;
  name: string;
  node: import('three').Object3D;
}
export function skinJoints(gltf: GLTF): Promise<SkinJoint[]>;
export function jointWorlds(
  gltf: GLTF,
  joints: SkinJoint[],
  clip: import('three').AnimationClip | null,
  times: number[],
): Record<string, number[]>[];
export function boneLengthChange(
  gltf: GLTF,
  joints: SkinJoint[],
  rest: Record<string, number[]>,
  frames: Record<string, number[]>[],
  moved?: Set<number>,
): number;
export function translatedNodes(gltf: GLTF, clipName: string): Set<number>;
export function shapedRecording(
  poses: Float32Array,
  parts: number,
  root: number,
  loop: { start: number; period: number } | null,
  inPlace: boolean,
): Float32Array;
export function rootPart(creature: { parts: { name: string }[]; joints?: { child: string }[] }): number;
export function loopClosure(
  gltf: GLTF,
  clip: import('three').AnimationClip,
  root: import('three').Object3D,
  nodes: import('three').Object3D[],
  scale: number,
): { mm: number; deg: number };
/** The largest distance between two skin joints at rest (file units; `gltf` freshly loaded). */
export function restSpan(gltf: GLTF): Promise<number>;
export function jointDrift(
  gltf: GLTF,
  poses: Float32Array,
  creature: {
    parts: RigPart[];
    source: { unit_scale: number; transform: { rotation: number[]; translation: number[] } };
  },
): Promise<number>;
