/**
 * Draws many copies of one creature cheaply: one InstancedMesh per distinct
 * part geometry (the quad bot has three: body sphere, thigh and shin
 * capsules), with one instance per creature and part. A generation of 84
 * spiders × 20 parts is then a handful of draw calls, which software WebGL
 * manages. Poses arrive as the worker's Float32Array (7 floats per part,
 * creatures in genome order) and are written straight into the instance
 * matrices, with each creature shifted onto its farm grid cell.
 */
import * as THREE from 'three';
import { mixRgb, parseHexColour, speciesRgb } from '../ui/colours';
import { POSE_FLOATS } from '../creature/farm-layout';
import { groupByGeometry, type PartShape } from '../creature/part-shapes';

/** Segments of curved parts: enough to read as round, few enough for software GL. */
const CAPSULE_CAP_SEGMENTS = 4;
const RADIAL_SEGMENTS = 12;
const SPHERE_H_SEGMENTS = 16;
const SPHERE_V_SEGMENTS = 10;
/** How much of a part's own colour shows through the species colour (0–1). */
const PART_COLOUR_SHARE = 0.35;

/** The three.js geometry of one part shape, centred on the part's origin (capsules along y). */
export function geometryFor(shape: PartShape): THREE.BufferGeometry {
  switch (shape.kind) {
    case 'box':
      return new THREE.BoxGeometry(shape.size[0], shape.size[1], shape.size[2]);
    case 'capsule':
      // The file gives the end-to-end length; three.js wants the straight middle.
      return new THREE.CapsuleGeometry(
        shape.radius,
        Math.max(0, shape.length - 2 * shape.radius),
        CAPSULE_CAP_SEGMENTS,
        RADIAL_SEGMENTS,
      );
    case 'sphere':
      return new THREE.SphereGeometry(shape.radius, SPHERE_H_SEGMENTS, SPHERE_V_SEGMENTS);
  }
}

interface Group {
  mesh: THREE.InstancedMesh;
  parts: number[];
}

/**
 * Uploads only the first `floats` of an instance buffer on the next render:
 * the buffers are sized for the whole population, and a replay draws one
 * creature, so a plain `needsUpdate` would send every instance to the GPU
 * each frame.
 */
function markWritten(attribute: THREE.InstancedBufferAttribute, floats: number): void {
  // (Without a range three.js would upload the whole buffer; nothing drawn, nothing to send.)
  if (floats <= 0) return;
  attribute.clearUpdateRanges();
  attribute.addUpdateRange(0, floats);
  attribute.needsUpdate = true;
}

export class CreatureInstances {
  readonly object = new THREE.Group();
  private readonly groups: Group[] = [];
  private readonly partColours: Array<[number, number, number]>;
  private count = 0;
  private readonly m = new THREE.Matrix4();
  private readonly p = new THREE.Vector3();
  private readonly q = new THREE.Quaternion();
  private readonly s = new THREE.Vector3(1, 1, 1);
  private readonly c = new THREE.Color();

  constructor(
    readonly shapes: readonly PartShape[],
    readonly capacity: number,
    material: THREE.Material,
  ) {
    this.partColours = shapes.map((s) => parseHexColour(s.colour));
    for (const g of groupByGeometry(shapes)) {
      const mesh = new THREE.InstancedMesh(geometryFor(g.shape), material, Math.max(1, capacity * g.parts.length));
      mesh.castShadow = true;
      mesh.receiveShadow = true;
      mesh.count = 0;
      mesh.frustumCulled = false;
      mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
      mesh.name = g.key;
      this.groups.push({ mesh, parts: g.parts });
      this.object.add(mesh);
    }
  }

  get partCount(): number {
    return this.shapes.length;
  }

  /** Creatures drawn. */
  get creatures(): number {
    return this.count;
  }

  /** Draws `count` creatures (at most the capacity), coloured by their species ids. */
  setCreatures(count: number, species: ArrayLike<number>): void {
    this.count = Math.max(0, Math.min(this.capacity, Math.floor(count)));
    for (const g of this.groups) {
      g.mesh.count = this.count * g.parts.length;
      let k = 0;
      for (let i = 0; i < this.count; i += 1) {
        const base = speciesRgb(species[i] ?? 0);
        for (const part of g.parts) {
          const rgb = mixRgb(base, this.partColours[part] ?? base, PART_COLOUR_SHARE);
          g.mesh.setColorAt(k, this.c.setRGB(rgb[0], rgb[1], rgb[2], THREE.SRGBColorSpace));
          k += 1;
        }
      }
      if (g.mesh.instanceColor) markWritten(g.mesh.instanceColor, k * 3);
    }
  }

  /**
   * Places the creatures from a pose buffer (`creatures × parts × 7` floats),
   * creature i shifted by (offsets[2i], 0, offsets[2i+1]); `offsets` may be
   * empty (everything at its own position). Creatures missing from the buffer
   * keep their last placement.
   */
  setPoses(poses: Float32Array, offsets: Float32Array): void {
    const parts = this.shapes.length;
    const have = Math.min(this.count, Math.floor(poses.length / (parts * POSE_FLOATS)));
    for (const g of this.groups) {
      let k = 0;
      for (let i = 0; i < have; i += 1) {
        const ox = offsets[2 * i] ?? 0;
        const oz = offsets[2 * i + 1] ?? 0;
        for (const part of g.parts) {
          const o = (i * parts + part) * POSE_FLOATS;
          const x = poses[o] as number;
          const y = poses[o + 1] as number;
          const z = poses[o + 2] as number;
          if (Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z)) {
            this.p.set(x + ox, y, z + oz);
            this.q.set(poses[o + 3] as number, poses[o + 4] as number, poses[o + 5] as number, poses[o + 6] as number);
            if (!(this.q.lengthSq() > 0.5)) this.q.identity();
            else this.q.normalize();
            this.m.compose(this.p, this.q, this.s);
            g.mesh.setMatrixAt(k, this.m);
          }
          k += 1;
        }
      }
      markWritten(g.mesh.instanceMatrix, k * 16);
    }
  }

  dispose(): void {
    for (const g of this.groups) {
      g.mesh.geometry.dispose();
      g.mesh.dispose();
    }
    this.object.clear();
  }
}
