/**
 * The page ↔ the import worker (`workers/import-client.ts` ↔
 * `workers/import.worker.ts`), which turns a dropped rigged glTF model into
 * a creature (`importGltf`) off the main thread: `import/init`,
 * `import/run` (the model's bytes, transferred, and the panel's options);
 * answers `import/ready`, `import/result` (the binding's JSON text) and
 * `import/error` (the importer's message: a refused file is normal).
 */
import { isCount, isFailure, isModule, isObject, isText } from './checks';

/** Largest model the page reads (the importer's own cap). */
export const MAX_MODEL_BYTES = 64 * 1024 * 1024;
/** Longest options text (a few numbers and names). */
export const MAX_IMPORT_OPTIONS_CHARS = 4096;
/** Longest answer text: a creature file, its templates and the rest pose. */
export const MAX_IMPORT_RESULT_CHARS = 4 * 1024 * 1024;

/** Main thread → import worker. */
export type MainToImport =
  | { type: 'import/init'; module: WebAssembly.Module }
  | { type: 'import/run'; id: number; bytes: ArrayBuffer; optionsJson: string };

/** Import worker → main thread. */
export type ImportToMain =
  | { type: 'import/ready' }
  | { type: 'import/result'; id: number; json: string }
  | { type: 'import/error'; id: number | null; during: string; message: string; fatal: boolean };

/** Is `v` a message the import worker understands? */
export function isMainToImport(v: unknown): v is MainToImport {
  if (!isObject(v)) return false;
  switch (v.type) {
    case 'import/init':
      return isModule(v.module);
    case 'import/run':
      return (
        isCount(v.id) &&
        v.bytes instanceof ArrayBuffer &&
        v.bytes.byteLength <= MAX_MODEL_BYTES &&
        isText(v.optionsJson, MAX_IMPORT_OPTIONS_CHARS)
      );
    default:
      return false;
  }
}

/** Is `v` a message the main thread understands from the import worker? */
export function isImportToMain(v: unknown): v is ImportToMain {
  if (!isObject(v)) return false;
  switch (v.type) {
    case 'import/ready':
      return true;
    case 'import/result':
      return isCount(v.id) && isText(v.json, MAX_IMPORT_RESULT_CHARS);
    case 'import/error':
      return (v.id === null || isCount(v.id)) && isFailure(v);
    default:
      return false;
  }
}
