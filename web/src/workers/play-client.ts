/**
 * The play page's handle on its worker (`play.worker.ts`): one promise per
 * request, answered by id and checked against `protocol/play.ts`. A worker
 * that traps or crashes is replaced on the next request, so a hostile link
 * cannot leave the page without a working worker.
 */
import type { ClipChoice, ExportFps } from '../protocol/env';
import { isPlayToMain, type MainToPlay, type PlayToMain, type ShareDescription, type SharedView } from '../protocol/play';

type Answer = Exclude<PlayToMain, { type: 'play/failed' }>;
type Waiter = { resolve: (a: Answer) => void; reject: (e: Error) => void };
type Request = MainToPlay extends infer M ? (M extends { id: number } ? Omit<M, 'id'> : never) : never;

export class PlayClient {
  private worker: Worker | null = null;
  private nextId = 1;
  private readonly waiting = new Map<number, Waiter>();

  constructor(private readonly module: WebAssembly.Module) {}

  async describe(payload: string): Promise<ShareDescription> {
    const a = await this.request({ type: 'play/describe', payload });
    if (a.type !== 'play/described') throw new Error('unexpected answer');
    return a.description;
  }

  async open(payload: string, taskJson: string, creatureJson: string): Promise<SharedView> {
    const a = await this.request({ type: 'play/open', payload, taskJson, creatureJson });
    if (a.type !== 'play/opened') throw new Error('unexpected answer');
    return a.view;
  }

  /** Opens a fetched run file's champion. */
  async openRun(text: string): Promise<SharedView> {
    const a = await this.request({ type: 'play/open-run', text });
    if (a.type !== 'play/opened') throw new Error('unexpected answer');
    return a.view;
  }

  /** Opens a fetched genome file on a task's files, replayed on episode `seed`. */
  async openGenome(genomeJson: string, taskJson: string, creatureJson: string, seed: number): Promise<SharedView> {
    const a = await this.request({ type: 'play/open-genome', genomeJson, taskJson, creatureJson, seed });
    if (a.type !== 'play/opened') throw new Error('unexpected answer');
    return a.view;
  }

  async genomeJson(): Promise<string> {
    const a = await this.request({ type: 'play/genome' });
    if (a.type !== 'play/genome') throw new Error('unexpected answer');
    return a.json;
  }

  /**
   * The replay as `.glb` and what its clip holds (`note`); with `model`
   * (transferred) on an imported creature's original rig; `clip` chooses a
   * loop, in place, the name (absent: the whole episode).
   */
  async exportAnimation(fps: ExportFps, model?: ArrayBuffer, clip?: ClipChoice): Promise<{ bytes: Uint8Array; note: string }> {
    const a = await this.request({ type: 'play/export', fps, ...(model ? { model } : {}), ...(clip ? { clip } : {}) }, model ? [model] : []);
    if (a.type !== 'play/export') throw new Error('unexpected answer');
    return { bytes: a.bytes, note: a.note };
  }

  terminate(): void {
    this.worker?.terminate();
    this.worker = null;
    for (const w of this.waiting.values()) w.reject(new Error('the shared creature view was closed'));
    this.waiting.clear();
  }

  private request(msg: Request, transfer: Transferable[] = []): Promise<Answer> {
    const worker = this.worker ?? this.start();
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.waiting.set(id, { resolve, reject });
      worker.postMessage({ ...msg, id }, transfer);
    });
  }

  private start(): Worker {
    const worker = new Worker(new URL('./play.worker.ts', import.meta.url), { type: 'module', name: 'shared-creature' });
    this.worker = worker;
    worker.onmessage = (event: MessageEvent<unknown>) => {
      const msg = event.data;
      if (!isPlayToMain(msg)) return;
      const waiter = this.waiting.get(msg.id);
      this.waiting.delete(msg.id);
      if (msg.type === 'play/failed') {
        waiter?.reject(new Error(msg.message));
        if (msg.fatal) this.replace('the worker stopped');
      } else waiter?.resolve(msg);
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
    for (const w of this.waiting.values()) w.reject(new Error(why));
    this.waiting.clear();
  }
}
