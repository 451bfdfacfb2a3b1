/**
 * What the benchmark page asks the Rapier-in-JS baseline worker and what it
 * answers. Genomes are made in the worker by the engine's own NEAT (untimed)
 * so the baseline drives the same kind of networks as the playground.
 */

/** One generation to run on the baseline. */
export interface BaselineRequest {
  creatureJson: string;
  /** NEAT config overrides for the genomes (e.g. population size, one hidden node). */
  neatConfigJson: string;
  inputs: number;
  outputs: number;
  seed: number;
  frames: number;
  dtSeconds: number;
  solverIterations: number;
  pgsIterations: number;
  gravity: number;
  /** Index of the part whose height the fitness integrates (`body.y × time`). */
  fitnessPart: number;
}

export type BaselineResult =
  | { ok: true; steps: number; ms: number; fitness: number[]; settleError: number; version: string }
  | { ok: false; message: string };
