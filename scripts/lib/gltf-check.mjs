// Checks of an exported animation (issue 9 §4), shared by the tests
// (tests/gltf-export.test.ts) and `npm run bench:share`: the Khronos
// validator's verdict, and how far three.js's GLTFLoader + AnimationMixer
// playing the clip back stray from the recorded replay.

import { validateBytes } from 'gltf-validator';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

/** The Khronos validator's errors for a GLB (severity 0 messages) and its error count. */
export async function validatorErrors(bytes) {
  const report = await validateBytes(bytes, { maxIssues: 50 });
  return { errors: report.issues.messages.filter((m) => m.severity === 0), count: report.issues.numErrors };
}

/**
 * Loads GLB bytes with three.js's GLTFLoader. In Node there is no `self`
 * (GLTFLoader reads `self.URL` for embedded images) and no image decoder:
 * `self` is pointed at the global object so a model with textures still
 * loads, its textures left out (GLTFLoader says so on the console).
 */
export function loadGlb(bytes) {
  globalThis.self ??= globalThis;
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  return new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));
}

/**
 * The rotation angle (radians) between two unit quaternions: with b in a's
 * hemisphere, |a−b| = 2·sin(θ/4) and |a+b| = 2·cos(θ/4), so θ =
 * 4·atan2(|a−b|, |a+b|). Unlike three.js's `angleTo` (2·acos of the dot
 * product) it stays exact for the small angles a tolerance check compares,
 * where acos turns float32 rounding into hundredths of a degree.
 */
export function rotationAngle(a, b) {
  const s = a.dot(b) < 0 ? -1 : 1;
  const d = Math.hypot(a.x - s * b.x, a.y - s * b.y, a.z - s * b.z, a.w - s * b.w);
  const m = Math.hypot(a.x + s * b.x, a.y + s * b.y, a.z + s * b.z, a.w + s * b.w);
  return 4 * Math.atan2(d, m);
}

/**
 * Plays `clip` on the loaded model at every `stride`-th of `frames` frames
 * and returns the largest position (mm) and rotation (°) error of
 * `targets`: each a node, the factor its world position is read in metres
 * (`scale`), and `expect(f)`, where it should be at frame f (`p` [x, y, z]
 * in metres, `q` [x, y, z, w]). The one sampling loop behind both checks.
 */
function clipErrors(gltf, clip, frames, dt, stride, targets) {
  const mixer = new THREE.AnimationMixer(gltf.scene);
  mixer.clipAction(clip).play();
  let mm = 0;
  let deg = 0;
  let samples = 0;
  const p = new THREE.Vector3();
  const q = new THREE.Quaternion();
  const want = new THREE.Quaternion();
  for (let f = 0; f < frames; f += stride) {
    mixer.setTime(Math.min(f * dt, clip.duration));
    gltf.scene.updateMatrixWorld(true);
    for (const { node, scale, expect } of targets) {
      const e = expect(f);
      node.getWorldPosition(p);
      node.getWorldQuaternion(q);
      mm = Math.max(mm, 1000 * Math.hypot(p.x * scale - e.p[0], p.y * scale - e.p[1], p.z * scale - e.p[2]));
      want.set(e.q[0], e.q[1], e.q[2], e.q[3]).normalize();
      deg = Math.max(deg, THREE.MathUtils.radToDeg(rotationAngle(q, want)));
      samples += 1;
    }
  }
  return { mm, deg, samples };
}

/**
 * Largest position (mm) and rotation (°) error of the loaded clip against
 * the recorded poses (7 floats per part per frame: position, quaternion
 * x y z w), sampled at every `stride`-th frame; part i is node i.
 */
export async function poseErrors(gltf, poses, parts, dt, stride) {
  const nodes = await Promise.all(Array.from({ length: parts }, (_, i) => gltf.parser.getDependency('node', i)));
  const clip = gltf.animations[0];
  if (!clip) throw new Error('no animation clip');
  const targets = nodes.map((node, i) => ({
    node,
    scale: 1,
    expect(f) {
      const o = (f * parts + i) * 7;
      return { p: [poses[o], poses[o + 1], poses[o + 2]], q: [poses[o + 3], poses[o + 4], poses[o + 5], poses[o + 6]] };
    },
  }));
  return clipErrors(gltf, clip, poses.length / (parts * 7), dt, stride, targets);
}

/** Hamilton product of quaternions given as [x, y, z, w]. */
function quatMul(a, b) {
  return [
    a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
    a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
    a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
    a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
  ];
}

/** Rotates the vector v by the unit quaternion q ([x, y, z, w]). */
function quatRotate(q, v) {
  const p = quatMul(quatMul(q, [v[0], v[1], v[2], 0]), [-q[0], -q[1], -q[2], q[3]]);
  return [p[0], p[1], p[2]];
}

/**
 * For a clip exported on an imported creature's original rig: the largest
 * error of every followed bone's WORLD rotation (°) and position (mm,
 * in metres after the unit scale) in the loaded model, played with the clip
 * named `clipName` at every `stride`-th recorded frame, against the replay's
 * body pose times the bone's bind offset mapped into file space through the
 * creature's `source` (`p = R·(s·p_file) + t`). `creature` is the parsed
 * creature file; part i of the replay is `creature.parts[i]`.
 */
export async function rigErrors(gltf, poses, creature, dt, stride, clipName) {
  const parts = creature.parts.length;
  const clip = gltf.animations.find((a) => a.name === clipName);
  if (!clip) throw new Error(`no animation clip named ${clipName}`);
  const src = creature.source;
  const inv = [-src.transform.rotation[0], -src.transform.rotation[1], -src.transform.rotation[2], src.transform.rotation[3]];
  const followed = [];
  for (let i = 0; i < parts; i += 1) {
    const bone = creature.parts[i].bone;
    if (bone) followed.push({ part: i, bone, node: await gltf.parser.getDependency('node', bone.node) });
  }
  const targets = followed.map(({ part, bone, node }) => ({
    node,
    scale: src.unit_scale,
    expect(f) {
      const o = (f * parts + part) * 7;
      const pq = [poses[o + 3], poses[o + 4], poses[o + 5], poses[o + 6]];
      const off = bone.offset;
      const rp = quatRotate(pq, off.translation);
      const pc = [poses[o] + rp[0] - src.transform.translation[0], poses[o + 1] + rp[1] - src.transform.translation[1], poses[o + 2] + rp[2] - src.transform.translation[2]];
      return { p: quatRotate(inv, pc), q: quatMul(inv, quatMul(pq, off.rotation)) };
    },
  }));
  const { deg, mm, samples } = clipErrors(gltf, clip, poses.length / (parts * 7), dt, stride, targets);
  return { deg, mm, samples, bones: followed.length };
}
