/**
 * The farm's 3D view renders in its own worker (`scene/render.worker.ts`) on
 * an OffscreenCanvas, so WebGL (and, with software rendering, every
 * rasterised frame) never blocks the page's thread. The page forwards the
 * canvas's pointer and wheel events and its size, and what to show; the
 * worker answers with statistics, replay frames (to light up the network)
 * and, in the test build only, probes (`render-probes.ts`).
 *
 * main → render  `render/init` (first, with the canvas), `render/size`, `render/event`,
 *                `render/creature`, `render/world`, `render/farm`, `render/poses`, `render/replay`,
 *                `render/skin`, `render/skin-shown`, `render/follow`, `render/frame-view`,
 *                `render/budget`, `render/enabled`; test build: `render/probe`, `render/skin-probe`.
 * render → main  `render/ready`, `render/stats`, `render/replay-frame`, `render/cursor`,
 *                `render/error`; test build: `render/probe-result`, `render/skin-probe-result`.
 */
import { isCount, isFiniteNumber, isInt, isObject } from './checks';
import { MAX_MODEL_BYTES } from './import';
import { isProbeFromRender, isProbeToRender, type ProbeFromRender, type ProbeToRender } from './render-probes';
import { isSpeedMode, type SpeedMode } from './views';

/** What the view shows, as it reports it. */
export type SceneContent = 'empty' | 'farm' | 'single';

/**
 * The original model of an imported creature in the view: `none` (no model
 * given: bodies as shapes), `loading`, `shown` (the skinned mesh follows the
 * bodies), `hidden` (loaded, but the bodies-as-shapes toggle is on),
 * `failed` (three.js could not use the model; `skinNote` says why).
 */
export type SkinState = 'none' | 'loading' | 'shown' | 'hidden' | 'failed';

/** Read-only numbers of the 3D view for the status line and the tests. */
export interface SceneStats {
  content: SceneContent;
  creatures: number;
  framesRendered: number;
  poseUpdates: number;
  /** `poseUpdates` as of the last frame drawn: equal to it once the latest poses are on screen. */
  drawnPoseUpdates: number;
  /** How long the replay's clock has run (ms; held or not, looping or not), 0 before a replay. */
  replayClockMs: number;
  /** Mean time of one `render` call (ms): the CPU side of a frame. */
  renderMs: number;
  /** Whether WebGL runs on the CPU (fewer pixels, lower frame rate, see scene/farm-scene.ts). */
  software: boolean;
  skin: SkinState;
  /** Why the model is not drawn when `skin` is `failed` (empty otherwise). */
  skinNote: string;
  /** Mean time of posing every shown skeleton from one pose update (ms). */
  skinMs: number;
  /** Static boxes in one copy of the task's world (0: flat ground). */
  worldBoxes: number;
}

/** The statistics before the view reports any. */
export const EMPTY_SCENE_STATS: SceneStats = {
  content: 'empty',
  creatures: 0,
  framesRendered: 0,
  poseUpdates: 0,
  drawnPoseUpdates: 0,
  replayClockMs: 0,
  renderMs: 0,
  software: false,
  skin: 'none',
  skinNote: '',
  skinMs: 0,
  worldBoxes: 0,
};

/** Most bones one part may carry along (the creature format's limit of merged bones). */
export const MAX_MERGED_BONES = 256;
/** Largest glTF node index a binding may name (the creature format's limit). */
export const MAX_BONE_NODE = 100_000;

/** The bone one creature part drives (the part's `bone` in the creature file, docs/creatures.md). */
export interface SkinBone {
  /** glTF node index of the bone. */
  node: number;
  /** Nodes merged into the part: they ride with it at their rest pose relative to `node`. */
  merged: number[];
  /** The bone's rest pose in the part's frame (`boneWorld = part · offset`): metres… */
  translation: [number, number, number];
  /** …and a unit quaternion [x, y, z, w]. */
  rotation: [number, number, number, number];
  /** The bone's world scale in the file (bodies carry none; the renderer restores it, times `unitScale`). */
  scale: [number, number, number];
}

/** How an imported creature's original skeleton follows its bodies. */
export interface SkinBinding {
  /** File units to metres (0.01 for a centimetre model). */
  unitScale: number;
  /** Per creature part, in creature order: the bone it drives, or null. */
  parts: Array<SkinBone | null>;
}

export type { SkinProbePart } from './render-probes';

/** A pointer or wheel event of the canvas, coordinates relative to the canvas (CSS px). */
export interface ForwardedEvent {
  kind: 'pointerdown' | 'pointermove' | 'pointerup' | 'pointercancel' | 'wheel' | 'contextmenu';
  pointerId: number;
  pointerType: string;
  button: number;
  buttons: number;
  clientX: number;
  clientY: number;
  deltaX: number;
  deltaY: number;
  deltaMode: number;
  ctrlKey: boolean;
  metaKey: boolean;
  shiftKey: boolean;
  altKey: boolean;
}

/** One creature part as the renderer draws it (see creature/part-shapes.ts). */
export type RenderPart =
  | { name: string; colour: string; kind: 'box'; size: [number, number, number] }
  | { name: string; colour: string; kind: 'capsule'; radius: number; length: number }
  | { name: string; colour: string; kind: 'sphere'; radius: number };

/** Most world boxes a view draws (a staircase of 64 steps is 64; a stranger's task may ask for more). */
export const MAX_WORLD_BOXES = 512;

/** One static box of the task's world (see creature/world-shapes.ts): centre (m), unit quaternion [x, y, z, w], full edge lengths (m). */
export interface RenderWorldBox {
  label: string;
  position: [number, number, number];
  rotation: [number, number, number, number];
  size: [number, number, number];
}

/** Main thread → render worker. */
/**
 * A recorded champion episode for the view to play in a loop at real time,
 * or with `holdFrame` to show that recorded frame only (a still).
 */
export interface ReplayData {
  poses: Float32Array;
  frameCount: number;
  partCount: number;
  dtSeconds: number;
  species: number;
  holdFrame?: number;
}

export type MainToRender =
  | { type: 'render/init'; canvas: OffscreenCanvas; width: number; height: number; pixelRatio: number }
  | { type: 'render/size'; width: number; height: number; pixelRatio: number }
  | { type: 'render/event'; event: ForwardedEvent }
  | { type: 'render/creature'; parts: RenderPart[]; capacity: number; walking: boolean }
  /** The task world's static boxes (steps, slopes), drawn under every creature shown; [] for flat ground. */
  | { type: 'render/world'; boxes: RenderWorldBox[] }
  | { type: 'render/farm'; count: number; species: Uint32Array }
  | { type: 'render/poses'; poses: Float32Array }
  | ({ type: 'render/replay' } & ReplayData)
  /** The original model for the current creature (after `render/creature`); null clears it (bodies as shapes). */
  | { type: 'render/skin'; model: ArrayBuffer | null; binding: SkinBinding | null }
  /** Whether the model (true) or the bodies as shapes (false) are drawn when a model is loaded. */
  | { type: 'render/skin-shown'; on: boolean }
  | { type: 'render/follow'; on: boolean }
  | { type: 'render/frame-view' }
  | { type: 'render/budget'; mode: SpeedMode }
  /** Switches drawing on or off (off: no frames at all, for slow machines and for measuring evaluation alone). */
  | { type: 'render/enabled'; on: boolean }
  | ProbeToRender;

/** Render worker → main thread. */
export type RenderToMain =
  | { type: 'render/ready'; software: boolean }
  | { type: 'render/stats'; stats: SceneStats }
  | { type: 'render/replay-frame'; frame: number }
  | { type: 'render/cursor'; cursor: string }
  | { type: 'render/error'; message: string }
  | ProbeFromRender;

const EVENT_KINDS: readonly string[] = [
  'pointerdown',
  'pointermove',
  'pointerup',
  'pointercancel',
  'wheel',
  'contextmenu',
];
const isFinite3 = (v: unknown): boolean => Array.isArray(v) && v.length === 3 && v.every(isFiniteNumber);

function isRenderWorldBox(v: unknown): v is RenderWorldBox {
  return (
    isObject(v) &&
    typeof v.label === 'string' &&
    isFinite3(v.position) &&
    Array.isArray(v.rotation) &&
    v.rotation.length === 4 &&
    v.rotation.every(isFiniteNumber) &&
    isFinite3(v.size)
  );
}

function isRenderPart(v: unknown): v is RenderPart {
  if (!isObject(v) || typeof v.name !== 'string' || typeof v.colour !== 'string') return false;
  switch (v.kind) {
    case 'box':
      return isFinite3(v.size);
    case 'capsule':
      return isFiniteNumber(v.radius) && isFiniteNumber(v.length);
    case 'sphere':
      return isFiniteNumber(v.radius);
    default:
      return false;
  }
}

function isForwardedEvent(v: unknown): v is ForwardedEvent {
  return (
    isObject(v) &&
    typeof v.kind === 'string' &&
    EVENT_KINDS.includes(v.kind) &&
    [v.pointerId, v.button, v.buttons, v.clientX, v.clientY, v.deltaX, v.deltaY, v.deltaMode].every(isFiniteNumber) &&
    typeof v.pointerType === 'string' &&
    [v.ctrlKey, v.metaKey, v.shiftKey, v.altKey].every((b) => typeof b === 'boolean')
  );
}

const isFiniteList = (v: unknown, n: number): boolean => Array.isArray(v) && v.length === n && v.every(isFiniteNumber);

function isSkinBone(v: unknown): v is SkinBone {
  return (
    isObject(v) &&
    isInt(v.node, 0, MAX_BONE_NODE) &&
    Array.isArray(v.merged) &&
    v.merged.length <= MAX_MERGED_BONES &&
    v.merged.every((m) => isInt(m, 0, MAX_BONE_NODE)) &&
    isFiniteList(v.translation, 3) &&
    isFiniteList(v.rotation, 4) &&
    isFiniteList(v.scale, 3)
  );
}

/** Is `v` a skin binding the renderer can use (sizes bounded, numbers finite)? */
export function isSkinBinding(v: unknown): v is SkinBinding {
  return (
    isObject(v) &&
    isFiniteNumber(v.unitScale) &&
    (v.unitScale as number) > 0 &&
    Array.isArray(v.parts) &&
    v.parts.length > 0 &&
    v.parts.length <= 64 &&
    v.parts.every((p) => p === null || isSkinBone(p))
  );
}

const isSize = (v: Record<string, unknown>): boolean =>
  isFiniteNumber(v.width) &&
  isFiniteNumber(v.height) &&
  isFiniteNumber(v.pixelRatio) &&
  (v.width as number) >= 0 &&
  (v.height as number) >= 0 &&
  (v.pixelRatio as number) > 0;

/** Is `v` a message the render worker understands? */
export function isMainToRender(v: unknown): v is MainToRender {
  if (!isObject(v)) return false;
  switch (v.type) {
    case 'render/init':
      return typeof OffscreenCanvas !== 'undefined' && v.canvas instanceof OffscreenCanvas && isSize(v);
    case 'render/size':
      return isSize(v);
    case 'render/event':
      return isForwardedEvent(v.event);
    case 'render/creature':
      return (
        Array.isArray(v.parts) &&
        v.parts.length > 0 &&
        v.parts.length <= 64 &&
        v.parts.every(isRenderPart) &&
        isInt(v.capacity, 1, 10_000) &&
        typeof v.walking === 'boolean'
      );
    case 'render/world':
      return Array.isArray(v.boxes) && v.boxes.length <= MAX_WORLD_BOXES && v.boxes.every(isRenderWorldBox);
    case 'render/farm':
      return isInt(v.count, 0, 10_000) && v.species instanceof Uint32Array;
    case 'render/poses':
      return v.poses instanceof Float32Array;
    case 'render/replay':
      return (
        v.poses instanceof Float32Array &&
        isCount(v.frameCount) &&
        isInt(v.partCount, 1, 64) &&
        isFiniteNumber(v.dtSeconds) &&
        (v.dtSeconds as number) > 0 &&
        isCount(v.species) &&
        v.poses.length >= (v.frameCount as number) * (v.partCount as number) * 7 &&
        (v.holdFrame === undefined || isInt(v.holdFrame, 0, (v.frameCount as number) - 1))
      );
    case 'render/skin':
      return (
        (v.model === null && v.binding === null) ||
        (v.model instanceof ArrayBuffer && v.model.byteLength <= MAX_MODEL_BYTES && isSkinBinding(v.binding))
      );
    case 'render/skin-shown':
      return typeof v.on === 'boolean';
    case 'render/follow':
      return typeof v.on === 'boolean';
    case 'render/frame-view':
      return true;
    case 'render/budget':
      return isSpeedMode(v.mode);
    case 'render/enabled':
      return typeof v.on === 'boolean';
    default:
      return __TEST_BUILD__ && isProbeToRender(v);
  }
}

function isSceneStats(v: unknown): v is SceneStats {
  return (
    isObject(v) &&
    (v.content === 'empty' || v.content === 'farm' || v.content === 'single') &&
    isCount(v.creatures) &&
    isCount(v.framesRendered) &&
    isCount(v.poseUpdates) &&
    isCount(v.drawnPoseUpdates) &&
    isFiniteNumber(v.replayClockMs) &&
    (v.replayClockMs as number) >= 0 &&
    isFiniteNumber(v.renderMs) &&
    typeof v.software === 'boolean' &&
    (v.skin === 'none' || v.skin === 'loading' || v.skin === 'shown' || v.skin === 'hidden' || v.skin === 'failed') &&
    typeof v.skinNote === 'string' &&
    isFiniteNumber(v.skinMs) &&
    isCount(v.worldBoxes)
  );
}

/** Is `v` a message the main thread understands from the render worker? */
export function isRenderToMain(v: unknown): v is RenderToMain {
  if (!isObject(v)) return false;
  switch (v.type) {
    case 'render/ready':
      return typeof v.software === 'boolean';
    case 'render/stats':
      return isSceneStats(v.stats);
    case 'render/replay-frame':
      return isCount(v.frame);
    case 'render/cursor':
      return typeof v.cursor === 'string' && v.cursor.length < 40;
    case 'render/error':
      return typeof v.message === 'string';
    default:
      return __TEST_BUILD__ && isProbeFromRender(v);
  }
}
