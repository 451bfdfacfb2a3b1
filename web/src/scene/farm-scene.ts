/**
 * The 3D view: the stage (sky, ground, grids, lights: `stage.ts`), the
 * camera that frames and can follow the champion (`follow-camera.ts`), and
 * the creatures themselves (`CreatureInstances`). It renders on demand: only when poses,
 * the camera or the size changed, so an idle or paused farm costs nothing.
 *
 * An imported creature whose model the page has is drawn as that model,
 * its skeleton following the bodies (`SkinnedCreatures`); a toggle shows
 * the bodies as shapes instead.
 *
 * Two ways to show creatures: the farm (a whole generation on a grid, watch
 * mode, fed pose by pose) and a champion replay (one creature, recorded
 * frames played here at real time in a loop, turbo mode, or held at one
 * frame, `replay-clock.ts`; the camera is framed on the first frame either way). The task's
 * world objects (steps, slopes) stand under each creature (`WorldMesh`).
 *
 * No DOM here beyond the canvas and an element-like event source for the
 * camera controls, so the same class runs in the render worker on an
 * OffscreenCanvas (`render.worker.ts`, the normal case: WebGL never blocks
 * the page's thread) or in the page itself where OffscreenCanvas is missing.
 */
import * as THREE from 'three';
import { creatureRadius, farmGrid, POSE_FLOATS, type FarmGrid } from '../creature/farm-layout';
import { boundingRadius, type PartShape } from '../creature/part-shapes';
import {
  EMPTY_SCENE_STATS,
  type RenderWorldBox,
  type ReplayData,
  type SceneStats,
  type SkinBinding,
  type SkinProbePart,
} from '../protocol/render';
import type { SpeedMode } from '../protocol/views';
import { CreatureInstances } from './creature-mesh';
import { FollowCamera, leaderIndex, type ControlsElement } from './follow-camera';
import { ReplayClock } from './replay-clock';
import { screenPoints } from './scene-probes';
import { WorldMesh } from './world-mesh';
import { MAX_SKINNED_CREATURES, SkinnedCreatures } from './skinned-creatures';
import { isSoftwareWebGL, Stage } from './stage';

export { isSoftwareWebGL, type ControlsElement };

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

/** A canvas three.js can render to: the page's canvas element or a worker's OffscreenCanvas. */
export type SceneCanvas = NonNullable<NonNullable<ConstructorParameters<typeof THREE.WebGLRenderer>[0]>['canvas']>;

export class FarmScene {
  readonly renderer: THREE.WebGLRenderer;
  private readonly scene = new THREE.Scene();
  private readonly view: FollowCamera;
  private readonly stage: Stage;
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
  private replay: ReplayClock | null = null;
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
    this.stats = { ...EMPTY_SCENE_STATS, software };
    this.world = new WorldMesh(software);
    // Lambert shading costs fewer operations per pixel than PBR: on a CPU rasteriser that is the frame rate.
    this.material = software
      ? new THREE.MeshLambertMaterial({ color: 0xffffff })
      : new THREE.MeshStandardMaterial({ color: 0xffffff, roughness: 0.55, metalness: 0.05 });
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: !software, powerPreference: 'high-performance' });
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    this.renderer.toneMapping = THREE.ACESFilmicToneMapping;
    this.renderer.toneMappingExposure = 1.0;

    this.view = new FollowCamera(controlsElement, () => (this.dirty = true));
    this.stage = new Stage(this.scene, software, this.world.object);
    this.frameHandle = requestAnimationFrame(this.frame);
  }

  /** The canvas's size in CSS pixels and the screen's pixel ratio. */
  setSize(cssWidth: number, cssHeight: number, pixelRatio: number): void {
    this.cssWidth = Math.max(1, Math.floor(cssWidth));
    this.cssHeight = Math.max(1, Math.floor(cssHeight));
    this.renderer.setPixelRatio(this.software ? SOFTWARE_RESOLUTION : Math.min(Math.max(1, pixelRatio), 2));
    this.renderer.setSize(this.cssWidth, this.cssHeight, false);
    this.view.setAspect(this.cssWidth / this.cssHeight);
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
    this.replay = new ReplayClock(replay, performance.now());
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
    if (binding.parts.length !== this.creatures?.partCount)
      return fail(`the model binds ${binding.parts.length} parts; the creature has ${this.creatures?.partCount ?? 0}`);
    SkinnedCreatures.load(model, binding).then(
      (skin) => {
        if (serial !== this.skinSerial || this.disposed) return skin.dispose();
        this.skin = skin;
        this.scene.add(skin.object);
        this.showSkin();
      },
      (err: unknown) => {
        if (serial === this.skinSerial)
          fail(`three.js could not use the model: ${err instanceof Error ? err.message : String(err)}`);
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
      radius = Math.max(
        1,
        (Math.max(this.grid.columns * this.grid.spacingZ, this.grid.rows * this.grid.spacingX) / 2) * 1.05,
      );
    } else if (this.lastPoses && this.lastPoses.length >= c.partCount * POSE_FLOATS) {
      // The box around the creature's parts: a humanoid is tall, a quad bot flat.
      const lo = new THREE.Vector3(Infinity, Infinity, Infinity);
      const hi = new THREE.Vector3(-Infinity, -Infinity, -Infinity);
      c.shapes.forEach((shape, i) => {
        const o = i * POSE_FLOATS;
        const r = boundingRadius(shape);
        const p = new THREE.Vector3(
          this.lastPoses?.[o] ?? 0,
          this.lastPoses?.[o + 1] ?? 0,
          this.lastPoses?.[o + 2] ?? 0,
        );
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
    this.view.frame(centre, radius, this.stats.content === 'farm');
    this.stage.fitShadow(radius * 1.3);
    this.stage.aimSun(centre);
    this.dirty = true;
  }

  /** Screen positions (CSS px in the canvas) of the first `n` shown creatures' first part; test build only. */
  probe(n: number): Array<[number, number]> {
    const c = this.creatures;
    const poses = this.lastPoses;
    if (!__TEST_BUILD__ || !c || !poses) return [];
    return screenPoints(
      this.view.camera,
      poses,
      this.offsets,
      { creatures: c.creatures, parts: c.partCount, cssWidth: this.cssWidth, cssHeight: this.cssHeight },
      n,
    );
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
    return leaderIndex(poses, c.partCount, c.creatures, this.walking);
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
    const moved = this.view.glide(x, z, dtFrames, this.replay?.held ?? false);
    if (!moved) return;
    this.stage.followSun(moved.x, moved.z);
    this.dirty = true;
  }

  /** Advances the replay to the frame due now (or to the held frame). */
  private replayStep(now: number): void {
    const r = this.replay;
    if (!r) return;
    this.stats.replayClockMs = r.clockMs(now);
    const frame = r.frameAt(now);
    if (frame === r.shown) return;
    // The camera is framed on the first frame, as when the replay plays from its start.
    if (r.shown === -1 && this.frame0 && frame !== 0) this.place(r.posesAt(0));
    r.shown = frame;
    this.place(r.posesAt(frame));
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
    if (this.view.update()) this.dirty = true;
    if (!this.dirty) return;
    this.dirty = false;
    this.lastRenderAt = now;
    const t0 = performance.now();
    this.renderer.render(this.scene, this.view.camera);
    const ms = performance.now() - t0;
    this.stats.renderMs = this.stats.framesRendered === 0 ? ms : this.stats.renderMs * 0.9 + ms * 0.1;
    this.stats.framesRendered += 1;
    this.stats.drawnPoseUpdates = this.stats.poseUpdates;
  };

  dispose(): void {
    this.disposed = true;
    cancelAnimationFrame(this.frameHandle);
    this.view.dispose();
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
