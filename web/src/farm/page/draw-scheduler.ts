/**
 * The one way to ask the farm page for a redraw. Each panel registers the
 * views it draws (a name and a function) and asks for them by name;
 * `invalidate` draws them on a later animation frame, throttled:
 *
 * - at most once per animation frame, and the costly views (charts, network,
 *   tabs) at most every few hundred ms: small populations finish dozens of
 *   generations a second, which must not flood the page;
 * - the costly ones one per frame (uPlot's redraw, the diagram's SVG and the
 *   tabs' DOM each bring their own style, layout and paint), so the end of a
 *   generation never adds up to one long task on the page's thread;
 * - the views that change by themselves while evolution runs are drawn
 *   together, on frames at least PERIODIC_FRAME_MS apart, so they cost the
 *   page ten rendering updates a second at most instead of one per view; the
 *   ones that answer the user (controls, editor status, parameters) are
 *   drawn at once.
 *
 * `drawNow` draws a view in the current task (a click's answer), `drawAll`
 * every view (a new selection).
 */

/** The page's views, in the order a frame draws them. */
export const VIEW_PARTS = [
  'head',
  'controls',
  'stats',
  'progress',
  'evaluator',
  'params',
  'fitness',
  'species',
  'gait',
  'network',
  'activations',
  'tabs',
] as const;
export type ViewPart = (typeof VIEW_PARTS)[number];

/**
 * Least time between two redraws of a view (ms). Every redraw costs the page
 * a rendering update (style, layout, paint), and while evolution keeps every
 * core busy each of those takes many times its CPU time in wall time, so
 * the numbers change a few times a second, not at the frame rate.
 */
const VIEW_MIN_MS: Partial<Record<ViewPart, number>> = {
  tabs: 250,
  fitness: 300,
  species: 300,
  gait: 300,
  network: 700,
  stats: 250,
  progress: 200,
  activations: 100,
};
/** Least time between two frames that redraw the views evolution updates by itself (ms). */
const PERIODIC_FRAME_MS = 100;
const HEAVY: ReadonlySet<ViewPart> = new Set<ViewPart>(['fitness', 'species', 'network', 'tabs']);
const PERIODIC: ReadonlySet<ViewPart> = new Set<ViewPart>([
  'tabs',
  'stats',
  'progress',
  'fitness',
  'species',
  'gait',
  'network',
  'activations',
]);
/** `drawAll` leaves these to their own events (the diagram's activations follow the replay's frames). */
const NOT_IN_DRAW_ALL: ReadonlySet<ViewPart> = new Set<ViewPart>(['activations']);
/** The order `drawAll` draws in. */
const DRAW_ALL_ORDER: readonly ViewPart[] = [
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
];

export class DrawScheduler {
  private readonly renderers = new Map<ViewPart, Array<() => void>>();
  private readonly dirty = new Set<ViewPart>();
  private readonly lastDrawn = new Map<ViewPart, number>();
  private lastPeriodicFrame = -Infinity;
  private frame = 0;
  private timer: ReturnType<typeof setTimeout> | null = null;
  private disposed = false;

  /** Says how to draw (a panel's share of) `part`; a view's functions run in the order registered. */
  register(part: ViewPart, render: () => void): void {
    const list = this.renderers.get(part);
    if (list) list.push(render);
    else this.renderers.set(part, [render]);
  }

  /** Asks for `parts` to be drawn on a coming frame (none: just re-arm for views left waiting). */
  invalidate(...parts: ViewPart[]): void {
    for (const p of parts) this.dirty.add(p);
    // A view that answers the user is drawn on the next frame even while a
    // timer waits for the throttled ones.
    const urgent = parts.some((p) => !PERIODIC.has(p));
    if (this.frame === 0 && (this.timer === null || urgent) && !this.disposed)
      this.frame = requestAnimationFrame((now) => this.draw(now));
  }

  /** Draws `part` now, outside the throttle. */
  drawNow(part: ViewPart): void {
    for (const render of this.renderers.get(part) ?? []) render();
  }

  /** Draws every view now (after a selection, reset or task change) and forgets what was waiting. */
  drawAll(): void {
    this.dirty.clear();
    for (const p of DRAW_ALL_ORDER) if (!NOT_IN_DRAW_ALL.has(p)) this.drawNow(p);
  }

  dispose(): void {
    this.disposed = true;
    cancelAnimationFrame(this.frame);
    if (this.timer !== null) clearTimeout(this.timer);
  }

  private draw(now: number): void {
    this.frame = 0;
    let wait = Infinity;
    let heavyDrawn = false;
    let heavyLeft = false;
    const periodicLeft = this.lastPeriodicFrame + PERIODIC_FRAME_MS - now;
    let periodicDrawn = false;
    const due = (part: ViewPart): boolean => {
      if (!this.dirty.has(part)) return false;
      if (PERIODIC.has(part) && periodicLeft > 1) {
        wait = Math.min(wait, periodicLeft);
        return false;
      }
      const gap = VIEW_MIN_MS[part] ?? 0;
      const left = (this.lastDrawn.get(part) ?? -Infinity) + gap - now;
      if (left > 0) {
        wait = Math.min(wait, left);
        return false;
      }
      if (HEAVY.has(part)) {
        if (heavyDrawn) {
          heavyLeft = true;
          return false;
        }
        heavyDrawn = true;
      }
      if (PERIODIC.has(part)) periodicDrawn = true;
      this.dirty.delete(part);
      this.lastDrawn.set(part, now);
      return true;
    };
    for (const part of VIEW_PARTS) {
      if (!due(part)) continue;
      this.drawNow(part);
      // On a status change (the controller notifies 'status' only then) the
      // pill and the generation counter are drawn together: Paused means the
      // counter holds, so the stats skip their throttle here.
      if (part === 'controls' && this.dirty.delete('stats')) {
        this.lastDrawn.set('stats', now);
        this.drawNow('stats');
      }
    }
    if (periodicDrawn) this.lastPeriodicFrame = now;
    // A costly view left for later is drawn with the next periodic frame.
    if (heavyLeft) wait = Math.min(wait, PERIODIC_FRAME_MS);
    if (wait < Infinity && this.timer === null && !this.disposed) {
      this.timer = setTimeout(() => {
        this.timer = null;
        this.invalidate();
      }, wait);
    }
  }
}
