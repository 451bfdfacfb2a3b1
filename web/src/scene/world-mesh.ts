/**
 * Draws the task world's static boxes (steps, slopes, blocks) under the
 * creatures: one InstancedMesh of a unit cube, one instance per box and
 * creature shown. Every creature of a farm lives in its own physics world,
 * so each farm cell gets its own copy of the world at the cell's offset (a
 * flight of steps per spider, which tile into a terraced field); a replay
 * shows one copy where the physics had it.
 */
import * as THREE from 'three';
import type { RenderWorldBox } from '../protocol/render';

/** Most instances drawn (boxes × creatures); cells past it show no world. */
export const MAX_WORLD_INSTANCES = 20_000;
/** Stone grey, lighter than the ground so the step edges read in software WebGL. */
const WORLD_COLOUR = 0x9a968c;

export class WorldMesh {
  /** Add this to the scene once; it holds no instances until boxes are set. */
  readonly object = new THREE.Group();
  private boxes: readonly RenderWorldBox[] = [];
  private mesh: THREE.InstancedMesh | null = null;
  /** The offsets the current mesh was built for (a copy), so an unchanged layout is not rebuilt. */
  private placedFor: Float32Array | null = null;
  private readonly geometry = new THREE.BoxGeometry(1, 1, 1);
  private readonly material: THREE.Material;

  constructor(software: boolean) {
    this.material = software
      ? new THREE.MeshLambertMaterial({ color: WORLD_COLOUR })
      : new THREE.MeshStandardMaterial({ color: WORLD_COLOUR, roughness: 0.85, metalness: 0 });
    this.object.name = 'world';
  }

  /** How many boxes one copy of the world has (tests and stats). */
  get boxCount(): number {
    return this.boxes.length;
  }

  /** The world's boxes; shown after the next `place`. */
  setBoxes(boxes: readonly RenderWorldBox[]): void {
    this.boxes = boxes.slice();
    this.clear();
  }

  /**
   * One copy of the world per (x, z) offset pair in `offsets` (a farm's grid
   * cells), or a single copy at the origin when `offsets` is empty (a replay).
   * The farm replays a champion every generation: the same layout again
   * keeps the mesh it has.
   */
  place(offsets: Float32Array): void {
    const n = this.boxes.length;
    const same =
      this.placedFor !== null &&
      this.placedFor.length === offsets.length &&
      this.placedFor.every((v, i) => v === offsets[i]);
    if (n === 0 || (this.mesh !== null && same)) return;
    this.clear();
    const copies = Math.max(1, Math.min(offsets.length / 2, Math.floor(MAX_WORLD_INSTANCES / n)));
    const mesh = new THREE.InstancedMesh(this.geometry, this.material, n * copies);
    mesh.castShadow = true;
    mesh.receiveShadow = true;
    const m = new THREE.Matrix4();
    const p = new THREE.Vector3();
    const q = new THREE.Quaternion();
    const s = new THREE.Vector3();
    for (let c = 0; c < copies; c += 1) {
      const dx = offsets[2 * c] ?? 0;
      const dz = offsets[2 * c + 1] ?? 0;
      this.boxes.forEach((b, i) => {
        p.set(b.position[0] + dx, b.position[1], b.position[2] + dz);
        q.set(b.rotation[0], b.rotation[1], b.rotation[2], b.rotation[3]);
        s.set(b.size[0], b.size[1], b.size[2]);
        mesh.setMatrixAt(c * n + i, m.compose(p, q, s));
      });
    }
    mesh.instanceMatrix.needsUpdate = true;
    mesh.computeBoundingSphere();
    this.mesh = mesh;
    this.placedFor = offsets.slice();
    this.object.add(mesh);
  }

  private clear(): void {
    this.placedFor = null;
    if (!this.mesh) return;
    this.object.remove(this.mesh);
    this.mesh.dispose();
    this.mesh = null;
  }

  dispose(): void {
    this.clear();
    this.geometry.dispose();
    this.material.dispose();
  }
}
