import { describe, expect, it } from 'vitest';
import { networkSignature } from '../web/src/ui/network-diagram';
import type { NetworkView } from '../web/src/protocol/views';

const net: NetworkView = {
  nodes: [
    { id: 0, kind: 'input', activation: 'identity' },
    { id: 1, kind: 'bias', activation: 'identity' },
    { id: 2, kind: 'output', activation: 'sigmoid' },
  ],
  links: [
    { from: 0, to: 2, weight: 0.5, enabled: true },
    { from: 1, to: 2, weight: -1.25, enabled: false },
  ],
};

describe('network signature (the diagram is redrawn only when it changes)', () => {
  it('is equal for equal networks in different objects', () => {
    expect(networkSignature(structuredClone(net))).toBe(networkSignature(net));
  });

  it('changes with anything the diagram draws', () => {
    const base = networkSignature(net);
    const changed: NetworkView[] = [
      { ...net, links: net.links.map((l, i) => (i === 0 ? { ...l, weight: 0.5000001 } : l)) },
      { ...net, links: net.links.map((l, i) => (i === 1 ? { ...l, enabled: true } : l)) },
      { ...net, links: [...net.links, { from: 0, to: 2, weight: 0.1, enabled: true }] },
      { ...net, nodes: net.nodes.map((n) => (n.id === 2 ? { ...n, activation: 'tanh' } : n)) },
      { ...net, nodes: [...net.nodes, { id: 3, kind: 'hidden', activation: 'sigmoid' }] },
    ];
    for (const c of changed) expect(networkSignature(c)).not.toBe(base);
  });
});
