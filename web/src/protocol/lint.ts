/**
 * The page ↔ the lint worker (`workers/lint-client.ts` ↔ `workers/lint.worker.ts`),
 * which checks evaluator text as the user types: `lint/init`, `lint/check`,
 * `lint/names`; answers `lint/ready` (the built-in functions), `lint/result`,
 * `lint/names-result`, `lint/error`.
 */
import { isCount, isFailure, isModule, isObject, isText } from './checks';
import { isDiagnostics, MAX_EVALUATOR_CHARS, MAX_FILE_CHARS, type EvaluatorDiagnostic } from './views';

/** Main thread → lint worker. */
export type MainToLint =
  | { type: 'lint/init'; module: WebAssembly.Module }
  | { type: 'lint/check'; id: number; source: string; taskJson: string; creatureJson: string }
  | { type: 'lint/names'; id: number; taskJson: string; creatureJson: string };

/** Lint worker → main thread. */
export type LintToMain =
  | { type: 'lint/ready'; functions: Array<{ name: string; help: string }> }
  | { type: 'lint/result'; id: number; diagnostics: EvaluatorDiagnostic[] }
  /** The names an evaluator of this task may read (`body.y`, `time`, …), for autocomplete. */
  | { type: 'lint/names-result'; id: number; names: string[] }
  | { type: 'lint/error'; id: number | null; during: string; message: string; fatal: boolean };

/** Is `v` a message the lint worker understands? */
export function isMainToLint(v: unknown): v is MainToLint {
  if (!isObject(v)) return false;
  switch (v.type) {
    case 'lint/init':
      return isModule(v.module);
    case 'lint/check':
      return (
        isCount(v.id) &&
        isText(v.source, MAX_EVALUATOR_CHARS) &&
        isText(v.taskJson, MAX_FILE_CHARS) &&
        isText(v.creatureJson, MAX_FILE_CHARS)
      );
    case 'lint/names':
      return isCount(v.id) && isText(v.taskJson, MAX_FILE_CHARS) && isText(v.creatureJson, MAX_FILE_CHARS);
    default:
      return false;
  }
}

/** Is `v` a message the main thread understands from the lint worker? */
export function isLintToMain(v: unknown): v is LintToMain {
  if (!isObject(v)) return false;
  switch (v.type) {
    case 'lint/ready':
      return (
        Array.isArray(v.functions) &&
        v.functions.every((f) => isObject(f) && typeof f.name === 'string' && typeof f.help === 'string')
      );
    case 'lint/result':
      return isCount(v.id) && isDiagnostics(v.diagnostics);
    case 'lint/names-result':
      return (
        isCount(v.id) &&
        Array.isArray(v.names) &&
        v.names.length <= 100_000 &&
        v.names.every((n) => typeof n === 'string')
      );
    case 'lint/error':
      return (v.id === null || isCount(v.id)) && isFailure(v);
    default:
      return false;
  }
}
