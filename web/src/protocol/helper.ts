/**
 * The environment worker ↔ its helper workers (`workers/env/helper-pool.ts` ↔
 * `workers/eval.worker.ts`): `helper/init` (the task and the evaluator in
 * force), `helper/evaluate` (one contiguous chunk of a generation's genomes,
 * binary), `helper/evaluator` (the evaluator in force changed, between
 * generations); answers `helper/ready`, `helper/result` (fitness and flags in
 * chunk order), `helper/error` (`fatal`: the helper trapped).
 */
import { isCount, isFailure, isFiniteNumber, isInt, isModule, isObject, isText } from './checks';
import { MAX_EVALUATOR_CHARS, MAX_FILE_CHARS, MAX_HELPERS } from './views';

/** Environment worker → helper worker. */
export type EnvToHelper =
  | {
      type: 'helper/init';
      module: WebAssembly.Module;
      taskJson: string;
      creatureJson: string;
      evaluator: string;
      index: number;
    }
  | { type: 'helper/evaluate'; job: number; start: number; count: number; genomes: Uint8Array; seed: number }
  | { type: 'helper/evaluator'; source: string };

/** Helper worker → environment worker. */
export type HelperToEnv =
  | { type: 'helper/ready'; index: number }
  | { type: 'helper/result'; job: number; start: number; fitness: Float64Array; flags: Uint8Array; ms: number }
  | { type: 'helper/error'; job: number | null; during: string; message: string; fatal: boolean };

/** Is `v` a message a helper worker understands? */
export function isEnvToHelper(v: unknown): v is EnvToHelper {
  if (!isObject(v)) return false;
  switch (v.type) {
    case 'helper/init':
      return (
        isModule(v.module) &&
        isText(v.taskJson, MAX_FILE_CHARS) &&
        isText(v.creatureJson, MAX_FILE_CHARS) &&
        isText(v.evaluator, MAX_EVALUATOR_CHARS) &&
        isInt(v.index, 0, MAX_HELPERS)
      );
    case 'helper/evaluate':
      return (
        isCount(v.job) &&
        isCount(v.start) &&
        isCount(v.count) &&
        v.genomes instanceof Uint8Array &&
        isInt(v.seed, 0, Number.MAX_SAFE_INTEGER)
      );
    case 'helper/evaluator':
      return isText(v.source, MAX_EVALUATOR_CHARS);
    default:
      return false;
  }
}

/** Is `v` a message the environment worker understands from a helper? */
export function isHelperToEnv(v: unknown): v is HelperToEnv {
  if (!isObject(v)) return false;
  switch (v.type) {
    case 'helper/ready':
      return isInt(v.index, 0, MAX_HELPERS);
    case 'helper/result':
      return (
        isCount(v.job) &&
        isCount(v.start) &&
        v.fitness instanceof Float64Array &&
        v.flags instanceof Uint8Array &&
        v.flags.length === v.fitness.length &&
        isFiniteNumber(v.ms)
      );
    case 'helper/error':
      return (v.job === null || isCount(v.job)) && isFailure(v);
    default:
      return false;
  }
}
