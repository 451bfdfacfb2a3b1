/**
 * The clock of a champion replay in the 3D view: a recorded episode played
 * at real time in a loop from when it was handed over, or held at one frame
 * (a still). It says which frame is due and hands out that frame's poses;
 * the scene places them.
 */
import { POSE_FLOATS } from '../creature/farm-layout';
import { replayFrameAt } from '../creature/replay';
import type { ReplayData } from '../protocol/render';

export class ReplayClock {
  /** The frame on screen (-1 before the first). */
  shown = -1;

  constructor(
    readonly data: ReplayData,
    private readonly startedAt: number,
  ) {}

  /** Held at a frame (a still) rather than playing. */
  get held(): boolean {
    return this.data.holdFrame !== undefined;
  }

  /** Milliseconds since the replay began (for the statistics). */
  clockMs(now: number): number {
    return Math.max(0, Math.round(now - this.startedAt));
  }

  /** The frame due at `now`: the held one when it is in the recording, else the loop's. */
  frameAt(now: number): number {
    const r = this.data;
    const held = r.holdFrame !== undefined && r.holdFrame >= 0 && r.holdFrame < r.frameCount ? r.holdFrame : null;
    return held ?? replayFrameAt(now - this.startedAt, r.frameCount, r.dtSeconds);
  }

  /** Every part's pose at `frame` (a view into the recording). */
  posesAt(frame: number): Float32Array {
    const size = this.data.partCount * POSE_FLOATS;
    return this.data.poses.subarray(frame * size, (frame + 1) * size);
  }
}
