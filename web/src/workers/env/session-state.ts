/**
 * The run session of one environment worker as a pure reducer: what the
 * environment is doing (running or paused, one step asked for, which
 * generation is under way and how, poisoned by a WASM trap, disposed) and
 * what each event makes it do next. `sessionReducer(state, event)` returns
 * the next state and the effects, in order, for the worker glue
 * (`environment.ts`) to carry out against the engine; the glue reports what
 * happened (a generation began, finished or failed) back as events. Keeping
 * the decisions here, with no engine, timer or message port in reach, lets
 * the unit tests drive every path (tests/session-state.test.ts).
 *
 * The rules: pause takes effect at once in watch mode (the creatures
 * freeze) and at the end of the generation in flight in turbo; Step runs
 * one generation as fast as it can (a watch generation under way is
 * fast-forwarded); a failure stops the run, and a trap also poisons the
 * environment for good (the page replaces the worker).
 */
import type { SpeedMode } from '../../protocol/views';

/** Where the generation under way is. */
export type SessionInFlight =
  | { readonly kind: 'none' }
  | { readonly kind: 'turbo'; readonly generation: number }
  /** `fast`: stepped as fast as possible (Step, or turbo chosen while it ran), not at real time. */
  | { readonly kind: 'watch'; readonly generation: number; readonly fast: boolean };

export interface SessionState {
  readonly running: boolean;
  /** Step was asked for: stop after the generation under way (or the one it starts). */
  readonly stepOnce: boolean;
  readonly mode: SpeedMode;
  /** The page shows this environment (replays and poses are worth sending). */
  readonly visible: boolean;
  /** A WASM trap: the instance is unusable, nothing runs any more. */
  readonly poisoned: boolean;
  readonly disposed: boolean;
  readonly inFlight: SessionInFlight;
  /** A generation has been evaluated, so there is a champion to replay. */
  readonly hasChampion: boolean;
}

/** What reaches the session: the page's commands and the glue's reports. */
export type SessionEvent =
  | { readonly type: 'run' }
  | { readonly type: 'pause' }
  | { readonly type: 'step' }
  | { readonly type: 'mode'; readonly mode: SpeedMode }
  | { readonly type: 'visible'; readonly visible: boolean }
  | { readonly type: 'dispose' }
  /** The glue is ready for the next generation (after a finished one's messages were handled). */
  | { readonly type: 'pump' }
  /** The engine began generation `generation`, evaluated as `kind`. */
  | { readonly type: 'began'; readonly kind: 'turbo' | 'watch'; readonly generation: number }
  /** The generation under way was reported (and its checkpoint saved); `ranAs`: how it was evaluated. */
  | { readonly type: 'finished'; readonly ranAs: SpeedMode }
  /**
   * Something failed; `fatal`: a trap (the instance is unusable);
   * `endsGeneration`: it was the generation under way that failed (it is abandoned).
   */
  | {
      readonly type: 'failed';
      readonly during: string;
      readonly message: string;
      readonly fatal: boolean;
      readonly endsGeneration: boolean;
    };

/** What the glue must do, in order. */
export type SessionEffect =
  /**
   * Post `env/state`: `sessionStatus` of the state when the effect is carried
   * out (an effect before it may have begun a generation), with the engine's generation.
   */
  | { readonly kind: 'post-state' }
  /** Begin the engine's next generation and evaluate it as `mode`; report `began`, then `finished` or `failed`. */
  | { readonly kind: 'begin-generation'; readonly mode: SpeedMode }
  /** Note when the watch clock stopped (the creatures freeze). */
  | { readonly kind: 'freeze-watch' }
  /** Shift the watch clock by the time it was frozen and step again now. */
  | { readonly kind: 'resume-watch' }
  /** Step the watch generation as fast as possible from now on (the clock no longer counts). */
  | { readonly kind: 'fast-forward-watch' }
  /** Record the champion's episode and post it as `env/replay`. */
  | { readonly kind: 'post-replay' }
  /** Let pending messages be handled, then report `pump`. */
  | { readonly kind: 'yield-then-pump' }
  /** Post `env/error`. */
  | { readonly kind: 'post-error'; readonly during: string; readonly message: string; readonly fatal: boolean }
  /** Stop the helper workers (after a trap). */
  | { readonly kind: 'stop-helpers' }
  /** Cancel the timers and stop the helper workers (dispose). */
  | { readonly kind: 'release' };

export interface SessionStep {
  readonly state: SessionState;
  readonly effects: readonly SessionEffect[];
}

/** A session before Start: paused, nothing under way. */
export function initialSession(mode: SpeedMode, visible: boolean, generation: number): SessionState {
  return {
    running: false,
    stepOnce: false,
    mode,
    visible,
    poisoned: false,
    disposed: false,
    inFlight: { kind: 'none' },
    hasChampion: generation > 0,
  };
}

/** The `env/state` message's fields for `s` (all but the engine's generation). */
export function sessionStatus(s: SessionState): { running: boolean; mode: SpeedMode; finishing: boolean } {
  // A watch generation freezes where it is on pause; a turbo one (or a
  // watch one fast-forwarded by Step) runs on to its end.
  const f = s.inFlight;
  const finishing = !s.running && (f.kind === 'turbo' || (f.kind === 'watch' && f.fast));
  return { running: s.running, mode: s.mode, finishing };
}

const POST_STATE: SessionEffect = { kind: 'post-state' };

/** Begins the next generation if the session should be running one. */
function pump(s: SessionState): SessionEffect[] {
  if (s.disposed || s.poisoned || !s.running || s.inFlight.kind !== 'none') return [];
  return [{ kind: 'begin-generation', mode: s.mode }];
}

/** The next state and effects for `event`. */
export function sessionReducer(s: SessionState, event: SessionEvent): SessionStep {
  switch (event.type) {
    case 'run': {
      if (s.poisoned || s.disposed) return { state: s, effects: [] };
      const next = { ...s, running: true, stepOnce: false };
      const resume: SessionEffect[] =
        s.inFlight.kind === 'watch' && !s.inFlight.fast && !s.running ? [{ kind: 'resume-watch' }] : [];
      return { state: next, effects: [...resume, POST_STATE, ...pump(next)] };
    }
    case 'pause': {
      if (s.disposed) return { state: s, effects: [] };
      const next = { ...s, running: false, stepOnce: false };
      const freeze: SessionEffect[] =
        s.running && s.inFlight.kind === 'watch' && !s.inFlight.fast ? [{ kind: 'freeze-watch' }] : [];
      return { state: next, effects: [...freeze, POST_STATE] };
    }
    case 'step': {
      if (s.poisoned || s.disposed) return { state: s, effects: [] };
      const f = s.inFlight;
      if (f.kind === 'watch') {
        const next = { ...s, running: false, stepOnce: true, inFlight: { ...f, fast: true } };
        return { state: next, effects: [{ kind: 'fast-forward-watch' }, POST_STATE] };
      }
      const next = { ...s, running: false, stepOnce: true };
      const begin: SessionEffect[] = f.kind === 'none' ? [{ kind: 'begin-generation', mode: 'turbo' }] : [];
      return { state: next, effects: [...begin, POST_STATE] };
    }
    case 'mode': {
      if (s.disposed) return { state: s, effects: [] };
      const f = s.inFlight;
      if (event.mode === 'turbo' && f.kind === 'watch' && s.running && !f.fast) {
        // Finish the generation on screen as fast as possible.
        const next = { ...s, mode: event.mode, inFlight: { ...f, fast: true } };
        return { state: next, effects: [{ kind: 'fast-forward-watch' }, POST_STATE] };
      }
      const next = { ...s, mode: event.mode };
      return { state: next, effects: [POST_STATE] };
    }
    case 'visible': {
      const next = { ...s, visible: event.visible };
      const replay =
        !s.disposed &&
        !s.poisoned &&
        event.visible &&
        s.mode === 'turbo' &&
        s.inFlight.kind === 'none' &&
        s.hasChampion;
      return { state: next, effects: replay ? [{ kind: 'post-replay' }] : [] };
    }
    case 'dispose':
      if (s.disposed) return { state: s, effects: [] };
      return { state: { ...s, disposed: true, running: false }, effects: [{ kind: 'release' }] };
    case 'pump':
      return { state: s, effects: pump(s) };
    case 'began': {
      const inFlight: SessionInFlight =
        event.kind === 'turbo'
          ? { kind: 'turbo', generation: event.generation }
          : { kind: 'watch', generation: event.generation, fast: false };
      return { state: { ...s, inFlight }, effects: [] };
    }
    case 'finished': {
      if (s.disposed || s.poisoned) return { state: { ...s, inFlight: { kind: 'none' } }, effects: [] };
      const stop = s.stepOnce;
      const next = {
        ...s,
        inFlight: { kind: 'none' } as const,
        hasChampion: true,
        stepOnce: false,
        running: stop ? false : s.running,
      };
      const replay: SessionEffect[] =
        next.visible && (event.ranAs === 'turbo' || next.mode === 'turbo') ? [{ kind: 'post-replay' }] : [];
      return { state: next, effects: [POST_STATE, ...replay, { kind: 'yield-then-pump' }] };
    }
    case 'failed': {
      if (s.disposed) return { state: s, effects: [] };
      const inFlight: SessionInFlight = event.endsGeneration ? { kind: 'none' } : s.inFlight;
      const next = { ...s, running: false, stepOnce: false, inFlight, poisoned: s.poisoned || event.fatal };
      const effects: SessionEffect[] = [];
      if (event.fatal) effects.push({ kind: 'stop-helpers' });
      effects.push({ kind: 'post-error', during: event.during, message: event.message, fatal: event.fatal });
      if (!event.fatal) effects.push(POST_STATE);
      return { state: next, effects };
    }
  }
}
