/**
 * The importer's worker: its own WASM instance runs `importGltf` on a
 * dropped model, so a 60 MB file or a slow import never blocks the page.
 * A refused file (not glTF, truncated, external URIs, too many bones) is an
 * `import/error` with the importer's message and the worker stays usable;
 * a trap poisons it and the client starts a new one. Messages are
 * `MainToImport` / `ImportToMain` in `protocol/import.ts`.
 */
import { isMainToImport, type ImportToMain } from '../protocol/import';
import { importGltf, instantiate } from './sim-binding';
import { describeFailure } from './worker-kit';

declare const self: DedicatedWorkerGlobalScope;

let ready = false;
let poisoned = false;

function post(msg: ImportToMain): void {
  self.postMessage(msg);
}

self.onmessage = async (event: MessageEvent<unknown>) => {
  const msg = event.data;
  if (poisoned) return;
  if (!isMainToImport(msg)) {
    post({
      type: 'import/error',
      id: null,
      during: 'reading a message',
      message: 'unknown message (or a model over 64 MiB)',
      fatal: false,
    });
    return;
  }
  if (msg.type === 'import/init') {
    if (ready) return;
    try {
      await instantiate(msg.module);
      ready = true;
      post({ type: 'import/ready' });
    } catch (err) {
      poisoned = true;
      post({
        type: 'import/error',
        id: null,
        during: 'starting the importer',
        message: describeFailure(err).message,
        fatal: true,
      });
    }
    return;
  }
  if (!ready) {
    post({
      type: 'import/error',
      id: msg.id,
      during: 'importing the model',
      message: 'the importer is not ready yet',
      fatal: false,
    });
    return;
  }
  try {
    post({ type: 'import/result', id: msg.id, json: importGltf(new Uint8Array(msg.bytes), msg.optionsJson) });
  } catch (err) {
    const d = describeFailure(err);
    if (d.fatal) poisoned = true;
    post({ type: 'import/error', id: msg.id, during: 'importing the model', message: d.message, fatal: d.fatal });
  }
};
