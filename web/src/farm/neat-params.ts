/**
 * The NEAT parameters the playground lets people tune while a run goes on,
 * with the engine's defaults and sensible slider ranges. They are sent to
 * the environment as one complete JSON object of these keys every time one
 * changes (`setNeatOverrides`), so the result does not depend on whether the
 * engine accumulates or replaces overrides, and they apply from the next
 * generation. Structural settings (inputs, initial connections, recurrence)
 * are left out: changing them mid-run would contradict the genomes alive.
 *
 * `NEAT_DEFAULTS` must equal `impl Default for NeatConfig` in
 * rust/neat-wasm/src/config.rs; tests/neat-params.test.ts compares it with
 * the WASM module's `neatDefaultsJson()` and fails on any drift. Pure data and functions, no DOM.
 */

/** One tunable key. */
export interface NeatParamSpec {
  key: string;
  label: string;
  /** Panel folder. */
  group: 'Mutation' | 'Structure' | 'Speciation' | 'Reproduction';
  min: number;
  max: number;
  step: number;
  /** True for whole numbers (sent as integers). */
  integer?: boolean;
  /** One line for the tooltip: why one would change it. */
  help: string;
}

/** The engine's defaults for the keys below (rust/neat-wasm/src/config.rs). */
export const NEAT_DEFAULTS: Readonly<Record<string, number>> = {
  weight_mutate_prob: 0.8,
  weight_gene_prob: 0.5,
  weight_perturb_prob: 0.9,
  weight_perturb_power: 0.5,
  weight_max: 8.0,
  add_node_prob: 0.03,
  add_connection_prob: 0.1,
  delete_node_prob: 0.001,
  delete_connection_prob: 0.01,
  toggle_enable_prob: 0.01,
  activation_mutate_prob: 0.05,
  compatibility_threshold: 3.0,
  target_species: 10,
  stagnation_limit: 15,
  survival_threshold: 0.2,
  elitism: 1,
  mutate_only_prob: 0.25,
  crossover_only_prob: 0.2,
  interspecies_mating_prob: 0.001,
};

/** The panel's keys, in display order. */
export const NEAT_PARAMS: readonly NeatParamSpec[] = [
  {
    key: 'weight_mutate_prob',
    label: 'weight mutation',
    group: 'Mutation',
    min: 0,
    max: 1,
    step: 0.01,
    help: 'Chance that an offspring’s weights are mutated.',
  },
  {
    key: 'weight_gene_prob',
    label: 'genes touched',
    group: 'Mutation',
    min: 0,
    max: 1,
    step: 0.01,
    help: 'Per gene, once weights mutate: chance this one changes.',
  },
  {
    key: 'weight_perturb_prob',
    label: 'perturb (vs replace)',
    group: 'Mutation',
    min: 0,
    max: 1,
    step: 0.01,
    help: 'Per changed gene: nudge the weight rather than draw a new one.',
  },
  {
    key: 'weight_perturb_power',
    label: 'perturb size',
    group: 'Mutation',
    min: 0,
    max: 5,
    step: 0.05,
    help: 'Standard deviation of a weight nudge.',
  },
  {
    key: 'weight_max',
    label: 'weight limit',
    group: 'Mutation',
    min: 0.5,
    max: 30,
    step: 0.5,
    help: 'Weights are clamped to ± this.',
  },
  {
    key: 'activation_mutate_prob',
    label: 'activation change',
    group: 'Mutation',
    min: 0,
    max: 1,
    step: 0.01,
    help: 'Chance to switch one node’s activation function.',
  },
  {
    key: 'add_node_prob',
    label: 'add node',
    group: 'Structure',
    min: 0,
    max: 1,
    step: 0.005,
    help: 'Chance to split a connection with a new hidden node.',
  },
  {
    key: 'add_connection_prob',
    label: 'add connection',
    group: 'Structure',
    min: 0,
    max: 1,
    step: 0.01,
    help: 'Chance to connect two unconnected nodes.',
  },
  {
    key: 'delete_node_prob',
    label: 'delete node',
    group: 'Structure',
    min: 0,
    max: 1,
    step: 0.001,
    help: 'AccNEAT’s subtractive mutation: remove a hidden node.',
  },
  {
    key: 'delete_connection_prob',
    label: 'delete connection',
    group: 'Structure',
    min: 0,
    max: 1,
    step: 0.005,
    help: 'AccNEAT’s subtractive mutation: remove a connection.',
  },
  {
    key: 'toggle_enable_prob',
    label: 'toggle link',
    group: 'Structure',
    min: 0,
    max: 1,
    step: 0.005,
    help: 'Chance to flip one connection’s enabled flag.',
  },
  {
    key: 'compatibility_threshold',
    label: 'compatibility δt',
    group: 'Speciation',
    min: 0.3,
    max: 20,
    step: 0.1,
    help: 'Distance under which two genomes share a species (adapts toward the target).',
  },
  {
    key: 'target_species',
    label: 'target species',
    group: 'Speciation',
    min: 0,
    max: 50,
    step: 1,
    integer: true,
    help: 'The threshold adapts toward this many species (0: fixed).',
  },
  {
    key: 'stagnation_limit',
    label: 'stagnation limit',
    group: 'Speciation',
    min: 1,
    max: 200,
    step: 1,
    integer: true,
    help: 'Generations without improvement before a species is removed.',
  },
  {
    key: 'survival_threshold',
    label: 'survivors',
    group: 'Reproduction',
    min: 0.05,
    max: 1,
    step: 0.01,
    help: 'Fraction of each species allowed to reproduce.',
  },
  {
    key: 'elitism',
    label: 'elites per species',
    group: 'Reproduction',
    min: 0,
    max: 10,
    step: 1,
    integer: true,
    help: 'Champions copied unchanged into the next generation.',
  },
  {
    key: 'mutate_only_prob',
    label: 'mutation only',
    group: 'Reproduction',
    min: 0,
    max: 1,
    step: 0.01,
    help: 'Fraction of offspring made without crossover.',
  },
  {
    key: 'crossover_only_prob',
    label: 'crossover only',
    group: 'Reproduction',
    min: 0,
    max: 1,
    step: 0.01,
    help: 'Chance a crossover child is not mutated.',
  },
  {
    key: 'interspecies_mating_prob',
    label: 'interspecies mating',
    group: 'Reproduction',
    min: 0,
    max: 1,
    step: 0.001,
    help: 'Chance a crossover takes its second parent from another species.',
  },
];

const SPEC_BY_KEY = new Map(NEAT_PARAMS.map((p) => [p.key, p]));

/** Values of every tunable key: engine defaults, then the task file's `neat` object over them. */
export function taskNeatDefaults(taskNeat: Readonly<Record<string, unknown>>): Record<string, number> {
  const out: Record<string, number> = {};
  for (const p of NEAT_PARAMS) {
    const fromTask = taskNeat[p.key];
    out[p.key] =
      typeof fromTask === 'number' && Number.isFinite(fromTask) ? fromTask : (NEAT_DEFAULTS[p.key] as number);
  }
  return out;
}

/**
 * A value for `key` brought into its range (whole for integer keys), or an
 * error message naming the key when it is not a finite number.
 */
export function clampNeatValue(
  key: string,
  value: unknown,
): { ok: true; value: number } | { ok: false; error: string } {
  const spec = SPEC_BY_KEY.get(key);
  if (!spec) return { ok: false, error: `${key}: not a tunable NEAT parameter` };
  if (typeof value !== 'number' || !Number.isFinite(value))
    return { ok: false, error: `${key}: expected a number, got ${JSON.stringify(value)}` };
  let v = Math.min(spec.max, Math.max(spec.min, value));
  if (spec.integer) v = Math.round(v);
  return { ok: true, value: v };
}

/**
 * The overrides JSON sent to the engine: the task file's own `neat` keys
 * (so nothing it sets is lost), then every tunable key with its current value.
 */
export function neatOverridesJson(
  taskNeat: Readonly<Record<string, unknown>>,
  values: Readonly<Record<string, number>>,
): string {
  const out: Record<string, unknown> = { ...taskNeat };
  for (const p of NEAT_PARAMS) {
    const v = values[p.key];
    if (v !== undefined) out[p.key] = p.integer ? Math.round(v) : v;
  }
  return JSON.stringify(out);
}

/** Keys whose value differs from the defaults, for the panel's "changed" note. */
export function changedKeys(
  values: Readonly<Record<string, number>>,
  defaults: Readonly<Record<string, number>>,
): string[] {
  return NEAT_PARAMS.filter((p) => values[p.key] !== defaults[p.key]).map((p) => p.key);
}
