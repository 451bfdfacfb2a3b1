/**
 * What the shared creature view says about a link it opened: whether the
 * fitness recomputed in this page has the stored bits (a mismatch is said,
 * never hidden), and whether the built-in files changed since the link was
 * made. Pure, so it is unit-tested.
 */

/** The figures the verdict is about. */
export interface VerdictInput {
  storedFitness: number;
  recomputedFitness: number;
  fitnessMatches: boolean;
  filesMatch: boolean;
  evaluatorEdited: boolean;
  /** False for a genome file, which stores no fitness: there is nothing to compare. */
  hasStoredFitness?: boolean;
}

export interface Verdict {
  /** `recomputed`: nothing was stored to compare with (a genome file). */
  state: 'identical' | 'mismatch' | 'recomputed';
  text: string;
  /** Notes to show next to it (files changed, evaluator edited). */
  notes: string[];
}

/** A number with enough digits to tell any two doubles apart. */
export function exactNumber(x: number): string {
  return Number.isNaN(x) ? 'NaN' : String(x);
}

export function verdictOf(v: VerdictInput): Verdict {
  const notes: string[] = [];
  if (!v.filesMatch)
    notes.push(
      'The built-in task or creature files changed since this link was made: the replay uses this site’s current files, so it may differ.',
    );
  if (v.evaluatorEdited)
    notes.push('The link carries its own evaluator (edited by its author), used here instead of the task’s.');
  if (v.hasStoredFitness === false) {
    return {
      state: 'recomputed',
      text: `Fitness computed here: ${exactNumber(v.recomputedFitness)} (a genome file stores no fitness to compare with).`,
      notes,
    };
  }
  if (v.fitnessMatches) {
    return {
      state: 'identical',
      text: `Fitness recomputed here: identical bits (${exactNumber(v.recomputedFitness)}).`,
      notes,
    };
  }
  const diff = v.recomputedFitness - v.storedFitness;
  return {
    state: 'mismatch',
    text: `Mismatch: the fitness recomputed here (${exactNumber(v.recomputedFitness)}) differs from the stored one (${exactNumber(v.storedFitness)}) by ${exactNumber(diff)}. This replay is not exactly the shared run.`,
    notes,
  };
}
