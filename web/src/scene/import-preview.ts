/**
 * The *Bring your own creature* preview: the original model (three.js
 * `GLTFLoader`, placed by the importer's file → creature transform) with the
 * ragdoll's bodies drawn over it at rest, so the user sees what each part
 * covers before evolving. The feet the templates use are drawn solid; the
 * part under the pointer is named in the canvas's tooltip, and a click on a
 * part hands its name to `onPick` (the panel toggles it as a foot). Drawn on
 * demand (after each import; hovering only sets the tooltip), on the main
 * thread: one model and a few dozen shapes, no animation.
 *
 * The model is parsed only after the importer accepted it, so nothing the
 * importer refuses (external URIs among them) reaches the loader.
 */
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import type { ImportedCreature } from '../creature/imported-creature';
import { geometryFor } from './creature-mesh';

/** How see-through the bodies are over the mesh (0–1). */
const BODY_OPACITY = 0.45;
/** How see-through the feet are: nearly solid, so the user sees which parts the templates step on. */
const FOOT_OPACITY = 0.9;

export class ImportPreview {
  private readonly renderer: THREE.WebGLRenderer;
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.PerspectiveCamera(35, 1, 0.01, 500);
  private content: THREE.Group | null = null;
  private showMesh = true;
  private showBodies = true;
  private mesh: THREE.Object3D | null = null;
  private bodies: THREE.Group | null = null;
  private feet = new Set<string>();
  private readonly ray = new THREE.Raycaster();
  /** Called with the part a click lands on (not the root: it cannot be a foot). */
  onPick: ((part: string) => void) | null = null;

  constructor(readonly canvas: HTMLCanvasElement) {
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true });
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
    this.scene.background = new THREE.Color('#eef1f5');
    this.scene.add(new THREE.HemisphereLight('#ffffff', '#8a94a3', 2.2));
    const sun = new THREE.DirectionalLight('#ffffff', 1.6);
    sun.position.set(2, 4, 3);
    this.scene.add(sun);
    const grid = new THREE.GridHelper(4, 16, '#9aa4b2', '#c9d0da');
    this.scene.add(grid);
    canvas.addEventListener('pointermove', (e) => {
      const part = this.partAt(e.clientX, e.clientY);
      canvas.title = part
        ? `${part}${this.feet.has(part) ? ' (foot)' : ''}: click to ${this.feet.has(part) ? 'drop it from' : 'add it to'} the feet`
        : '';
      canvas.style.cursor = part ? 'pointer' : '';
    });
    canvas.addEventListener('click', (e) => {
      const part = this.partAt(e.clientX, e.clientY);
      if (part) this.onPick?.(part);
    });
  }

  /** The part drawn under a point (client px), or null: the root and empty space count as none. */
  partAt(clientX: number, clientY: number): string | null {
    if (!this.bodies || !this.showBodies) return null;
    const r = this.canvas.getBoundingClientRect();
    if (r.width <= 0 || r.height <= 0) return null;
    const ndc = new THREE.Vector2(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
    this.ray.setFromCamera(ndc, this.camera);
    const hit = this.ray.intersectObjects(this.bodies.children, false)[0];
    const index = hit ? this.bodies.children.indexOf(hit.object) : -1;
    return index > 0 ? hit!.object.name : null;
  }

  /** Shows `c` over its model (`modelBytes`, the file the user gave). */
  async show(c: ImportedCreature, modelBytes: ArrayBuffer): Promise<void> {
    this.clear();
    this.feet = new Set(c.feet);
    const group = new THREE.Group();
    const bodies = new THREE.Group();
    c.shapes.forEach((shape, i) => {
      const foot = this.feet.has(shape.name);
      const m = new THREE.Mesh(
        geometryFor(shape),
        new THREE.MeshStandardMaterial({
          color: shape.colour,
          transparent: true,
          opacity: foot ? FOOT_OPACITY : BODY_OPACITY,
          depthWrite: false,
          emissive: foot ? new THREE.Color('#3a5a2a') : new THREE.Color('#000000'),
        }),
      );
      const p = c.restPoses.subarray(i * 7, i * 7 + 7);
      m.position.set(p[0] ?? 0, p[1] ?? 0, p[2] ?? 0);
      m.quaternion.set(p[3] ?? 0, p[4] ?? 0, p[5] ?? 0, p[6] ?? 1);
      m.name = shape.name;
      bodies.add(m);
    });
    group.add(bodies);
    this.bodies = bodies;
    try {
      const gltf = await new GLTFLoader().parseAsync(modelBytes, '');
      const t = c.transform;
      const holder = new THREE.Group();
      holder.scale.setScalar(t.unitScale);
      holder.quaternion.set(...t.rotation);
      holder.position.set(t.translation[0], t.translation[1] + c.lift, t.translation[2]);
      holder.add(gltf.scene);
      group.add(holder);
      this.mesh = holder;
    } catch {
      // The bodies alone still say what was built; the caller shows the note.
      this.mesh = null;
    }
    this.scene.add(group);
    this.content = group;
    this.apply();
    this.frame(group);
  }

  /** Whether the model could be drawn (false when three.js could not read it). */
  get meshShown(): boolean {
    return this.mesh !== null;
  }

  setVisible(mesh: boolean, bodies: boolean): void {
    this.showMesh = mesh;
    this.showBodies = bodies;
    this.apply();
  }

  dispose(): void {
    this.clear();
    this.renderer.dispose();
  }

  private apply(): void {
    if (this.mesh) this.mesh.visible = this.showMesh;
    if (this.bodies) this.bodies.visible = this.showBodies;
    this.render();
  }

  private frame(object: THREE.Object3D): void {
    const box = new THREE.Box3().setFromObject(object);
    const size = box.getSize(new THREE.Vector3());
    const centre = box.getCenter(new THREE.Vector3());
    const radius = Math.max(0.1, size.length() / 2);
    const distance = radius / Math.sin(THREE.MathUtils.degToRad(this.camera.fov / 2));
    // A three-quarter view from the front (+x) and the right (+z).
    this.camera.position.copy(centre).add(new THREE.Vector3(0.75, 0.45, 0.5).normalize().multiplyScalar(distance));
    this.camera.lookAt(centre);
    this.camera.near = distance / 100;
    this.camera.far = distance * 10;
    this.render();
  }

  private render(): void {
    const w = Math.max(1, this.canvas.clientWidth);
    const h = Math.max(1, this.canvas.clientHeight);
    if (this.canvas.width !== Math.round(w * this.renderer.getPixelRatio())) this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.renderer.render(this.scene, this.camera);
  }

  private clear(): void {
    if (!this.content) return;
    this.scene.remove(this.content);
    this.content.traverse((o) => {
      if (o instanceof THREE.Mesh) {
        o.geometry.dispose();
        const mats: THREE.Material[] = Array.isArray(o.material) ? o.material : [o.material];
        for (const m of mats) m.dispose();
      }
    });
    this.content = null;
    this.mesh = null;
    this.bodies = null;
  }
}
