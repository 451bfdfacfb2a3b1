/**
 * The simulation classes of the WASM module (sim-wasm's `web.rs`, see
 * docs/playground-design.md) for the farm's workers, and how a worker
 * instantiates the module that the page compiled once and shared. The
 * types come from wasm-bindgen's generated `.d.ts`, so `tsc` checks every
 * call against the Rust side.
 *
 * Only the workers import this; the main thread never runs physics.
 */
import init from '../wasm/pkg/creature_farm.js';

export {
  builtinFunctionsJson,
  checkEvaluator,
  describeRunFile,
  describeShareLink,
  importGltf,
  linkChampionBytes,
  SharedCreature,
  SimEnvironment,
  SimEvaluator,
  slotNamesJson,
} from '../wasm/pkg/creature_farm.js';

/** Instantiates the shared module in this worker (no fetch, no compile). */
export async function instantiate(module: WebAssembly.Module): Promise<void> {
  await init({ module_or_path: module });
}
