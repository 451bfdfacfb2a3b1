/**
 * The 3D view's camera: an orbit camera (drag to turn, wheel to zoom,
 * right-drag to pan), framed on what is shown, and, when asked, gliding
 * after the creature to follow: the replayed one, or in the farm the one
 * furthest along (walkers) or highest (standers).
 */
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { POSE_FLOATS } from '../creature/farm-layout';

/** How quickly the follow camera catches up (fraction of the gap per 60 Hz frame). */
const FOLLOW_GAIN = 0.12;

/** What the orbit camera listens to: the canvas element, or the render worker's event proxy. */
export type ControlsElement = ConstructorParameters<typeof OrbitControls>[1];

/**
 * The creature to follow in a farm's poses (`creatures` copies of
 * `partCount` parts): the one whose first part is furthest along x
 * (`walking`) or highest; null when none has a finite position.
 */
export function leaderIndex(
  poses: Float32Array,
  partCount: number,
  creatures: number,
  walking: boolean,
): number | null {
  const stride = partCount * POSE_FLOATS;
  let best = -Infinity;
  let index: number | null = null;
  for (let i = 0; i * stride + 2 < poses.length && i < creatures; i += 1) {
    const v = walking ? (poses[i * stride] as number) : (poses[i * stride + 1] as number);
    if (Number.isFinite(v) && v > best) {
      best = v;
      index = i;
    }
  }
  return index;
}

export class FollowCamera {
  readonly camera = new THREE.PerspectiveCamera(45, 1, 0.05, 400);
  readonly controls: OrbitControls;

  /** `onChange`: the user moved the camera (the view must be drawn again). */
  constructor(controlsElement: ControlsElement, onChange: () => void) {
    this.camera.position.set(3.2, 2.2, 3.6);
    this.controls = new OrbitControls(this.camera, controlsElement);
    this.controls.enableDamping = true;
    this.controls.dampingFactor = 0.12;
    this.controls.maxPolarAngle = Math.PI * 0.495;
    this.controls.minDistance = 0.3;
    this.controls.maxDistance = 120;
    this.controls.target.set(0, 0.25, 0);
    this.controls.addEventListener('change', onChange);
  }

  setAspect(aspect: number): void {
    this.camera.aspect = aspect;
    this.camera.updateProjectionMatrix();
  }

  /** Looks at `centre` from far enough to see `radius` metres: lower for one creature (horizon and sky in sight), higher over a whole farm. */
  frame(centre: THREE.Vector3, radius: number, farm: boolean): void {
    const dir = (farm ? new THREE.Vector3(0.75, 0.62, 0.9) : new THREE.Vector3(0.8, 0.32, 0.95)).normalize();
    const dist = (radius / Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2))) * (farm ? 0.72 : 1.1);
    this.controls.target.copy(centre);
    this.camera.position.copy(centre).addScaledVector(dir, Math.max(1.2, dist));
    this.controls.update();
  }

  /**
   * Moves towards ground point (`x`, `z`) by the share of the gap due after
   * `dtFrames` 60 Hz frames (all of it when `held`: a still is framed at
   * once); returns the new target, or null when it did not move.
   */
  glide(x: number, z: number, dtFrames: number, held: boolean): { x: number; z: number } | null {
    const t = held ? 1 : 1 - Math.pow(1 - FOLLOW_GAIN, dtFrames);
    const target = this.controls.target;
    const dx = (x - target.x) * t;
    const dz = (z - target.z) * t;
    if (Math.abs(dx) + Math.abs(dz) < 1e-5) return null;
    target.x += dx;
    target.z += dz;
    this.camera.position.x += dx;
    this.camera.position.z += dz;
    return { x: target.x, z: target.z };
  }

  /** Applies the damping; true when the camera moved. */
  update(): boolean {
    return this.controls.update();
  }

  dispose(): void {
    this.controls.dispose();
  }
}
