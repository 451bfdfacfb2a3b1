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
import { ReplaceableWorker } from './replaceable-worker';

type Answer = Exclude<PlayToMain, { type: 'play/failed' }>;
type Request = MainToPlay extends infer M ? (M extends { id: number } ? Omit<M, 'id'> : never) : never;

export class PlayClient {
  private readonly host: ReplaceableWorker<Answer>;

  constructor(module: WebAssembly.Module) {
    this.host = new ReplaceableWorker({
      spawn: () =>
        new Worker(new URL('./play.worker.ts', import.meta.url), { type: 'module', name: 'shared-creature' }),
      init: (worker) => worker.postMessage({ type: 'play/init', module } satisfies MainToPlay),
      onMessage: (data) => this.receive(data),
      crashed: (event) => event.message || 'the worker failed',
    });
  }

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
    this.host.stop('the shared creature view was closed');
  }

  private request<T>(msg: Request, pick: (a: Answer) => T | undefined, transfer: Transferable[] = []): Promise<T> {
    return this.host.request((id) => ({ ...msg, id }), pick, transfer, { what: msg.type });
  }

  private receive(msg: unknown): void {
    if (!isPlayToMain(msg)) return;
    if (msg.type === 'play/failed') {
      this.host.pending.reject(msg.id, new Error(msg.message));
      if (msg.fatal) this.host.stop('the worker stopped');
    } else this.host.pending.resolve(msg.id, msg);
  }
}

/** The view of a shared creature, from an `open…` request's answer. */
function opened(a: Answer): SharedView | undefined {
  return a.type === 'play/opened' ? a.view : undefined;
}
