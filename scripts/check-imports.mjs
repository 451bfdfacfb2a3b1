#!/usr/bin/env node
// Checks the shape of the source trees (issue 8, "the house"):
//
// - no import circle between files, and none between folders, in `web/src`
//   (TypeScript `import` / `export … from` / `import()` with relative paths)
//   and in each `rust/*/src` (Rust `mod` declarations give the module tree;
//   `use crate::…`, `use super::…`, `use self::…` and `crate::…` / `super::…`
//   paths in code are the edges, followed through `pub use` re-exports to the
//   file that defines the item, so a folder's `mod.rs` front door is not a
//   circle with the files behind it; a crate's root file (`lib.rs`, `main.rs`,
//   `bin/*.rs`) counts for circles between files, not between folders);
// - in `web/src`, imports only go down the folder order of WEB_LAYERS (the
//   page below nothing, the geometry of creatures below the farm, the 3D
//   view and the play page), and every folder has its place in it;
// - no source file over MAX_LINES lines unless ALLOWED_LONG_FILES says why;
// - no path to a folder outside the checkout (the sibling `shared`, where the example
//   models once were) in code, tests, scripts or package.json: a clone of
//   this repository alone must build and test (issue 19).
//
// Node built-ins only. Usage:
//   node scripts/check-imports.mjs [web] [rust]      (default: both)
//   node scripts/check-imports.mjs --root DIR [web] [rust]
// `--root` checks another tree laid out like this repository (the unit test's
// fixtures). Exit code 1 when anything is found, with every finding listed.

import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve, sep } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

/** Longest source file accepted without an entry in ALLOWED_LONG_FILES. */
export const MAX_LINES = 600;

/**
 * Source files allowed over MAX_LINES, each with its reason (paths from the
 * repository root, `/` separators). Keep this short: a long file is a room
 * that wants splitting.
 */
export const ALLOWED_LONG_FILES = new Map([
  [
    'rust/fitness-lang/src/compiler.rs',
    'a single-pass recursive-descent parser that emits bytecode as it recognises each rule, with no syntax tree in between; every rule shares one Compiler state (locals, diagnostics, peephole folding), so a split by grammar level would only spread that state across files',
  ],
  [
    'rust/neat-wasm/src/format.rs',
    'the genome and population formats, JSON and binary, and the one assemble step that validates a loaded population for both, side by side so a field added to one form is seen next to the other',
  ],
  [
    'rust/neat-wasm/src/population.rs',
    'advance is the NEAT generation (speciate, stagnation, shares, reproduction) in the order the paper gives it; its tests are in population_tests.rs',
  ],
]);

/**
 * The folders of web/src from the bottom up: a file may import files of its
 * own folder and of folders in lower layers only (not of its layer's other
 * folders, nor higher). `.` is web/src itself (the entry point).
 */
export const WEB_LAYERS = [
  // Message shapes and guards shared by the page and the workers.
  ['protocol'],
  // What a creature is (part shapes, layout, replay, world, task files), the NEAT views, share links, DOM widgets.
  ['creature', 'neat', 'share', 'ui'],
  // The workers' common pieces and clients.
  ['workers'],
  // The environment worker; the 3D view.
  ['workers/env', 'scene'],
  // The farm's page model, the play page, the XOR page.
  ['farm', 'play', 'xor'],
  // The farm page's panels.
  ['farm/page'],
  ['.'],
];

/** Folders of web/src that are generated, not written (wasm-bindgen's output). */
const WEB_GENERATED = ['wasm/pkg'];

const posix = (p) => p.split(sep).join('/');

function walk(dir, ext, skip = () => false) {
  const out = [];
  if (!existsSync(dir)) return out;
  for (const name of readdirSync(dir).sort()) {
    const p = join(dir, name);
    if (skip(p)) continue;
    const st = statSync(p);
    if (st.isDirectory()) out.push(...walk(p, ext, skip));
    else if (name.endsWith(ext)) out.push(p);
  }
  return out;
}

// ------------------------------------------------------------------ cycles

/**
 * The circles of a directed graph (`Map<node, Set<node>>`): one entry per
 * strongly connected component with more than one node (or a self-loop),
 * given as a closed path through it (first node repeated at the end).
 */
export function findCycles(graph) {
  let index = 0;
  const idx = new Map();
  const low = new Map();
  const stack = [];
  const onStack = new Set();
  const components = [];
  const nodes = new Set(graph.keys());
  for (const targets of graph.values()) for (const t of targets) nodes.add(t);
  const edges = (n) => graph.get(n) ?? new Set();
  // Iterative Tarjan, so deep trees do not overflow the stack.
  for (const start of [...nodes].sort()) {
    if (idx.has(start)) continue;
    const work = [[start, [...edges(start)].sort(), 0]];
    idx.set(start, index);
    low.set(start, index);
    index += 1;
    stack.push(start);
    onStack.add(start);
    while (work.length > 0) {
      const frame = work[work.length - 1];
      const [v, succ] = frame;
      if (frame[2] < succ.length) {
        const w = succ[frame[2]];
        frame[2] += 1;
        if (!idx.has(w)) {
          idx.set(w, index);
          low.set(w, index);
          index += 1;
          stack.push(w);
          onStack.add(w);
          work.push([w, [...edges(w)].sort(), 0]);
        } else if (onStack.has(w)) {
          low.set(v, Math.min(low.get(v), idx.get(w)));
        }
        continue;
      }
      work.pop();
      if (work.length > 0) {
        const parent = work[work.length - 1][0];
        low.set(parent, Math.min(low.get(parent), low.get(v)));
      }
      if (low.get(v) === idx.get(v)) {
        const comp = [];
        let w;
        do {
          w = stack.pop();
          onStack.delete(w);
          comp.push(w);
        } while (w !== v);
        if (comp.length > 1 || edges(v).has(v)) components.push(comp.sort());
      }
    }
  }
  return components.map((comp) => cyclePath(graph, comp)).sort((a, b) => a[0].localeCompare(b[0]));
}

/** A shortest closed path through a component, starting at its first node (breadth-first). */
function cyclePath(graph, comp) {
  const inside = new Set(comp);
  const start = comp[0];
  const prev = new Map();
  const queue = [start];
  const seen = new Set([start]);
  while (queue.length > 0) {
    const v = queue.shift();
    for (const w of [...(graph.get(v) ?? [])].sort()) {
      if (!inside.has(w)) continue;
      if (w === start) {
        const path = [start];
        for (let x = v; x !== start; x = prev.get(x)) path.splice(1, 0, x);
        return [...path, start];
      }
      if (!seen.has(w)) {
        seen.add(w);
        prev.set(w, v);
        queue.push(w);
      }
    }
  }
  return [...comp, start];
}

/**
 * The folder graph of a file graph: an edge between two folders for any
 * edge between their files, except edges from `fronts` (a crate's root file:
 * re-exporting the crate's folders is its job, not a dependency of its folder).
 */
export function folderGraph(fileGraph, folderOf, fronts = new Set()) {
  const g = new Map();
  for (const [from, targets] of fileGraph) {
    if (fronts.has(from)) continue;
    const a = folderOf(from);
    for (const to of targets) {
      const b = folderOf(to);
      if (a === b) continue;
      if (!g.has(a)) g.set(a, new Set());
      g.get(a).add(b);
    }
  }
  return g;
}

// ------------------------------------------------------------------ TypeScript

const TS_IMPORT = /^\s*(?:import|export)\s(?:[^;'"]*?\sfrom\s*)?['"]([^'"]+)['"]/gm;
const TS_DYNAMIC = /\bimport\(\s*['"]([^'"]+)['"]\s*\)/g;

function resolveTs(fromFile, spec) {
  if (!spec.startsWith('.')) return null;
  const base = resolve(dirname(fromFile), spec);
  const candidates = [base, base.replace(/\.js$/, '.ts'), `${base}.ts`, join(base, 'index.ts')];
  return candidates.find((c) => c.endsWith('.ts') && existsSync(c)) ?? null;
}

/** The file import graph of a TypeScript tree (paths relative to `root`). */
export function tsGraph(srcDir, root) {
  const skip = (p) => WEB_GENERATED.some((g) => posix(relative(srcDir, p)) === g);
  const files = walk(srcDir, '.ts', skip);
  const graph = new Map();
  for (const f of files) {
    const text = readFileSync(f, 'utf8');
    const targets = new Set();
    for (const re of [TS_IMPORT, TS_DYNAMIC]) {
      for (const m of text.matchAll(re)) {
        const to = resolveTs(f, m[1]);
        if (to && to !== f) targets.add(posix(relative(root, to)));
      }
    }
    graph.set(posix(relative(root, f)), targets);
  }
  return { files: files.map((f) => posix(relative(root, f))), graph };
}

// ------------------------------------------------------------------ Rust

/** Rust text without comments, string and char literals (so braces and paths in them do not count). */
export function stripRust(text) {
  let out = '';
  let i = 0;
  const n = text.length;
  while (i < n) {
    const c = text[i];
    const d = text[i + 1];
    if (c === '/' && d === '/') {
      while (i < n && text[i] !== '\n') i += 1;
    } else if (c === '/' && d === '*') {
      let depth = 1;
      i += 2;
      while (i < n && depth > 0) {
        if (text[i] === '/' && text[i + 1] === '*') ((depth += 1), (i += 2));
        else if (text[i] === '*' && text[i + 1] === '/') ((depth -= 1), (i += 2));
        else {
          if (text[i] === '\n') out += '\n';
          i += 1;
        }
      }
    } else if (
      (c === 'r' || (c === 'b' && d === 'r')) &&
      /^b?r#*"/.test(text.slice(i, i + 40)) &&
      !/\w/.test(text[i - 1] ?? '')
    ) {
      const m = /^b?r(#*)"/.exec(text.slice(i));
      const close = `"${m[1]}`;
      const end = text.indexOf(close, i + m[0].length);
      const stop = end < 0 ? n : end + close.length;
      out += '""' + '\n'.repeat((text.slice(i, stop).match(/\n/g) ?? []).length);
      i = stop;
    } else if (c === '"') {
      i += 1;
      let lines = 0;
      while (i < n && text[i] !== '"') {
        if (text[i] === '\\') i += 1;
        else if (text[i] === '\n') lines += 1;
        i += 1;
      }
      i += 1;
      out += '""' + '\n'.repeat(lines);
    } else if (c === "'") {
      // A char literal ('x', '\n', '\u{..}'), or a lifetime ('a), which stays.
      const m = /^'(?:\\(?:u\{[0-9a-fA-F]+\}|x[0-9a-fA-F]{2}|.)|[^\\'])'/u.exec(text.slice(i, i + 12));
      if (m) {
        out += "' '";
        i += m[0].length;
      } else {
        out += c;
        i += 1;
      }
    } else {
      out += c;
      i += 1;
    }
  }
  return out;
}

/** Expands a use tree (`crate::a::{b::C, d as e, self}`) into paths of segments, with the alias if any; a glob ends in `*`. */
export function expandUseTree(tree) {
  const out = [];
  const splitTop = (s) => {
    const parts = [];
    let depth = 0;
    let from = 0;
    for (let i = 0; i < s.length; i += 1) {
      if (s[i] === '{') depth += 1;
      else if (s[i] === '}') depth -= 1;
      else if (s[i] === ',' && depth === 0) {
        parts.push(s.slice(from, i));
        from = i + 1;
      }
    }
    parts.push(s.slice(from));
    return parts.map((x) => x.trim()).filter(Boolean);
  };
  const segments = (s) =>
    s
      .split('::')
      .map((x) => x.trim())
      .filter(Boolean);
  const walkTree = (prefix, s) => {
    const brace = s.indexOf('{');
    if (brace < 0) {
      const m = /^(.*?)\s+as\s+([A-Za-z_]\w*)$/s.exec(s);
      const segs = segments(m ? m[1] : s);
      if (segs.length === 1 && segs[0] === 'self') out.push({ segs: prefix, alias: m ? m[2] : null });
      else out.push({ segs: [...prefix, ...segs], alias: m ? m[2] : null });
      return;
    }
    const head = segments(s.slice(0, brace));
    for (const part of splitTop(s.slice(brace + 1, s.lastIndexOf('}')))) walkTree([...prefix, ...head], part);
  };
  walkTree([], tree.trim());
  return out;
}

/**
 * One crate's modules: file → { path (module segments), children (name →
 * file), uses, reexports }, from its root file following `mod` declarations.
 */
function rustCrate(rootFile) {
  const modules = new Map();
  const byPath = new Map();
  const visit = (file, path) => {
    if (modules.has(file) || !existsSync(file)) return;
    const text = stripRust(readFileSync(file, 'utf8'));
    const isDirOwner = /(?:^|[\\/])(?:mod|lib|main)\.rs$/.test(file) || path.length === 0;
    const childDir = isDirOwner ? dirname(file) : join(dirname(file), file.slice(dirname(file).length + 1, -3));
    const info = { file, path, text, children: new Map(), inline: inlineModules(text) };
    modules.set(file, info);
    byPath.set(path.join('::'), file);
    for (const m of text.matchAll(/^\s*(?:#\[[^\]]*\]\s*)*(?:pub(?:\([^)]*\))?\s+)?mod\s+([A-Za-z_]\w*)\s*;/gm)) {
      const name = m[1];
      const a = join(childDir, `${name}.rs`);
      const b = join(childDir, name, 'mod.rs');
      const child = existsSync(a) ? a : existsSync(b) ? b : null;
      if (!child) continue;
      info.children.set(name, child);
      visit(child, [...path, name]);
    }
  };
  visit(rootFile, []);
  return { modules, byPath };
}

/** Inline `mod name { … }` blocks of a stripped file: their ranges and names, for `super::` inside them. */
function inlineModules(text) {
  const ranges = [];
  const stack = [];
  let depth = 0;
  const re = /\bmod\s+([A-Za-z_]\w*)\s*\{|[{}]/g;
  for (const m of text.matchAll(re)) {
    if (m[1]) {
      depth += 1;
      stack.push({ name: m[1], depth, start: m.index });
    } else if (m[0] === '{') depth += 1;
    else {
      const top = stack[stack.length - 1];
      if (top && top.depth === depth) {
        stack.pop();
        ranges.push({ start: top.start, end: m.index, names: [...stack.map((s) => s.name), top.name] });
      }
      depth -= 1;
    }
  }
  return ranges;
}

function inlinePathAt(info, pos) {
  let best = [];
  for (const r of info.inline) if (r.start <= pos && pos <= r.end && r.names.length > best.length) best = r.names;
  return best;
}

/** The `use` declarations of a module text (start offset, tree text, whether public). */
function useDecls(text) {
  const out = [];
  for (const m of text.matchAll(/(^|[;{}\s])(pub(?:\([^)]*\))?\s+)?use\s+([^;]+);/g)) {
    out.push({ index: m.index + m[1].length, end: m.index + m[0].length, pub: Boolean(m[2]), tree: m[3] });
  }
  return out;
}

/** The file graph of one crate (paths relative to `root`). */
function rustCrateGraph(rootFile, root) {
  const { modules, byPath } = rustCrate(rootFile);
  const rel = (f) => posix(relative(root, f));
  // Re-exports per module: exported name → the path it names (absolute segments).
  const reexports = new Map();
  const declsOf = new Map();
  for (const info of modules.values()) {
    const decls = useDecls(info.text);
    declsOf.set(info.file, decls);
    const map = new Map();
    for (const d of decls) {
      if (!d.pub) continue;
      for (const u of expandUseTree(d.tree)) {
        const abs = absolute(info, inlinePathAt(info, d.index), u.segs);
        if (!abs) continue;
        const name = u.alias ?? u.segs[u.segs.length - 1];
        if (name && name !== '*') map.set(name, abs);
      }
    }
    reexports.set(info.file, map);
  }

  function absolute(info, inline, segs) {
    if (segs.length === 0) return null;
    let base = [...info.path, ...inline];
    let rest = segs;
    if (rest[0] === 'crate') {
      base = [];
      rest = rest.slice(1);
    } else if (rest[0] === 'self' || rest[0] === 'super') {
      while (rest[0] === 'self' || rest[0] === 'super') {
        if (rest[0] === 'super') base = base.slice(0, -1);
        rest = rest.slice(1);
      }
    } else if (inline.length === 0 && info.children.has(rest[0])) {
      // `use child::Item` names a child module of this one.
    } else return null; // another crate, or a name in scope
    return [...base, ...rest];
  }

  /** The file an absolute path lands in, following re-exports of the item it ends in. */
  function target(abs, depth = 0) {
    let file = byPath.get('') ?? null;
    let i = 0;
    for (; i < abs.length; i += 1) {
      const next = byPath.get(abs.slice(0, i + 1).join('::'));
      if (!next) break;
      file = next;
    }
    if (!file) return null;
    const item = abs[i];
    if (item && item !== '*' && depth < 8) {
      const via = reexports.get(file)?.get(item);
      if (via) return target([...via, ...abs.slice(i + 1)], depth + 1) ?? file;
    }
    return file;
  }

  const graph = new Map();
  for (const info of modules.values()) {
    const targets = new Set();
    const add = (abs) => {
      if (!abs) return;
      const t = target(abs);
      if (t && t !== info.file) targets.add(rel(t));
    };
    const decls = declsOf.get(info.file);
    for (const d of decls)
      for (const u of expandUseTree(d.tree)) add(absolute(info, inlinePathAt(info, d.index), u.segs));
    // Paths in code (`crate::a::f()`, `super::X`), outside the use declarations.
    let code = info.text;
    for (const d of [...decls].reverse())
      code = code.slice(0, d.index) + ' '.repeat(d.end - d.index) + code.slice(d.end);
    for (const m of code.matchAll(/(?<![\w:])((?:crate|super)(?:::[A-Za-z_]\w*)+)/g)) {
      add(absolute(info, inlinePathAt(info, m.index), m[1].split('::')));
    }
    graph.set(rel(info.file), targets);
  }
  return graph;
}

/** The file graph of every crate under `rustDir` (`rust/<crate>/src`): library, main and bin roots. */
export function rustGraph(rustDir, root) {
  const graph = new Map();
  const files = [];
  const crateRoots = new Set();
  if (!existsSync(rustDir)) return { files, graph, roots: crateRoots };
  for (const crate of readdirSync(rustDir).sort()) {
    const src = join(rustDir, crate, 'src');
    if (!existsSync(src) || !statSync(src).isDirectory()) continue;
    files.push(...walk(src, '.rs').map((f) => posix(relative(root, f))));
    const roots = ['lib.rs', 'main.rs'].map((r) => join(src, r)).filter(existsSync);
    const bin = join(src, 'bin');
    if (existsSync(bin)) {
      for (const name of readdirSync(bin).sort()) {
        const p = join(bin, name);
        if (name.endsWith('.rs')) roots.push(p);
        else if (existsSync(join(p, 'main.rs'))) roots.push(join(p, 'main.rs'));
      }
    }
    for (const r of roots) {
      crateRoots.add(posix(relative(root, r)));
      for (const [k, v] of rustCrateGraph(r, root)) graph.set(k, new Set([...(graph.get(k) ?? []), ...v]));
    }
  }
  return { files, graph, roots: crateRoots };
}

// ------------------------------------------------------------------ the check

/** Files over MAX_LINES that the allow-list does not explain. */
export function longFiles(files, root, allowed = ALLOWED_LONG_FILES) {
  const out = [];
  for (const f of files) {
    const lines = readFileSync(join(root, f), 'utf8').split('\n').length - 1;
    if (lines > MAX_LINES && !allowed.has(f)) out.push({ file: f, lines });
  }
  return out;
}

/** Where code, tests and scripts live (paths from the root); each is scanned for OUTSIDE_PATH. */
const CODE_PLACES = ['web/src', 'rust', 'scripts', 'tests', 'playwright', 'python', 'bench', 'package.json'];
const CODE_EXTS = ['.rs', '.ts', '.mts', '.mjs', '.js', '.py', '.toml', '.json', '.sh'];
/** A path that leaves the checkout for the sibling `shared` folder. */
const OUTSIDE_PATH = /\.\.[\\/]+shared\b|['"]\.\.['"]\s*,\s*['"]shared['"]/;

/** Every `file:line` of code under `root` that names a folder outside the checkout. */
export function outsidePaths(root) {
  const out = [];
  const skip = (p) => /[\\/](node_modules|target|pkg|\.venv|dist)$/.test(p);
  for (const place of CODE_PLACES) {
    const abs = join(root, place);
    if (!existsSync(abs)) continue;
    const files = statSync(abs).isDirectory() ? CODE_EXTS.flatMap((e) => walk(abs, e, skip)) : [abs];
    for (const f of [...new Set(files)].sort()) {
      const lines = readFileSync(f, 'utf8').split('\n');
      lines.forEach((line, i) => {
        if (OUTSIDE_PATH.test(line)) out.push(`${posix(relative(root, f))}:${i + 1}`);
      });
    }
  }
  return out.sort();
}

/**
 * Imports against the folder order (`layers`, folders relative to `srcDir`
 * from the bottom up): one line for each import from a folder to one not
 * below it, and one for each folder that has no layer.
 */
export function layerFindings(graph, srcDir, layers = WEB_LAYERS) {
  const layerOf = new Map(layers.flatMap((folders, i) => folders.map((f) => [f, i])));
  const folder = (file) => posix(relative(srcDir, dirname(file))) || '.';
  const out = [];
  const unplaced = new Set();
  for (const [from, targets] of [...graph].sort(([a], [b]) => a.localeCompare(b))) {
    const a = folder(from);
    if (!layerOf.has(a)) unplaced.add(a);
    for (const to of [...targets].sort()) {
      const b = folder(to);
      if (a === b || !layerOf.has(a) || !layerOf.has(b)) continue;
      if (layerOf.get(b) >= layerOf.get(a)) {
        const why = layerOf.get(b) === layerOf.get(a) ? 'beside it' : 'above it';
        out.push(`${from} imports ${to}: ${b} is ${why} in the folder order (WEB_LAYERS in scripts/check-imports.mjs)`);
      }
    }
  }
  for (const f of [...unplaced].sort())
    out.push(`folder ${f} has no place in the folder order (add it to WEB_LAYERS in scripts/check-imports.mjs)`);
  return out;
}

/** Checks the `web` and/or `rust` trees under `root`; returns the findings as lines (empty: clean). */
export function check(root, trees = ['web', 'rust']) {
  const problems = [];
  const report = (label, { files, graph, roots = new Set() }) => {
    for (const c of findCycles(graph)) problems.push(`${label}: import circle between files: ${c.join(' → ')}`);
    const folders = folderGraph(graph, (f) => posix(dirname(f)), roots);
    for (const c of findCycles(folders)) problems.push(`${label}: import circle between folders: ${c.join(' → ')}`);
    for (const { file, lines } of longFiles(files, root))
      problems.push(
        `${label}: ${file} has ${lines} lines (over ${MAX_LINES}; split it or explain it in ALLOWED_LONG_FILES in scripts/check-imports.mjs)`,
      );
  };
  if (trees.includes('web')) {
    const web = tsGraph(join(root, 'web', 'src'), root);
    report('web', web);
    for (const line of layerFindings(web.graph, 'web/src')) problems.push(`web: ${line}`);
  }
  if (trees.includes('rust')) report('rust', rustGraph(join(root, 'rust'), root));
  for (const at of outsidePaths(root))
    problems.push(
      `${at}: a path outside the checkout (the sibling shared folder); a clone of this repository alone must build and test, so keep what it needs inside (the example models are in web/public/models)`,
    );
  return problems;
}

function main(argv) {
  let root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
  const trees = [];
  for (let i = 0; i < argv.length; i += 1) {
    if (argv[i] === '--root') root = resolve(argv[++i] ?? '.');
    else if (argv[i] === 'web' || argv[i] === 'rust') trees.push(argv[i]);
    else {
      console.error(
        `check-imports: unknown argument "${argv[i]}"; usage: node scripts/check-imports.mjs [--root DIR] [web] [rust]`,
      );
      return 2;
    }
  }
  const chosen = trees.length > 0 ? trees : ['web', 'rust'];
  const problems = check(root, chosen);
  for (const p of problems) console.log(p);
  console.log(
    problems.length === 0
      ? `check-imports: ${chosen.join(' and ')}: no import circles, web/src in its folder order, no file over ${MAX_LINES} lines unexplained, no path outside the checkout`
      : `check-imports: ${problems.length} problem${problems.length === 1 ? '' : 's'}`,
  );
  return problems.length === 0 ? 0 : 1;
}

if (process.argv[1] && import.meta.url === pathToFileURL(resolve(process.argv[1])).href)
  process.exitCode = main(process.argv.slice(2));
