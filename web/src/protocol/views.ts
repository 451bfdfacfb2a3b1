/**
 * The view types more than one channel carries (networks for the diagram,
 * fitness histories for the charts, species, evaluator diagnostics, the
 * speed mode) and their guards, plus the size limits of what crosses a
 * channel. The pages, the workers, `neat/` and `ui/` import these from here,
 * so none of them imports another's module for a type.
 */
import { isCount, isFiniteNumber, isInt, isNumber, isNumberArray, isObject } from './checks';

/** Most helper workers one environment starts (also bounded by the cores). */
export const MAX_HELPERS = 16;
/** Longest evaluator text accepted (fitness-lang's own limit is 16 KiB of UTF-8). */
export const MAX_EVALUATOR_CHARS = 16 * 1024;
/** Longest task or creature file text accepted (the Rust loader's limit is 512 KiB). */
export const MAX_FILE_CHARS = 512 * 1024;

/** One node of a network as the diagram draws it. */
export interface DiagramNode {
  id: number;
  kind: 'input' | 'bias' | 'hidden' | 'output';
  /** Activation function name, shown as a tooltip. */
  activation: string;
}

/** One connection of a network as the diagram draws it. */
export interface DiagramLink {
  from: number;
  to: number;
  weight: number;
  enabled: boolean;
}

/** A genome reduced to what the diagram needs (see `neat/genome-view.ts`). */
export interface NetworkView {
  nodes: DiagramNode[];
  links: DiagramLink[];
}

/**
 * Fitness over the run, oldest first; the three arrays have one entry per
 * kept generation. Long runs keep every other old entry (bounded size), so
 * `generations` says which generation each entry is.
 */
export interface FitnessHistory {
  generations: number[];
  best: number[];
  mean: number[];
}

/** How an environment runs: every creature drawn at real time, or as fast as the cores allow. */
export type SpeedMode = 'watch' | 'turbo';

/** One species in one generation's report. */
export interface SpeciesReport {
  /** Stable id, never reused in a run (the charts stack by it). */
  id: number;
  size: number;
  best: number;
}

/** One evaluator problem: 1-based lines, columns in Unicode characters, end exclusive. */
export interface EvaluatorDiagnostic {
  line: number;
  column: number;
  endLine: number;
  endColumn: number;
  message: string;
}

export function isNetworkView(v: unknown): v is NetworkView {
  if (!isObject(v) || !Array.isArray(v.nodes) || !Array.isArray(v.links)) return false;
  const kinds = ['input', 'bias', 'hidden', 'output'];
  return (
    v.nodes.every(
      (n) =>
        isObject(n) && isFiniteNumber(n.id) && kinds.includes(n.kind as string) && typeof n.activation === 'string',
    ) &&
    v.links.every(
      (l) =>
        isObject(l) &&
        isFiniteNumber(l.from) &&
        isFiniteNumber(l.to) &&
        typeof l.weight === 'number' &&
        typeof l.enabled === 'boolean',
    )
  );
}

export function isFitnessHistory(v: unknown): v is FitnessHistory {
  return (
    isObject(v) &&
    isNumberArray(v.generations) &&
    isNumberArray(v.best) &&
    isNumberArray(v.mean) &&
    v.best.length === v.generations.length &&
    v.mean.length === v.generations.length
  );
}

const SPEED_MODES: readonly string[] = ['watch', 'turbo'];
export const isSpeedMode = (v: unknown): v is SpeedMode => typeof v === 'string' && SPEED_MODES.includes(v);

export function isSpeciesReport(v: unknown): v is SpeciesReport {
  return isObject(v) && isCount(v.id) && isCount(v.size) && isNumber(v.best);
}

/** Checks a diagnostic: positions ≥ 1, end not before start. */
export function isEvaluatorDiagnostic(v: unknown): v is EvaluatorDiagnostic {
  return (
    isObject(v) &&
    isInt(v.line, 1, Number.MAX_SAFE_INTEGER) &&
    isInt(v.column, 1, Number.MAX_SAFE_INTEGER) &&
    isInt(v.endLine, 1, Number.MAX_SAFE_INTEGER) &&
    isInt(v.endColumn, 1, Number.MAX_SAFE_INTEGER) &&
    (v.endLine > v.line || (v.endLine === v.line && v.endColumn >= v.column)) &&
    typeof v.message === 'string'
  );
}

export const isDiagnostics = (v: unknown): v is EvaluatorDiagnostic[] =>
  Array.isArray(v) && v.every(isEvaluatorDiagnostic);
