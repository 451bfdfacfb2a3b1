/**
 * The page's handle on the import worker: one promise per import, answered
 * by id. The model's bytes are transferred (not copied). A worker that
 * trapped or crashed is replaced on the next import, so one hostile file
 * cannot switch importing off.
 */
import { isImportToMain, type MainToImport } from '../protocol/import';
import { anyAnswer } from '../protocol/rpc';
import { ReplaceableWorker } from './replaceable-worker';

/** Why the imports in flight fail when the importer stopped by itself. */
const IMPORTER_STOPPED = 'the importer stopped; try again';

export class ImportClient {
  /** The importer; an answer is `importGltf`'s JSON text. */
  private readonly host: ReplaceableWorker<string>;

  constructor(module: WebAssembly.Module) {
    this.host = new ReplaceableWorker({
      spawn: () => new Worker(new URL('./import.worker.ts', import.meta.url), { type: 'module', name: 'importer' }),
      init: (worker) => worker.postMessage({ type: 'import/init', module } satisfies MainToImport),
      onMessage: (data) => this.receive(data),
      crashed: () => IMPORTER_STOPPED,
    });
  }

  /** Imports `bytes` with the panel's options; resolves with `importGltf`'s JSON text. */
  run(bytes: ArrayBuffer, optionsJson: string): Promise<string> {
    const msg = (id: number): MainToImport => ({ type: 'import/run', id, bytes, optionsJson });
    return this.host.request(msg, anyAnswer, [bytes]);
  }

  terminate(): void {
    this.host.stop('the importer was stopped');
  }

  private receive(msg: unknown): void {
    if (!isImportToMain(msg) || msg.type === 'import/ready') return;
    if (msg.type === 'import/result') this.host.pending.resolve(msg.id, msg.json);
    else {
      if (msg.id !== null) this.host.pending.reject(msg.id, new Error(msg.message));
      if (msg.fatal) this.host.stop(IMPORTER_STOPPED);
    }
  }
}
