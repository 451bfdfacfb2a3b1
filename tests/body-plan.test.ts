/**
 * The benchmark's TypeScript body plan (the Rapier-in-JS baseline builds the
 * quad bot from it) must put the parts where sim-wasm puts them, and its
 * mapping of each hinge onto a Rapier.js revolute joint must read the same
 * angle. Checked on the real creature files: joint anchors coincide at the
 * rest pose, the lowest point sits at the spawn clearance, and the Rapier
 * frames derived from the axes see the rest angle as offset + sign · rest.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  angleAboutX,
  buildBodyPlan,
  hingeMapping,
  lowestY,
  pmul,
  posesFor,
  qconj,
  qmul,
  qrot,
  restPlacement,
  rotationArc,
  SPAWN_CLEARANCE_M,
  type Pose,
} from '../web/bench/body-plan';
import { JsNetwork } from '../web/bench/js-network';

const creature = (name: string): string =>
  readFileSync(new URL(`../web/public/creatures/${name}.creature.json`, import.meta.url), 'utf8');

describe('body plan of the baseline', () => {
  for (const name of ['quadbot', 'spider', 'spiderbot', 'humanoid']) {
    it(`${name}: joint anchors coincide at the rest pose and the creature stands on the ground`, () => {
      const plan = buildBodyPlan(creature(name));
      const poses = restPlacement(plan, 0, 0, 0);
      for (const jp of plan.joints) {
        const a = pmul(poses[jp.parent] as Pose, jp.frame1).p;
        const b = pmul(poses[jp.child] as Pose, jp.frame2).p;
        expect(Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]), jp.name).toBeLessThan(1e-9);
      }
      expect(lowestY(plan, poses)).toBeCloseTo(SPAWN_CLEARANCE_M, 9);
    });
  }

  it('maps every quad bot hinge onto a revolute joint that reads the same angle', () => {
    const plan = buildBodyPlan(creature('quadbot'));
    const poses = posesFor(
      plan,
      plan.joints.map((j) => j.rest),
    );
    for (const jp of plan.joints) {
      expect(jp.hinge).toBe(true);
      const m = hingeMapping(jp);
      // Rapier's frames: the minimal arcs from +x to each body's local axis.
      const g1 = rotationArc([1, 0, 0], m.axis1);
      const g2 = rotationArc([1, 0, 0], m.axis2);
      const parent = (poses[jp.parent] as Pose).q;
      const child = (poses[jp.child] as Pose).q;
      const rel = qmul(qmul(qconj(g1), qmul(qconj(parent), child)), g2);
      // A pure rotation about x: y and z parts vanish…
      expect(Math.hypot(rel[1], rel[2]), jp.name).toBeLessThan(1e-9);
      // …by the angle the mapping predicts.
      expect(angleAboutX(rel), jp.name).toBeCloseTo(m.offset + m.sign * jp.rest[0], 9);
      // The axes are the hinge's, seen from either body.
      const w1 = qrot(parent, m.axis1);
      const w2 = qrot(child, m.axis2);
      expect(Math.hypot(w1[0] - w2[0], w1[1] - w2[1], w1[2] - w2[2])).toBeLessThan(1e-9);
    }
  });
});

describe('JS network of the baseline', () => {
  it('computes sigmoid(w · x + bias) for a one-layer genome, and a recurrent self link from the last frame', () => {
    const genome = JSON.stringify({
      inputs: 1,
      outputs: 1,
      nodes: [
        { id: 0, kind: 'input', activation: 'identity' },
        { id: 1, kind: 'bias', activation: 'identity' },
        { id: 2, kind: 'output', activation: 'sigmoid' },
      ],
      connections: [
        { innovation: 0, from: 0, to: 2, weight: 0.5, enabled: true },
        { innovation: 1, from: 1, to: 2, weight: -0.25, enabled: true },
        { innovation: 2, from: 2, to: 2, weight: 1, enabled: true },
        { innovation: 3, from: 1, to: 2, weight: 100, enabled: false },
      ],
    });
    const net = new JsNetwork(genome);
    const out = new Float64Array(1);
    const sig = (x: number): number => 1 / (1 + Math.exp(-4.9 * x));
    net.activate([1], out);
    const first = sig(0.5 - 0.25);
    expect(out[0]).toBeCloseTo(first, 12);
    net.activate([1], out);
    expect(out[0]).toBeCloseTo(sig(0.25 + first), 12);
  });
});
