/**
 * The play page's handle on its worker (`play.worker.ts`): one promise per
 * request, answered by id and checked against `protocol/play.ts`. A worker
 * that traps or crashes is replaced on the next request, so a hostile link
 * cannot leave the page without a working worker.
 */
import type { ClipChoice, ExportFps } from '../protocol/env';
import {
  isPlayToMain,
  type MainToPlay,
  type PlayToMain,
  type ShareDescription,
  type SharedView,
} from '../protocol/play';
import { PendingRequests } from '../protocol/rpc';

type Answer = Exclude<PlayToMain, { type: 'play/failed' }>;
type Request = MainToPlay extends infer M ? (M extends { id: number } ? Omit<M, 'id'> : never) : never;

export class PlayClient {
  private worker: Worker | null = null;
  private readonly pending = new PendingRequests<Answer>();

  constructor(private readonly module: WebAssembly.Module) {}

  describe(payload: string): Promise<ShareDescription> {
    return this.request({ type: 'play/describe', payload }, (a) =>
      a.type === 'play/described' ? a.description : undefined,
    );
  }

  open(payload: string, taskJson: string, creatureJson: string): Promise<SharedView> {
    return this.request({ type: 'play/open', payload, taskJson, creatureJson }, opened);
  }

  /** Opens a fetched run file's champion. */
  openRun(text: string): Promise<SharedView> {
    return this.request({ type: 'play/open-run', text }, opened);
  }

  /** Opens a fetched genome file on a task's files, replayed on episode `seed`. */
  openGenome(genomeJson: string, taskJson: string, creatureJson: string, seed: number): Promise<SharedView> {
    return this.request({ type: 'play/open-genome', genomeJson, taskJson, creatureJson, seed }, opened);
  }

  genomeJson(): Promise<string> {
    return this.request({ type: 'play/genome' }, (a) => (a.type === 'play/genome' ? a.json : undefined));
  }

  /**
   * The replay as `.glb` and what its clip holds (`note`); with `model`
   * (transferred) on an imported creature's original rig; `clip` chooses a
   * loop, in place, the name (absent: the whole episode).
   */
  exportAnimation(
    fps: ExportFps,
    model?: ArrayBuffer,
    clip?: ClipChoice,
  ): Promise<{ bytes: Uint8Array; note: string }> {
    const msg: Request = { type: 'play/export', fps, ...(model ? { model } : {}), ...(clip ? { clip } : {}) };
    return this.request(
      msg,
      (a) => (a.type === 'play/export' ? { bytes: a.bytes, note: a.note } : undefined),
      model ? [model] : [],
    );
  }

  terminate(): void {
    this.worker?.terminate();
    this.worker = null;
    this.pending.rejectAll(new Error('the shared creature view was closed'));
  }

  private request<T>(msg: Request, pick: (a: Answer) => T | undefined, transfer: Transferable[] = []): Promise<T> {
    const worker = this.worker ?? this.start();
    return this.pending.request((id) => worker.postMessage({ ...msg, id }, transfer), pick, { what: msg.type });
  }

  private start(): Worker {
    const worker = new Worker(new URL('./play.worker.ts', import.meta.url), {
      type: 'module',
      name: 'shared-creature',
    });
    this.worker = worker;
    worker.onmessage = (event: MessageEvent<unknown>) => {
      const msg = event.data;
      if (!isPlayToMain(msg)) return;
      if (msg.type === 'play/failed') {
        this.pending.reject(msg.id, new Error(msg.message));
        if (msg.fatal) this.replace('the worker stopped');
      } else this.pending.resolve(msg.id, msg);
    };
    worker.onerror = (event: ErrorEvent) => {
      event.preventDefault();
      this.replace(event.message || 'the worker failed');
    };
    worker.postMessage({ type: 'play/init', module: this.module } satisfies MainToPlay);
    return worker;
  }

  private replace(why: string): void {
    this.worker?.terminate();
    this.worker = null;
    this.pending.rejectAll(new Error(why));
  }
}

/** The view of a shared creature, from an `open…` request's answer. */
function opened(a: Answer): SharedView | undefined {
  return a.type === 'play/opened' ? a.view : undefined;
}
