/**
 * Reads a genome's JSON (as `NeatPopulation.championJson()` returns it, or
 * as a user may paste it later) into the small `NetworkView` the diagrams
 * draw. It checks every field it uses and names the path of the first bad
 * one, because this JSON crosses a boundary (WASM, files, links). Fields it
 * does not need are ignored: the Rust side validates genomes strictly; this
 * reader only draws them.
 *
 * Accepted shapes: `{ nodes: [...], connections: [...] }`, optionally wrapped
 * as `{ genome: { ... } }`. Nodes are `{ id, kind, activation }` with kind
 * one of input/bias/hidden/output; connections `{ from, to, weight, enabled }`.
 */
import type { DiagramLink, DiagramNode, NetworkView } from '../protocol/views';

/** Largest genome the diagram reads; beyond this it would be unreadable anyway. */
export const MAX_VIEW_NODES = 5_000;
export const MAX_VIEW_LINKS = 50_000;

/** Why a genome could not be read: the field path and the reason. */
export class GenomeViewError extends Error {
  constructor(
    readonly path: string,
    readonly reason: string,
  ) {
    super(`genome ${path}: ${reason}`);
    this.name = 'GenomeViewError';
  }
}

const KINDS: readonly DiagramNode['kind'][] = ['input', 'bias', 'hidden', 'output'];

type Json = Record<string, unknown>;
const isObject = (v: unknown): v is Json => typeof v === 'object' && v !== null && !Array.isArray(v);

function nodeId(v: unknown, path: string): number {
  if (typeof v !== 'number' || !Number.isInteger(v) || v < 0 || v > 0xffff_ffff) {
    throw new GenomeViewError(path, `expected a node id (integer ≥ 0), got ${JSON.stringify(v)}`);
  }
  return v;
}

/** Parses already decoded JSON into a NetworkView; throws GenomeViewError. */
export function networkViewFromValue(value: unknown): NetworkView {
  let g = value;
  let base = '';
  if (isObject(g) && isObject(g.genome)) {
    g = g.genome;
    base = 'genome.';
  }
  if (!isObject(g)) throw new GenomeViewError(base || '(root)', 'expected an object with nodes and connections');
  if (!Array.isArray(g.nodes)) throw new GenomeViewError(`${base}nodes`, 'expected an array');
  if (!Array.isArray(g.connections)) throw new GenomeViewError(`${base}connections`, 'expected an array');
  if (g.nodes.length > MAX_VIEW_NODES) {
    throw new GenomeViewError(
      `${base}nodes`,
      `${g.nodes.length} nodes is more than the ${MAX_VIEW_NODES} a diagram shows`,
    );
  }
  if (g.connections.length > MAX_VIEW_LINKS) {
    throw new GenomeViewError(
      `${base}connections`,
      `${g.connections.length} connections is more than the ${MAX_VIEW_LINKS} a diagram shows`,
    );
  }

  const seen = new Set<number>();
  const nodes: DiagramNode[] = g.nodes.map((n: unknown, i: number) => {
    const path = `${base}nodes[${i}]`;
    if (!isObject(n)) throw new GenomeViewError(path, 'expected an object');
    const id = nodeId(n.id, `${path}.id`);
    if (seen.has(id)) throw new GenomeViewError(`${path}.id`, `node id ${id} appears twice`);
    seen.add(id);
    if (typeof n.kind !== 'string' || !KINDS.includes(n.kind as DiagramNode['kind'])) {
      throw new GenomeViewError(`${path}.kind`, `expected one of ${KINDS.join(', ')}, got ${JSON.stringify(n.kind)}`);
    }
    const activation = n.activation === undefined ? 'identity' : n.activation;
    if (typeof activation !== 'string') throw new GenomeViewError(`${path}.activation`, 'expected a string');
    return { id, kind: n.kind as DiagramNode['kind'], activation };
  });

  const links: DiagramLink[] = g.connections.map((c: unknown, i: number) => {
    const path = `${base}connections[${i}]`;
    if (!isObject(c)) throw new GenomeViewError(path, 'expected an object');
    const from = nodeId(c.from, `${path}.from`);
    const to = nodeId(c.to, `${path}.to`);
    if (!seen.has(from)) throw new GenomeViewError(`${path}.from`, `no node has id ${from}`);
    if (!seen.has(to)) throw new GenomeViewError(`${path}.to`, `no node has id ${to}`);
    if (typeof c.weight !== 'number' || !Number.isFinite(c.weight)) {
      throw new GenomeViewError(`${path}.weight`, `expected a finite number, got ${JSON.stringify(c.weight)}`);
    }
    const enabled = c.enabled === undefined ? true : c.enabled;
    if (typeof enabled !== 'boolean') throw new GenomeViewError(`${path}.enabled`, 'expected true or false');
    return { from, to, weight: c.weight, enabled };
  });

  return { nodes, links };
}

/** Parses genome JSON text into a NetworkView; throws GenomeViewError (path `(json)` for bad JSON). */
export function networkViewFromJson(text: string): NetworkView {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (err) {
    throw new GenomeViewError('(json)', err instanceof Error ? err.message : String(err));
  }
  return networkViewFromValue(value);
}
