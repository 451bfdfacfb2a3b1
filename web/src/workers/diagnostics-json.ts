/**
 * Reads the evaluator diagnostics JSON the WASM checker returns
 * (`setEvaluator`, `checkEvaluator`): 1-based lines and columns in Unicode
 * characters, end exclusive, accepting `endLine` or `end_line` spellings and
 * checking every field. Used by the workers that call the checker.
 */
import type { EvaluatorDiagnostic } from '../protocol/views';

/** Most diagnostics kept from one check (fitness-lang reports at most 50). */
export const MAX_DIAGNOSTICS = 100;
/** Longest message kept. */
const MAX_MESSAGE_CHARS = 2_000;

type Json = Record<string, unknown>;
const isObject = (v: unknown): v is Json => typeof v === 'object' && v !== null && !Array.isArray(v);

function position(o: Json, names: readonly string[], path: string): number {
  for (const name of names) {
    const v = o[name];
    if (v === undefined) continue;
    if (typeof v !== 'number' || !Number.isInteger(v) || v < 1)
      throw new Error(`${path}.${name}: expected a whole number ≥ 1, got ${JSON.stringify(v)}`);
    return v;
  }
  throw new Error(`${path}: missing ${names.join(' / ')}`);
}

/** Reads the checker's JSON (`[]` when the evaluator is valid); throws an Error naming the bad field. */
export function parseDiagnosticsJson(text: string): EvaluatorDiagnostic[] {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (err) {
    throw new Error(`evaluator diagnostics are not JSON: ${err instanceof Error ? err.message : String(err)}`);
  }
  if (!Array.isArray(value)) throw new Error('evaluator diagnostics: expected a JSON array');
  return value.slice(0, MAX_DIAGNOSTICS).map((d: unknown, i: number) => {
    const path = `diagnostics[${i}]`;
    if (!isObject(d)) throw new Error(`${path}: expected an object`);
    const line = position(d, ['line'], path);
    const column = position(d, ['column'], path);
    let endLine = position(d, ['endLine', 'end_line'], path);
    let endColumn = position(d, ['endColumn', 'end_column'], path);
    if (endLine < line || (endLine === line && endColumn < column)) {
      endLine = line;
      endColumn = column;
    }
    if (typeof d.message !== 'string') throw new Error(`${path}.message: expected a string`);
    const message = d.message.length > MAX_MESSAGE_CHARS ? `${d.message.slice(0, MAX_MESSAGE_CHARS)}…` : d.message;
    return { line, column, endLine, endColumn, message };
  });
}
