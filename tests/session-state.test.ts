import { describe, expect, it } from 'vitest';
import {
  initialSession,
  sessionReducer,
  sessionStatus,
  type SessionEffect,
  type SessionEvent,
  type SessionState,
} from '../web/src/workers/env/session-state';

/** Runs `events` from `state`, returning the last state and every effect's kind (with its mode for begin-generation). */
function drive(state: SessionState, ...events: SessionEvent[]): { state: SessionState; effects: string[] } {
  const effects: string[] = [];
  let s = state;
  for (const e of events) {
    const step = sessionReducer(s, e);
    s = step.state;
    effects.push(...step.effects.map(name));
  }
  return { state: s, effects };
}

function name(e: SessionEffect): string {
  if (e.kind === 'begin-generation') return `begin:${e.mode}`;
  if (e.kind === 'post-error') return `error:${e.fatal ? 'fatal' : 'recoverable'}`;
  return e.kind;
}

const idle = (mode: 'turbo' | 'watch' = 'turbo', visible = true): SessionState => initialSession(mode, visible, 0);
const failed = (fatal: boolean, endsGeneration = true): SessionEvent => ({
  type: 'failed',
  during: 'evaluating generation 0',
  message: 'boom',
  fatal,
  endsGeneration,
});

describe('the run session', () => {
  it('starts paused with nothing under way, and Run begins a generation in the chosen mode', () => {
    const s = idle('watch');
    expect(sessionStatus(s)).toEqual({ running: false, mode: 'watch', finishing: false });
    const { state, effects } = drive(s, { type: 'run' });
    expect(effects).toEqual(['post-state', 'begin:watch']);
    expect(state.running).toBe(true);
    // Run again while a generation is under way begins no second one.
    const again = drive(drive(state, { type: 'began', kind: 'watch', generation: 0 }).state, { type: 'run' });
    expect(again.effects).toEqual(['post-state']);
  });

  it('keeps running from generation to generation until paused', () => {
    const running = drive(idle(), { type: 'run' }, { type: 'began', kind: 'turbo', generation: 0 }).state;
    const done = drive(running, { type: 'finished', ranAs: 'turbo' });
    expect(done.effects).toEqual(['post-state', 'post-replay', 'yield-then-pump']);
    expect(drive(done.state, { type: 'pump' }).effects).toEqual(['begin:turbo']);
    // Paused in turbo: the generation in flight finishes, and no next one begins.
    const paused = drive(running, { type: 'pause' });
    expect(paused.effects).toEqual(['post-state']);
    expect(sessionStatus(paused.state)).toEqual({ running: false, mode: 'turbo', finishing: true });
    const after = drive(paused.state, { type: 'finished', ranAs: 'turbo' }, { type: 'pump' });
    expect(after.effects).not.toContain('begin:turbo');
    expect(after.state.inFlight.kind).toBe('none');
  });

  it('steps one generation as fast as it can, then stops', () => {
    const stepped = drive(idle('watch'), { type: 'step' });
    // Step evaluates in turbo even when watch is chosen.
    expect(stepped.effects).toEqual(['begin:turbo', 'post-state']);
    const began = drive(stepped.state, { type: 'began', kind: 'turbo', generation: 0 }).state;
    expect(sessionStatus(began).finishing).toBe(true);
    const done = drive(began, { type: 'finished', ranAs: 'turbo' }, { type: 'pump' });
    expect(done.state.running).toBe(false);
    expect(done.state.stepOnce).toBe(false);
    expect(done.effects).not.toContain('begin:turbo');
  });

  it('fast-forwards a watch generation on Step, and freezes and resumes its clock on pause and run', () => {
    const watching = drive(idle('watch'), { type: 'run' }, { type: 'began', kind: 'watch', generation: 3 }).state;
    const paused = drive(watching, { type: 'pause' });
    expect(paused.effects).toEqual(['freeze-watch', 'post-state']);
    // A frozen watch generation is not finishing: it waits where it is.
    expect(sessionStatus(paused.state).finishing).toBe(false);
    expect(drive(paused.state, { type: 'pause' }).effects).toEqual(['post-state']);
    expect(drive(paused.state, { type: 'run' }).effects).toEqual(['resume-watch', 'post-state']);
    const stepped = drive(paused.state, { type: 'step' });
    expect(stepped.effects).toEqual(['fast-forward-watch', 'post-state']);
    expect(stepped.state.inFlight).toEqual({ kind: 'watch', generation: 3, fast: true });
    expect(sessionStatus(stepped.state).finishing).toBe(true);
  });

  it('finishes a watch generation fast when turbo is chosen while it runs', () => {
    const watching = drive(idle('watch'), { type: 'run' }, { type: 'began', kind: 'watch', generation: 0 }).state;
    const turbo = drive(watching, { type: 'mode', mode: 'turbo' });
    expect(turbo.effects).toEqual(['fast-forward-watch', 'post-state']);
    // The next generation is a turbo one, and its champion is replayed.
    const next = drive(turbo.state, { type: 'finished', ranAs: 'turbo' }, { type: 'pump' });
    expect(next.effects).toEqual(['post-state', 'post-replay', 'yield-then-pump', 'begin:turbo']);
  });

  it('replays the champion only when shown, in turbo, between generations, once there is one', () => {
    const hidden = idle('turbo', false);
    expect(drive(hidden, { type: 'visible', visible: true }).effects).toEqual([]);
    const ran = drive(
      hidden,
      { type: 'step' },
      { type: 'began', kind: 'turbo', generation: 0 },
      { type: 'finished', ranAs: 'turbo' },
    );
    expect(ran.effects).not.toContain('post-replay');
    expect(drive(ran.state, { type: 'visible', visible: true }).effects).toEqual(['post-replay']);
    // While running: not in the middle of a generation (the next finished one brings it).
    const busy = drive(ran.state, { type: 'run' }, { type: 'began', kind: 'turbo', generation: 1 }).state;
    expect(drive(busy, { type: 'visible', visible: true }).effects).toEqual([]);
    // A restored run has a champion from the start.
    expect(drive(initialSession('turbo', false, 7), { type: 'visible', visible: true }).effects).toEqual([
      'post-replay',
    ]);
    // Watch mode streams poses instead.
    const watch = drive(initialSession('watch', true, 7), { type: 'visible', visible: true });
    expect(watch.effects).toEqual([]);
  });

  it('stops on a failure, and a trap poisons the session for good', () => {
    const running = drive(idle(), { type: 'run' }, { type: 'began', kind: 'turbo', generation: 0 }).state;
    const recoverable = drive(running, failed(false));
    expect(recoverable.effects).toEqual(['error:recoverable', 'post-state']);
    expect(recoverable.state.running).toBe(false);
    expect(drive(recoverable.state, { type: 'run' }).effects).toEqual(['post-state', 'begin:turbo']);

    const trapped = drive(running, failed(true));
    expect(trapped.effects).toEqual(['stop-helpers', 'error:fatal']);
    expect(trapped.state.poisoned).toBe(true);
    expect(drive(trapped.state, { type: 'run' }, { type: 'step' }, { type: 'pump' }).effects).toEqual([]);
  });

  it('keeps the generation under way when something else failed', () => {
    const running = drive(idle(), { type: 'run' }, { type: 'began', kind: 'turbo', generation: 4 }).state;
    const s = drive(running, failed(false, false)).state;
    expect(s.inFlight).toEqual({ kind: 'turbo', generation: 4 });
    // So Run does not begin a second generation beside it.
    expect(drive(s, { type: 'run' }).effects).toEqual(['post-state']);
  });

  it('releases everything once on dispose and ignores what comes after', () => {
    const running = drive(idle(), { type: 'run' }, { type: 'began', kind: 'turbo', generation: 0 }).state;
    const disposed = drive(running, { type: 'dispose' });
    expect(disposed.effects).toEqual(['release']);
    const after = drive(
      disposed.state,
      { type: 'dispose' },
      { type: 'run' },
      { type: 'finished', ranAs: 'turbo' },
      { type: 'pump' },
      failed(true),
    );
    expect(after.effects).toEqual([]);
  });
});
