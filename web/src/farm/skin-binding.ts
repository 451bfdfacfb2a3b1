/**
 * Reads what the skinned view needs from an imported creature file: which
 * model it came from (`source`: file name, size, FNV-1a hash, unit scale)
 * and, per part, the bone it drives with its rest offset, scale and merged
 * bones (`parts[i].bone`, docs/creatures.md). The engine validated the file
 * when the environment loaded it; this reads it again with every field
 * checked, because the view trusts nothing that crosses to its worker. Pure,
 * no three.js.
 */
import { isSkinBinding, MAX_BONE_NODE, MAX_MERGED_BONES, type SkinBinding, type SkinBone } from '../protocol/render';
import { MAX_PARTS } from '../creature/part-shapes';

/** The model an imported creature names, and how its skeleton follows the bodies. */
export interface SkinSource {
  /** The model's file name as the user gave it. */
  file: string;
  /** Its size in bytes. */
  bytes: number;
  /** FNV-1a 64 of its bytes, 16 lower-case hex digits (the importer writes it). */
  hash: string;
  binding: SkinBinding;
}

type Json = Record<string, unknown>;
const isObject = (v: unknown): v is Json => typeof v === 'object' && v !== null && !Array.isArray(v);

function numbers(v: unknown, n: number, what: string): number[] {
  if (!Array.isArray(v) || v.length !== n || !v.every((x) => typeof x === 'number' && Number.isFinite(x)))
    throw new Error(`${what}: expected ${n} numbers`);
  return v as number[];
}

function node(v: unknown, what: string): number {
  if (typeof v !== 'number' || !Number.isInteger(v) || v < 0 || v > MAX_BONE_NODE)
    throw new Error(`${what}: expected a node index from 0 to ${MAX_BONE_NODE}`);
  return v;
}

function bone(v: unknown, at: string): SkinBone {
  if (!isObject(v)) throw new Error(`${at}: expected an object`);
  const offset = v.offset;
  if (!isObject(offset)) throw new Error(`${at}.offset: expected an object`);
  const merged = v.merged ?? [];
  if (!Array.isArray(merged) || merged.length > MAX_MERGED_BONES)
    throw new Error(`${at}.merged: expected at most ${MAX_MERGED_BONES} bones`);
  const [tx, ty, tz] = numbers(offset.translation, 3, `${at}.offset.translation`) as [number, number, number];
  const [qx, qy, qz, qw] = numbers(offset.rotation, 4, `${at}.offset.rotation`) as [number, number, number, number];
  const len = Math.hypot(qx, qy, qz, qw);
  if (!(Math.abs(len - 1) < 0.01)) throw new Error(`${at}.offset.rotation: not a unit quaternion`);
  const [sx, sy, sz] = numbers(v.scale ?? [1, 1, 1], 3, `${at}.scale`) as [number, number, number];
  if (!(sx > 0 && sy > 0 && sz > 0)) throw new Error(`${at}.scale: expected positive numbers`);
  return {
    node: node(v.node, `${at}.node`),
    merged: merged.map((m: unknown, j) => node(isObject(m) ? m.node : m, `${at}.merged[${j}].node`)),
    translation: [tx, ty, tz],
    rotation: [qx / len, qy / len, qz / len, qw / len],
    scale: [sx, sy, sz],
  };
}

/**
 * The model and bone binding of a creature file, or null for a creature
 * without a `source` (a built-in one). Throws an Error naming the first bad
 * field.
 */
export function readSkinSource(creatureJson: string): SkinSource | null {
  const c: unknown = JSON.parse(creatureJson);
  if (!isObject(c) || !isObject(c.source)) return null;
  const src = c.source;
  if (typeof src.file !== 'string' || src.file.length === 0)
    throw new Error('source.file: expected the model’s file name');
  if (typeof src.hash !== 'string' || !/^[0-9a-f]{16}$/.test(src.hash))
    throw new Error('source.hash: expected 16 hex digits');
  if (typeof src.bytes !== 'number' || !Number.isInteger(src.bytes) || src.bytes < 1)
    throw new Error('source.bytes: expected the model’s size');
  const unitScale = src.unit_scale ?? 1;
  if (typeof unitScale !== 'number' || !(unitScale > 0) || !Number.isFinite(unitScale))
    throw new Error('source.unit_scale: expected a positive number');
  if (!Array.isArray(c.parts) || c.parts.length === 0 || c.parts.length > MAX_PARTS)
    throw new Error(`parts: expected 1 to ${MAX_PARTS} parts`);
  const parts = c.parts.map((p: unknown, i) =>
    isObject(p) && p.bone !== undefined ? bone(p.bone, `parts[${i}].bone`) : null,
  );
  if (parts.every((p) => p === null)) throw new Error('no part names a bone of the model');
  const binding: SkinBinding = { unitScale, parts };
  if (!isSkinBinding(binding)) throw new Error('the bone binding is out of range');
  return { file: src.file.slice(0, 256), bytes: src.bytes, hash: src.hash, binding };
}
