import { describe, expect, it } from 'vitest';
import { creatureRadius, farmGrid } from '../web/src/creature/farm-layout';

describe('farm layout', () => {
  it('puts every creature on its own cell, centred on the origin', () => {
    const g = farmGrid(84, 0.5, 1.5);
    expect(g.columns * g.rows).toBeGreaterThanOrEqual(84);
    const cells = new Set<string>();
    let sx = 0;
    let sz = 0;
    for (let i = 0; i < 84; i += 1) {
      const x = g.offsets[2 * i] as number;
      const z = g.offsets[2 * i + 1] as number;
      cells.add(`${x.toFixed(3)},${z.toFixed(3)}`);
      sx += x;
      sz += z;
    }
    expect(cells.size).toBe(84);
    expect(Math.abs(sz / 84)).toBeLessThan(g.spacingZ);
    expect(Math.abs(sx / 84)).toBeLessThan(g.spacingX);
    // Walkers get more room along x, the walking direction.
    expect(g.spacingX).toBeGreaterThan(g.spacingZ);
  });

  it('measures a creature from its first pose', () => {
    const shapes = [
      { name: 'body', colour: '#000000', kind: 'sphere' as const, radius: 0.1 },
      { name: 'leg', colour: '#000000', kind: 'sphere' as const, radius: 0.05 },
    ];
    const poses = new Float32Array([1, 0.2, 1, 0, 0, 0, 1, 1.3, 0.2, 1.4, 0, 0, 0, 1]);
    expect(creatureRadius(poses, shapes)).toBeCloseTo(0.55, 5);
  });
});
