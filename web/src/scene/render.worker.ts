/**
 * The render worker: the farm's 3D view (`FarmScene`) on the OffscreenCanvas
 * the page transferred, so WebGL never blocks the page's thread. The orbit
 * camera listens to an element-like proxy that replays the pointer and
 * wheel events the page forwards (`EventProxy`); cursor changes go back to
 * the page. Messages are `MainToRender` / `RenderToMain` in
 * protocol/render.ts.
 */
import { isMainToRender, type ForwardedEvent, type RenderToMain } from '../protocol/render';
import { FarmScene, isSoftwareWebGL, type ControlsElement } from './farm-scene';

declare const self: DedicatedWorkerGlobalScope;

/** How often statistics go to the page (ms). */
const STATS_MS = 250;
/** Least time between two replay-frame messages (ms): the network diagram needs no more. */
const REPLAY_FRAME_MS = 66;

function post(msg: RenderToMain): void {
  self.postMessage(msg);
}

type Listener = (event: unknown) => void;

/**
 * What OrbitControls needs of a DOM element, in a worker: listeners (it
 * registers on the element and on its `ownerDocument`, both this object),
 * the size, a bounding rectangle at the origin (forwarded coordinates are
 * relative to the canvas), pointer capture (done by the page) and a style
 * whose cursor changes are sent to the page.
 */
class EventProxy {
  private readonly listeners = new Map<string, Set<Listener>>();
  clientWidth = 1;
  clientHeight = 1;
  readonly ownerDocument = this;
  readonly style: { touchAction: string; cursor: string };

  constructor() {
    let cursor = 'auto';
    this.style = {
      touchAction: '',
      get cursor() {
        return cursor;
      },
      set cursor(v: string) {
        if (v !== cursor) {
          cursor = v;
          post({ type: 'render/cursor', cursor: v });
        }
      },
    };
  }

  addEventListener(type: string, fn: Listener): void {
    let set = this.listeners.get(type);
    if (!set) {
      set = new Set();
      this.listeners.set(type, set);
    }
    set.add(fn);
  }

  removeEventListener(type: string, fn: Listener): void {
    this.listeners.get(type)?.delete(fn);
  }

  getRootNode(): EventProxy {
    return this;
  }

  getBoundingClientRect(): {
    left: number;
    top: number;
    width: number;
    height: number;
    right: number;
    bottom: number;
    x: number;
    y: number;
  } {
    return {
      left: 0,
      top: 0,
      x: 0,
      y: 0,
      width: this.clientWidth,
      height: this.clientHeight,
      right: this.clientWidth,
      bottom: this.clientHeight,
    };
  }

  setPointerCapture(): void {}
  releasePointerCapture(): void {}
  hasPointerCapture(): boolean {
    return false;
  }
  focus(): void {}

  /** Replays a forwarded event to the listeners, as an event-like object. */
  dispatch(e: ForwardedEvent): void {
    const event = {
      ...e,
      type: e.kind,
      pageX: e.clientX,
      pageY: e.clientY,
      offsetX: e.clientX,
      offsetY: e.clientY,
      isPrimary: true,
      target: this,
      preventDefault() {},
      stopPropagation() {},
    };
    for (const fn of [...(this.listeners.get(e.kind) ?? [])]) fn(event);
  }
}

let scene: FarmScene | null = null;
const proxy = new EventProxy();
let lastReplayFramePost = -Infinity;
/** A replay frame held back by the rate limit, posted when the interval is over (so the last one shown is always reported: a held still's only frame). */
let pendingReplayFrame: number | null = null;

self.onmessage = (event: MessageEvent<unknown>) => {
  const msg = event.data;
  if (!isMainToRender(msg)) {
    post({ type: 'render/error', message: 'the 3D view received a message of unknown shape' });
    return;
  }
  try {
    if (msg.type === 'render/init') {
      if (scene) return;
      const software = isSoftwareWebGL();
      proxy.clientWidth = msg.width;
      proxy.clientHeight = msg.height;
      scene = new FarmScene(msg.canvas, proxy as unknown as ControlsElement, software);
      scene.setSize(msg.width, msg.height, msg.pixelRatio);
      scene.onReplayFrame = (frame) => {
        const wait = REPLAY_FRAME_MS - (performance.now() - lastReplayFramePost);
        if (wait <= 0) {
          lastReplayFramePost = performance.now();
          post({ type: 'render/replay-frame', frame });
          return;
        }
        if (pendingReplayFrame === null) {
          setTimeout(() => {
            if (pendingReplayFrame === null) return;
            lastReplayFramePost = performance.now();
            post({ type: 'render/replay-frame', frame: pendingReplayFrame });
            pendingReplayFrame = null;
          }, wait);
        }
        pendingReplayFrame = frame;
      };
      setInterval(() => {
        if (scene) post({ type: 'render/stats', stats: scene.info });
      }, STATS_MS);
      post({ type: 'render/ready', software });
      return;
    }
    const s = scene;
    if (!s) return;
    switch (msg.type) {
      case 'render/size':
        proxy.clientWidth = msg.width;
        proxy.clientHeight = msg.height;
        s.setSize(msg.width, msg.height, msg.pixelRatio);
        break;
      case 'render/event':
        proxy.dispatch(msg.event);
        break;
      case 'render/creature':
        s.setCreature(msg.parts, msg.capacity, msg.walking);
        break;
      case 'render/world':
        s.setWorld(msg.boxes);
        break;
      case 'render/farm':
        s.showFarm(msg.count, msg.species);
        break;
      case 'render/poses':
        s.setPoses(msg.poses);
        break;
      case 'render/replay':
        s.playReplay(msg);
        break;
      case 'render/skin':
        s.setSkin(msg.model, msg.binding);
        break;
      case 'render/skin-shown':
        s.setSkinShown(msg.on);
        break;
      case 'render/follow':
        s.setFollow(msg.on);
        break;
      case 'render/frame-view':
        s.frameView();
        break;
      case 'render/budget':
        s.setBudget(msg.mode);
        break;
      case 'render/enabled':
        s.setEnabled(msg.on);
        break;
      default:
        // The probes (protocol/render-probes.ts): the test build only; production drops this branch.
        if (__TEST_BUILD__) {
          post(
            msg.type === 'render/probe'
              ? { type: 'render/probe-result', id: msg.id, points: s.probe(msg.n) }
              : { type: 'render/skin-probe-result', id: msg.id, parts: s.skinProbe() },
          );
        }
    }
  } catch (err) {
    post({ type: 'render/error', message: err instanceof Error ? err.message : String(err) });
  }
};
