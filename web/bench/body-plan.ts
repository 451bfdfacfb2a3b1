/**
 * A creature file's geometry resolved in TypeScript, for the Rapier-in-JS
 * baseline of the browser benchmark (`rapier-baseline.worker.ts`): the same
 * rules as sim-wasm's `body_plan.rs` (joint frames from `axis`,
 * `secondary_axis`, `child_rotation_deg` and the anchors; poses from joint
 * angles; the lowest point for placing the creature on the ground), so the
 * baseline builds the same bodies in the same pose. It exists only to make
 * the comparison honest; the playground itself never simulates in JS.
 *
 * Quaternions are `[x, y, z, w]`; a pose is a translation and a rotation.
 */

export type Vec3 = [number, number, number];
export type Quat = [number, number, number, number];
export interface Pose {
  p: Vec3;
  q: Quat;
}

export const IDENTITY: Quat = [0, 0, 0, 1];
const DEG = Math.PI / 180;

export function qmul(a: Quat, b: Quat): Quat {
  return [
    a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
    a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
    a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
    a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
  ];
}

export function qconj(q: Quat): Quat {
  return [-q[0], -q[1], -q[2], q[3]];
}

export function qnormalize(q: Quat): Quat {
  const n = Math.hypot(q[0], q[1], q[2], q[3]) || 1;
  return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
}

export function qrot(q: Quat, v: Vec3): Vec3 {
  const r = qmul(qmul(q, [v[0], v[1], v[2], 0]), qconj(q));
  return [r[0], r[1], r[2]];
}

export function qaxis(axis: Vec3, angle: number): Quat {
  const s = Math.sin(angle / 2);
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
}

/** Euler degrees about fixed x, then y, then z (`R = Rz · Ry · Rx`), as the file formats use. */
export function eulerDeg(d: Vec3): Quat {
  return qnormalize(
    qmul(qmul(qaxis([0, 0, 1], d[2] * DEG), qaxis([0, 1, 0], d[1] * DEG)), qaxis([1, 0, 0], d[0] * DEG)),
  );
}

/** The rotation whose joint angles (2·asin of the quaternion's x, y, z) are `a` (radians). */
export function rotationFromJointAngles(a: Vec3): Quat {
  const s = a.map((x) => Math.sin(0.5 * x)) as Vec3;
  const sum = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
  if (sum > 1) {
    const k = 1 / Math.sqrt(sum);
    return [s[0] * k, s[1] * k, s[2] * k, 0];
  }
  return [s[0], s[1], s[2], Math.sqrt(1 - sum)];
}

/** Rotation of an orthonormal basis given by its columns. */
export function quatFromBasis(x: Vec3, y: Vec3, z: Vec3): Quat {
  const [m00, m10, m20] = x;
  const [m01, m11, m21] = y;
  const [m02, m12, m22] = z;
  const tr = m00 + m11 + m22;
  let q: Quat;
  if (tr > 0) {
    const s = Math.sqrt(tr + 1) * 2;
    q = [(m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s, 0.25 * s];
  } else if (m00 > m11 && m00 > m22) {
    const s = Math.sqrt(1 + m00 - m11 - m22) * 2;
    q = [0.25 * s, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s];
  } else if (m11 > m22) {
    const s = Math.sqrt(1 + m11 - m00 - m22) * 2;
    q = [(m01 + m10) / s, 0.25 * s, (m12 + m21) / s, (m02 - m20) / s];
  } else {
    const s = Math.sqrt(1 + m22 - m00 - m11) * 2;
    q = [(m02 + m20) / s, (m12 + m21) / s, 0.25 * s, (m10 - m01) / s];
  }
  return qnormalize(q);
}

const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const scale = (a: Vec3, k: number): Vec3 => [a[0] * k, a[1] * k, a[2] * k];
const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const len = (a: Vec3): number => Math.hypot(a[0], a[1], a[2]);

/** The joint basis: x along `axis`, y the part of the hint perpendicular to it (as `rot::basis_from_axes`). */
export function basisFromAxes(axis: Vec3, secondary?: Vec3): Quat {
  const l = len(axis);
  if (!(l > 0)) throw new Error('joint axis is zero');
  const x = scale(axis, 1 / l);
  const hint: Vec3 = secondary ?? (Math.abs(x[1]) < 0.9 ? [0, 1, 0] : [0, 0, 1]);
  const yRaw = sub(hint, scale(x, dot(x, hint)));
  if (len(yRaw) < 0.05 * len(hint)) throw new Error('secondary axis is (nearly) parallel to the axis');
  const y = scale(yRaw, 1 / len(yRaw));
  return quatFromBasis(x, y, cross(x, y));
}

export function pmul(a: Pose, b: Pose): Pose {
  return { p: add(a.p, qrot(a.q, b.p)), q: qnormalize(qmul(a.q, b.q)) };
}

export function pinv(a: Pose): Pose {
  const q = qconj(a.q);
  return { p: scale(qrot(q, a.p), -1), q };
}

/** Shapes as sim-wasm builds their colliders. */
export type PlanShape =
  | { kind: 'box'; half: Vec3 }
  | { kind: 'capsule'; halfHeight: number; radius: number }
  | { kind: 'sphere'; radius: number };

export interface PlanPart {
  name: string;
  shape: PlanShape;
  density: number;
  friction: number;
}

export interface PlanJoint {
  name: string;
  parent: number;
  child: number;
  hinge: boolean;
  frame1: Pose;
  frame2: Pose;
  /** Radians per axis; locked axes [0, 0]. */
  limits: [[number, number], [number, number], [number, number]];
  rest: Vec3;
  stiffness: number;
  damping: number;
  maxTorque: number;
  /** rad/s at output 1. */
  maxSpeed: number;
}

export interface BodyPlan {
  parts: PlanPart[];
  joints: PlanJoint[];
  /** Joint indices, every parent placed before its children. */
  order: number[];
  selfCollision: boolean;
}

type Json = Record<string, unknown>;
const obj = (v: unknown, at: string): Json => {
  if (typeof v !== 'object' || v === null || Array.isArray(v)) throw new Error(`${at}: expected an object`);
  return v as Json;
};
const num = (v: unknown, at: string, fallback?: number): number => {
  if (v === undefined && fallback !== undefined) return fallback;
  if (typeof v !== 'number' || !Number.isFinite(v)) throw new Error(`${at}: expected a number`);
  return v;
};
const vec = (v: unknown, at: string, fallback?: Vec3): Vec3 => {
  if (v === undefined && fallback) return fallback;
  if (!Array.isArray(v) || v.length !== 3) throw new Error(`${at}: expected [x, y, z]`);
  return [num(v[0], `${at}[0]`), num(v[1], `${at}[1]`), num(v[2], `${at}[2]`)];
};

/** Default part density (kg/m³) and friction of the creature format. */
const DEFAULT_DENSITY = 1000;
const DEFAULT_FRICTION = 0.9;
const DEFAULT_LIMIT_DEG = 45;

/** Resolves a creature file (already validated by the Rust loader in the real app). */
export function buildBodyPlan(creatureJson: string): BodyPlan {
  const c = obj(JSON.parse(creatureJson), 'creature');
  const motor = obj(c.motor, 'motor');
  const partsRaw = c.parts;
  const jointsRaw = c.joints;
  if (!Array.isArray(partsRaw) || !Array.isArray(jointsRaw))
    throw new Error('creature: parts and joints must be lists');
  const parts: PlanPart[] = partsRaw.map((pr: unknown, i: number) => {
    const p = obj(pr, `parts[${i}]`);
    const s = obj(p.shape, `parts[${i}].shape`);
    let shape: PlanShape;
    if (s.type === 'box') {
      const size = vec(s.size, `parts[${i}].shape.size`);
      shape = { kind: 'box', half: scale(size, 0.5) };
    } else if (s.type === 'capsule') {
      const r = num(s.radius, `parts[${i}].shape.radius`);
      shape = {
        kind: 'capsule',
        radius: r,
        halfHeight: Math.max(0, 0.5 * num(s.length, `parts[${i}].shape.length`) - r),
      };
    } else if (s.type === 'sphere') {
      shape = { kind: 'sphere', radius: num(s.radius, `parts[${i}].shape.radius`) };
    } else throw new Error(`parts[${i}].shape.type: unknown shape`);
    return {
      name: String(p.name),
      shape,
      density: num(p.density, `parts[${i}].density`, DEFAULT_DENSITY),
      friction: num(p.friction, `parts[${i}].friction`, DEFAULT_FRICTION),
    };
  });
  const index = (name: unknown, at: string): number => {
    const i = parts.findIndex((p) => p.name === name);
    if (i < 0) throw new Error(`${at}: no part is named ${JSON.stringify(name)}`);
    return i;
  };
  const joints: PlanJoint[] = jointsRaw.map((jr: unknown, j: number) => {
    const jd = obj(jr, `joints[${j}]`);
    const at = `joints[${j}]`;
    const hinge = jd.type === 'hinge';
    if (!hinge && jd.type !== 'ball') throw new Error(`${at}.type: expected hinge or ball`);
    const basis = basisFromAxes(
      vec(jd.axis, `${at}.axis`),
      jd.secondary_axis === undefined ? undefined : vec(jd.secondary_axis, `${at}.secondary_axis`),
    );
    const childRot = eulerDeg(vec(jd.child_rotation_deg, `${at}.child_rotation_deg`, [0, 0, 0]));
    const limitsDeg = (jd.limits_deg ?? {}) as Json;
    const restDeg = (jd.rest_deg ?? {}) as Json;
    const axes = ['x', 'y', 'z'] as const;
    const limits = axes.map((a, i) => {
      if (hinge && i > 0) return [0, 0] as [number, number];
      const l = limitsDeg[a];
      const pair = Array.isArray(l)
        ? [num(l[0], `${at}.limits_deg.${a}[0]`), num(l[1], `${at}.limits_deg.${a}[1]`)]
        : [-DEFAULT_LIMIT_DEG, DEFAULT_LIMIT_DEG];
      return [(pair[0] as number) * DEG, (pair[1] as number) * DEG] as [number, number];
    }) as PlanJoint['limits'];
    const rest = axes.map((a, i) => (hinge && i > 0 ? 0 : num(restDeg[a], `${at}.rest_deg.${a}`, 0) * DEG)) as Vec3;
    const m = jd.motor === undefined ? motor : obj(jd.motor, `${at}.motor`);
    return {
      name: String(jd.name),
      parent: index(jd.parent, `${at}.parent`),
      child: index(jd.child, `${at}.child`),
      hinge,
      frame1: { p: vec(jd.parent_anchor, `${at}.parent_anchor`), q: basis },
      frame2: { p: vec(jd.child_anchor, `${at}.child_anchor`), q: qnormalize(qmul(qconj(childRot), basis)) },
      limits,
      rest,
      stiffness: num(m.stiffness, `${at}.motor.stiffness`),
      damping: num(m.damping, `${at}.motor.damping`),
      maxTorque: num(m.max_torque, `${at}.motor.max_torque`),
      maxSpeed: num(m.max_speed_deg, `${at}.motor.max_speed_deg`) * DEG,
    };
  });
  const placed = parts.map((_, i) => i === 0);
  const order: number[] = [];
  while (order.length < joints.length) {
    const before = order.length;
    joints.forEach((jp, j) => {
      if (placed[jp.parent] && !placed[jp.child]) {
        placed[jp.child] = true;
        order.push(j);
      }
    });
    if (order.length === before) throw new Error('joints do not form a tree rooted at the first part');
  }
  return { parts, joints, order, selfCollision: c.self_collision !== 'none' };
}

/** Part poses in the creature frame for joint angles (radians per joint), root at the origin. */
export function posesFor(plan: BodyPlan, angles: readonly Vec3[]): Pose[] {
  const out: Pose[] = plan.parts.map(() => ({ p: [0, 0, 0], q: IDENTITY }));
  for (const j of plan.order) {
    const jp = plan.joints[j] as PlanJoint;
    const a = angles[j] ?? [0, 0, 0];
    const parent = out[jp.parent] as Pose;
    out[jp.child] = pmul(
      pmul(pmul(parent, jp.frame1), { p: [0, 0, 0], q: rotationFromJointAngles(a) }),
      pinv(jp.frame2),
    );
  }
  return out;
}

/** Lowest world y of all parts at these poses. */
export function lowestY(plan: BodyPlan, poses: readonly Pose[]): number {
  let low = Infinity;
  plan.parts.forEach((part, i) => {
    const pose = poses[i] as Pose;
    const c = pose.p;
    const s = part.shape;
    let y: number;
    if (s.kind === 'sphere') y = c[1] - s.radius;
    else if (s.kind === 'capsule') y = c[1] - Math.abs(qrot(pose.q, [0, 1, 0])[1] * s.halfHeight) - s.radius;
    else {
      const ext =
        Math.abs(qrot(pose.q, [1, 0, 0])[1]) * s.half[0] +
        Math.abs(qrot(pose.q, [0, 1, 0])[1]) * s.half[1] +
        Math.abs(qrot(pose.q, [0, 0, 1])[1]) * s.half[2];
      y = c[1] - ext;
    }
    low = Math.min(low, y);
  });
  return low;
}

/** Gap (m) left under the creature's lowest point when placed (sim-wasm's SPAWN_CLEARANCE_M). */
export const SPAWN_CLEARANCE_M = 0.005;

/** Part poses in the world at the rest pose, the lowest point just above y = 0 at (x, z), turned by `yawDeg`. */
export function restPlacement(plan: BodyPlan, x: number, z: number, yawDeg: number): Pose[] {
  const local = posesFor(
    plan,
    plan.joints.map((j) => j.rest),
  );
  const lowest = lowestY(plan, local);
  const placement: Pose = { p: [x, -lowest + SPAWN_CLEARANCE_M, z], q: qaxis([0, 1, 0], yawDeg * DEG) };
  return local.map((p) => pmul(placement, p));
}

/** The minimal-arc rotation taking unit `from` to unit `to` (what Rapier uses to build a frame from an axis). */
export function rotationArc(from: Vec3, to: Vec3): Quat {
  const d = dot(from, to);
  if (d < -0.999999) throw new Error('antiparallel axes');
  const c = cross(from, to);
  return qnormalize([c[0], c[1], c[2], 1 + d]);
}

/** The angle (radians) of a rotation known to be about x, in the joint-angle convention. */
export function angleAboutX(q: Quat): number {
  const w = q[3] < 0 ? -q[3] : q[3];
  const x = q[3] < 0 ? -q[0] : q[0];
  return 2 * Math.atan2(x, w);
}

/**
 * How a hinge maps onto a Rapier.js revolute joint built from its two local
 * axes (`JointData.revoluteWithAxes`), whose zero angle Rapier derives from
 * the axes alone: the axis sign to use (chosen so neither axis is opposite
 * +x, where the derived frame is ambiguous) and the offset between Rapier's
 * angle and ours: `rapier = offset + sign · ours`.
 */
export function hingeMapping(jp: PlanJoint): { sign: 1 | -1; axis1: Vec3; axis2: Vec3; offset: number } {
  const a1 = qrot(jp.frame1.q, [1, 0, 0]);
  const a2 = qrot(jp.frame2.q, [1, 0, 0]);
  const flipY: Quat = [0, 1, 0, 0];
  for (const sign of [1, -1] as const) {
    const s1 = scale(a1, sign);
    const s2 = scale(a2, sign);
    if (s1[0] < -0.999 || s2[0] < -0.999) continue;
    // Our frames with the x axis flipped when sign = -1 (a half turn about y negates the angle).
    const f1 = sign === 1 ? jp.frame1.q : qmul(jp.frame1.q, flipY);
    const f2 = sign === 1 ? jp.frame2.q : qmul(jp.frame2.q, flipY);
    const alpha = angleAboutX(qmul(qconj(rotationArc([1, 0, 0], s1)), f1));
    const beta = angleAboutX(qmul(qconj(f2), rotationArc([1, 0, 0], s2)));
    return { sign, axis1: s1, axis2: s2, offset: alpha + beta };
  }
  throw new Error(`joint ${jp.name}: its two axes cannot be expressed as one Rapier.js revolute joint`);
}
