/**
 * Animation export, checked rather than assumed (issue 9 §4): against the
 * WASM build in Node, a quadbot-stand run of two small generations exports
 * its champion with `exportAnimation`; the Khronos validator (npm
 * `gltf-validator`) must report 0 errors, and three.js's GLTFLoader must load
 * it back with every part's pose, sampled through an AnimationMixer at the
 * recorded frames, within 1 mm + the reduction tolerance of the recorded
 * replay (`recordChampion()`) and its rotation within 0.5° + the tolerance.
 * Needs the WASM build (`npm run build:wasm`).
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { validateBytes } from 'gltf-validator';
import * as THREE from 'three';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { beforeAll, describe, expect, it } from 'vitest';
import init, { SimEnvironment } from '../web/src/wasm/pkg/creature_farm.js';

const creatures = (file: string): string => readFileSync(fileURLToPath(new URL(`../web/public/creatures/${file}`, import.meta.url)), 'utf8');

beforeAll(async () => {
  await init({ module_or_path: readFileSync(fileURLToPath(new URL('../web/src/wasm/pkg/creature_farm_bg.wasm', import.meta.url))) });
});

/** A quadbot-stand run of `generations` generations (population 6), evaluated here. */
function evolved(generations: number): SimEnvironment {
  const env = new SimEnvironment(creatures('quadbot-stand.task.json'), creatures('quadbot.creature.json'), 1, '{"population_size": 6}');
  for (let g = 0; g < generations; g += 1) {
    env.beginGeneration();
    const batch = env.evaluateRange(0, env.populationSize());
    const fitness = batch.fitness;
    const flags = batch.flags;
    batch.free();
    env.advance(fitness, flags, fitness.length * env.frames());
  }
  return env;
}

function load(bytes: Uint8Array): Promise<GLTF> {
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  return new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));
}

/** Largest position (mm) and rotation (°) error of the loaded clip against the recording, at every `stride`-th frame. */
async function poseErrors(gltf: GLTF, poses: Float32Array, parts: number, dt: number, stride: number): Promise<{ mm: number; deg: number; samples: number }> {
  const nodes = await Promise.all(Array.from({ length: parts }, (_, i) => gltf.parser.getDependency('node', i) as Promise<THREE.Object3D>));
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
      mm = Math.max(mm, 1000 * Math.hypot(p.x - (poses[o] as number), p.y - (poses[o + 1] as number), p.z - (poses[o + 2] as number)));
      want.set(poses[o + 3] as number, poses[o + 4] as number, poses[o + 5] as number, poses[o + 6] as number);
      deg = Math.max(deg, THREE.MathUtils.radToDeg(q.angleTo(want)));
      samples += 1;
    });
  }
  return { mm, deg, samples };
}

describe('glTF animation export', () => {
  it('validates with 0 errors and replays the recorded poses within the tolerances', async () => {
    const env = evolved(2);
    const parts = env.partCount();
    const dt = env.dtSeconds();
    const poses = env.recordChampion();
    for (const [tolMm, tolDeg] of [
      [1, 0.5],
      [0, 0],
    ] as const) {
      const bytes = env.exportAnimation(0, tolMm, tolDeg);
      const report = await validateBytes(bytes, { maxIssues: 50 });
      expect(report.issues.messages.filter((m) => m.severity === 0)).toEqual([]);
      expect(report.issues.numErrors).toBe(0);
      const gltf = await load(bytes);
      expect(gltf.animations).toHaveLength(1);
      const e = await poseErrors(gltf, poses, parts, dt, 7);
      expect(e.samples).toBeGreaterThan(parts * 10);
      expect(e.mm).toBeLessThanOrEqual(1 + tolMm);
      expect(e.deg).toBeLessThanOrEqual(0.5 + tolDeg);
    }
    // 30 fps: fewer keys, still valid.
    const at30 = env.exportAnimation(30, 1, 0.5);
    expect((await validateBytes(at30)).issues.numErrors).toBe(0);
    env.free();
  }, 60_000);
});
