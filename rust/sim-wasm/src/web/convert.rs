//! Conversions at the boundary: core errors into `Error`s, JS numbers into
//! seeds and counts, task and creature texts into loaded tasks (with the file
//! names errors show), diagnostics into the editor's JSON.

use crate::evolution::{EvolutionTask, MAX_JS_SEED};
use crate::files::{file_name_for, CreatureDef, TaskDef, CREATURE_SUFFIX, TASK_SUFFIX};
use crate::model::LoadedTask;
use fitness_lang::Diagnostic;
use wasm_bindgen::prelude::*;

/// A core error as a JS `Error` with its message.
pub(super) fn js(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// The file names errors name for a task text and a creature text.
pub(super) fn file_names(task_json: &str, creature_json: &str) -> (String, String) {
    (
        file_name_for(task_json, TASK_SUFFIX, "task.json"),
        file_name_for(creature_json, CREATURE_SUFFIX, "creature.json"),
    )
}

pub(super) fn load_task(task_json: &str, creature_json: &str) -> Result<EvolutionTask, JsError> {
    let (tf, cf) = file_names(task_json, creature_json);
    EvolutionTask::from_json(task_json, &tf, creature_json, &cf).map_err(js)
}

/// Diagnostics as the editor reads them: `[{line, column, endLine, endColumn, message}]`.
pub(super) fn diagnostics_json(d: &[Diagnostic]) -> String {
    let list: Vec<serde_json::Value> = d
        .iter()
        .map(|d| {
            serde_json::json!({
                "line": d.line,
                "column": d.column,
                "endLine": d.end_line,
                "endColumn": d.end_column,
                "message": d.message,
            })
        })
        .collect();
    serde_json::Value::Array(list).to_string()
}

/// An episode or run seed from JS.
pub(super) fn seed_from_js(seed: f64) -> Result<u64, JsError> {
    whole_from_js(seed, "seed")
}

/// A whole number in `[0, 2^53)` from JS (`what` names it in the error).
pub(super) fn whole_from_js(value: f64, what: &str) -> Result<u64, JsError> {
    if (0.0..=MAX_JS_SEED as f64).contains(&value) && value.fract() == 0.0 {
        Ok(value as u64)
    } else {
        Err(JsError::new(&format!(
            "{what} must be a whole number between 0 and 2^53 - 1, got {value}"
        )))
    }
}

/// `task` with the evaluator `source`, or an Error with its rendered diagnostics.
pub(super) fn compiled(task: &EvolutionTask, source: &str) -> Result<EvolutionTask, JsError> {
    task.with_evaluator(source).map_err(|d| {
        JsError::new(&format!(
            "the evaluator does not compile:\n{}",
            fitness_lang::render_all(&d, source)
        ))
    })
}

/// The task and creature texts resolved into a loaded task (no evaluator compiled).
pub(super) fn loaded_only(task_json: &str, creature_json: &str) -> Result<LoadedTask, JsError> {
    let (tf, cf) = file_names(task_json, creature_json);
    let t = TaskDef::from_json(task_json, &tf).map_err(js)?;
    let c = CreatureDef::from_json(creature_json, &cf).map_err(js)?;
    LoadedTask::new(t, c).map_err(js)
}
