/**
 * The kinematic replay of the shared creature view (issue 9 §4, the paper's
 * first future-work item): the champion's exported `.glb` (the same bytes
 * *Export animation* downloads) loaded with three.js's `GLTFLoader` and
 * played by an `AnimationMixer` — keyframes only, no physics engine — next
 * to the physics replay, so anyone can see that the clip an animator takes
 * home moves as the simulated creature did.
 *
 * The clip's clock runs whether or not WebGL is there (the poses stay
 * readable for the tests); drawing is skipped when no WebGL context can be
 * made, and the caller says so. Loaded on demand: the page's bundle does not
 * carry three.js.
 */
import * as THREE from 'three';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';

/** Clip times sampled to frame the camera on the whole motion (a walker leaves its start). */
const FRAMING_SAMPLES = 12;
/** Vertical field of view of the camera (degrees). */
const FOV_DEG = 40;

function parse(bytes: Uint8Array): Promise<GLTF> {
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  return new Promise((resolve, reject) =>
    new GLTFLoader().parse(buffer, '', resolve, (err) => reject(err instanceof Error ? err : new Error(String(err)))),
  );
}

export class KinematicView {
  /** Whether the clip is drawn (false: no WebGL here; the clock still runs). */
  readonly drawing: boolean;
  private readonly mixer: THREE.AnimationMixer;
  private readonly clip: THREE.AnimationClip;
  private readonly action: THREE.AnimationAction;
  private readonly renderer: THREE.WebGLRenderer | null;
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.PerspectiveCamera(FOV_DEG, 1, 0.01, 200);
  private readonly resize: ResizeObserver;
  private raf = 0;
  private last = 0;
  private disposed = false;
  /** Clip seconds the clip is held at (a still), null while it plays. */
  private heldAt: number | null = null;
  /** Frames drawn (the tests read that it plays). */
  framesDrawn = 0;

  private constructor(
    private readonly host: HTMLElement,
    private readonly gltf: GLTF,
    private readonly nodes: THREE.Object3D[],
  ) {
    const clip = gltf.animations[0];
    if (!clip) throw new Error('the exported file has no animation clip');
    this.clip = clip;
    this.mixer = new THREE.AnimationMixer(gltf.scene);
    this.action = this.mixer.clipAction(clip).play();
    this.scene.background = new THREE.Color(0x9fb4c8);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x445566, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(3, 6, 4);
    this.scene.add(sun, gltf.scene);
    this.renderer = KinematicView.makeRenderer();
    this.drawing = this.renderer !== null;
    if (this.renderer) {
      this.renderer.domElement.dataset.testid = 'kinematic-canvas';
      host.append(this.renderer.domElement);
    }
    this.frameCamera();
    this.resize = new ResizeObserver(() => this.fit());
    this.resize.observe(host);
    this.fit();
    this.last = performance.now();
    this.raf = requestAnimationFrame((t) => this.tick(t));
  }

  /** Loads `glb` (parts are its first `partCount` nodes, as the exporter writes them) and starts playing it in a loop. */
  static async create(host: HTMLElement, glb: Uint8Array, partCount: number): Promise<KinematicView> {
    const gltf = await parse(glb);
    const nodes = await Promise.all(
      Array.from({ length: partCount }, (_, i) => gltf.parser.getDependency('node', i) as Promise<THREE.Object3D>),
    );
    return new KinematicView(host, gltf, nodes);
  }

  private static makeRenderer(): THREE.WebGLRenderer | null {
    try {
      return new THREE.WebGLRenderer({ antialias: false });
    } catch {
      return null;
    }
  }

  /** Seconds into the clip now. */
  get time(): number {
    return this.heldAt ?? this.mixer.time % Math.max(1e-9, this.clip.duration);
  }

  /** Stops the clip at `t` seconds (bounded by the clip) and keeps it there. */
  hold(t: number): void {
    this.heldAt = Math.min(Math.max(0, t), this.clip.duration);
    this.poseAt(this.heldAt);
  }

  /**
   * Poses the clip at `t` s exactly, the clip's end included: the action
   * plays once and clamps (reset first, as a clamped action stops). A
   * repeating action wraps `t = duration` to the first key, which showed an
   * episode's last frame as its first pose (issue 20).
   */
  private poseAt(t: number): void {
    this.action.setLoop(THREE.LoopOnce, 1);
    this.action.clampWhenFinished = true;
    this.action.reset().play();
    this.mixer.setTime(t);
  }

  /** Back to looping playback at mixer time `t` (s). */
  private loopFrom(t: number): void {
    this.action.setLoop(THREE.LoopRepeat, Infinity);
    this.action.reset().play();
    this.mixer.setTime(t);
  }

  get duration(): number {
    return this.clip.duration;
  }

  /**
   * Every part's world pose at clip time `t` (s): 7 floats per part (x, y,
   * z, qx, qy, qz, qw), as the physics replay stores them. Playback goes on
   * from where it was.
   */
  sample(t: number): Float32Array {
    const now = this.mixer.time;
    this.poseAt(Math.min(Math.max(0, t), this.clip.duration));
    this.gltf.scene.updateMatrixWorld(true);
    const out = new Float32Array(this.nodes.length * 7);
    const p = new THREE.Vector3();
    const q = new THREE.Quaternion();
    this.nodes.forEach((node, i) => {
      node.getWorldPosition(p);
      node.getWorldQuaternion(q);
      out.set([p.x, p.y, p.z, q.x, q.y, q.z, q.w], i * 7);
    });
    if (this.heldAt === null) this.loopFrom(now);
    else this.poseAt(this.heldAt);
    return out;
  }

  /** Aims the camera at the box the creature moves through over the whole clip. */
  private frameCamera(): void {
    const box = new THREE.Box3();
    for (let i = 0; i <= FRAMING_SAMPLES; i += 1) {
      this.poseAt((this.clip.duration * i) / FRAMING_SAMPLES);
      this.gltf.scene.updateMatrixWorld(true);
      box.expandByObject(this.gltf.scene);
    }
    this.loopFrom(0);
    const centre = box.getCenter(new THREE.Vector3());
    const radius = Math.max(0.2, box.getSize(new THREE.Vector3()).length() / 2);
    // A little farther than the bounding sphere needs, so the limbs never leave the view.
    const distance = (1.3 * radius) / Math.sin(THREE.MathUtils.degToRad(FOV_DEG / 2));
    this.camera.position.copy(centre).add(new THREE.Vector3(0.6, 0.45, 1).normalize().multiplyScalar(distance));
    this.camera.lookAt(centre);
    const grid = new THREE.GridHelper(Math.ceil(radius * 6), Math.ceil(radius * 6) * 2, 0x55606e, 0x7a8796);
    grid.position.set(centre.x, 0, centre.z);
    this.scene.add(grid);
  }

  private fit(): void {
    const w = Math.max(1, this.host.clientWidth);
    const hgt = Math.max(1, this.host.clientHeight);
    this.camera.aspect = w / hgt;
    this.camera.updateProjectionMatrix();
    this.renderer?.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
    this.renderer?.setSize(w, hgt);
  }

  private tick(now: number): void {
    if (this.disposed) return;
    if (this.heldAt === null) this.mixer.update(Math.min(0.1, (now - this.last) / 1000));
    this.last = now;
    if (this.renderer) {
      this.renderer.render(this.scene, this.camera);
      this.framesDrawn += 1;
    }
    this.raf = requestAnimationFrame((t) => this.tick(t));
  }

  dispose(): void {
    this.disposed = true;
    cancelAnimationFrame(this.raf);
    this.resize.disconnect();
    this.mixer.stopAllAction();
    this.renderer?.dispose();
    this.renderer?.domElement.remove();
  }
}
