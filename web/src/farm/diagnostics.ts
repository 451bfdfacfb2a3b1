/**
 * Evaluator diagnostics between the Rust checker and the editor.
 *
 * fitness-lang reports 1-based lines and columns counted in Unicode
 * characters (code points), end exclusive; CodeMirror places marks by UTF-16
 * offsets into the document. `parseDiagnosticsJson` reads what the WASM
 * side returns (accepting `endLine` or `end_line` spellings, checking every
 * field), and `diagnosticOffsets` converts a position into offsets of a given
 * text, so a squiggle sits under the right characters even after an emoji.
 * Pure, no DOM: shared by the workers and the page, unit-tested.
 */
import type { EvaluatorDiagnostic } from '../workers/protocol';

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
    if (typeof v !== 'number' || !Number.isInteger(v) || v < 1) throw new Error(`${path}.${name}: expected a whole number ≥ 1, got ${JSON.stringify(v)}`);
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

/** Start offsets (UTF-16) of every line of `doc`, lines split at `\n`. */
export function lineStarts(doc: string): number[] {
  const starts = [0];
  for (let i = doc.indexOf('\n'); i >= 0; i = doc.indexOf('\n', i + 1)) starts.push(i + 1);
  return starts;
}

/**
 * UTF-16 offset of 1-based `line` and code-point `column` in `doc`, clamped
 * to the line's end (a column past it, as for "missing `)` at end of line",
 * lands on the end) and to the last line.
 */
export function offsetOf(doc: string, starts: readonly number[], line: number, column: number): number {
  const li = Math.min(Math.max(1, line), starts.length) - 1;
  const lineStart = starts[li] as number;
  const lineEnd = li + 1 < starts.length ? (starts[li + 1] as number) - 1 : doc.length;
  let offset = lineStart;
  for (let c = 1; c < column && offset < lineEnd; c += 1) {
    const code = doc.charCodeAt(offset);
    // A high surrogate followed by a low one is one character in two UTF-16 units.
    offset += code >= 0xd800 && code <= 0xdbff && offset + 1 < lineEnd ? 2 : 1;
  }
  return Math.min(offset, lineEnd);
}

/** The `[from, to)` UTF-16 range of a diagnostic in `doc`. */
export function diagnosticOffsets(doc: string, d: EvaluatorDiagnostic, starts: readonly number[] = lineStarts(doc)): { from: number; to: number } {
  const from = offsetOf(doc, starts, d.line, d.column);
  const to = Math.max(from, offsetOf(doc, starts, d.endLine, d.endColumn));
  return { from, to };
}

/** `line:column message` for status lines and tooltips. */
export function formatDiagnostic(d: EvaluatorDiagnostic): string {
  return `${d.line}:${d.column} ${d.message}`;
}
