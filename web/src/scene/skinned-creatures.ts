/**
 * Draws an imported creature as its original model (issue 10 §4): the glTF
 * the user imported, one copy per creature shown, each copy's skeleton
 * posed from that creature's bodies every pose update, so the mesh deforms
 * with the physics and the GPU does the skinning.
 *
 * Each part drives the bone it follows: `boneWorld = body · offset` with the
 * part's `bone.offset` and the bone's world scale restored (× the model's
 * unit scale; rigid bodies carry none). Every other node of the model rides
 * with a carrier part at its rest pose relative to that part's bone: merged
 * bones with the part they were merged into, any other node with the part
 * of its nearest carried ancestor, top-level nodes with the root part. Only
 * the nodes where the carrier changes ("heads") get their world matrix
 * written; three.js composes their descendants from the rest local
 * transforms as usual, and skins from bone world matrices alone (attached
 * bind mode), so the model's own placement does not matter.
 *
 * Poses come as the same Float32Array the body shapes read (7 floats per
 * part, creatures in genome order), with each creature shifted onto its
 * farm cell. Copies are made on demand (a generation of 64 is 64 copies)
 * and up to `MAX_SKINNED_CREATURES`.
 */
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { clone as cloneSkinned } from 'three/examples/jsm/utils/SkeletonUtils.js';
import { POSE_FLOATS } from '../creature/farm-layout';
import type { SkinBinding, SkinProbePart } from '../protocol/render';
import { findProbeVertices, probeSkin, type ProbeVertex } from './scene-probes';

/** Most creatures drawn as their model; a larger generation is drawn as bodies (the caller says so). */
export const MAX_SKINNED_CREATURES = 256;

/** A node whose world matrix is written: `world = carrier bone world · rel`. */
interface Head {
  /** Index of the node in a copy's node list (traversal order). */
  index: number;
  /** The part whose bone carries it. */
  part: number;
  /** Its rest pose relative to the carrier bone's rest world pose. */
  rel: THREE.Matrix4;
}

/** One creature's copy of the model. */
interface Copy {
  root: THREE.Object3D;
  nodes: THREE.Object3D[];
}

function traverseList(root: THREE.Object3D): THREE.Object3D[] {
  const out: THREE.Object3D[] = [];
  root.traverse((o) => out.push(o));
  return out;
}

export class SkinnedCreatures {
  readonly object = new THREE.Group();
  private readonly copies: Copy[] = [];
  private count = 0;
  /** Per part with a bone: its scale restored in the view (unit scale × the bone's world scale). */
  private readonly scales: Array<THREE.Vector3 | null>;
  /** Per part: the bone's rest offset in the part's frame. */
  private readonly offsetT: Array<THREE.Vector3 | null>;
  private readonly offsetQ: Array<THREE.Quaternion | null>;
  /** Scratch: one world matrix per part of the creature being posed. */
  private readonly partWorld: THREE.Matrix4[];
  private readonly p = new THREE.Vector3();
  private readonly q = new THREE.Quaternion();
  private readonly t = new THREE.Vector3();

  private constructor(
    private readonly prototype: THREE.Object3D,
    private readonly heads: Head[],
    /** Per part, its bone's node index in a copy (the probe reads these three). */
    readonly boneIndex: Array<number | null>,
    readonly skinnedIndex: number[],
    readonly probeVertices: Array<ProbeVertex | null>,
    readonly binding: SkinBinding,
    readonly partCount: number,
  ) {
    this.scales = binding.parts.map((b) =>
      b ? new THREE.Vector3(...b.scale).multiplyScalar(binding.unitScale) : null,
    );
    this.offsetT = binding.parts.map((b) => (b ? new THREE.Vector3(...b.translation) : null));
    this.offsetQ = binding.parts.map((b) => (b ? new THREE.Quaternion(...b.rotation).normalize() : null));
    this.partWorld = binding.parts.map(() => new THREE.Matrix4());
    this.object.name = 'skinned-creatures';
  }

  /**
   * Parses `model` (a GLB or self-contained glTF the importer accepted) and
   * prepares it for `binding`. Throws when three.js cannot read the model
   * or it lacks a node the binding names.
   */
  static async load(model: ArrayBuffer, binding: SkinBinding): Promise<SkinnedCreatures> {
    const gltf = await new GLTFLoader().parseAsync(model, '');
    const parser = gltf.parser;
    const nodeCount = parser.json.nodes?.length ?? 0;
    const objectOf = async (node: number, what: string): Promise<THREE.Object3D> => {
      if (node >= nodeCount) throw new Error(`${what} names node ${node}; the model has ${nodeCount} nodes`);
      return (await parser.getDependency('node', node)) as THREE.Object3D;
    };
    const root = gltf.scene;
    root.updateMatrixWorld(true);
    const nodes = traverseList(root);
    const indexOf = new Map(nodes.map((o, i) => [o, i]));
    // Which part carries each node: followed bones, merged bones, then inherited from the parent.
    const direct = new Map<THREE.Object3D, number>();
    const boneIndex: Array<number | null> = [];
    for (const [k, b] of binding.parts.entries()) {
      if (!b) {
        boneIndex.push(null);
        continue;
      }
      const o = await objectOf(b.node, `part ${k}`);
      const at = indexOf.get(o);
      if (at === undefined) throw new Error(`part ${k}'s bone (node ${b.node}) is not in the model's scene`);
      direct.set(o, k);
      boneIndex.push(at);
      for (const m of b.merged) {
        const mo = await objectOf(m, `part ${k}'s merged bone`);
        if (!direct.has(mo)) direct.set(mo, k);
      }
    }
    const rootPart = boneIndex.findIndex((i) => i !== null);
    if (rootPart < 0) throw new Error('no part names a bone of the model');
    const carrier = new Map<THREE.Object3D, number>();
    const heads: Head[] = [];
    for (const [i, o] of nodes.entries()) {
      const inherited = o.parent ? carrier.get(o.parent) : undefined;
      const part = direct.get(o) ?? inherited ?? rootPart;
      carrier.set(o, part);
      if (part === inherited && !direct.has(o)) continue;
      const boneRest = (nodes[boneIndex[part] as number] as THREE.Object3D).matrixWorld;
      heads.push({ index: i, part, rel: boneRest.clone().invert().multiply(o.matrixWorld) });
    }
    // Skinned meshes: culled by bounds that never move with the bones otherwise.
    const skinnedIndex: number[] = [];
    for (const [i, o] of nodes.entries()) {
      if (o instanceof THREE.Mesh) {
        o.frustumCulled = false;
        o.castShadow = true;
        o.receiveShadow = true;
      }
      if (o instanceof THREE.SkinnedMesh) skinnedIndex.push(i);
    }
    // Only the probe reads them: production does not search the model's vertices.
    const probeVertices = __TEST_BUILD__ ? findProbeVertices(nodes, skinnedIndex, boneIndex) : [];
    return new SkinnedCreatures(root, heads, boneIndex, skinnedIndex, probeVertices, binding, binding.parts.length);
  }

  /** Creatures drawn. */
  get creatures(): number {
    return this.count;
  }

  /** Draws `count` creatures (at most MAX_SKINNED_CREATURES); copies are made as needed. */
  setCreatures(count: number): void {
    this.count = Math.max(0, Math.min(MAX_SKINNED_CREATURES, Math.floor(count)));
    while (this.copies.length < this.count) {
      const root = cloneSkinned(this.prototype);
      const nodes = traverseList(root);
      for (const h of this.heads) (nodes[h.index] as THREE.Object3D).matrixWorldAutoUpdate = false;
      this.copies.push({ root, nodes });
      this.object.add(root);
    }
    this.copies.forEach((c, i) => (c.root.visible = i < this.count));
  }

  /**
   * Poses the creatures' skeletons from a pose buffer (`creatures × parts ×
   * 7` floats), creature i shifted by (offsets[2i], 0, offsets[2i+1]).
   * Creatures missing from the buffer, or with a non-finite body, keep
   * their last pose.
   */
  setPoses(poses: Float32Array, offsets: Float32Array): void {
    const parts = this.partCount;
    const have = Math.min(this.count, Math.floor(poses.length / (parts * POSE_FLOATS)));
    for (let i = 0; i < have; i += 1) {
      const ox = offsets[2 * i] ?? 0;
      const oz = offsets[2 * i + 1] ?? 0;
      if (!this.partMatrices(poses, i * parts * POSE_FLOATS, ox, oz)) continue;
      const copy = this.copies[i] as Copy;
      for (const h of this.heads)
        (copy.nodes[h.index] as THREE.Object3D).matrixWorld.multiplyMatrices(
          this.partWorld[h.part] as THREE.Matrix4,
          h.rel,
        );
    }
  }

  /** Fills `partWorld` with each bone's world matrix from one creature's bodies; false if a body is not finite. */
  private partMatrices(poses: Float32Array, base: number, ox: number, oz: number): boolean {
    for (let k = 0; k < this.partCount; k += 1) {
      const t = this.offsetT[k];
      const oq = this.offsetQ[k];
      const s = this.scales[k];
      if (!t || !oq || !s) continue;
      const o = base + k * POSE_FLOATS;
      this.p.set((poses[o] as number) + ox, poses[o + 1] as number, (poses[o + 2] as number) + oz);
      this.q.set(poses[o + 3] as number, poses[o + 4] as number, poses[o + 5] as number, poses[o + 6] as number);
      if (!Number.isFinite(this.p.x + this.p.y + this.p.z) || !(this.q.lengthSq() > 0.5)) return false;
      this.q.normalize();
      this.p.add(this.t.copy(t).applyQuaternion(this.q));
      this.q.multiply(oq);
      (this.partWorld[k] as THREE.Matrix4).compose(this.p, this.q, s);
    }
    return true;
  }

  /**
   * The first creature's bodies (as drawn, grid offset included) against its
   * bones' world poses and one skinned vertex per bone, as three.js skins
   * them from the last `setPoses` (test build only).
   */
  probe(poses: Float32Array, ox: number, oz: number): SkinProbePart[] | null {
    const copy = this.copies[0];
    if (!__TEST_BUILD__ || !copy || this.count === 0 || poses.length < this.partCount * POSE_FLOATS) return null;
    return probeSkin(copy, this, poses, ox, oz);
  }

  dispose(): void {
    const seen = new Set<object>();
    const free = (o: THREE.Object3D): void => {
      if (!(o instanceof THREE.Mesh)) return;
      const mats: THREE.Material[] = Array.isArray(o.material) ? o.material : [o.material];
      const textures = mats.flatMap((m) =>
        Object.values(m).filter((v): v is THREE.Texture => v instanceof THREE.Texture),
      );
      for (const x of [o.geometry, ...mats, ...textures]) {
        if (seen.has(x)) continue;
        seen.add(x);
        x.dispose();
      }
      if (o instanceof THREE.SkinnedMesh) o.skeleton.dispose();
    };
    this.prototype.traverse(free);
    for (const c of this.copies) c.root.traverse(free);
    this.object.clear();
    this.copies.length = 0;
  }
}
