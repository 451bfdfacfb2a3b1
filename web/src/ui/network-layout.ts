/**
 * Where each node and link of a network diagram goes. Pure geometry, no DOM,
 * so it is unit-tested and reused by every page that draws a brain (XOR now,
 * creature controllers later); `network-diagram.ts` turns it into SVG.
 *
 * Columns: inputs and bias on the left, outputs on the right, hidden nodes in
 * between at their longest-path depth from the inputs over enabled links
 * (links that close a cycle are drawn as recurrent and do not push depth;
 * links into a source never do).
 * Inside a column nodes are ordered by the mean height of their sources (one
 * barycentre pass, ties by id), which removes most crossings of small nets.
 * Disabled links are not drawn.
 */
import type { DiagramNode, NetworkView } from '../protocol/views';

/** Size of the drawing area in SVG user units. */
export interface LayoutBox {
  width: number;
  height: number;
  /** Empty margin around the nodes' centres, in the same units. */
  padding: number;
}

/** A node with its place. */
export interface PlacedNode extends DiagramNode {
  x: number;
  y: number;
  column: number;
}

/** How a link runs relative to the columns. */
export type LinkShape = 'forward' | 'recurrent' | 'self';

/** A link with its endpoints and its look. */
export interface PlacedLink {
  from: number;
  to: number;
  weight: number;
  x1: number;
  y1: number;
  x2: number;
  y2: number;
  shape: LinkShape;
  /** Columns the link moves right (1 for neighbouring columns; 0 or less for recurrent links). */
  span: number;
  /** Stroke width in user units: thicker for larger |weight|. */
  width: number;
  /** Stroke colour: amber for positive weights, blue for negative, paler when weak. */
  colour: string;
}

/** The whole placed diagram. */
export interface NetworkLayout {
  nodes: PlacedNode[];
  links: PlacedLink[];
  /** Number of columns (≥ 2: sources and outputs). */
  columns: number;
}

/** Thinnest and thickest link strokes, in user units. */
export const MIN_LINK_WIDTH = 0.75;
export const MAX_LINK_WIDTH = 4;

/**
 * Stroke width for a weight: linear in |w| / maxAbs from MIN_LINK_WIDTH to
 * MAX_LINK_WIDTH, so the strongest link of the net is always the thickest.
 */
export function linkWidth(weight: number, maxAbs: number): number {
  const t = maxAbs > 0 ? Math.min(1, Math.abs(weight) / maxAbs) : 0;
  return MIN_LINK_WIDTH + (MAX_LINK_WIDTH - MIN_LINK_WIDTH) * t;
}

/**
 * Stroke colour for a weight: hue 32° (amber) for excitatory, 210° (blue) for
 * inhibitory; lightness falls from 80 % to 55 % as |w| / maxAbs grows.
 */
export function linkColour(weight: number, maxAbs: number): string {
  const t = maxAbs > 0 ? Math.min(1, Math.abs(weight) / maxAbs) : 0;
  const hue = weight >= 0 ? 32 : 210;
  const lightness = Math.round(80 - 25 * t);
  return `hsl(${hue} 85% ${lightness}%)`;
}

const isSource = (n: DiagramNode): boolean => n.kind === 'input' || n.kind === 'bias';

/**
 * Longest-path depth of every node over `edges` (pairs of node ids, no self
 * loops), sources at 0, others at least 1. First a DFS from the sources (then
 * from any node not reached) marks each edge into a node still on the DFS
 * stack as a back edge: those close cycles and are drawn as recurrent. The
 * rest is acyclic, and depths follow in topological order. Iterative
 * throughout, so a long chain cannot overflow the call stack. `nodes` must
 * be in a fixed order (the caller sorts them) for a deterministic result.
 */
function depths(nodes: DiagramNode[], edges: Array<[number, number]>): Map<number, number> {
  const succ = new Map<number, number[]>();
  for (const n of nodes) succ.set(n.id, []);
  for (const [a, b] of edges) succ.get(a)?.push(b);
  for (const list of succ.values()) list.sort((x, y) => x - y);

  const state = new Map<number, 'open' | 'done'>();
  const back = new Set<string>();
  const finished: number[] = [];
  const roots = [...nodes.filter(isSource), ...nodes.filter((n) => !isSource(n))];
  for (const root of roots) {
    if (state.has(root.id)) continue;
    const stack: Array<[number, number]> = [[root.id, 0]];
    state.set(root.id, 'open');
    while (stack.length > 0) {
      const frame = stack[stack.length - 1] as [number, number];
      const list = succ.get(frame[0]) ?? [];
      if (frame[1] < list.length) {
        const next = list[frame[1]] as number;
        frame[1] += 1;
        const s = state.get(next);
        if (s === 'open') back.add(`${frame[0]}>${next}`);
        else if (s === undefined) {
          state.set(next, 'open');
          stack.push([next, 0]);
        }
        continue;
      }
      stack.pop();
      state.set(frame[0], 'done');
      finished.push(frame[0]);
    }
  }

  // Reverse finishing order of a DFS is a topological order of the forward edges.
  const depth = new Map<number, number>();
  for (const n of nodes) depth.set(n.id, isSource(n) ? 0 : 1);
  for (let i = finished.length - 1; i >= 0; i -= 1) {
    const id = finished[i] as number;
    const d = depth.get(id) as number;
    for (const next of succ.get(id) ?? []) {
      if (back.has(`${id}>${next}`)) continue;
      if ((depth.get(next) as number) < d + 1) depth.set(next, d + 1);
    }
  }
  for (const n of nodes) if (isSource(n)) depth.set(n.id, 0);
  return depth;
}

const kindOrder: Record<DiagramNode['kind'], number> = { input: 0, bias: 1, hidden: 2, output: 3 };

/** Places the nodes and links of `net` in `box`. */
export function layoutNetwork(net: NetworkView, box: LayoutBox): NetworkLayout {
  const nodes = [...net.nodes].sort((a, b) => kindOrder[a.kind] - kindOrder[b.kind] || a.id - b.id);
  const ids = new Set(nodes.map((n) => n.id));
  const enabled = net.links.filter((l) => l.enabled && ids.has(l.from) && ids.has(l.to));
  const d = depths(
    nodes,
    enabled.filter((l) => l.from !== l.to).map((l) => [l.from, l.to] as [number, number]),
  );

  let maxHidden = 0;
  for (const n of nodes) if (n.kind === 'hidden') maxHidden = Math.max(maxHidden, d.get(n.id) ?? 1);
  const outputColumn = maxHidden + 1;
  const columnOf = (n: DiagramNode): number =>
    isSource(n) ? 0 : n.kind === 'output' ? outputColumn : Math.min(d.get(n.id) ?? 1, maxHidden);

  const columns: DiagramNode[][] = Array.from({ length: outputColumn + 1 }, () => []);
  for (const n of nodes) columns[columnOf(n)]?.push(n);

  const innerW = Math.max(0, box.width - 2 * box.padding);
  const innerH = Math.max(0, box.height - 2 * box.padding);
  const pos = new Map<number, { x: number; y: number; column: number }>();
  const predsOf = new Map<number, number[]>();
  for (const l of enabled) {
    if (l.from === l.to) continue;
    const list = predsOf.get(l.to) ?? [];
    list.push(l.from);
    predsOf.set(l.to, list);
  }

  columns.forEach((col, c) => {
    let ordered = col;
    if (c > 0) {
      // Barycentre of already placed sources; nodes without one keep id order at the end.
      const bary = (n: DiagramNode): number => {
        const ys = (predsOf.get(n.id) ?? []).map((p) => pos.get(p)?.y).filter((y): y is number => y !== undefined);
        return ys.length > 0 ? ys.reduce((a, b) => a + b, 0) / ys.length : Number.POSITIVE_INFINITY;
      };
      const keyed = col.map((n) => ({ n, key: bary(n) }));
      keyed.sort((a, b) => (a.key === b.key ? a.n.id - b.n.id : a.key - b.key));
      ordered = keyed.map((k) => k.n);
    }
    const x = box.padding + (outputColumn === 0 ? 0 : (innerW * c) / outputColumn);
    ordered.forEach((n, i) => {
      const y = box.padding + (innerH * (i + 0.5)) / ordered.length;
      pos.set(n.id, { x, y, column: c });
    });
  });

  const placedNodes: PlacedNode[] = nodes.map((n) => {
    const p = pos.get(n.id) as { x: number; y: number; column: number };
    return { ...n, x: p.x, y: p.y, column: p.column };
  });

  const maxAbs = enabled.reduce((m, l) => Math.max(m, Number.isFinite(l.weight) ? Math.abs(l.weight) : 0), 0);
  const placedLinks: PlacedLink[] = enabled.map((l) => {
    const a = pos.get(l.from) as { x: number; y: number; column: number };
    const b = pos.get(l.to) as { x: number; y: number; column: number };
    const shape: LinkShape = l.from === l.to ? 'self' : b.column <= a.column ? 'recurrent' : 'forward';
    return {
      from: l.from,
      to: l.to,
      weight: l.weight,
      x1: a.x,
      y1: a.y,
      x2: b.x,
      y2: b.y,
      shape,
      span: b.column - a.column,
      width: linkWidth(l.weight, maxAbs),
      colour: linkColour(l.weight, maxAbs),
    };
  });

  return { nodes: placedNodes, links: placedLinks, columns: outputColumn + 1 };
}
