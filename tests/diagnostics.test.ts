import { describe, expect, it } from 'vitest';
import { diagnosticOffsets, formatDiagnostic, lineStarts, offsetOf } from '../web/src/ui/diagnostics';
import { parseDiagnosticsJson } from '../web/src/workers/diagnostics-json';

describe('reading the checker’s diagnostics', () => {
  it('accepts both spellings of the end position', () => {
    const snake = parseDiagnosticsJson(
      '[{"line":2,"column":11,"end_line":2,"end_column":17,"message":"unknown name `bodyy.y`"}]',
    );
    const camel = parseDiagnosticsJson(
      '[{"line":2,"column":11,"endLine":2,"endColumn":17,"message":"unknown name `bodyy.y`"}]',
    );
    expect(snake).toEqual(camel);
    expect(snake[0]).toEqual({ line: 2, column: 11, endLine: 2, endColumn: 17, message: 'unknown name `bodyy.y`' });
    expect(parseDiagnosticsJson('[]')).toEqual([]);
  });

  it('names the bad field', () => {
    expect(() => parseDiagnosticsJson('{}')).toThrow(/expected a JSON array/);
    expect(() => parseDiagnosticsJson('[{"line":0,"column":1,"end_line":1,"end_column":1,"message":"x"}]')).toThrow(
      /diagnostics\[0\]\.line/,
    );
    expect(() => parseDiagnosticsJson('[{"line":1,"column":1,"end_line":1,"message":"x"}]')).toThrow(
      /endColumn \/ end_column/,
    );
    expect(() => parseDiagnosticsJson('[{"line":1,"column":1,"end_line":1,"end_column":2,"message":3}]')).toThrow(
      /message/,
    );
    expect(() => parseDiagnosticsJson('nope')).toThrow(/not JSON/);
  });

  it('turns an end before the start into a point', () => {
    const [d] = parseDiagnosticsJson('[{"line":3,"column":5,"end_line":2,"end_column":1,"message":"m"}]');
    expect(d).toMatchObject({ endLine: 3, endColumn: 5 });
  });
});

describe('placing diagnostics in the editor', () => {
  const doc = 'let h = body.y\nfitness += bodyy.y * time\n';

  it('maps line and column to the offset of that character', () => {
    const { from, to } = diagnosticOffsets(doc, { line: 2, column: 12, endLine: 2, endColumn: 19, message: '' });
    expect(doc.slice(from, to)).toBe('bodyy.y');
  });

  it('counts columns in characters, not UTF-16 units', () => {
    const text = '# 🕷 walks\nfitness += spider.x';
    // 🕷 is one character but two UTF-16 units.
    const { from, to } = diagnosticOffsets(text, { line: 1, column: 5, endLine: 1, endColumn: 10, message: '' });
    expect(text.slice(from, to)).toBe('walks');
  });

  it('clamps positions past the end of a line or the text', () => {
    const starts = lineStarts(doc);
    expect(offsetOf(doc, starts, 1, 99)).toBe(doc.indexOf('\n'));
    expect(offsetOf(doc, starts, 99, 1)).toBe(doc.length);
    const point = diagnosticOffsets('fitness += (1', { line: 1, column: 14, endLine: 1, endColumn: 14, message: '' });
    expect(point).toEqual({ from: 13, to: 13 });
  });

  it('formats as line:column message', () => {
    expect(formatDiagnostic({ line: 2, column: 12, endLine: 2, endColumn: 19, message: 'unknown name' })).toBe(
      '2:12 unknown name',
    );
  });
});
