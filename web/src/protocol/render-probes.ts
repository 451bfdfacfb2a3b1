/**
 * The render worker's probes, for the browser tests: screen positions of the
 * first creatures, and the first creature's bodies against its skinned mesh.
 * They exist in the test build only (`__TEST_BUILD__`, web/vite.config.ts):
 * `render.ts` accepts these messages only there, so in production this
 * module is not in the bundle and the worker answers no probe.
 *
 * main → render  `render/probe`, `render/skin-probe`.
 * render → main  `render/probe-result`, `render/skin-probe-result`.
 */
import { isCount, isFiniteNumber, isInt, isNumberArray, isObject } from './checks';

/** One part of the skinned-view probe: what the body says and what the mesh shows. */
export interface SkinProbePart {
  /** The body's pose as drawn (grid offset included): x, y, z, qx, qy, qz, qw. */
  body: number[];
  /** The followed bone's world pose as three.js skins with it (same layout), null without a bone. */
  bone: number[] | null;
  /** World position of one skinned vertex this bone moves alone (weight ≥ 0.9), null if none. */
  vertex: number[] | null;
}

/** Main thread → render worker. */
export type ProbeToRender =
  /** Screen positions of the first `n` drawn creatures. */
  | { type: 'render/probe'; id: number; n: number }
  /** The first creature's bodies against its skinned mesh. */
  | { type: 'render/skin-probe'; id: number };

/** Render worker → main thread. */
export type ProbeFromRender =
  | { type: 'render/probe-result'; id: number; points: Array<[number, number]> }
  | { type: 'render/skin-probe-result'; id: number; parts: SkinProbePart[] | null };

function isSkinProbePart(v: unknown): v is SkinProbePart {
  return (
    isObject(v) &&
    isNumberArray(v.body) &&
    (v.bone === null || isNumberArray(v.bone)) &&
    (v.vertex === null || isNumberArray(v.vertex))
  );
}

/** Is `v` (an object) a probe request? */
export function isProbeToRender(v: Record<string, unknown>): boolean {
  if (v.type === 'render/probe') return isCount(v.id) && isInt(v.n, 0, 10_000);
  if (v.type === 'render/skin-probe') return isCount(v.id);
  return false;
}

/** Is `v` (an object) a probe's answer? */
export function isProbeFromRender(v: Record<string, unknown>): boolean {
  if (v.type === 'render/probe-result')
    return (
      isCount(v.id) &&
      Array.isArray(v.points) &&
      v.points.every((p) => Array.isArray(p) && p.length === 2 && p.every(isFiniteNumber))
    );
  if (v.type === 'render/skin-probe-result')
    return (
      isCount(v.id) &&
      (v.parts === null || (Array.isArray(v.parts) && v.parts.length <= 64 && v.parts.every(isSkinProbePart)))
    );
  return false;
}
