/**
 * The page's handle on the 3D view. Normally the view renders in a worker
 * on an OffscreenCanvas (`render.worker.ts`): this class owns the canvas
 * element, forwards its pointer and wheel events and its size, and passes
 * on what to show. Where OffscreenCanvas is missing it runs `FarmScene` on
 * the page itself, behind the same methods, so the page does not care
 * (three.js is then loaded on demand: the page's own bundle does not carry it).
 */
import {
  EMPTY_SCENE_STATS,
  isRenderToMain,
  type ForwardedEvent,
  type MainToRender,
  type ReplayData,
  type RenderWorldBox,
  type SceneStats,
  type SkinBinding,
  type SkinProbePart,
} from '../protocol/render';
import type { ProbeFromRender } from '../protocol/render-probes';
import { PendingRequests } from '../protocol/rpc';
import type { SpeedMode } from '../protocol/views';
import type { PartShape } from '../creature/part-shapes';
import type { FarmScene } from './farm-scene';

export { EMPTY_SCENE_STATS };

function forwarded(
  kind: ForwardedEvent['kind'],
  e: PointerEvent | WheelEvent | MouseEvent,
  rect: DOMRect,
): ForwardedEvent {
  const p = e as Partial<PointerEvent> & Partial<WheelEvent>;
  return {
    kind,
    pointerId: p.pointerId ?? 1,
    pointerType: p.pointerType ?? 'mouse',
    button: e.button,
    buttons: e.buttons,
    clientX: e.clientX - rect.left,
    clientY: e.clientY - rect.top,
    deltaX: p.deltaX ?? 0,
    deltaY: p.deltaY ?? 0,
    deltaMode: p.deltaMode ?? 0,
    ctrlKey: e.ctrlKey,
    metaKey: e.metaKey,
    shiftKey: e.shiftKey,
    altKey: e.altKey,
  };
}

export class SceneView {
  readonly canvas: HTMLCanvasElement;
  private worker: Worker | null = null;
  private local: FarmScene | null = null;
  private stats: SceneStats = EMPTY_SCENE_STATS;
  /** Probes awaiting the worker's answer (test build): the answer message itself. */
  private readonly probes = new PendingRequests<ProbeFromRender>();
  private readonly resizeObserver: ResizeObserver;
  private readonly removers: Array<() => void> = [];
  /** Called when the replay shows another frame (at most ~15 times a second). */
  onReplayFrame: ((frame: number) => void) | null = null;
  /** Called if the view fails (the page shows the message). */
  onError: ((message: string) => void) | null = null;

  /** Creates the view in `host`: in a render worker when the browser can, else on the page. */
  static async create(host: HTMLElement): Promise<SceneView> {
    const view = new SceneView(host);
    if (!view.worker) {
      const { FarmScene, isSoftwareWebGL } = await import('./farm-scene');
      const { width, height } = view.size();
      const local = new FarmScene(view.canvas, view.canvas, isSoftwareWebGL());
      local.setSize(width, height, window.devicePixelRatio || 1);
      local.onReplayFrame = (frame) => view.onReplayFrame?.(frame);
      view.local = local;
    }
    return view;
  }

  private constructor(private readonly host: HTMLElement) {
    this.canvas = document.createElement('canvas');
    this.canvas.className = 'scene-canvas';
    this.canvas.dataset.testid = 'scene-canvas';
    this.canvas.tabIndex = 0;
    this.canvas.setAttribute('aria-label', '3D view of the creatures: drag to orbit, wheel to zoom, right-drag to pan');
    host.append(this.canvas);
    const { width, height } = this.size();
    if (typeof this.canvas.transferControlToOffscreen === 'function' && typeof Worker !== 'undefined') {
      const offscreen = this.canvas.transferControlToOffscreen();
      const worker = new Worker(new URL('./render.worker.ts', import.meta.url), { type: 'module', name: 'render' });
      this.worker = worker;
      worker.onmessage = (e: MessageEvent<unknown>) => this.receive(e.data);
      worker.onerror = (e: ErrorEvent) => {
        e.preventDefault();
        this.onError?.(`the 3D view stopped: ${e.message || 'its worker failed'}`);
      };
      this.post({ type: 'render/init', canvas: offscreen, width, height, pixelRatio: window.devicePixelRatio || 1 }, [
        offscreen,
      ]);
      this.forwardEvents();
    }
    this.resizeObserver = new ResizeObserver(() => {
      const s = this.size();
      if (this.worker)
        this.post({ type: 'render/size', width: s.width, height: s.height, pixelRatio: window.devicePixelRatio || 1 });
      else this.local?.setSize(s.width, s.height, window.devicePixelRatio || 1);
    });
    this.resizeObserver.observe(host);
  }

  private size(): { width: number; height: number } {
    return {
      width: Math.max(1, Math.floor(this.host.clientWidth)),
      height: Math.max(1, Math.floor(this.host.clientHeight)),
    };
  }

  private post(msg: MainToRender, transfer: Transferable[] = []): void {
    this.worker?.postMessage(msg, transfer);
  }

  private receive(data: unknown): void {
    if (!isRenderToMain(data)) return;
    switch (data.type) {
      case 'render/ready':
        this.stats = { ...this.stats, software: data.software };
        break;
      case 'render/stats':
        this.stats = data.stats;
        break;
      case 'render/replay-frame':
        this.onReplayFrame?.(data.frame);
        break;
      case 'render/cursor':
        this.canvas.style.cursor = data.cursor;
        break;
      case 'render/error':
        this.onError?.(data.message);
        break;
      default:
        // A probe's answer (test build only; production accepts none).
        if (!__TEST_BUILD__) break;
        this.probes.resolve(data.id, data);
    }
  }

  /** Forwards the canvas's pointer and wheel events to the worker's camera controls. */
  private forwardEvents(): void {
    const c = this.canvas;
    const on = <K extends keyof HTMLElementEventMap>(
      type: K,
      fn: (e: HTMLElementEventMap[K]) => void,
      opts?: AddEventListenerOptions,
    ): void => {
      c.addEventListener(type, fn, opts);
      this.removers.push(() => c.removeEventListener(type, fn, opts));
    };
    const send = (kind: ForwardedEvent['kind'], e: PointerEvent | WheelEvent | MouseEvent): void => {
      this.post({ type: 'render/event', event: forwarded(kind, e, c.getBoundingClientRect()) });
    };
    on('pointerdown', (e) => {
      c.setPointerCapture(e.pointerId);
      c.focus({ preventScroll: true });
      send('pointerdown', e);
    });
    // Moves matter to the camera only while a button is held (a drag).
    on('pointermove', (e) => {
      if (e.buttons !== 0 || c.hasPointerCapture(e.pointerId)) send('pointermove', e);
    });
    on('pointerup', (e) => {
      if (c.hasPointerCapture(e.pointerId)) c.releasePointerCapture(e.pointerId);
      send('pointerup', e);
    });
    on('pointercancel', (e) => send('pointercancel', e));
    on(
      'wheel',
      (e) => {
        e.preventDefault();
        send('wheel', e);
      },
      { passive: false },
    );
    on('contextmenu', (e) => {
      e.preventDefault();
      send('contextmenu', e);
    });
    c.style.touchAction = 'none';
  }

  setCreature(shapes: readonly PartShape[], capacity: number, walking: boolean): void {
    if (this.local) this.local.setCreature(shapes, capacity, walking);
    else this.post({ type: 'render/creature', parts: [...shapes], capacity, walking });
  }

  /** The task world's static boxes (steps, slopes); [] for flat ground. */
  setWorld(boxes: readonly RenderWorldBox[]): void {
    if (this.local) this.local.setWorld(boxes);
    else this.post({ type: 'render/world', boxes: [...boxes] });
  }

  showFarm(count: number, species: Uint32Array): void {
    if (this.local) this.local.showFarm(count, species);
    else this.post({ type: 'render/farm', count, species: species.slice() });
  }

  /** Hands over a pose buffer (transferred to the worker: the caller must not keep using it). */
  setPoses(poses: Float32Array): void {
    if (this.local) this.local.setPoses(poses);
    else this.post({ type: 'render/poses', poses }, [poses.buffer]);
  }

  /**
   * Plays a champion replay, or holds it at `r.holdFrame` (its poses are copied: the caller keeps them).
   * The copy is transferred, not cloned again, so the page's thread copies
   * the recording once.
   */
  playReplay(r: ReplayData): void {
    if (this.local) {
      this.local.playReplay(r);
      return;
    }
    const poses = r.poses.slice();
    const hold = r.holdFrame === undefined ? {} : { holdFrame: r.holdFrame };
    this.post(
      {
        type: 'render/replay',
        poses,
        frameCount: r.frameCount,
        partCount: r.partCount,
        dtSeconds: r.dtSeconds,
        species: r.species,
        ...hold,
      },
      [poses.buffer],
    );
  }

  /**
   * Draws the current creature as its original model (after `setCreature`;
   * `model` is copied, the caller keeps it), or as shapes with nulls.
   */
  setSkin(model: ArrayBuffer | null, binding: SkinBinding | null): void {
    if (this.local) {
      this.local.setSkin(model, binding);
      return;
    }
    const copy = model ? model.slice(0) : null;
    this.post({ type: 'render/skin', model: copy, binding }, copy ? [copy] : []);
  }

  /** Model (true) or bodies as shapes (false), when a model is loaded. */
  setSkinShown(on: boolean): void {
    if (this.local) this.local.setSkinShown(on);
    else this.post({ type: 'render/skin-shown', on });
  }

  /** The first creature's bodies against its skinned mesh, null unless the model is shown (test build; null in production). */
  skinProbe(): Promise<SkinProbePart[] | null> {
    if (!__TEST_BUILD__) return Promise.resolve(null);
    if (this.local) return Promise.resolve(this.local.skinProbe());
    // A view disposed meanwhile answers null, as one that shows no model.
    const parts = (a: ProbeFromRender) => (a.type === 'render/skin-probe-result' ? a.parts : undefined);
    return this.probes
      .request((id) => this.post({ type: 'render/skin-probe', id }), parts, { what: 'the skin probe' })
      .catch(() => null);
  }

  setFollow(on: boolean): void {
    if (this.local) this.local.setFollow(on);
    else this.post({ type: 'render/follow', on });
  }

  frameView(): void {
    if (this.local) this.local.frameView();
    else this.post({ type: 'render/frame-view' });
  }

  setEnabled(on: boolean): void {
    if (this.local) this.local.setEnabled(on);
    else this.post({ type: 'render/enabled', on });
  }

  setBudget(mode: SpeedMode): void {
    if (this.local) this.local.setBudget(mode);
    else this.post({ type: 'render/budget', mode });
  }

  /** Screen positions of the first `n` creatures drawn (test build; none in production). */
  probe(n: number): Promise<Array<[number, number]>> {
    if (!__TEST_BUILD__) return Promise.resolve([]);
    if (this.local) return Promise.resolve(this.local.probe(n));
    // A view disposed meanwhile answers no points.
    const points = (a: ProbeFromRender) => (a.type === 'render/probe-result' ? a.points : undefined);
    return this.probes
      .request((id) => this.post({ type: 'render/probe', id, n }), points, { what: 'the probe' })
      .catch((): Array<[number, number]> => []);
  }

  /** The latest statistics (from the worker, a quarter of a second old at most). */
  get info(): SceneStats {
    return this.local ? this.local.info : this.stats;
  }

  dispose(): void {
    this.resizeObserver.disconnect();
    for (const r of this.removers) r();
    this.worker?.terminate();
    this.worker = null;
    this.local?.dispose();
    this.probes.rejectAll(new Error('the 3D view was disposed'));
    this.canvas.remove();
  }
}
