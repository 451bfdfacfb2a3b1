/**
 * A NEAT network evaluated in plain JavaScript, the way most browser NEAT
 * projects do it, for the Rapier-in-JS baseline of the browser benchmark.
 * It reads the engine's genome JSON and computes, each frame, every hidden
 * and output node in a topological order of the enabled forward links;
 * links that close a cycle read the source's value from the previous frame
 * (the usual recurrent convention). The playground itself never uses this:
 * its networks run inside WASM.
 */

type Json = Record<string, unknown>;

/** NEAT's steepened sigmoid slope (neat-wasm's SIGMOID_SLOPE). */
const SIGMOID_SLOPE = 4.9;
/** Bound on unbounded activations, as the engine's. */
const MAX_UNBOUNDED = 1e6;

const bound = (x: number): number => (Number.isNaN(x) ? 0 : Math.max(-MAX_UNBOUNDED, Math.min(MAX_UNBOUNDED, x)));

const ACTIVATIONS: Record<string, (x: number) => number> = {
  sigmoid: (x) => 1 / (1 + Math.exp(-SIGMOID_SLOPE * x)),
  tanh: Math.tanh,
  relu: (x) => bound(x > 0 ? x : 0),
  sin: Math.sin,
  gauss: (x) => Math.exp(-x * x),
  abs: (x) => bound(Math.abs(x)),
  identity: bound,
  step: (x) => (x > 0 ? 1 : 0),
};

export class JsNetwork {
  private readonly values: Float64Array;
  private readonly inputIdx: number[];
  private readonly biasIdx: number[];
  private readonly outputIdx: number[];
  /** Per computed node in order: its index, activation, and incoming (source index, weight). */
  private readonly steps: Array<{ node: number; f: (x: number) => number; from: Int32Array; w: Float64Array }>;

  constructor(genomeJson: string) {
    const g = JSON.parse(genomeJson) as Json;
    const nodes = (g.nodes ?? []) as Json[];
    const links = ((g.connections ?? []) as Json[]).filter((c) => c.enabled !== false);
    const index = new Map<number, number>();
    nodes.forEach((n, i) => index.set(Number(n.id), i));
    this.values = new Float64Array(nodes.length);
    this.inputIdx = [];
    this.biasIdx = [];
    this.outputIdx = [];
    nodes.forEach((n, i) => {
      if (n.kind === 'input') this.inputIdx.push(i);
      else if (n.kind === 'bias') this.biasIdx.push(i);
      else if (n.kind === 'output') this.outputIdx.push(i);
    });
    // Kahn's algorithm over enabled links between computed nodes; what is left in a cycle goes last.
    const incoming = nodes.map(() => [] as Array<[number, number]>);
    const succ = nodes.map(() => [] as number[]);
    const indeg = new Array<number>(nodes.length).fill(0);
    const source = (i: number): boolean => nodes[i]?.kind === 'input' || nodes[i]?.kind === 'bias';
    for (const c of links) {
      const a = index.get(Number(c.from));
      const b = index.get(Number(c.to));
      if (a === undefined || b === undefined) continue;
      incoming[b]?.push([a, Number(c.weight)]);
      if (!source(a) && a !== b) {
        succ[a]?.push(b);
        indeg[b] = (indeg[b] ?? 0) + 1;
      }
    }
    const order: number[] = [];
    const queue = nodes.map((_, i) => i).filter((i) => !source(i) && indeg[i] === 0);
    const done = new Set<number>();
    while (queue.length > 0) {
      const i = queue.shift() as number;
      order.push(i);
      done.add(i);
      for (const s of succ[i] ?? []) {
        indeg[s] = (indeg[s] ?? 0) - 1;
        if (indeg[s] === 0) queue.push(s);
      }
    }
    nodes.forEach((_, i) => {
      if (!source(i) && !done.has(i)) order.push(i);
    });
    this.steps = order.map((i) => {
      const inc = incoming[i] ?? [];
      const name = String(nodes[i]?.activation ?? 'sigmoid');
      return {
        node: i,
        f: ACTIVATIONS[name] ?? (ACTIVATIONS.sigmoid as (x: number) => number),
        from: Int32Array.from(inc.map((x) => x[0])),
        w: Float64Array.from(inc.map((x) => x[1])),
      };
    });
  }

  get outputCount(): number {
    return this.outputIdx.length;
  }

  /** One frame: inputs in, outputs written. */
  activate(inputs: ArrayLike<number>, outputs: Float64Array): void {
    const v = this.values;
    this.inputIdx.forEach((idx, k) => (v[idx] = inputs[k] ?? 0));
    for (const b of this.biasIdx) v[b] = 1;
    for (const s of this.steps) {
      let sum = 0;
      for (let k = 0; k < s.from.length; k += 1) sum += (v[s.from[k] as number] as number) * (s.w[k] as number);
      v[s.node] = s.f(sum);
    }
    this.outputIdx.forEach((idx, k) => (outputs[k] = v[idx] as number));
  }
}
