/**
 * The shared creature view's read-only test hooks (`window.__play`): where
 * the page is (loading, shown, problem) and what the 3D view draws, so the
 * browser tests read state instead of scraping pixels. Installed in the
 * test build only (`__TEST_BUILD__`, web/vite.config.ts).
 */
import type { SceneStats } from '../protocol/render';
import type { SceneView } from '../scene/scene-view';
import type { KinematicView } from './kinematic-view';

export type PlayState = 'loading' | 'shown' | 'problem';

/** The kinematic replay (exported clip, no physics) as the tests read it. */
export interface KinematicHooks {
  /** Clip seconds now, and the clip's length. */
  time: number;
  duration: number;
  /** Whether WebGL draws it, and frames drawn so far. */
  drawing: boolean;
  framesDrawn: number;
}

export interface PlayHooks {
  state: PlayState;
  readonly scene: SceneStats | null;
  /** Physics replay frames shown so far (the 3D view's replay clock moves; 1 when held). */
  physicsFrames: number;
  /** The recorded frame the 3D view last reported showing (-1 until it shows one). */
  shownFrame: number;
  /** The frame `t=` holds both replays at, null while they play. */
  heldFrame: number | null;
  /** Seconds per physics frame of the replay (0 until shown). */
  dtSeconds: number;
  /** `'loading'`, `'shown'`, or the reason the kinematic replay is missing. */
  kinematicState: string;
  readonly kinematic: KinematicHooks | null;
  /** The physics replay's recorded poses of `frame` (7 floats per part), null when out of range. */
  physicsPose(frame: number): number[] | null;
  /** The kinematic clip's poses at `t` seconds, null until it is loaded. */
  kinematicPose(t: number): number[] | null;
}

/** What the hooks read from the page. */
export interface PlaySources {
  scene(): SceneView | null;
  kinematic(): KinematicView | null;
  replay(): { poses: Float32Array; partCount: number; frameCount: number } | null;
}

declare global {
  interface Window {
    __play?: PlayHooks;
  }
}

/** What the page records as it goes, and the hooks report. */
export type PlayProgress = Pick<
  PlayHooks,
  'state' | 'physicsFrames' | 'shownFrame' | 'heldFrame' | 'dtSeconds' | 'kinematicState'
>;

/** Installs `window.__play` over the page's `progress`; the returned function takes it down with the page. */
export function playHooks(progress: PlayProgress, src: PlaySources): () => void {
  const hooks: PlayHooks = {
    get state() {
      return progress.state;
    },
    get physicsFrames() {
      return progress.physicsFrames;
    },
    get shownFrame() {
      return progress.shownFrame;
    },
    get heldFrame() {
      return progress.heldFrame;
    },
    get dtSeconds() {
      return progress.dtSeconds;
    },
    get kinematicState() {
      return progress.kinematicState;
    },
    get scene() {
      return src.scene()?.info ?? null;
    },
    get kinematic() {
      const k = src.kinematic();
      return k ? { time: k.time, duration: k.duration, drawing: k.drawing, framesDrawn: k.framesDrawn } : null;
    },
    physicsPose(frame: number) {
      const r = src.replay();
      if (!r || !Number.isInteger(frame) || frame < 0 || frame >= r.frameCount) return null;
      return Array.from(r.poses.subarray(frame * r.partCount * 7, (frame + 1) * r.partCount * 7));
    },
    kinematicPose(t: number) {
      const k = src.kinematic();
      return k ? Array.from(k.sample(t)) : null;
    },
  };
  window.__play = hooks;
  return () => {
    if (window.__play === hooks) delete window.__play;
  };
}
