// The task world's static boxes as the 3D view reads them (creature/world-shapes.ts):
// the ground is left to the view, every field is checked, the count bounded.
import { describe, expect, it } from 'vitest';
import { parseWorldShapes } from '../web/src/creature/world-shapes';
import { MAX_WORLD_BOXES } from '../web/src/protocol/render';

const ground = {
  label: 'ground',
  position: [0, -0.05, 0],
  rotation: [0, 0, 0, 1],
  size: [400, 0.1, 400],
  ground: true,
};
const step = (i: number): object => ({
  label: `world.objects[0] step ${i}`,
  position: [0.625 + 0.25 * i, 0.02 + 0.04 * i, 0],
  rotation: [0, 0, 0, 1],
  size: [0.25, 0.04 * (i + 1), 2],
  ground: false,
});

describe('world shapes', () => {
  it('reads the boxes and leaves the ground plane to the view', () => {
    const boxes = parseWorldShapes(JSON.stringify([ground, step(0), step(1)]));
    expect(boxes).toHaveLength(2);
    expect(boxes[1]).toEqual({
      label: 'world.objects[0] step 1',
      position: [0.875, 0.06, 0],
      rotation: [0, 0, 0, 1],
      size: [0.25, 0.08, 2],
    });
    expect(parseWorldShapes('[]')).toEqual([]);
  });

  it('says which field of which box is wrong', () => {
    expect(() => parseWorldShapes('{')).toThrow(/not JSON/);
    expect(() => parseWorldShapes('{}')).toThrow(/expected a list/);
    expect(() => parseWorldShapes(JSON.stringify([step(0), { ...step(1), size: [0.25, -1, 2] }]))).toThrow(
      /\[1\]\.size: expected 3 edge lengths/,
    );
    expect(() => parseWorldShapes(JSON.stringify([{ ...step(0), position: [0, 'up', 0] }]))).toThrow(/\[0\]\.position/);
    expect(() => parseWorldShapes(JSON.stringify([{ ...step(0), rotation: [0, 0, 0.5, 0.5] }]))).toThrow(
      /\[0\]\.rotation: not a unit quaternion/,
    );
    expect(() => parseWorldShapes(JSON.stringify([{ ...step(0), position: [1e6, 0, 0] }]))).toThrow(/\[0\]\.position/);
  });

  it('refuses more boxes than a view draws', () => {
    const many = Array.from({ length: MAX_WORLD_BOXES + 1 }, (_, i) => step(i % 5));
    expect(() => parseWorldShapes(JSON.stringify(many))).toThrow(
      new RegExp(`${MAX_WORLD_BOXES + 1} boxes; at most ${MAX_WORLD_BOXES}`),
    );
    expect(parseWorldShapes(JSON.stringify(many.slice(1)))).toHaveLength(MAX_WORLD_BOXES);
  });
});
