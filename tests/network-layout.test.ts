import { describe, expect, it } from 'vitest';
import { layoutNetwork, linkColour, linkWidth, MAX_LINK_WIDTH, MIN_LINK_WIDTH } from '../web/src/ui/network-layout';
import type { NetworkView } from '../web/src/protocol/views';

const box = { width: 400, height: 200, padding: 20 };

/** 2 inputs (0, 1), bias (2), output (3), hidden 4 and 5 in a chain. */
const xorNet: NetworkView = {
  nodes: [
    { id: 3, kind: 'output', activation: 'sigmoid' },
    { id: 0, kind: 'input', activation: 'identity' },
    { id: 1, kind: 'input', activation: 'identity' },
    { id: 2, kind: 'bias', activation: 'identity' },
    { id: 5, kind: 'hidden', activation: 'sigmoid' },
    { id: 4, kind: 'hidden', activation: 'sigmoid' },
  ],
  links: [
    { from: 0, to: 4, weight: 2, enabled: true },
    { from: 1, to: 4, weight: -2, enabled: true },
    { from: 4, to: 5, weight: 1, enabled: true },
    { from: 5, to: 3, weight: 4, enabled: true },
    { from: 2, to: 3, weight: -0.5, enabled: true },
    { from: 0, to: 3, weight: 3, enabled: false },
  ],
};

const byId = (l: ReturnType<typeof layoutNetwork>) => new Map(l.nodes.map((n) => [n.id, n]));

describe('network layout', () => {
  it('puts sources left, hidden by depth, outputs right', () => {
    const layout = layoutNetwork(xorNet, box);
    const n = byId(layout);
    expect(layout.columns).toBe(4);
    expect([0, 1, 2].map((id) => n.get(id)?.column)).toEqual([0, 0, 0]);
    expect(n.get(4)?.column).toBe(1);
    expect(n.get(5)?.column).toBe(2);
    expect(n.get(3)?.column).toBe(3);
    expect(n.get(0)?.x).toBe(box.padding);
    expect(n.get(3)?.x).toBe(box.width - box.padding);
  });

  it('keeps every node inside the padded box', () => {
    for (const node of layoutNetwork(xorNet, box).nodes) {
      expect(node.x).toBeGreaterThanOrEqual(box.padding);
      expect(node.x).toBeLessThanOrEqual(box.width - box.padding);
      expect(node.y).toBeGreaterThanOrEqual(box.padding);
      expect(node.y).toBeLessThanOrEqual(box.height - box.padding);
    }
  });

  it('orders the source column inputs first, then bias', () => {
    const n = byId(layoutNetwork(xorNet, box));
    const ys = [0, 1, 2].map((id) => n.get(id)?.y ?? Number.NaN);
    expect(ys[0]).toBeLessThan(ys[1] as number);
    expect(ys[1]).toBeLessThan(ys[2] as number);
  });

  it('hides disabled links and sizes links by |weight|', () => {
    const layout = layoutNetwork(xorNet, box);
    expect(layout.links).toHaveLength(5);
    expect(layout.links.some((l) => l.from === 0 && l.to === 3)).toBe(false);
    const strongest = layout.links.find((l) => l.from === 5 && l.to === 3);
    const weakest = layout.links.find((l) => l.from === 2 && l.to === 3);
    expect(strongest?.width).toBe(MAX_LINK_WIDTH);
    expect(weakest?.width).toBeLessThan(strongest?.width ?? 0);
    expect(weakest?.colour).toContain('hsl(210');
    expect(strongest?.colour).toContain('hsl(32');
  });

  it('draws cycles as recurrent links and terminates on them', () => {
    const net: NetworkView = {
      nodes: [
        { id: 0, kind: 'input', activation: 'identity' },
        { id: 1, kind: 'output', activation: 'sigmoid' },
        { id: 2, kind: 'hidden', activation: 'tanh' },
        { id: 3, kind: 'hidden', activation: 'tanh' },
      ],
      links: [
        { from: 0, to: 2, weight: 1, enabled: true },
        { from: 2, to: 3, weight: 1, enabled: true },
        { from: 3, to: 2, weight: 1, enabled: true },
        { from: 3, to: 3, weight: 0.5, enabled: true },
        { from: 3, to: 1, weight: 1, enabled: true },
        { from: 1, to: 2, weight: -1, enabled: true },
      ],
    };
    const layout = layoutNetwork(net, box);
    const shapes = new Map(layout.links.map((l) => [`${l.from}-${l.to}`, l.shape]));
    expect(shapes.get('0-2')).toBe('forward');
    expect(shapes.get('2-3')).toBe('forward');
    expect(shapes.get('3-2')).toBe('recurrent');
    expect(shapes.get('3-3')).toBe('self');
    expect(shapes.get('1-2')).toBe('recurrent');
    const n = byId(layout);
    expect(n.get(1)?.column).toBe(layout.columns - 1);
  });

  it('places a hidden node without enabled inputs next to the sources', () => {
    const net: NetworkView = {
      nodes: [
        { id: 0, kind: 'input', activation: 'identity' },
        { id: 1, kind: 'output', activation: 'sigmoid' },
        { id: 2, kind: 'hidden', activation: 'sigmoid' },
      ],
      links: [
        { from: 0, to: 2, weight: 1, enabled: false },
        { from: 2, to: 1, weight: 1, enabled: true },
      ],
    };
    const n = byId(layoutNetwork(net, box));
    expect(n.get(2)?.column).toBe(1);
    expect(n.get(1)?.column).toBe(2);
  });

  it('lays out a long chain without deep recursion', () => {
    const count = 3000;
    const nodes: NetworkView['nodes'] = [
      { id: 0, kind: 'input', activation: 'identity' },
      { id: 1, kind: 'output', activation: 'sigmoid' },
    ];
    const links: NetworkView['links'] = [];
    for (let i = 0; i < count; i += 1) {
      nodes.push({ id: 2 + i, kind: 'hidden', activation: 'sigmoid' });
      links.push({ from: i === 0 ? 0 : 1 + i, to: 2 + i, weight: 1, enabled: true });
    }
    links.push({ from: 1 + count, to: 1, weight: 1, enabled: true });
    // Reverse the node list so the DFS starts at the far end of the chain.
    const layout = layoutNetwork({ nodes: nodes.reverse(), links }, box);
    expect(layout.columns).toBe(count + 2);
  });

  it('is the same for the same input, whatever the node order', () => {
    const a = layoutNetwork(xorNet, box);
    const b = layoutNetwork({ ...xorNet, nodes: [...xorNet.nodes].reverse() }, box);
    expect(b).toEqual(a);
  });
});

describe('link style', () => {
  it('scales width linearly between the bounds', () => {
    expect(linkWidth(0, 2)).toBe(MIN_LINK_WIDTH);
    expect(linkWidth(-2, 2)).toBe(MAX_LINK_WIDTH);
    expect(linkWidth(1, 2)).toBeCloseTo((MIN_LINK_WIDTH + MAX_LINK_WIDTH) / 2, 12);
    expect(linkWidth(10, 2)).toBe(MAX_LINK_WIDTH);
    expect(linkWidth(1, 0)).toBe(MIN_LINK_WIDTH);
  });

  it('colours by sign, darker when strong', () => {
    expect(linkColour(1, 1)).toBe('hsl(32 85% 55%)');
    expect(linkColour(-1, 1)).toBe('hsl(210 85% 55%)');
    expect(linkColour(0, 1)).toBe('hsl(32 85% 80%)');
  });
});

describe('link spans', () => {
  it('counts the columns a link moves right', () => {
    const layout = layoutNetwork(xorNet, box);
    const span = new Map(layout.links.map((l) => [`${l.from}-${l.to}`, l.span]));
    expect(span.get('0-4')).toBe(1);
    expect(span.get('2-3')).toBe(3);
  });
});
