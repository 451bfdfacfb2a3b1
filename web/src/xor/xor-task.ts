/**
 * The XOR task: the four cases, the classic fitness and the "solved" test.
 * XOR is the smallest problem that needs a hidden node, which makes it
 * NEAT's standard proof that structure is grown, not just weights tuned.
 * Pure functions, shared by the worker and the unit tests.
 */

/** Inputs and expected output of one XOR case. */
export interface XorCase {
  inputs: readonly [number, number];
  target: number;
}

/** The four cases, in the order every array of outputs uses. */
export const XOR_CASES: readonly XorCase[] = [
  { inputs: [0, 0], target: 0 },
  { inputs: [0, 1], target: 1 },
  { inputs: [1, 0], target: 1 },
  { inputs: [1, 1], target: 0 },
];

/** Network inputs per case (the bias node is the network's own). */
export const XOR_INPUTS = 2;
/** Network outputs per case. */
export const XOR_OUTPUTS = 1;
/** Fitness of a perfect network: 4 cases, no error. */
export const XOR_MAX_FITNESS = XOR_CASES.length;
/** Outputs on the target's side of this threshold count as right. */
export const XOR_THRESHOLD = 0.5;

/**
 * The inputs of all four cases as one row-major batch (`nCases × 2`), the
 * shape `NeatPopulation.activateBatch` takes, so a genome is evaluated with
 * one call into WASM.
 */
export function xorInputBatch(): Float32Array {
  const batch = new Float32Array(XOR_CASES.length * XOR_INPUTS);
  XOR_CASES.forEach((c, i) => batch.set(c.inputs, i * XOR_INPUTS));
  return batch;
}

/**
 * Classic XOR fitness: 4 − Σ (output − target)² over the four cases, so it
 * lies in [0, 4] for outputs in [0, 1]. Each difference and square is
 * rounded to f32 and the sum kept in f64, exactly as the Rust experiment
 * (`neat::experiments::xor::evaluate`) does, so a browser run and a native
 * run from the same seed select the same genomes. A NaN or infinite output
 * (a broken network) scores 0 instead of poisoning the statistics.
 */
export function xorFitness(outputs: ArrayLike<number>): number {
  if (outputs.length !== XOR_CASES.length) {
    throw new Error(`xorFitness: expected ${XOR_CASES.length} outputs, got ${outputs.length}`);
  }
  let sse = 0;
  for (let i = 0; i < XOR_CASES.length; i += 1) {
    const out = outputs[i] as number;
    if (!Number.isFinite(out)) return 0;
    const d = Math.fround(Math.fround(out) - (XOR_CASES[i] as XorCase).target);
    sse += Math.fround(d * d);
  }
  return XOR_MAX_FITNESS - sse;
}

/**
 * Index of the first genome whose outputs solve XOR, or -1. `outputs` holds
 * four values per genome, genome after genome. The first in index order,
 * as the Rust experiment picks it.
 */
export function firstSolver(outputs: readonly ArrayLike<number>[]): number {
  return outputs.findIndex((o) => isXorSolved(o));
}

/** Is this output right for this case (on the target's side of 0.5)? */
export function isCaseRight(output: number, target: number): boolean {
  return target >= XOR_THRESHOLD ? output > XOR_THRESHOLD : output < XOR_THRESHOLD;
}

/** XOR is solved when all four outputs are on the right side of 0.5. */
export function isXorSolved(outputs: ArrayLike<number>): boolean {
  if (outputs.length !== XOR_CASES.length) return false;
  for (let i = 0; i < XOR_CASES.length; i += 1) {
    if (!isCaseRight(outputs[i] as number, (XOR_CASES[i] as XorCase).target)) return false;
  }
  return true;
}
