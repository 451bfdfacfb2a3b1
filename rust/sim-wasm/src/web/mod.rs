//! The thin wasm-bindgen layer (feature `web`): what the playground's
//! workers call, exactly as docs/playground-design.md lists it.
//!
//! - `SimEnvironment` (environment worker): a population on a task;
//!   `beginGeneration` (the one place a new evaluator takes effect), turbo
//!   (`evaluateRange` or helpers, then `advance`), watch (`watchBegin`,
//!   `watchStep`, `watchPoses`…), champion replays, checkpoints.
//! - `SimEvaluator` (helper workers): evaluates binary genome lists.
//! - `EvaluationBatch`: what an evaluation returns (fitness and flags).
//! - `checkEvaluator`, `builtinFunctionsJson`, `slotNamesJson`: the editor.
//! - `describeShareLink`, `SharedCreature`: the shared creature view (a
//!   link, a run file's champion or a genome file).
//! - `describeRunFile`: a run file described before it is continued
//!   (`SimEnvironment.fromRunFile`; `runFile()` writes one).
//! - `importGltf` (import worker): a rigged glTF model as a creature, with
//!   its report, rest pose and task templates.
//! - `NeatPopulation`, `xorConfigJson` and `neatDefaultsJson` are re-exported from NEAT's own
//!   bindings, so the one module the browser loads has both.
//!
//! Panics: a hook installed when the module starts (`#[wasm_bindgen(start)]`)
//! writes the panic message to `console.error`, which the workers capture
//! just before the trap (the only way a panic message crosses). No logic
//! lives here: every fallible export throws an `Error` carrying the core's
//! message.
#![deny(clippy::unwrap_used)]

mod batch;
mod convert;
mod editor;
mod environment;
mod helper;
mod import;
mod runs;
mod share;

pub use batch::EvaluationBatch;
pub use editor::{builtin_functions_json, check_evaluator, slot_names_json};
pub use environment::SimEnvironment;
pub use helper::SimEvaluator;
pub use import::import_gltf;
pub use neat::web::{neat_defaults_json, xor_config_json, NeatPopulation};
pub use runs::describe_run_file;
pub use share::{describe_share_link, SharedCreature};

use wasm_bindgen::prelude::*;

// ------------------------------------------------------------------ panics

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = console, js_name = error)]
    fn console_error(message: &str);
}

/// Installs the panic hook (runs once when the module is instantiated).
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        console_error(&format!("Rust panic in the simulation: {info}"));
    }));
}

/// Panics on purpose with the message "panic requested by a test", so a test
/// can check that a panic message reaches the page (not for the app).
#[doc(hidden)]
#[wasm_bindgen(js_name = panicForTests)]
pub fn panic_for_tests() {
    panic!("panic requested by a test");
}
