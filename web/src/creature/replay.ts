/**
 * Timing of the champion replay: the recorded episode plays at real time
 * (one frame per physics step), holds its last frame for a moment so the
 * final pose can be seen, and starts over; or it is held at one frame (a
 * still, `#/play?…&t=`). Pure, so it is unit-tested.
 */

/** How long the last frame stays on screen before the replay loops (ms). */
export const REPLAY_HOLD_MS = 800;

/** The frame to show `elapsedMs` after the replay started. */
export function replayFrameAt(
  elapsedMs: number,
  frameCount: number,
  dtSeconds: number,
  holdMs = REPLAY_HOLD_MS,
): number {
  if (frameCount <= 1 || !(dtSeconds > 0) || !Number.isFinite(elapsedMs) || elapsedMs < 0) return 0;
  const playMs = frameCount * dtSeconds * 1000;
  const t = elapsedMs % (playMs + Math.max(0, holdMs));
  return t >= playMs ? frameCount - 1 : Math.min(frameCount - 1, Math.floor(t / (dtSeconds * 1000)));
}

/**
 * The recorded frame at episode time `seconds` (frame `i` is the state
 * after `i` physics steps, frame 0 the start): the nearest one, or null when
 * `seconds` is past the last (the episode ended before) or not a time.
 */
export function frameAtSeconds(seconds: number, frameCount: number, dtSeconds: number): number | null {
  if (!Number.isFinite(seconds) || seconds < 0 || !(dtSeconds > 0) || frameCount < 1) return null;
  const frame = Math.round(seconds / dtSeconds);
  return frame <= frameCount - 1 ? frame : null;
}
