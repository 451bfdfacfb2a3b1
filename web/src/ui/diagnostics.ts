/**
 * Placing evaluator diagnostics in the editor's text. fitness-lang reports
 * 1-based lines and columns counted in Unicode characters (code points), end
 * exclusive; CodeMirror places marks by UTF-16 offsets into the document.
 * `diagnosticOffsets` converts a position into offsets of a given text, so a
 * squiggle sits under the right characters even after an emoji. Pure, no
 * DOM, unit-tested. (Reading the checker's JSON is `workers/diagnostics-json.ts`.)
 */
import type { EvaluatorDiagnostic } from '../protocol/views';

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
export function diagnosticOffsets(
  doc: string,
  d: EvaluatorDiagnostic,
  starts: readonly number[] = lineStarts(doc),
): { from: number; to: number } {
  const from = offsetOf(doc, starts, d.line, d.column);
  const to = Math.max(from, offsetOf(doc, starts, d.endLine, d.endColumn));
  return { from, to };
}

/** `line:column message` for status lines and tooltips. */
export function formatDiagnostic(d: EvaluatorDiagnostic): string {
  return `${d.line}:${d.column} ${d.message}`;
}
