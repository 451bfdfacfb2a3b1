/**
 * Reads `worldShapesJson()` (the task world's static boxes as the physics
 * builds them: a box, a slope or every step of a staircase, each a centre,
 * a quaternion and full edge lengths) with every field checked, so the 3D
 * view draws the steps a spider climbs instead of a spider climbing air.
 * The ground plane is left out: the view draws its own. A shared link's
 * task comes from a stranger, so the count is bounded. Pure, no three.js.
 */
import { MAX_WORLD_BOXES, type RenderWorldBox } from '../protocol/render';

/** One static box as the renderer draws it (metres, unit quaternion). */
export type WorldBox = RenderWorldBox;

/** Coordinates beyond this (m) are refused: nothing sensible draws from them. */
const EXTENT_M = 1000;

type Json = Record<string, unknown>;
const isObject = (v: unknown): v is Json => typeof v === 'object' && v !== null && !Array.isArray(v);

function numbers(v: unknown, n: number, path: string, ok: (x: number) => boolean, what: string): number[] {
  if (!Array.isArray(v) || v.length !== n || !v.every((x) => typeof x === 'number' && Number.isFinite(x) && ok(x))) {
    throw new Error(`world shapes ${path}: expected ${n} ${what}, got ${JSON.stringify(v)?.slice(0, 80)}`);
  }
  return v as number[];
}

/** Parses the JSON text; throws an Error naming the first bad field. */
export function parseWorldShapes(text: string): WorldBox[] {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (err) {
    throw new Error(`world shapes are not JSON: ${err instanceof Error ? err.message : String(err)}`);
  }
  if (!Array.isArray(value)) throw new Error('world shapes: expected a list');
  const out: WorldBox[] = [];
  value.forEach((b: unknown, i: number) => {
    const at = `[${i}]`;
    if (!isObject(b)) throw new Error(`world shapes ${at}: expected an object`);
    if (b.ground === true) return;
    const [x, y, z] = numbers(b.position, 3, `${at}.position`, (v) => Math.abs(v) <= EXTENT_M, 'coordinates in metres');
    const q = numbers(b.rotation, 4, `${at}.rotation`, (v) => Math.abs(v) <= 1.001, 'quaternion components');
    const len = Math.hypot(q[0] as number, q[1] as number, q[2] as number, q[3] as number);
    if (Math.abs(len - 1) > 1e-3)
      throw new Error(`world shapes ${at}.rotation: not a unit quaternion (length ${len.toFixed(4)})`);
    const [sx, sy, sz] = numbers(b.size, 3, `${at}.size`, (v) => v > 0 && v <= 2 * EXTENT_M, 'edge lengths in metres');
    out.push({
      label: typeof b.label === 'string' ? b.label.slice(0, 64) : `box ${i}`,
      position: [x as number, y as number, z as number],
      rotation: [q[0] as number, q[1] as number, q[2] as number, q[3] as number],
      size: [sx as number, sy as number, sz as number],
    });
  });
  if (out.length > MAX_WORLD_BOXES)
    throw new Error(`world shapes: ${out.length} boxes; at most ${MAX_WORLD_BOXES} are drawn`);
  return out;
}
