import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { afterEach, describe, expect, it } from 'vitest';
import { check, expandUseTree, findCycles, longFiles, MAX_LINES } from '../scripts/check-imports.mjs';

type Check = (root: string, trees?: string[]) => string[];
const run = check as Check;

const roots: string[] = [];
/** Writes a fixture tree (path → text) into a fresh temporary folder laid out like the repository. */
function tree(files: Record<string, string>): string {
  const root = mkdtempSync(join(tmpdir(), 'check-imports-'));
  roots.push(root);
  for (const [path, text] of Object.entries(files)) {
    const p = join(root, path);
    mkdirSync(dirname(p), { recursive: true });
    writeFileSync(p, text);
  }
  return root;
}
afterEach(() => {
  for (const r of roots.splice(0)) rmSync(r, { recursive: true, force: true });
});

describe('the import check on TypeScript', () => {
  it('passes a clean tree, whatever comments and non-relative imports say', () => {
    const root = tree({
      'web/src/main.ts': "import { a } from './ui/a';\nimport 'three';\nexport * from './ui/b';\n",
      'web/src/ui/a.ts':
        "/**\n * import { main } from '../main';\n */\nimport type { B } from './b';\nexport const a: B = 1;\n",
      'web/src/ui/b.ts': 'export type B = number;\n',
      // Generated code is not ours to arrange.
      'web/src/wasm/pkg/x.ts': "import '../../main';\n",
    });
    expect(run(root, ['web'])).toEqual([]);
  });

  it('finds a circle between files, through multi-line imports and re-exports', () => {
    const root = tree({
      'web/src/a.ts': "import {\n  b,\n} from './b';\nexport const a = b;\n",
      'web/src/b.ts': "export { c as b } from './c.js';\n",
      'web/src/c.ts': "import { a } from './a';\nexport const c = a;\n",
    });
    expect(run(root, ['web'])).toEqual([
      'web: import circle between files: web/src/a.ts → web/src/b.ts → web/src/c.ts → web/src/a.ts',
    ]);
  });

  it('finds a circle between folders that no two files close', () => {
    const root = tree({
      'web/src/farm/page.ts': "import { view } from '../ui/view';\nexport const page = view;\n",
      'web/src/ui/view.ts': 'export const view = 1;\n',
      'web/src/ui/chart.ts': "import { colour } from '../farm/colour';\nexport const chart = colour;\n",
      'web/src/farm/colour.ts': 'export const colour = 2;\n',
    });
    expect(run(root, ['web'])).toEqual([
      'web: import circle between folders: web/src/farm → web/src/ui → web/src/farm',
      // The edge against the folder order is named too.
      'web: web/src/ui/chart.ts imports web/src/farm/colour.ts: farm is above it in the folder order (WEB_LAYERS in scripts/check-imports.mjs)',
    ]);
  });

  it('refuses an import up or across the folder order, and a folder with no place in it', () => {
    const root = tree({
      // The 3D view reaching into the farm's page model (it must use creature/).
      'web/src/scene/farm-scene.ts':
        "import { farmGrid } from '../farm/farm-layout';\nimport { POSE_FLOATS } from '../creature/farm-layout';\nexport const s = farmGrid + POSE_FLOATS;\n",
      'web/src/farm/farm-layout.ts':
        "import { POSE_FLOATS } from '../creature/farm-layout';\nexport const farmGrid = POSE_FLOATS;\n",
      'web/src/creature/farm-layout.ts': 'export const POSE_FLOATS = 7;\n',
      // play and farm are one layer: neither may import the other.
      'web/src/play/play-page.ts': "import { farmGrid } from '../farm/farm-layout';\nexport const p = farmGrid;\n",
      'web/src/gadgets/x.ts': "import { POSE_FLOATS } from '../creature/farm-layout';\nexport const x = POSE_FLOATS;\n",
    });
    expect(run(root, ['web'])).toEqual([
      'web: web/src/play/play-page.ts imports web/src/farm/farm-layout.ts: farm is beside it in the folder order (WEB_LAYERS in scripts/check-imports.mjs)',
      'web: web/src/scene/farm-scene.ts imports web/src/farm/farm-layout.ts: farm is above it in the folder order (WEB_LAYERS in scripts/check-imports.mjs)',
      'web: folder gadgets has no place in the folder order (add it to WEB_LAYERS in scripts/check-imports.mjs)',
    ]);
  });

  it('names a long file unless the allow-list explains it', () => {
    const long = 'export const x = 1;\n'.repeat(MAX_LINES + 1);
    const root = tree({ 'web/src/long.ts': long, 'web/src/ok.ts': 'export const y = 1;\n'.repeat(MAX_LINES) });
    expect(run(root, ['web'])).toEqual([
      `web: web/src/long.ts has ${MAX_LINES + 1} lines (over ${MAX_LINES}; split it or explain it in ALLOWED_LONG_FILES in scripts/check-imports.mjs)`,
    ]);
    expect(longFiles(['web/src/long.ts'], root, new Map([['web/src/long.ts', 'a generated table']]))).toEqual([]);
  });
});

describe('the import check on Rust', () => {
  /** A crate whose folder `shapes/` is a front door: private files, re-exports in mod.rs. */
  const clean = {
    'rust/demo/src/lib.rs': 'pub mod math;\npub mod shapes;\npub use shapes::Shape;\n',
    'rust/demo/src/math.rs':
      '/// `use crate::shapes::Shape` in a comment is not an import.\npub fn square(x: f64) -> f64 { x * x }\n',
    'rust/demo/src/shapes/mod.rs':
      'mod circle;\nmod area;\npub use self::circle::Circle;\npub use area::{area, Shape as Shape};\n',
    'rust/demo/src/shapes/circle.rs': 'use super::Shape;\npub struct Circle(pub f64);\nimpl Shape for Circle {}\n',
    'rust/demo/src/shapes/area.rs':
      'use crate::math::square;\npub trait Shape {}\npub fn area(r: f64) -> f64 { square(r) * 3.14 }\n#[cfg(test)]\nmod tests {\n    use super::*;\n    #[test]\n    fn a() { let s = "}"; assert!(area(1.0) > 3.0 && s.len() == 1); }\n}\n',
    'rust/demo/src/bin/tool.rs': 'use demo::shapes::area;\nfn main() { println!("{}", area(2.0)); }\n',
  };

  it('passes a crate whose mod.rs front doors re-export their files', () => {
    expect(run(tree(clean), ['rust'])).toEqual([]);
  });

  it('finds a circle between files, also through a path in code and a re-export', () => {
    const root = tree({
      ...clean,
      // math now needs a shape, and shapes' area needs math: a real circle.
      'rust/demo/src/math.rs': 'pub fn square(x: f64) -> f64 { let _ = crate::Shape::default; x * x }\n',
    });
    expect(run(root, ['rust'])).toEqual([
      'rust: import circle between files: rust/demo/src/math.rs → rust/demo/src/shapes/area.rs → rust/demo/src/math.rs',
      'rust: import circle between folders: rust/demo/src → rust/demo/src/shapes → rust/demo/src',
    ]);
  });

  it('finds a circle between folders made by two different files', () => {
    const root = tree({
      'rust/demo/src/lib.rs': 'mod model;\nmod scoring;\n',
      'rust/demo/src/model/mod.rs': 'mod task;\nmod spec;\npub use task::Task;\npub use spec::Spec;\n',
      'rust/demo/src/model/task.rs': 'use crate::scoring::Score;\npub struct Task(Score);\n',
      'rust/demo/src/model/spec.rs': 'pub struct Spec;\n',
      'rust/demo/src/scoring/mod.rs': 'mod score;\npub use score::Score;\n',
      'rust/demo/src/scoring/score.rs': 'use crate::model::Spec;\npub struct Score(Spec);\n',
    });
    expect(run(root, ['rust'])).toEqual([
      'rust: import circle between folders: rust/demo/src/model → rust/demo/src/scoring → rust/demo/src/model',
    ]);
  });

  it('expands use trees with groups, aliases and self', () => {
    expect(expandUseTree('crate::a::{b::C, d as e, self, f::{g, h::*}}')).toEqual([
      { segs: ['crate', 'a', 'b', 'C'], alias: null },
      { segs: ['crate', 'a', 'd'], alias: 'e' },
      { segs: ['crate', 'a'], alias: null },
      { segs: ['crate', 'a', 'f', 'g'], alias: null },
      { segs: ['crate', 'a', 'f', 'h', '*'], alias: null },
    ]);
  });
});

describe('finding circles', () => {
  it('reports each circle once, as a closed path', () => {
    const g = new Map([
      ['a', new Set(['b'])],
      ['b', new Set(['c', 'a'])],
      ['c', new Set(['d'])],
      ['d', new Set(['c'])],
      ['e', new Set(['e'])],
    ]);
    expect(findCycles(g)).toEqual([
      ['a', 'b', 'a'],
      ['c', 'd', 'c'],
      ['e', 'e'],
    ]);
    expect(findCycles(new Map([['a', new Set(['b'])]]))).toEqual([]);
  });
});

describe('paths outside the checkout', () => {
  it('names each file and line of code that reaches for the sibling shared folder, in any quoting', () => {
    // The fixtures spell the folder in pieces, so this file itself passes the check.
    const sib = ['sha', 'red'].join('');
    const root = tree({
      'web/src/ok.ts': "import { a } from './shared/a';\nexport const b = a;\n",
      'web/src/shared/a.ts': 'export const a = 1;\n',
      'tests/models.test.ts': `const MODELS = '../${sib}/models';\n`,
      'scripts/bench.mjs': `// fine\nconst dir = join(ROOT, '..', '${sib}', 'models');\n`,
      'rust/x/src/lib.rs': `const M: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../${sib}/models");\n`,
      'package.json': `{ "scripts": { "bench": "node x.mjs ../${sib}/models" } }\n`,
    });
    // (The fixture's own folder has no place in the folder order: that finding is not this test's.)
    const outside = run(root, ['web']).filter((p) => !p.startsWith('web: folder shared'));
    expect(outside.map((p) => p.split(':').slice(0, 2).join(':'))).toEqual([
      'package.json:1',
      'rust/x/src/lib.rs:1',
      'scripts/bench.mjs:2',
      'tests/models.test.ts:1',
    ]);
  });
});

describe('this repository', () => {
  it('has a web tree without circles or unexplained long files, in its folder order', () => {
    expect(run(resolve(__dirname, '..'), ['web'])).toEqual([]);
  });
});
