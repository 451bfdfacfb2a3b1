/**
 * The page's handle on the import worker: one promise per import, answered
 * by id. The model's bytes are transferred (not copied). A worker that
 * trapped or crashed is replaced on the next import, so one hostile file
 * cannot switch importing off.
 */
import { isImportToMain, type MainToImport } from '../protocol/import';

type Waiter = { resolve: (json: string) => void; reject: (e: Error) => void };

export class ImportClient {
  private worker: Worker | null = null;
  private nextId = 1;
  private readonly waiting = new Map<number, Waiter>();

  constructor(private readonly module: WebAssembly.Module) {}

  /** Imports `bytes` with the panel's options; resolves with `importGltf`'s JSON text. */
  run(bytes: ArrayBuffer, optionsJson: string): Promise<string> {
    const worker = this.worker ?? this.start();
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.waiting.set(id, { resolve, reject });
      const msg: MainToImport = { type: 'import/run', id, bytes, optionsJson };
      worker.postMessage(msg, [bytes]);
    });
  }

  terminate(): void {
    this.worker?.terminate();
    this.worker = null;
    for (const w of this.waiting.values()) w.reject(new Error('the importer was stopped'));
    this.waiting.clear();
  }

  private start(): Worker {
    const worker = new Worker(new URL('./import.worker.ts', import.meta.url), { type: 'module', name: 'importer' });
    this.worker = worker;
    worker.onmessage = (event: MessageEvent<unknown>) => {
      const msg = event.data;
      if (!isImportToMain(msg) || msg.type === 'import/ready') return;
      const waiter = msg.id === null ? undefined : this.waiting.get(msg.id);
      if (msg.id !== null) this.waiting.delete(msg.id);
      if (msg.type === 'import/result') waiter?.resolve(msg.json);
      else {
        waiter?.reject(new Error(msg.message));
        if (msg.fatal) this.replace();
      }
    };
    worker.onerror = (event: ErrorEvent) => {
      event.preventDefault();
      this.replace();
    };
    const init: MainToImport = { type: 'import/init', module: this.module };
    worker.postMessage(init);
    return worker;
  }

  private replace(): void {
    this.worker?.terminate();
    this.worker = null;
    for (const w of this.waiting.values()) w.reject(new Error('the importer stopped; try again'));
    this.waiting.clear();
  }
}
