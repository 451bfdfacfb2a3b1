import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { DrawScheduler, VIEW_PARTS, type ViewPart } from '../web/src/farm/page/draw-scheduler';

/** Animation frames run by hand, at the times the test chooses. */
let frames: Array<(now: number) => void> = [];
function runFrame(now: number): void {
  const due = frames;
  frames = [];
  for (const f of due) f(now);
}

beforeEach(() => {
  frames = [];
  vi.useFakeTimers();
  vi.stubGlobal('requestAnimationFrame', (f: (now: number) => void) => frames.push(f));
  vi.stubGlobal('cancelAnimationFrame', () => undefined);
});
afterEach(() => {
  vi.useRealTimers();
  vi.unstubAllGlobals();
});

/** A scheduler whose every view records its drawing in `drawn`. */
function recording(): { s: DrawScheduler; drawn: ViewPart[] } {
  const s = new DrawScheduler();
  const drawn: ViewPart[] = [];
  for (const p of VIEW_PARTS) s.register(p, () => drawn.push(p));
  return { s, drawn };
}

describe('the farm page’s draw scheduler', () => {
  it('draws what was asked on the next frame, in the page’s order, with every panel’s share', () => {
    const { s, drawn } = recording();
    const second: string[] = [];
    s.register('head', () => second.push('head, second panel'));
    s.invalidate('params', 'head');
    expect(drawn).toEqual([]);
    runFrame(1000);
    expect(drawn).toEqual(['head', 'params']);
    expect(second).toEqual(['head, second panel']);
    runFrame(1016);
    expect(drawn).toEqual(['head', 'params']);
  });

  it('draws the stats with the controls, past their throttle, so Paused and the counter agree', () => {
    const { s, drawn } = recording();
    s.invalidate('stats');
    runFrame(1000);
    expect(drawn).toEqual(['stats']);
    s.invalidate('stats');
    s.invalidate('controls');
    runFrame(1050);
    expect(drawn).toEqual(['stats', 'controls', 'stats']);
  });

  it('keeps a view to its least gap and draws one costly view per frame', () => {
    const { s, drawn } = recording();
    s.invalidate('fitness', 'species');
    runFrame(1000);
    expect(drawn).toEqual(['fitness']);
    // The other costly one waits for the next periodic frame (a timer re-arms the frame).
    vi.advanceTimersByTime(100);
    runFrame(1100);
    expect(drawn).toEqual(['fitness', 'species']);
    // fitness again only 300 ms after it was drawn.
    s.invalidate('fitness');
    vi.advanceTimersByTime(150);
    runFrame(1150);
    expect(drawn).toEqual(['fitness', 'species']);
    vi.advanceTimersByTime(200);
    runFrame(1301);
    expect(drawn).toEqual(['fitness', 'species', 'fitness']);
  });

  it('drawAll draws every view now except the activations and forgets what waited; drawNow draws one', () => {
    const { s, drawn } = recording();
    s.invalidate('activations', 'tabs');
    s.drawAll();
    expect(drawn).toEqual([
      'head',
      'tabs',
      'controls',
      'stats',
      'progress',
      'fitness',
      'species',
      'gait',
      'network',
      'evaluator',
      'params',
    ]);
    drawn.length = 0;
    runFrame(1000);
    expect(drawn).toEqual([]);
    s.drawNow('evaluator');
    expect(drawn).toEqual(['evaluator']);
  });

  it('draws nothing after dispose', () => {
    const { s, drawn } = recording();
    s.dispose();
    s.invalidate('controls');
    runFrame(1000);
    expect(drawn).toEqual([]);
  });
});
