import { describe, expect, it } from 'vitest';
import { boundingRadius, geometryKey, groupByGeometry, parsePartShapes } from '../web/src/creature/part-shapes';

const QUAD = JSON.stringify([
  { name: 'body', type: 'sphere', radius: 0.15, colour: '#8c9bab' },
  { name: 'thigh_fr', type: 'capsule', radius: 0.035, length: 0.24, colour: '#d9822b' },
  { name: 'shin_fr', type: 'capsule', radius: 0.03, length: 0.32, colour: '#e0a050' },
  { name: 'thigh_br', type: 'capsule', radius: 0.035, length: 0.24, colour: '#d9822b' },
  { name: 'plate', type: 'box', size: [0.2, 0.02, 0.1], colour: 'red' },
]);

describe('part shapes', () => {
  it('reads the renderer’s JSON (flattened shape fields)', () => {
    const parts = parsePartShapes(QUAD);
    expect(parts).toHaveLength(5);
    expect(parts[0]).toEqual({ name: 'body', colour: '#8c9bab', kind: 'sphere', radius: 0.15 });
    expect(parts[4]).toMatchObject({ kind: 'box', size: [0.2, 0.02, 0.1], colour: '#a0a8b4' });
  });

  it('groups parts sharing a geometry (one InstancedMesh each)', () => {
    const groups = groupByGeometry(parsePartShapes(QUAD));
    expect(groups.map((g) => g.parts)).toEqual([[0], [1, 3], [2], [4]]);
    expect(geometryKey({ name: 'a', colour: '#000000', kind: 'capsule', radius: 0.035, length: 0.24 })).toBe(
      'capsule:0.0350:0.2400',
    );
  });

  it('bounds parts by a sphere', () => {
    expect(boundingRadius({ name: 'a', colour: '#000000', kind: 'box', size: [2, 2, 1] })).toBeCloseTo(1.5, 12);
    expect(boundingRadius({ name: 'a', colour: '#000000', kind: 'capsule', radius: 0.1, length: 1 })).toBe(0.5);
  });

  it('names the bad field', () => {
    expect(() => parsePartShapes('[{"type":"cone","radius":1}]')).toThrow(/\[0\]\.type/);
    expect(() => parsePartShapes('[{"type":"sphere","radius":-1}]')).toThrow(/\[0\]\.radius/);
    expect(() => parsePartShapes('[{"type":"box","size":[1,1]}]')).toThrow(/\[0\]\.size/);
    expect(() => parsePartShapes('[]')).toThrow(/0 parts/);
    expect(() => parsePartShapes('{')).toThrow(/not JSON/);
  });
});
