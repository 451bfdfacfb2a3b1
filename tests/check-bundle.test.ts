import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterEach, describe, expect, it } from 'vitest';
import { MARKERS, productionProblems, scanBuild, testBuildProblems } from '../scripts/check-bundle.mjs';

const dirs: string[] = [];
/** A build folder with these files (path → text). */
function build(files: Record<string, string>): string {
  const dir = mkdtempSync(join(tmpdir(), 'check-bundle-'));
  dirs.push(dir);
  for (const [path, text] of Object.entries(files)) {
    mkdirSync(join(dir, path, '..'), { recursive: true });
    writeFileSync(join(dir, path), text);
  }
  return dir;
}
afterEach(() => {
  for (const d of dirs.splice(0)) rmSync(d, { recursive: true, force: true });
});

describe('the bundle check', () => {
  it('passes a clean production build and names each marker it finds, with its file', () => {
    const clean = scanBuild(
      build({ 'index.html': '<script src="assets/main.js"></script>', 'assets/main.js': 'console.log("farm")' }),
    );
    expect(productionProblems(clean)).toEqual([]);
    const dirty = scanBuild(
      build({
        'index.html': '',
        'assets/main.js': 'window.__farm={}',
        'assets/render.worker.js': 'x.type==="render/probe"',
        'bench/index.html': '',
      }),
    );
    const problems = productionProblems(dirty);
    expect(problems.some((p) => p.startsWith('"__farm"') && p.includes('assets/main.js'))).toBe(true);
    expect(problems.some((p) => p.startsWith('"render/probe"') && p.includes('assets/render.worker.js'))).toBe(true);
    expect(problems.some((p) => p.includes('bench/'))).toBe(true);
  });

  it('requires every marker in the test build, so a renamed one cannot pass unseen', () => {
    const all = scanBuild(
      build({ 'index.html': '', 'assets/all.js': MARKERS.map((m) => m.text).join(' '), 'bench/index.html': '' }),
    );
    expect(testBuildProblems(all)).toEqual([]);
    const missing = scanBuild(
      build({
        'index.html': '',
        'assets/all.js': MARKERS.slice(1)
          .map((m) => m.text)
          .join(' '),
      }),
    );
    const problems = testBuildProblems(missing);
    expect(problems[0]).toContain(`"${MARKERS[0]!.text}"`);
    expect(problems.some((p) => p.includes('no bench/ page'))).toBe(true);
  });
});
