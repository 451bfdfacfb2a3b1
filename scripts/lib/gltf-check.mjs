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
 * Poses `root` at clip time `t` (s) exactly as a player shows the frame at
 * `t`, the clip's end included: the action plays ONCE and clamps, and is
 * reset before every sample. A repeating action (three.js's default) wraps
 * `t = duration` back to the first key, so an episode's last frame would be
 * compared with its first pose (issue 20: 2,470.9 mm on a walker). Returns
 * the action (made once per mixer and clip).
 */
export function poseAt(mixer, clip, t) {
  const action = mixer.clipAction(clip);
  action.setLoop(THREE.LoopOnce, 1);
  action.clampWhenFinished = true;
  action.reset().play();
  mixer.setTime(t);
  return action;
}

/**
 * Plays `clip` on `root` (a loaded model's scene) at every `stride`-th of
 * `frames` frames and returns the largest position (mm) and rotation (°)
 * error of `targets`: each a node, the factor its world position is read
 * in metres (`scale`), and `expect(f)`, where it should be at frame f (`p`
 * [x, y, z] in metres, `q` [x, y, z, w]). The one sampling loop behind
 * every check; frame f is clip time f·dt (`poseAt`, never wrapped).
 */
export function clipErrors(root, clip, frames, dt, stride, targets) {
  const mixer = new THREE.AnimationMixer(root);
  let mm = 0;
  let deg = 0;
  let samples = 0;
  const p = new THREE.Vector3();
  const q = new THREE.Quaternion();
  const want = new THREE.Quaternion();
  for (let f = 0; f < frames; f += stride) {
    poseAt(mixer, clip, f * dt);
    root.updateMatrixWorld(true);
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
  mixer.stopAllAction();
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
  return clipErrors(gltf.scene, clip, poses.length / (parts * 7), dt, stride, targets);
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
  const inv = [
    -src.transform.rotation[0],
    -src.transform.rotation[1],
    -src.transform.rotation[2],
    src.transform.rotation[3],
  ];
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
      const pc = [
        poses[o] + rp[0] - src.transform.translation[0],
        poses[o + 1] + rp[1] - src.transform.translation[1],
        poses[o + 2] + rp[2] - src.transform.translation[2],
      ];
      return { p: quatRotate(inv, pc), q: quatMul(inv, quatMul(pq, off.rotation)) };
    },
  }));
  const { deg, mm, samples } = clipErrors(gltf.scene, clip, poses.length / (parts * 7), dt, stride, targets);
  return { deg, mm, samples, bones: followed.length };
}

/**
 * The nodes of every skin of the loaded model (each joint once, node order):
 * `{ index, name, node }` with `name` the glTF node's own name (Blender names
 * its bones so) and `node` three.js's object.
 */
export async function skinJoints(gltf) {
  const json = gltf.parser.json;
  const seen = new Set();
  for (const skin of json.skins ?? []) for (const j of skin.joints) seen.add(j);
  const out = [];
  for (const index of [...seen].sort((a, b) => a - b)) {
    out.push({
      index,
      name: json.nodes[index].name ?? `node${index}`,
      node: await gltf.parser.getDependency('node', index),
    });
  }
  return out;
}

/**
 * Every joint's world position (file units) with `clip` posed at each of
 * `times` (s, `poseAt`: the end is the last key), as `{ name: [x, y, z] }`
 * per time. `clip` null: the rest pose.
 */
export function jointWorlds(gltf, joints, clip, times) {
  const mixer = new THREE.AnimationMixer(gltf.scene);
  const p = new THREE.Vector3();
  const out = [];
  for (const t of times) {
    if (clip) poseAt(mixer, clip, t);
    gltf.scene.updateMatrixWorld(true);
    const at = {};
    for (const { name, node } of joints) at[name] = node.getWorldPosition(p).toArray();
    out.push(at);
  }
  mixer.stopAllAction();
  return out;
}

/**
 * The largest change of a bone's length (the distance from its joint to
 * its parent joint, file units) over `frames` (`jointWorlds` output) from
 * its length at rest (`rest`, one `jointWorlds` frame). Bones whose node is
 * in `moved` (the root bones a clip translates: root motion) are left out.
 */
export function boneLengthChange(gltf, joints, rest, frames, moved = new Set()) {
  const json = gltf.parser.json;
  const parentOf = new Map();
  (json.nodes ?? []).forEach((n, i) => (n.children ?? []).forEach((c) => parentOf.set(c, i)));
  const byIndex = new Map(joints.map((j) => [j.index, j.name]));
  const d = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  let worst = 0;
  for (const { index, name } of joints) {
    const parent = byIndex.get(parentOf.get(index));
    if (parent === undefined || moved.has(index)) continue;
    const length = d(rest[name], rest[parent]);
    for (const f of frames) worst = Math.max(worst, Math.abs(d(f[name], f[parent]) - length));
  }
  return worst;
}

/**
 * The recording a clip holds (frames × parts × 7): frames `start..=start +
 * period` of a loop (`loop` null: all), and in place, the root part's
 * horizontal travel from the first frame taken off every part. As the
 * exporter cuts it (its report gives `loop`), re-derived for the check.
 */
export function shapedRecording(poses, parts, root, loop, inPlace) {
  const per = parts * 7;
  const cut = loop ? poses.slice(loop.start * per, (loop.start + loop.period + 1) * per) : poses.slice();
  if (!inPlace) return cut;
  const frames = cut.length / per;
  const x0 = cut[root * 7];
  const z0 = cut[root * 7 + 2];
  const out = cut.slice();
  for (let f = 0; f < frames; f += 1) {
    const dx = cut[f * per + root * 7] - x0;
    const dz = cut[f * per + root * 7 + 2] - z0;
    for (let k = 0; k < parts; k += 1) {
      out[f * per + k * 7] = cut[f * per + k * 7] - dx;
      out[f * per + k * 7 + 2] = cut[f * per + k * 7 + 2] - dz;
    }
  }
  return out;
}

/** The nodes `clipName`'s channels translate (glTF JSON of a loaded model). */
export function translatedNodes(gltf, clipName) {
  const clip = (gltf.parser.json.animations ?? []).find((a, i) => (a.name || `animation_${i}`) === clipName);
  return new Set((clip?.channels ?? []).filter((c) => c.target.path === 'translation').map((c) => c.target.node));
}

/** The creature's root part: the first part no joint attaches. */
export function rootPart(creature) {
  const children = new Set((creature.joints ?? []).map((j) => j.child));
  const i = creature.parts.findIndex((p) => !children.has(p.name));
  return Math.max(0, i);
}

/**
 * How far a looping clip's last pose is from its first, relative to the
 * root bone `root` (three.js object): every node of `nodes`' position in
 * the root's frame (mm, file units × `scale` m) and rotation relative to
 * the root's (°), and the root's height and tilt (its turn less any turn
 * about the vertical: heading and horizontal travel are what a loop
 * carries on).
 */
export function loopClosure(gltf, clip, root, nodes, scale) {
  const mixer = new THREE.AnimationMixer(gltf.scene);
  const pose = (t) => {
    poseAt(mixer, clip, t);
    gltf.scene.updateMatrixWorld(true);
    const rp = root.getWorldPosition(new THREE.Vector3());
    const rq = root.getWorldQuaternion(new THREE.Quaternion());
    const inv = rq.clone().invert();
    return {
      rp,
      rq,
      rel: nodes.map((n) => ({
        p: n.getWorldPosition(new THREE.Vector3()).sub(rp).applyQuaternion(inv),
        q: inv.clone().multiply(n.getWorldQuaternion(new THREE.Quaternion())),
      })),
    };
  };
  const a = pose(0);
  const b = pose(clip.duration);
  mixer.stopAllAction();
  let mm = Math.abs(a.rp.y - b.rp.y) * scale * 1000;
  // The root's tilt: its turn from a to b less any turn about the vertical.
  const up = new THREE.Vector3(0, 1, 0);
  const turned = up.clone().applyQuaternion(b.rq.clone().multiply(a.rq.clone().invert()));
  let deg = (turned.angleTo(up) * 180) / Math.PI;
  a.rel.forEach((r, i) => {
    mm = Math.max(mm, r.p.distanceTo(b.rel[i].p) * scale * 1000);
    deg = Math.max(deg, (rotationAngle(r.q, b.rel[i].q) * 180) / Math.PI);
  });
  return { mm, deg };
}

/**
 * How far the physics' joints drift, as a rig with fixed bone lengths sees
 * it (m): for every followed bone, how far its body puts it (`part ·
 * offset`, from the replay `poses`) from where its nearest followed
 * ancestor's body and the rest offset between the two bones put it, at
 * worst over the recording, summed down its chain; the largest sum. A clip
 * that keeps rest lengths and the bodies' rotations cannot follow the
 * bodies closer than this. `gltf`: the model freshly loaded (at rest).
 */
export async function jointDrift(gltf, poses, creature) {
  gltf.scene.updateMatrixWorld(true);
  const parts = creature.parts.length;
  const frames = poses.length / (parts * 7);
  const src = creature.source;
  const inv = [
    -src.transform.rotation[0],
    -src.transform.rotation[1],
    -src.transform.rotation[2],
    src.transform.rotation[3],
  ];
  const at = (f, i) => {
    const o = (f * parts + i) * 7;
    const q = [poses[o + 3], poses[o + 4], poses[o + 5], poses[o + 6]];
    const off = creature.parts[i].bone.offset;
    const r = quatRotate(q, off.translation);
    const p = quatRotate(
      inv,
      [0, 1, 2].map((k) => poses[o + k] + r[k] - src.transform.translation[k]),
    ).map((x) => x / src.unit_scale);
    return { p, q: quatMul(inv, quatMul(q, off.rotation)) };
  };
  const nodes = await Promise.all(
    creature.parts.map((p) => (p.bone ? gltf.parser.getDependency('node', p.bone.node) : null)),
  );
  const drift = new Map();
  const chain = (i) => {
    if (drift.has(i)) return drift.get(i);
    let a = -1;
    for (let up = nodes[i].parent; up && a < 0; up = up.parent) a = nodes.indexOf(up);
    let d = 0;
    if (a >= 0) {
      // The rest offset from bone a to bone i, in a's world frame at rest.
      const rest = nodes[i].getWorldPosition(new THREE.Vector3()).sub(nodes[a].getWorldPosition(new THREE.Vector3()));
      const local = rest.applyQuaternion(nodes[a].getWorldQuaternion(new THREE.Quaternion()).invert()).toArray();
      let worst = 0;
      for (let f = 0; f < frames; f += 1) {
        const [b, c] = [at(f, i), at(f, a)];
        const want = quatRotate(c.q, local);
        worst = Math.max(
          worst,
          Math.hypot(b.p[0] - c.p[0] - want[0], b.p[1] - c.p[1] - want[1], b.p[2] - c.p[2] - want[2]),
        );
      }
      d = worst * src.unit_scale + chain(a);
    }
    drift.set(i, d);
    return d;
  };
  let most = 0;
  creature.parts.forEach((p, i) => {
    if (p.bone) most = Math.max(most, chain(i));
  });
  return most;
}

/** The largest distance between two skin joints at rest (file units; `gltf` freshly loaded): the body's size. */
export async function restSpan(gltf) {
  const rest = Object.values(jointWorlds(gltf, await skinJoints(gltf), null, [0])[0]);
  let span = 0;
  for (const a of rest) for (const b of rest) span = Math.max(span, Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
  return span;
}
