/**
 * The NEAT settings the XOR page starts from: the same as the engine's XOR
 * experiment (`neat::experiments::xor::config()` in rust/neat-wasm), written
 * as overrides of `NeatConfig::default()`, so the page and the native
 * benchmark (`npm run bench:neat`) evolve the same populations for the same
 * seed. If the Rust experiment is retuned, this must follow: the unit test
 * tests/xor-config.test.ts reads the Rust function and fails on any drift.
 *
 * In short: no hidden nodes at the start, inputs and bias fully connected to
 * the output, feed-forward, sigmoid only, no subtractive mutations.
 */
export const XOR_CONFIG: Readonly<Record<string, unknown>> = {
  population_size: 150,
  initial_hidden: 0,
  initial_connection: 'full',
  allow_recurrent: false,
  activation_options: ['sigmoid'],
  weight_init_stdev: 1.0,
  weight_max: 8.0,
  weight_mutate_prob: 0.8,
  weight_gene_prob: 1.0,
  weight_perturb_prob: 0.9,
  weight_perturb_power: 2.0,
  add_node_prob: 0.03,
  add_connection_prob: 0.5,
  delete_node_prob: 0.0,
  delete_connection_prob: 0.0,
  toggle_enable_prob: 0.0,
  reenable_prob: 0.0,
  activation_mutate_prob: 0.0,
  compatibility_threshold: 3.0,
  target_species: 10,
};

/** XOR_CONFIG as the JSON text the page's config box starts with. */
export function xorConfigText(): string {
  return JSON.stringify(XOR_CONFIG, null, 2);
}
