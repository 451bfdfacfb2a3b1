/**
 * The page's handle on the import worker: one promise per import, answered
 * by id. The model's bytes are transferred (not copied). A worker that
 * trapped or crashed is replaced on the next import, so one hostile file
 * cannot switch importing off.
 */
import { isImportToMain, type MainToImport } from '../protocol/import';
import { anyAnswer, PendingRequests } from '../protocol/rpc';

export class ImportClient {
  private worker: Worker | null = null;
  /** Imports in flight; an answer is `importGltf`'s JSON text. */
  private readonly pending = new PendingRequests<string>();

  constructor(private readonly module: WebAssembly.Module) {}

  /** Imports `bytes` with the panel's options; resolves with `importGltf`'s JSON text. */
  run(bytes: ArrayBuffer, optionsJson: string): Promise<string> {
    const worker = this.worker ?? this.start();
    return this.pending.request((id) => {
      const msg: MainToImport = { type: 'import/run', id, bytes, optionsJson };
      worker.postMessage(msg, [bytes]);
    }, anyAnswer);
  }

  terminate(): void {
    this.worker?.terminate();
    this.worker = null;
    this.pending.rejectAll(new Error('the importer was stopped'));
  }

  private start(): Worker {
    const worker = new Worker(new URL('./import.worker.ts', import.meta.url), { type: 'module', name: 'importer' });
    this.worker = worker;
    worker.onmessage = (event: MessageEvent<unknown>) => {
      const msg = event.data;
      if (!isImportToMain(msg) || msg.type === 'import/ready') return;
      if (msg.type === 'import/result') this.pending.resolve(msg.id, msg.json);
      else {
        if (msg.id !== null) this.pending.reject(msg.id, new Error(msg.message));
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
    this.pending.rejectAll(new Error('the importer stopped; try again'));
  }
}
