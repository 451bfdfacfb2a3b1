/**
 * The skinned view's bone driving (`scene/skinned-creatures.ts`) in Node,
 * on the example models imported by the real importer (WASM build): at the
 * rest pose every followed bone lands where the model puts it (the preview's
 * placement: unit scale, facing rotation, translation and lift), a rigid
 * move of all bodies moves every skinned vertex rigidly, and turning one
 * body turns the vertices its bone moves with it while a vertex of another
 * body stays. Also the binding reader's checks. Needs `npm run build:wasm`
 * and the repository's example models (web/public/models).
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { beforeAll, describe, expect, it } from 'vitest';
import { readModel } from '../scripts/lib/models.mjs';
import init, { importGltf } from '../web/src/wasm/pkg/creature_farm.js';
import { creatureNameFor, parseImportResult, type ImportedCreature } from '../web/src/creature/imported-creature';
import { readSkinSource } from '../web/src/farm/skin-binding';
import type { SkinProbePart } from '../web/src/protocol/render';
import { SkinnedCreatures } from '../web/src/scene/skinned-creatures';

const modelBytes = (file: string): ArrayBuffer => {
  const b = readModel(file);
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;
};

beforeAll(async () => {
  // GLTFLoader reads `self.URL` for embedded images (the spider's texture); in Node the texture then fails to load and is left out, as three.js does with any unreadable image.
  (globalThis as { self?: unknown }).self ??= globalThis;
  const wasmPath = fileURLToPath(new URL('../web/src/wasm/pkg/creature_farm_bg.wasm', import.meta.url));
  await init({ module_or_path: readFileSync(wasmPath) });
});

const imported = (file: string): ImportedCreature =>
  parseImportResult(
    importGltf(new Uint8Array(modelBytes(file)), JSON.stringify({ name: creatureNameFor(file), fileName: file })),
  );

/** Poses after applying `m` (a rigid transform) to the bodies in `parts` (all when null). */
function moved(rest: Float32Array, m: THREE.Matrix4, parts: number[] | null): Float32Array {
  const out = rest.slice();
  const p = new THREE.Vector3();
  const q = new THREE.Quaternion();
  const mq = new THREE.Quaternion().setFromRotationMatrix(m);
  for (let k = 0; k < rest.length / 7; k += 1) {
    if (parts && !parts.includes(k)) continue;
    p.fromArray(rest, k * 7).applyMatrix4(m);
    q.fromArray(rest, k * 7 + 3).premultiply(mq);
    out.set([p.x, p.y, p.z, q.x, q.y, q.z, q.w], k * 7);
  }
  return out;
}

async function probeAt(sc: SkinnedCreatures, poses: Float32Array): Promise<SkinProbePart[]> {
  sc.setPoses(poses, new Float32Array([0, 0]));
  const parts = sc.probe(poses, 0, 0);
  if (!parts) throw new Error('no probe');
  return parts;
}

describe.each(['RiggedFigure.glb', 'spider-animations.glb', 'RiggedSimple.glb'])('skinned %s', (file) => {
  it('puts every bone where the model has it at rest, and moves the mesh with the bodies', async () => {
    const c = imported(file);
    const source = readSkinSource(c.creatureJson);
    if (!source) throw new Error('no source');
    const sc = await SkinnedCreatures.load(modelBytes(file), source.binding);
    sc.setCreatures(1);
    const rest = await probeAt(sc, c.restPoses);

    // The model placed as the import preview places it.
    const gltf = await new GLTFLoader().parseAsync(modelBytes(file), '');
    const holder = new THREE.Group();
    holder.scale.setScalar(c.transform.unitScale);
    holder.quaternion.set(...c.transform.rotation);
    holder.position.set(c.transform.translation[0], c.transform.translation[1] + c.lift, c.transform.translation[2]);
    holder.add(gltf.scene);
    holder.updateMatrixWorld(true);
    const p = new THREE.Vector3();
    const q = new THREE.Quaternion();
    const s = new THREE.Vector3();
    let checked = 0;
    for (const [k, b] of source.binding.parts.entries()) {
      if (!b) continue;
      const node = (await gltf.parser.getDependency('node', b.node)) as THREE.Object3D;
      node.matrixWorld.decompose(p, q, s);
      const got = rest[k]?.bone;
      if (!got) throw new Error(`part ${k} has no bone pose`);
      expect(Math.hypot(got[0]! - p.x, got[1]! - p.y, got[2]! - p.z)).toBeLessThan(2e-3);
      const angleDeg = THREE.MathUtils.radToDeg(new THREE.Quaternion(got[3], got[4], got[5], got[6]).angleTo(q));
      expect(angleDeg).toBeLessThan(0.5);
      checked += 1;
    }
    expect(checked).toBe(c.shapes.length);

    // A rigid move of the whole creature moves every probed vertex rigidly.
    const m = new THREE.Matrix4().compose(
      new THREE.Vector3(1.5, 0.3, -2),
      new THREE.Quaternion().setFromEuler(new THREE.Euler(0.3, 1.2, -0.2)),
      new THREE.Vector3(1, 1, 1),
    );
    const after = await probeAt(sc, moved(c.restPoses, m, null));
    let vertices = 0;
    rest.forEach((r, k) => {
      if (!r.vertex) return;
      const want = new THREE.Vector3().fromArray(r.vertex).applyMatrix4(m);
      const got = new THREE.Vector3().fromArray(after[k]!.vertex!);
      expect(got.distanceTo(want)).toBeLessThan(0.02 * Math.max(1, c.report.sizeM));
      vertices += 1;
    });
    expect(vertices).toBeGreaterThan(0);
  });
});

it('turning one body turns its own vertices and leaves another body’s alone', async () => {
  const file = 'RiggedFigure.glb';
  const c = imported(file);
  const source = readSkinSource(c.creatureJson)!;
  const sc = await SkinnedCreatures.load(modelBytes(file), source.binding);
  sc.setCreatures(1);
  const rest = await probeAt(sc, c.restPoses);
  // The last part with a probe vertex, turned 40° about its own centre.
  const k = rest
    .map((r, i) => (r.vertex ? i : -1))
    .filter((i) => i > 0)
    .pop()!;
  const centre = new THREE.Vector3().fromArray(c.restPoses, k * 7);
  const turn = new THREE.Matrix4()
    .makeTranslation(centre.x, centre.y, centre.z)
    .multiply(new THREE.Matrix4().makeRotationZ(THREE.MathUtils.degToRad(40)))
    .multiply(new THREE.Matrix4().makeTranslation(-centre.x, -centre.y, -centre.z));
  const after = await probeAt(sc, moved(c.restPoses, turn, [k]));
  const want = new THREE.Vector3().fromArray(rest[k]!.vertex!).applyMatrix4(turn);
  const got = new THREE.Vector3().fromArray(after[k]!.vertex!);
  expect(got.distanceTo(want)).toBeLessThan(0.01);
  // It did move (the check above could not pass by standing still)…
  expect(got.distanceTo(new THREE.Vector3().fromArray(rest[k]!.vertex!))).toBeGreaterThan(0.01);
  // …and the root's vertex did not.
  expect(
    new THREE.Vector3()
      .fromArray(after[0]!.vertex ?? rest[0]!.body)
      .distanceTo(new THREE.Vector3().fromArray(rest[0]!.vertex ?? rest[0]!.body)),
  ).toBeLessThan(1e-4);
});

describe('readSkinSource', () => {
  it('reads an imported creature and ignores a built-in one', () => {
    const c = imported('RiggedFigure.glb');
    const s = readSkinSource(c.creatureJson)!;
    expect(s.file).toBe('RiggedFigure.glb');
    expect(s.hash).toMatch(/^[0-9a-f]{16}$/);
    expect(s.binding.parts).toHaveLength(15);
    expect(s.binding.parts.some((p) => p && p.merged.length > 0)).toBe(true);
    const builtin = readFileSync(
      fileURLToPath(new URL('../web/public/creatures/quadbot.creature.json', import.meta.url)),
      'utf8',
    );
    expect(readSkinSource(builtin)).toBeNull();
  });

  it('names the bad field', () => {
    const c = JSON.parse(imported('RiggedSimple.glb').creatureJson) as {
      source: Record<string, unknown>;
      parts: Array<{ bone: Record<string, unknown> }>;
    };
    const bad = (edit: (x: typeof c) => void): string => {
      const x = structuredClone(c);
      edit(x);
      return JSON.stringify(x);
    };
    expect(() => readSkinSource(bad((x) => (x.source.hash = 'xyz')))).toThrow(/source\.hash/);
    expect(() => readSkinSource(bad((x) => (x.parts[0]!.bone.node = -1)))).toThrow(/parts\[0\]\.bone\.node/);
    expect(() =>
      readSkinSource(bad((x) => ((x.parts[1]!.bone.offset as { rotation: number[] }).rotation = [0, 0, 0, 3]))),
    ).toThrow(/parts\[1\]\.bone\.offset\.rotation/);
    expect(() =>
      readSkinSource(
        bad((x) => (x.parts[0]!.bone.merged = Array.from({ length: 300 }, (_, i) => ({ node: i, name: '' })))),
      ),
    ).toThrow(/merged/);
  });
});
