/**
 * The 3D view: a ground plane with a metre grid, a gradient sky, a sun with
 * soft shadows and a fill light, an orbit camera (drag to turn, wheel to
 * zoom, right-drag to pan) that can follow the champion, and the creatures
 * themselves (`CreatureInstances`). It renders on demand: only when poses,
 * the camera or the size changed, so an idle or paused farm costs nothing.
 *
 * An imported creature whose model the page has is drawn as that model,
 * its skeleton following the bodies (`SkinnedCreatures`); a toggle shows
 * the bodies as shapes instead.
 *
 * Two ways to show creatures: the farm (a whole generation on a grid, watch
 * mode, fed pose by pose) and a champion replay (one creature, recorded
 * frames played here at real time in a loop, turbo mode, or held at one
 * frame; the camera is framed on the first frame either way). The task's
 * world objects (steps, slopes) stand under each creature (`WorldMesh`).
 *
 * No DOM here beyond the canvas and an element-like event source for the
 * camera controls, so the same class runs in the render worker on an
 * OffscreenCanvas (`render.worker.ts`, the normal case: WebGL never blocks
 * the page's thread) or in the page itself where OffscreenCanvas is missing.
 */
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { creatureRadius, farmGrid, POSE_FLOATS, type FarmGrid } from '../creature/farm-layout';
import { boundingRadius, type PartShape } from '../creature/part-shapes';
import { replayFrameAt } from '../creature/replay';
import type { RenderWorldBox, SceneStats, SkinBinding, SkinProbePart } from '../protocol/render';
import type { SpeedMode } from '../protocol/views';
import { CreatureInstances } from './creature-mesh';
import { screenPoints } from './scene-probes';
import { WorldMesh } from './world-mesh';
import { MAX_SKINNED_CREATURES, SkinnedCreatures } from './skinned-creatures';

/** Shadow map size in texels (GPU, and software WebGL where every texel costs CPU). */
const SHADOW_MAP_PX = 2048;
const SOFTWARE_SHADOW_MAP_PX = 512;
/** Fraction of the CSS-pixel resolution rendered with software WebGL (then scaled up by the browser). */
const SOFTWARE_RESOLUTION = 0.5;
/**
 * Frame-rate caps with software WebGL, where every frame costs tens of
 * milliseconds of CPU (rasterising, then reading the canvas back for the
 * compositor) that the physics workers need: the whole farm in watch mode
 * (real-time bound anyway), a lower rate for a replaying champion in turbo,
 * where every core should be evaluating.
 */
export const SOFTWARE_MAX_FPS: Readonly<Record<SpeedMode, number>> = { watch: 30, turbo: 12 };
/** Extra room between farm rows for walking tasks (m). */
const WALK_ROOM_M = 1.5;
/** How quickly the follow camera catches up (fraction of the gap per 60 Hz frame). */
const FOLLOW_GAIN = 0.12;

const SKY_VERTEX = /* glsl */ `
varying vec3 vDir;
void main() {
  vDir = normalize(position);
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;
const SKY_FRAGMENT = /* glsl */ `
uniform vec3 topColour;
uniform vec3 horizonColour;
uniform vec3 groundColour;
varying vec3 vDir;
void main() {
  float h = vDir.y;
  vec3 c = h > 0.0 ? mix(horizonColour, topColour, pow(h, 0.55)) : mix(horizonColour, groundColour, pow(-h, 0.4));
  gl_FragColor = vec4(c, 1.0);
  #include <colorspace_fragment>
}`;

/**
 * Whether WebGL runs on the CPU (SwiftShader, llvmpipe): there every pixel
 * and every shadow texel costs CPU time the physics workers need, so the
 * view renders fewer pixels, without MSAA and with a smaller shadow map.
 * Works in the page and in a worker.
 */
export function isSoftwareWebGL(): boolean {
  try {
    // This module is also type-checked for workers (no DOM), hence the indirect `document`.
    const doc = (globalThis as { document?: { createElement(tag: 'canvas'): OffscreenCanvas } }).document;
    const canvas = typeof OffscreenCanvas !== 'undefined' ? new OffscreenCanvas(1, 1) : doc?.createElement('canvas');
    if (!canvas) return false;
    const gl = (canvas.getContext('webgl2') ?? canvas.getContext('webgl')) as WebGLRenderingContext | WebGL2RenderingContext | null;
    if (!gl) return false;
    const ext = gl.getExtension('WEBGL_debug_renderer_info');
    const renderer = ext ? String(gl.getParameter(ext.UNMASKED_RENDERER_WEBGL)) : String(gl.getParameter(gl.RENDERER));
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    return /swiftshader|llvmpipe|softpipe|software/i.test(renderer);
  } catch {
    return false;
  }
}

/** A recorded champion episode to play in a loop, or to hold at `holdFrame` (a still). */
export interface ReplayData {
  poses: Float32Array;
  frameCount: number;
  partCount: number;
  dtSeconds: number;
  species: number;
  holdFrame?: number;
}

/** A canvas three.js can render to: the page's canvas element or a worker's OffscreenCanvas. */
export type SceneCanvas = NonNullable<NonNullable<ConstructorParameters<typeof THREE.WebGLRenderer>[0]>['canvas']>;
/** What the orbit camera listens to: the canvas element, or the render worker's event proxy. */
export type ControlsElement = ConstructorParameters<typeof OrbitControls>[1];

export class FarmScene {
  readonly renderer: THREE.WebGLRenderer;
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.PerspectiveCamera(45, 1, 0.05, 400);
  private readonly controls: OrbitControls;
  private readonly sun = new THREE.DirectionalLight(0xfff1dc, 2.4);
  private readonly material: THREE.Material;
  private creatures: CreatureInstances | null = null;
  private skin: SkinnedCreatures | null = null;
  /** Bumped with every creature or model change, so a model that finishes loading late is dropped. */
  private skinSerial = 0;
  private skinWanted = true;
  private grid: FarmGrid | null = null;
  private offsets: Float32Array = new Float32Array(0);
  private dirty = true;
  private frameHandle = 0;
  private readonly stats: SceneStats;
  /** The task world's static boxes (steps…), one copy per creature shown. */
  private readonly world: WorldMesh;
  private lastPoses: Float32Array | null = null;
  private follow = false;
  private walking = false;
  private lastFrameAt = 0;
  private lastRenderAt = 0;
  private softwareFps: number = SOFTWARE_MAX_FPS.watch;
  private enabled = true;
  private disposed = false;
  /** True until the first poses of new content arrive (the camera is framed on them). */
  private frame0 = true;
  private cssWidth = 1;
  private cssHeight = 1;
  private replay: (ReplayData & { startedAt: number; shown: number }) | null = null;
  /** Called when the replay shows another recorded frame (the page lights up the network with it). */
  onReplayFrame: ((frame: number) => void) | null = null;

  /**
   * `controlsElement` receives the pointer and wheel events for the orbit
   * camera: the canvas itself in the page, an event proxy in the worker.
   */
  constructor(
    canvas: SceneCanvas,
    controlsElement: ControlsElement,
    readonly software: boolean,
  ) {
    this.stats = { content: 'empty', creatures: 0, framesRendered: 0, poseUpdates: 0, drawnPoseUpdates: 0, replayClockMs: 0, renderMs: 0, software, skin: 'none', skinNote: '', skinMs: 0, worldBoxes: 0 };
    this.world = new WorldMesh(software);
    // Lambert shading costs fewer operations per pixel than PBR: on a CPU rasteriser that is the frame rate.
    this.material = software ? new THREE.MeshLambertMaterial({ color: 0xffffff }) : new THREE.MeshStandardMaterial({ color: 0xffffff, roughness: 0.55, metalness: 0.05 });
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: !software, powerPreference: 'high-performance' });
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    this.renderer.toneMapping = THREE.ACESFilmicToneMapping;
    this.renderer.toneMappingExposure = 1.0;

    this.camera.position.set(3.2, 2.2, 3.6);
    this.controls = new OrbitControls(this.camera, controlsElement);
    this.controls.enableDamping = true;
    this.controls.dampingFactor = 0.12;
    this.controls.maxPolarAngle = Math.PI * 0.495;
    this.controls.minDistance = 0.3;
    this.controls.maxDistance = 120;
    this.controls.target.set(0, 0.25, 0);
    this.controls.addEventListener('change', () => (this.dirty = true));

    this.buildWorld();
    this.frameHandle = requestAnimationFrame(this.frame);
  }

  private buildWorld(): void {
    const sky = new THREE.Mesh(
      new THREE.SphereGeometry(300, 32, 16),
      new THREE.ShaderMaterial({
        vertexShader: SKY_VERTEX,
        fragmentShader: SKY_FRAGMENT,
        side: THREE.BackSide,
        depthWrite: false,
        uniforms: {
          topColour: { value: new THREE.Color(0x3d6fb0) },
          horizonColour: { value: new THREE.Color(0xc9d8e6) },
          groundColour: { value: new THREE.Color(0x4a4f45) },
        },
      }),
    );
    sky.name = 'sky';
    this.scene.add(sky);
    this.scene.fog = new THREE.Fog(0xc9d8e6, 40, 160);

    const ground = new THREE.Mesh(
      new THREE.PlaneGeometry(400, 400),
      this.software ? new THREE.MeshLambertMaterial({ color: 0x6d7a5c }) : new THREE.MeshStandardMaterial({ color: 0x6d7a5c, roughness: 0.95, metalness: 0 }),
    );
    ground.rotation.x = -Math.PI / 2;
    ground.receiveShadow = true;
    ground.name = 'ground';
    this.scene.add(ground);
    this.scene.add(this.world.object);

    // Half-metre lines near the farm only (far away they shimmer), metre lines further out.
    const minor = new THREE.GridHelper(24, 48, 0x5d6a4e, 0x5d6a4e);
    (minor.material as THREE.Material).transparent = true;
    (minor.material as THREE.Material).opacity = 0.35;
    minor.position.y = 0.001;
    const major = new THREE.GridHelper(80, 80, 0x2f3a28, 0x46523b);
    (major.material as THREE.Material).transparent = true;
    (major.material as THREE.Material).opacity = 0.6;
    major.position.y = 0.002;
    this.scene.add(minor, major);

    const hemi = new THREE.HemisphereLight(0xd6e4ff, 0x4a4233, 1.1);
    this.scene.add(hemi);
    this.sun.position.set(6, 10, 4);
    this.sun.castShadow = true;
    const shadowPx = this.software ? SOFTWARE_SHADOW_MAP_PX : SHADOW_MAP_PX;
    this.sun.shadow.mapSize.set(shadowPx, shadowPx);
    this.sun.shadow.bias = -0.0004;
    this.sun.shadow.normalBias = 0.02;
    this.sun.shadow.radius = 3;
    this.scene.add(this.sun, this.sun.target);
    this.fitShadow(3);
  }

  /** Sizes the sun's shadow box to cover `radius` metres around the view target. */
  private fitShadow(radius: number): void {
    const cam = this.sun.shadow.camera;
    const r = Math.max(1.5, radius);
    cam.left = -r;
    cam.right = r;
    cam.top = r;
    cam.bottom = -r;
    cam.near = 0.5;
    cam.far = 40 + r;
    cam.updateProjectionMatrix();
  }

  /** The canvas's size in CSS pixels and the screen's pixel ratio. */
  setSize(cssWidth: number, cssHeight: number, pixelRatio: number): void {
    this.cssWidth = Math.max(1, Math.floor(cssWidth));
    this.cssHeight = Math.max(1, Math.floor(cssHeight));
    this.renderer.setPixelRatio(this.software ? SOFTWARE_RESOLUTION : Math.min(Math.max(1, pixelRatio), 2));
    this.renderer.setSize(this.cssWidth, this.cssHeight, false);
    this.camera.aspect = this.cssWidth / this.cssHeight;
    this.camera.updateProjectionMatrix();
    this.dirty = true;
  }

  /** Sets the creature drawn (its part shapes) and how many copies fit. */
  setCreature(shapes: readonly PartShape[], capacity: number, walking: boolean): void {
    if (this.creatures) {
      this.scene.remove(this.creatures.object);
      this.creatures.dispose();
    }
    this.creatures = new CreatureInstances(shapes, capacity, this.material);
    this.scene.add(this.creatures.object);
    this.setSkin(null, null);
    this.walking = walking;
    this.grid = null;
    this.replay = null;
    this.stats.content = 'empty';
    this.lastPoses = null;
    this.dirty = true;
  }

  /** The task world's static boxes, drawn under every creature shown ([] for flat ground). */
  setWorld(boxes: readonly RenderWorldBox[]): void {
    this.world.setBoxes(boxes);
    this.world.place(this.offsets);
    this.stats.worldBoxes = this.world.boxCount;
    this.dirty = true;
  }

  /** Shows a whole generation on the farm grid, coloured by species; poses follow with `setPoses`. */
  showFarm(count: number, species: ArrayLike<number>): void {
    if (!this.creatures) return;
    const sameGrid = this.stats.content === 'farm' && this.grid !== null && this.grid.offsets.length === count * 2;
    this.replay = null;
    this.creatures.setCreatures(count, species);
    this.stats.content = 'farm';
    this.showSkin();
    if (!sameGrid) this.grid = null;
    this.lastPoses = null;
    this.dirty = true;
  }

  /** Places the farm's creatures from a pose buffer (every creature's parts). */
  setPoses(poses: Float32Array): void {
    const c = this.creatures;
    if (!c || this.stats.content !== 'farm' || poses.length === 0) return;
    if (!this.grid) {
      this.grid = farmGrid(c.creatures, creatureRadius(poses, c.shapes), this.walking ? WALK_ROOM_M : 0);
      this.offsets = this.grid.offsets;
      this.world.place(this.offsets);
      this.frame0 = true;
    }
    this.place(poses);
  }

  /** Plays a recorded champion episode in a loop, at real time (or holds it at `holdFrame`). */
  playReplay(replay: ReplayData): void {
    const c = this.creatures;
    if (!c || replay.partCount !== c.partCount || replay.frameCount === 0) return;
    const fresh = this.stats.content !== 'single';
    c.setCreatures(1, [replay.species]);
    this.stats.content = 'single';
    this.showSkin();
    this.grid = null;
    this.offsets = new Float32Array(0);
    this.world.place(this.offsets);
    this.replay = { ...replay, startedAt: performance.now(), shown: -1 };
    if (fresh) this.frame0 = true;
    this.dirty = true;
  }

  /**
   * Draws the current creature as its original model (`model`, the bytes
   * the importer accepted, bound by `binding`), or as shapes again with
   * nulls. Loads asynchronously; a failure is reported in the statistics
   * (`skin: 'failed'`, `skinNote`) and the shapes stay.
   */
  setSkin(model: ArrayBuffer | null, binding: SkinBinding | null): void {
    const serial = ++this.skinSerial;
    if (this.skin) {
      this.scene.remove(this.skin.object);
      this.skin.dispose();
      this.skin = null;
    }
    this.stats.skinNote = '';
    this.stats.skinMs = 0;
    this.stats.skin = model && binding ? 'loading' : 'none';
    this.showSkin();
    if (!model || !binding) return;
    const fail = (why: string): void => {
      this.stats.skin = 'failed';
      this.stats.skinNote = why.slice(0, 300);
    };
    if (binding.parts.length !== this.creatures?.partCount) return fail(`the model binds ${binding.parts.length} parts; the creature has ${this.creatures?.partCount ?? 0}`);
    SkinnedCreatures.load(model, binding).then(
      (skin) => {
        if (serial !== this.skinSerial || this.disposed) return skin.dispose();
        this.skin = skin;
        this.scene.add(skin.object);
        this.showSkin();
      },
      (err: unknown) => {
        if (serial === this.skinSerial) fail(`three.js could not use the model: ${err instanceof Error ? err.message : String(err)}`);
      },
    );
  }

  /** Model (true) or bodies as shapes (false), when a model is loaded. */
  setSkinShown(on: boolean): void {
    this.skinWanted = on;
    this.showSkin();
  }

  /** Chooses between the model and the shapes for what is shown now, and poses the one that appears. */
  private showSkin(): void {
    const c = this.creatures;
    const skin = this.skin;
    this.dirty = true;
    if (!c) return;
    if (!skin) {
      c.object.visible = true;
      return;
    }
    const fits = c.creatures <= MAX_SKINNED_CREATURES;
    const on = this.skinWanted && fits;
    this.stats.skin = on ? 'shown' : 'hidden';
    this.stats.skinNote = fits ? '' : `more than ${MAX_SKINNED_CREATURES} creatures: drawn as bodies`;
    skin.object.visible = on;
    c.object.visible = !on;
    if (!on) return;
    skin.setCreatures(c.creatures);
    if (this.lastPoses) skin.setPoses(this.lastPoses, this.offsets);
  }

  private place(poses: Float32Array): void {
    const c = this.creatures;
    if (!c) return;
    c.setPoses(poses, this.offsets);
    if (this.skin?.object.visible) {
      const t0 = performance.now();
      this.skin.setPoses(poses, this.offsets);
      const ms = performance.now() - t0;
      this.stats.skinMs = this.stats.skinMs === 0 ? ms : this.stats.skinMs * 0.9 + ms * 0.1;
    }
    this.lastPoses = poses;
    this.stats.poseUpdates += 1;
    if (this.frame0) {
      this.frame0 = false;
      this.frameView();
    }
    this.dirty = true;
  }

  /** Follows the champion: the replayed one, or in the farm the creature furthest along (walkers) or highest (standers). */
  setFollow(on: boolean): void {
    this.follow = on;
    this.dirty = true;
  }

  /** Switches drawing on or off (off: no frames are rendered; the content keeps updating). */
  setEnabled(on: boolean): void {
    this.enabled = on;
    this.dirty = true;
  }

  /** Which frame-rate cap applies with software WebGL (see SOFTWARE_MAX_FPS). */
  setBudget(mode: SpeedMode): void {
    this.softwareFps = SOFTWARE_MAX_FPS[mode];
  }

  /** Points the camera at everything shown. */
  frameView(): void {
    const c = this.creatures;
    if (!c) return;
    let radius = 1;
    const centre = new THREE.Vector3(0, 0.2, 0);
    if (this.stats.content === 'farm' && this.grid) {
      radius = Math.max(1, (Math.max(this.grid.columns * this.grid.spacingZ, this.grid.rows * this.grid.spacingX) / 2) * 1.05);
    } else if (this.lastPoses && this.lastPoses.length >= c.partCount * POSE_FLOATS) {
      // The box around the creature's parts: a humanoid is tall, a quad bot flat.
      const lo = new THREE.Vector3(Infinity, Infinity, Infinity);
      const hi = new THREE.Vector3(-Infinity, -Infinity, -Infinity);
      c.shapes.forEach((shape, i) => {
        const o = i * POSE_FLOATS;
        const r = boundingRadius(shape);
        const p = new THREE.Vector3(this.lastPoses?.[o] ?? 0, this.lastPoses?.[o + 1] ?? 0, this.lastPoses?.[o + 2] ?? 0);
        if (![p.x, p.y, p.z].every(Number.isFinite)) return;
        lo.min(p.clone().subScalar(r));
        hi.max(p.clone().addScalar(r));
      });
      if (Number.isFinite(lo.x) && Number.isFinite(hi.x)) {
        centre.copy(lo).add(hi).multiplyScalar(0.5);
        centre.y = Math.max(0.1, centre.y);
        radius = Math.max(0.6, lo.distanceTo(hi) * 0.75);
      }
    }
    // A lower view for one creature (horizon and sky in sight), higher over a whole farm.
    const farm = this.stats.content === 'farm';
    const dir = (farm ? new THREE.Vector3(0.75, 0.62, 0.9) : new THREE.Vector3(0.8, 0.32, 0.95)).normalize();
    const dist = (radius / Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2))) * (farm ? 0.72 : 1.1);
    this.controls.target.copy(centre);
    this.camera.position.copy(centre).addScaledVector(dir, Math.max(1.2, dist));
    this.controls.update();
    this.fitShadow(radius * 1.3);
    this.sun.target.position.copy(centre);
    this.sun.position.copy(centre).add(new THREE.Vector3(6, 10, 4));
    this.dirty = true;
  }

  /** Screen positions (CSS px in the canvas) of the first `n` shown creatures' first part; test build only. */
  probe(n: number): Array<[number, number]> {
    const c = this.creatures;
    const poses = this.lastPoses;
    if (!__TEST_BUILD__ || !c || !poses) return [];
    return screenPoints(this.camera, poses, this.offsets, { creatures: c.creatures, parts: c.partCount, cssWidth: this.cssWidth, cssHeight: this.cssHeight }, n);
  }

  /** The first creature's bodies against its skinned mesh (null unless the model is shown); test build only. */
  skinProbe(): SkinProbePart[] | null {
    const skin = this.skin;
    if (!__TEST_BUILD__ || !skin?.object.visible || !this.lastPoses) return null;
    return skin.probe(this.lastPoses, this.offsets[0] ?? 0, this.offsets[1] ?? 0);
  }

  /** Read-only numbers for status and tests. */
  get info(): SceneStats {
    return { ...this.stats, creatures: this.creatures?.creatures ?? 0 };
  }

  /** The creature to follow: 0 in a replay, else the farm's leader. */
  private followIndex(): number | null {
    const c = this.creatures;
    const poses = this.lastPoses;
    if (!this.follow || !c || !poses) return null;
    if (this.stats.content === 'single') return 0;
    const stride = c.partCount * POSE_FLOATS;
    let best = -Infinity;
    let index: number | null = null;
    for (let i = 0; i * stride + 2 < poses.length && i < c.creatures; i += 1) {
      const v = this.walking ? (poses[i * stride] as number) : (poses[i * stride + 1] as number);
      if (Number.isFinite(v) && v > best) {
        best = v;
        index = i;
      }
    }
    return index;
  }

  private followStep(dtFrames: number): void {
    const c = this.creatures;
    const poses = this.lastPoses;
    const i = this.followIndex();
    if (i === null || !c || !poses) return;
    const o = i * c.partCount * POSE_FLOATS;
    const x = (poses[o] as number) + (this.offsets[2 * i] ?? 0);
    const z = (poses[o + 2] as number) + (this.offsets[2 * i + 1] ?? 0);
    if (!Number.isFinite(x) || !Number.isFinite(z)) return;
    // Playing, the camera glides after the creature; on a held frame (a still) it is there at once.
    const held = this.replay?.holdFrame !== undefined;
    const t = held ? 1 : 1 - Math.pow(1 - FOLLOW_GAIN, dtFrames);
    const dx = (x - this.controls.target.x) * t;
    const dz = (z - this.controls.target.z) * t;
    if (Math.abs(dx) + Math.abs(dz) < 1e-5) return;
    this.controls.target.x += dx;
    this.controls.target.z += dz;
    this.camera.position.x += dx;
    this.camera.position.z += dz;
    this.sun.target.position.set(this.controls.target.x, 0, this.controls.target.z);
    this.sun.position.set(this.controls.target.x + 6, 10, this.controls.target.z + 4);
    this.dirty = true;
  }

  /** Advances the replay to the frame due now (or to the held frame). */
  private replayStep(now: number): void {
    const r = this.replay;
    if (!r) return;
    const held = r.holdFrame !== undefined && r.holdFrame >= 0 && r.holdFrame < r.frameCount ? r.holdFrame : null;
    this.stats.replayClockMs = Math.max(0, Math.round(now - r.startedAt));
    const frame = held ?? replayFrameAt(now - r.startedAt, r.frameCount, r.dtSeconds);
    if (frame === r.shown) return;
    const size = r.partCount * POSE_FLOATS;
    // The camera is framed on the first frame, as when the replay plays from its start.
    if (r.shown === -1 && this.frame0 && frame !== 0) this.place(r.poses.subarray(0, size));
    r.shown = frame;
    this.place(r.poses.subarray(frame * size, (frame + 1) * size));
    this.onReplayFrame?.(frame);
  }

  private readonly frame = (now: number): void => {
    if (this.disposed) return;
    this.frameHandle = requestAnimationFrame(this.frame);
    if (!this.enabled) return;
    if (this.software && now - this.lastRenderAt < 1000 / this.softwareFps - 2) return;
    const dtFrames = this.lastFrameAt > 0 ? Math.min(10, (now - this.lastFrameAt) / (1000 / 60)) : 1;
    this.lastFrameAt = now;
    this.replayStep(now);
    this.followStep(dtFrames);
    if (this.controls.update()) this.dirty = true;
    if (!this.dirty) return;
    this.dirty = false;
    this.lastRenderAt = now;
    const t0 = performance.now();
    this.renderer.render(this.scene, this.camera);
    const ms = performance.now() - t0;
    this.stats.renderMs = this.stats.framesRendered === 0 ? ms : this.stats.renderMs * 0.9 + ms * 0.1;
    this.stats.framesRendered += 1;
    this.stats.drawnPoseUpdates = this.stats.poseUpdates;
  };

  dispose(): void {
    this.disposed = true;
    cancelAnimationFrame(this.frameHandle);
    this.controls.dispose();
    this.creatures?.dispose();
    this.skin?.dispose();
    this.world.dispose();
    this.material.dispose();
    this.scene.traverse((o) => {
      if (o instanceof THREE.Mesh) {
        o.geometry.dispose();
        const m = o.material as THREE.Material | THREE.Material[];
        if (Array.isArray(m)) m.forEach((x) => x.dispose());
        else m.dispose();
      }
    });
    this.renderer.dispose();
  }
}
