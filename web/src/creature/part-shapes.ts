/**
 * Reads `partShapesJson()` (what the renderer needs per creature part: name,
 * shape, size, colour) with every field checked, and groups parts that share
 * a geometry, so the farm view draws each distinct part shape with one
 * InstancedMesh for the whole generation. Pure, no three.js.
 */
import type { RenderPart } from '../protocol/render';

/** One part as the renderer draws it; sizes in metres (the type travels to the render worker). */
export type PartShape = RenderPart;

/** Most parts a creature may have (the Rust loader's limit). */
export const MAX_PARTS = 64;
/** Sizes outside this range (m) are refused: nothing sensible draws from them. */
const SIZE_RANGE_M = { min: 1e-4, max: 100 } as const;

type Json = Record<string, unknown>;
const isObject = (v: unknown): v is Json => typeof v === 'object' && v !== null && !Array.isArray(v);

function size(v: unknown, path: string): number {
  if (typeof v !== 'number' || !Number.isFinite(v) || v < SIZE_RANGE_M.min || v > SIZE_RANGE_M.max) {
    throw new Error(
      `part shapes ${path}: expected a size in metres (${SIZE_RANGE_M.min}–${SIZE_RANGE_M.max}), got ${JSON.stringify(v)}`,
    );
  }
  return v;
}

/** Parses the JSON text; throws an Error naming the first bad field. */
export function parsePartShapes(text: string): PartShape[] {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (err) {
    throw new Error(`part shapes are not JSON: ${err instanceof Error ? err.message : String(err)}`);
  }
  if (!Array.isArray(value)) throw new Error('part shapes: expected a list');
  if (value.length === 0 || value.length > MAX_PARTS)
    throw new Error(`part shapes: ${value.length} parts; expected 1 to ${MAX_PARTS}`);
  return value.map((p: unknown, i: number): PartShape => {
    const at = `[${i}]`;
    if (!isObject(p)) throw new Error(`part shapes ${at}: expected an object`);
    const name = typeof p.name === 'string' ? p.name.slice(0, 64) : `part ${i}`;
    const colour = typeof p.colour === 'string' && /^#[0-9a-fA-F]{6}$/.test(p.colour) ? p.colour : '#a0a8b4';
    const kind = p.type ?? p.kind;
    switch (kind) {
      case 'box': {
        const s = p.size;
        if (!Array.isArray(s) || s.length !== 3) throw new Error(`part shapes ${at}.size: expected [x, y, z]`);
        return {
          name,
          colour,
          kind: 'box',
          size: [size(s[0], `${at}.size[0]`), size(s[1], `${at}.size[1]`), size(s[2], `${at}.size[2]`)],
        };
      }
      case 'capsule':
        return {
          name,
          colour,
          kind: 'capsule',
          radius: size(p.radius, `${at}.radius`),
          length: size(p.length, `${at}.length`),
        };
      case 'sphere':
        return { name, colour, kind: 'sphere', radius: size(p.radius, `${at}.radius`) };
      default:
        throw new Error(`part shapes ${at}.type: expected box, capsule or sphere, got ${JSON.stringify(kind)}`);
    }
  });
}

/** A key equal for parts that can share one geometry (sizes rounded to 0.1 mm). */
export function geometryKey(p: PartShape): string {
  const r = (v: number): string => v.toFixed(4);
  switch (p.kind) {
    case 'box':
      return `box:${r(p.size[0])}:${r(p.size[1])}:${r(p.size[2])}`;
    case 'capsule':
      return `capsule:${r(p.radius)}:${r(p.length)}`;
    case 'sphere':
      return `sphere:${r(p.radius)}`;
  }
}

/** Part indices grouped by geometry, groups in order of their first part. */
export function groupByGeometry(
  parts: readonly PartShape[],
): Array<{ key: string; shape: PartShape; parts: number[] }> {
  const groups = new Map<string, { key: string; shape: PartShape; parts: number[] }>();
  parts.forEach((p, i) => {
    const key = geometryKey(p);
    const g = groups.get(key);
    if (g) g.parts.push(i);
    else groups.set(key, { key, shape: p, parts: [i] });
  });
  return [...groups.values()];
}

/** Radius (m) of a sphere around the part's centre that holds the whole part. */
export function boundingRadius(p: PartShape): number {
  switch (p.kind) {
    case 'box':
      return Math.hypot(p.size[0], p.size[1], p.size[2]) / 2;
    case 'capsule':
      return Math.max(p.radius, p.length / 2);
    case 'sphere':
      return p.radius;
  }
}
