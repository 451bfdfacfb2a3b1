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

/** Loads GLB bytes with three.js's GLTFLoader. */
export function loadGlb(bytes) {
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
 * Largest position (mm) and rotation (°) error of the loaded clip against
 * the recorded poses (7 floats per part per frame: position, quaternion
 * x y z w), sampled at every `stride`-th frame; part i is node i.
 */
export async function poseErrors(gltf, poses, parts, dt, stride) {
  const nodes = await Promise.all(Array.from({ length: parts }, (_, i) => gltf.parser.getDependency('node', i)));
  const clip = gltf.animations[0];
  if (!clip) throw new Error('no animation clip');
  const mixer = new THREE.AnimationMixer(gltf.scene);
  mixer.clipAction(clip).play();
  const frames = poses.length / (parts * 7);
  let mm = 0;
  let deg = 0;
  let samples = 0;
  const p = new THREE.Vector3();
  const q = new THREE.Quaternion();
  const want = new THREE.Quaternion();
  for (let f = 0; f < frames; f += stride) {
    mixer.setTime(Math.min(f * dt, clip.duration));
    gltf.scene.updateMatrixWorld(true);
    nodes.forEach((node, i) => {
      const o = (f * parts + i) * 7;
      node.getWorldPosition(p);
      node.getWorldQuaternion(q);
      mm = Math.max(mm, 1000 * Math.hypot(p.x - poses[o], p.y - poses[o + 1], p.z - poses[o + 2]));
      want.set(poses[o + 3], poses[o + 4], poses[o + 5], poses[o + 6]).normalize();
      deg = Math.max(deg, THREE.MathUtils.radToDeg(rotationAngle(q, want)));
      samples += 1;
    });
  }
  return { mm, deg, samples };
}
