import { describe, expect, it } from 'vitest';
import {
  GenomeViewError,
  MAX_VIEW_NODES,
  networkViewFromJson,
  networkViewFromValue,
} from '../web/src/neat/genome-view';

const genome = {
  inputs: 2,
  outputs: 1,
  nodes: [
    { id: 0, kind: 'input', activation: 'identity' },
    { id: 1, kind: 'input', activation: 'identity' },
    { id: 2, kind: 'bias', activation: 'identity' },
    { id: 3, kind: 'output', activation: 'sigmoid' },
  ],
  connections: [
    { innovation: 0, from: 0, to: 3, weight: 0.5, enabled: true },
    { innovation: 1, from: 1, to: 3, weight: -0.25, enabled: false },
  ],
};

function errorOf(fn: () => unknown): GenomeViewError {
  try {
    fn();
  } catch (err) {
    if (err instanceof GenomeViewError) return err;
    throw err;
  }
  throw new Error('expected a GenomeViewError');
}

describe('genome view', () => {
  it('reads nodes and connections', () => {
    const view = networkViewFromJson(JSON.stringify(genome));
    expect(view.nodes.map((n) => n.kind)).toEqual(['input', 'input', 'bias', 'output']);
    expect(view.links).toEqual([
      { from: 0, to: 3, weight: 0.5, enabled: true },
      { from: 1, to: 3, weight: -0.25, enabled: false },
    ]);
  });

  it('accepts a { genome } wrapper and names paths inside it', () => {
    expect(networkViewFromValue({ genome }).nodes).toHaveLength(4);
    const bad = { genome: { ...genome, connections: [{ from: 0, to: 9, weight: 1, enabled: true }] } };
    expect(errorOf(() => networkViewFromValue(bad)).path).toBe('genome.connections[0].to');
  });

  it('names the field that is wrong', () => {
    const withKind = { ...genome, nodes: [...genome.nodes, { id: 4, kind: 'sensor', activation: 'x' }] };
    expect(errorOf(() => networkViewFromValue(withKind)).path).toBe('nodes[4].kind');
    const dupId = { ...genome, nodes: [...genome.nodes, { id: 3, kind: 'hidden', activation: 'tanh' }] };
    expect(errorOf(() => networkViewFromValue(dupId)).message).toMatch(/nodes\[4\]\.id: node id 3 appears twice/);
    const nanWeight = { ...genome, connections: [{ from: 0, to: 3, weight: 'big', enabled: true }] };
    expect(errorOf(() => networkViewFromValue(nanWeight)).path).toBe('connections[0].weight');
    const negId = { ...genome, nodes: [{ id: -1, kind: 'input' }] };
    expect(errorOf(() => networkViewFromValue(negId)).path).toBe('nodes[0].id');
    expect(errorOf(() => networkViewFromValue({ nodes: [] })).path).toBe('connections');
    expect(errorOf(() => networkViewFromValue([])).path).toBe('(root)');
  });

  it('reports bad JSON as such', () => {
    const err = errorOf(() => networkViewFromJson('{"nodes": ['));
    expect(err.path).toBe('(json)');
  });

  it('bounds the size it reads', () => {
    const nodes = Array.from({ length: MAX_VIEW_NODES + 1 }, (_, i) => ({ id: i, kind: 'hidden' }));
    expect(errorOf(() => networkViewFromValue({ nodes, connections: [] })).message).toMatch(/more than/);
  });
});
