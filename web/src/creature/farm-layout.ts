/**
 * Where each creature of a generation stands in the farm view. Every
 * creature lives in its own physics world with the same start, so the view
 * offsets each one onto a grid cell, like the paper's plane of 84 spiders.
 * Rows run along z (across the walking direction +x) so walkers do not walk
 * into the creature ahead as early; the spacing comes from the creature's
 * size in its first pose. Pure functions.
 */
import { boundingRadius, type PartShape } from './part-shapes';

/** Floats per part in a pose buffer: x, y, z, qx, qy, qz, qw. */
export const POSE_FLOATS = 7;

/** Grid of `count` cells: offsets (x, z) in metres, centred on the origin. */
export interface FarmGrid {
  columns: number;
  rows: number;
  spacingX: number;
  spacingZ: number;
  offsets: Float32Array;
}

/**
 * The grid for `count` creatures `radius` metres across each (half-width):
 * about twice as many columns across (z) as rows along x, and walkers get
 * `walkRoomM` extra metres between rows.
 */
export function farmGrid(count: number, radius: number, walkRoomM = 0): FarmGrid {
  const n = Math.max(0, Math.floor(count));
  const r = Number.isFinite(radius) && radius > 0 ? radius : 0.5;
  const spacingZ = 2 * r + Math.max(0.25, r * 0.6);
  const spacingX = spacingZ + Math.max(0, walkRoomM);
  const columns = Math.max(1, Math.ceil(Math.sqrt(n * 2 * (spacingX / spacingZ))));
  const rows = Math.max(1, Math.ceil(n / columns));
  const offsets = new Float32Array(n * 2);
  for (let i = 0; i < n; i += 1) {
    const c = i % columns;
    const row = Math.floor(i / columns);
    offsets[2 * i] = (row - (rows - 1) / 2) * spacingX;
    offsets[2 * i + 1] = (c - (columns - 1) / 2) * spacingZ;
  }
  return { columns, rows, spacingX, spacingZ, offsets };
}

/**
 * Half-width (m) of a creature in the horizontal plane: the farthest any
 * part reaches from the first part's centre, measured on its first pose
 * (`poses` holds at least one creature's parts).
 */
export function creatureRadius(poses: Float32Array, shapes: readonly PartShape[]): number {
  if (shapes.length === 0 || poses.length < shapes.length * POSE_FLOATS) return 0.5;
  const x0 = poses[0] as number;
  const z0 = poses[2] as number;
  let r = 0;
  shapes.forEach((s, i) => {
    const dx = (poses[i * POSE_FLOATS] as number) - x0;
    const dz = (poses[i * POSE_FLOATS + 2] as number) - z0;
    const d = Math.hypot(dx, dz) + boundingRadius(s);
    if (Number.isFinite(d)) r = Math.max(r, d);
  });
  return r > 0 ? r : 0.5;
}
