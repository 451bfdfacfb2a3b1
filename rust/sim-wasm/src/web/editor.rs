//! What the evaluator editor calls: checking a source against a task's slot
//! names, the built-in functions and the slot names for autocomplete.

use super::convert::{diagnostics_json, js, loaded_only};
use crate::scoring::compile_evaluator;
use wasm_bindgen::prelude::*;

/// Compiles `source` against the task's slot names: diagnostics JSON
/// `[{line, column, endLine, endColumn, message}]` (1-based, columns in
/// characters, end exclusive), `[]` when valid. Throws if the task or
/// creature file itself is invalid.
#[wasm_bindgen(js_name = checkEvaluator)]
pub fn check_evaluator(
    source: &str,
    task_json: &str,
    creature_json: &str,
) -> Result<String, JsError> {
    let task = loaded_only(task_json, creature_json)?;
    Ok(match compile_evaluator(&task, source) {
        Ok(_) => "[]".to_string(),
        Err(d) => diagnostics_json(&d),
    })
}

/// The evaluator's built-in functions: `[{"name", "help"}]`, for autocomplete.
#[wasm_bindgen(js_name = builtinFunctionsJson)]
pub fn builtin_functions_json() -> String {
    let list: Vec<serde_json::Value> = fitness_lang::builtin_functions()
        .iter()
        .map(|(name, help)| serde_json::json!({"name": name, "help": help}))
        .collect();
    serde_json::Value::Array(list).to_string()
}

/// The names an evaluator of this task may read (slot names), as a JSON array.
#[wasm_bindgen(js_name = slotNamesJson)]
pub fn slot_names_json(task_json: &str, creature_json: &str) -> Result<String, JsError> {
    let task = loaded_only(task_json, creature_json)?;
    serde_json::to_string(task.slot_names()).map_err(js)
}
