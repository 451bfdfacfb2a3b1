/**
 * What the 3D view's probes compute (protocol/render-probes.ts), for the
 * browser tests: screen positions of drawn creatures, and an imported
 * creature's bodies against its skinned mesh. Called only behind
 * `__TEST_BUILD__` (web/vite.config.ts), so the production bundle drops
 * this module: it neither searches a model's vertices nor reads skeletons
 * back.
 */
import * as THREE from 'three';
import { POSE_FLOATS } from '../creature/farm-layout';
import type { SkinProbePart } from '../protocol/render';

/** A probe vertex must be moved by its bone with at least this weight (0–1). */
const PROBE_MIN_WEIGHT = 0.9;

/** Per part: a vertex its bone moves alone (an index into the skinned meshes, and the vertex). */
export interface ProbeVertex {
  mesh: number;
  vertex: number;
}

/** Screen positions (CSS px) of the first part of the first `n` of `creatures`, each shifted by its grid offset. */
export function screenPoints(
  camera: THREE.Camera,
  poses: Float32Array,
  offsets: Float32Array,
  view: { creatures: number; parts: number; cssWidth: number; cssHeight: number },
  n: number,
): Array<[number, number]> {
  const out: Array<[number, number]> = [];
  const v = new THREE.Vector3();
  for (let i = 0; i < Math.min(n, view.creatures); i += 1) {
    const o = i * view.parts * POSE_FLOATS;
    if (o + 2 >= poses.length) break;
    v.set(
      (poses[o] as number) + (offsets[2 * i] ?? 0),
      poses[o + 1] as number,
      (poses[o + 2] as number) + (offsets[2 * i + 1] ?? 0),
    );
    v.project(camera);
    out.push([((v.x + 1) / 2) * view.cssWidth, ((1 - v.y) / 2) * view.cssHeight]);
  }
  return out;
}

/** Per part, a vertex of some skinned mesh (`skinnedIndex` into `nodes`) its bone moves with weight ≥ PROBE_MIN_WEIGHT. */
export function findProbeVertices(
  nodes: THREE.Object3D[],
  skinnedIndex: number[],
  boneIndex: Array<number | null>,
): Array<ProbeVertex | null> {
  return boneIndex.map((bi) => {
    if (bi === null) return null;
    const bone = nodes[bi];
    for (const [m, ni] of skinnedIndex.entries()) {
      const mesh = nodes[ni] as THREE.SkinnedMesh;
      const j = mesh.skeleton.bones.indexOf(bone as THREE.Bone);
      const idx = mesh.geometry.getAttribute('skinIndex');
      const w = mesh.geometry.getAttribute('skinWeight');
      if (j < 0 || !idx || !w) continue;
      for (let v = 0; v < idx.count; v += 1) {
        for (let c = 0; c < 4; c += 1) {
          if (idx.getComponent(v, c) === j && w.getComponent(v, c) >= PROBE_MIN_WEIGHT) return { mesh: m, vertex: v };
        }
      }
    }
    return null;
  });
}

/**
 * One creature copy's bodies (as drawn: the first creature's poses shifted
 * by (ox, 0, oz)) against its bones' world poses and one skinned vertex per
 * bone, as three.js skins them now.
 */
export function probeSkin(
  copy: { root: THREE.Object3D; nodes: THREE.Object3D[] },
  rig: {
    boneIndex: Array<number | null>;
    skinnedIndex: number[];
    probeVertices: Array<ProbeVertex | null>;
    partCount: number;
  },
  poses: Float32Array,
  ox: number,
  oz: number,
): SkinProbePart[] {
  copy.root.updateMatrixWorld(true);
  const p = new THREE.Vector3();
  const q = new THREE.Quaternion();
  const s = new THREE.Vector3();
  return Array.from({ length: rig.partCount }, (_, k): SkinProbePart => {
    const o = k * POSE_FLOATS;
    const body = Array.from(poses.subarray(o, o + POSE_FLOATS));
    body[0] = (body[0] as number) + ox;
    body[2] = (body[2] as number) + oz;
    const bi = rig.boneIndex[k];
    let bone: number[] | null = null;
    if (bi !== null && bi !== undefined) {
      (copy.nodes[bi] as THREE.Object3D).matrixWorld.decompose(p, q, s);
      bone = [p.x, p.y, p.z, q.x, q.y, q.z, q.w];
    }
    const pv = rig.probeVertices[k];
    let vertex: number[] | null = null;
    if (pv) {
      const mesh = copy.nodes[rig.skinnedIndex[pv.mesh] as number] as THREE.SkinnedMesh;
      mesh.getVertexPosition(pv.vertex, p).applyMatrix4(mesh.matrixWorld);
      vertex = [p.x, p.y, p.z];
    }
    return { body, bone, vertex };
  });
}
