/**
 * Draws a network (see `network-layout.ts` for where things go) as an SVG:
 * nodes as circles coloured by kind, links as strokes whose colour is the
 * weight's sign and width its size, recurrent links as arcs. Each element
 * has a <title>, so hovering shows ids, activation and weight.
 */
import type { NetworkView } from '../protocol/views';
import { layoutNetwork, type PlacedLink, type PlacedNode } from './network-layout';

const SVG_NS = 'http://www.w3.org/2000/svg';
/** Node circle radius in SVG user units. */
const NODE_RADIUS = 11;

function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number>,
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  return el;
}

function titled<T extends SVGElement>(el: T, text: string): T {
  const t = svg('title', {});
  t.textContent = text;
  el.append(t);
  return el;
}

/** Short label drawn inside a node: given names or x1, x2 … for inputs, 1 for the bias (it always outputs 1), y1 … for outputs. */
export function nodeLabel(
  node: PlacedNode,
  inputNames: readonly string[],
  outputNames: readonly string[],
  index: number,
): string {
  if (node.kind === 'bias') return '1';
  if (node.kind === 'input') return inputNames[index] ?? `x${index + 1}`;
  if (node.kind === 'output') return outputNames[index] ?? `y${index + 1}`;
  return '';
}

function linkPath(l: PlacedLink): string {
  if (l.shape === 'self') {
    const r = NODE_RADIUS * 1.6;
    return `M ${l.x1 - 4} ${l.y1 - NODE_RADIUS} C ${l.x1 - r} ${l.y1 - 3 * r}, ${l.x1 + r} ${l.y1 - 3 * r}, ${l.x1 + 4} ${l.y1 - NODE_RADIUS}`;
  }
  if (l.shape === 'recurrent') {
    // Arc below the straight line, so backward links stand apart from forward ones.
    const mx = (l.x1 + l.x2) / 2;
    const my = Math.max(l.y1, l.y2) + 28 + Math.abs(l.x1 - l.x2) * 0.15;
    return `M ${l.x1} ${l.y1} Q ${mx} ${my} ${l.x2} ${l.y2}`;
  }
  if (l.span > 1) {
    // A link that skips columns bends a little (more the more it skips), so it
    // does not run hidden under the nodes and links of the columns between.
    const mx = (l.x1 + l.x2) / 2;
    const my = (l.y1 + l.y2) / 2 - 14 * (l.span - 1);
    return `M ${l.x1} ${l.y1} Q ${mx} ${my} ${l.x2} ${l.y2}`;
  }
  return `M ${l.x1} ${l.y1} L ${l.x2} ${l.y2}`;
}

/** Options of a diagram. */
export interface DiagramOptions {
  width: number;
  height: number;
  inputNames?: readonly string[];
  outputNames?: readonly string[];
  /** Node radius in user units (default 11); smaller for big networks. */
  nodeRadius?: number;
  /** Draw labels inside the nodes (default true; unreadable in big networks, where hovering still names each node). */
  labels?: boolean;
}

/** Renders `net` into a new <svg> element. */
export function renderNetworkDiagram(net: NetworkView, opts: DiagramOptions): SVGSVGElement {
  const layout = layoutNetwork(net, {
    width: opts.width,
    height: opts.height,
    padding: (opts.nodeRadius ?? NODE_RADIUS) * 2.5,
  });
  const root = svg('svg', {
    viewBox: `0 0 ${opts.width} ${opts.height}`,
    class: 'network-diagram',
    role: 'img',
    'aria-label': `network with ${layout.nodes.length} nodes and ${layout.links.length} enabled links`,
  });
  const links = svg('g', { class: 'links' });
  for (const l of layout.links) {
    links.append(
      titled(
        svg('path', {
          d: linkPath(l),
          stroke: l.colour,
          'stroke-width': l.width.toFixed(2),
          fill: 'none',
          'stroke-linecap': 'round',
          class: `link link-${l.shape}`,
          'data-weight': l.weight.toFixed(4),
        }),
        `${l.from} → ${l.to}  weight ${l.weight.toFixed(3)}${l.shape === 'forward' ? '' : ` (${l.shape})`}`,
      ),
    );
  }
  const nodes = svg('g', { class: 'nodes' });
  const counters = { input: 0, output: 0 };
  for (const n of layout.nodes) {
    let index = 0;
    if (n.kind === 'input') index = counters.input++;
    if (n.kind === 'output') index = counters.output++;
    const g = svg('g', { class: `node node-${n.kind}`, transform: `translate(${n.x} ${n.y})`, 'data-node': n.id });
    g.append(svg('circle', { r: opts.nodeRadius ?? NODE_RADIUS }));
    const label = opts.labels === false ? '' : nodeLabel(n, opts.inputNames ?? [], opts.outputNames ?? [], index);
    if (label) {
      const t = svg('text', { 'text-anchor': 'middle', 'dominant-baseline': 'central' });
      t.textContent = label;
      g.append(t);
    }
    nodes.append(
      titled(g, `${n.kind} node ${n.id}${n.kind === 'hidden' || n.kind === 'output' ? `, ${n.activation}` : ''}`),
    );
  }
  root.append(links, nodes);
  return root;
}

/**
 * A text that is equal for two networks exactly when the diagram would draw
 * them the same (nodes, kinds, activations, links, weights, enabled flags):
 * the page redraws the diagram only when the champion's network changed.
 */
export function networkSignature(net: NetworkView): string {
  const nodes = net.nodes.map((n) => `${n.id}:${n.kind}:${n.activation}`).join(',');
  const links = net.links.map((l) => `${l.from}>${l.to}:${l.weight}:${l.enabled ? 1 : 0}`).join(',');
  return `${nodes}|${links}`;
}

/** Each diagram's node circles by node id, and the fill last written to each (found once per diagram). */
const circlesOf = new WeakMap<SVGSVGElement, Map<number, { circle: SVGCircleElement; fill: string }>>();

/**
 * Shows live node values on a diagram drawn by `renderNetworkDiagram`: each
 * node's ring is filled in proportion to |value| (clamped to 1), amber for
 * positive and blue for negative, so a replaying champion's network visibly
 * pulses with its motor commands. Nodes without a value are left as drawn.
 * Called many times a second while a replay runs, so it looks the circles up
 * once per diagram and writes only the fills that change.
 */
export function setNodeActivations(
  root: SVGSVGElement,
  nodeIds: readonly number[],
  values: ArrayLike<number>,
  offset = 0,
): void {
  let circles = circlesOf.get(root);
  if (!circles) {
    circles = new Map();
    for (const g of root.querySelectorAll<SVGGElement>('g.node')) {
      const circle = g.querySelector('circle');
      if (circle) circles.set(Number(g.dataset.node), { circle, fill: '' });
    }
    circlesOf.set(root, circles);
  }
  nodeIds.forEach((id, i) => {
    const entry = circles.get(id);
    const v = values[offset + i] as number;
    if (!entry || !Number.isFinite(v)) return;
    const a = Math.min(1, Math.abs(v));
    // Whole percent steps: finer changes are invisible and would only cost style work.
    const fill = v >= 0 ? `hsl(32 85% ${Math.round(18 + 42 * a)}%)` : `hsl(210 85% ${Math.round(18 + 42 * a)}%)`;
    if (fill === entry.fill) return;
    entry.fill = fill;
    entry.circle.style.fill = fill;
  });
}
