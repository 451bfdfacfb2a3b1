//! Run files in the page: what one says before anything is continued
//! (`describeRunFile`), so the page can set up its views. Continuing is
//! `SimEnvironment.fromRunFile`, replaying its champion
//! `SharedCreature.fromRunFile`; the format is `crate::evolution::RunFile`.

use super::convert::js;
use crate::evolution::RunFile;
use wasm_bindgen::prelude::*;

/// What a run file holds, as JSON `{taskName, generation, seed,
/// populationSize, evaluatorSource, neatOverrides, taskJson, creatureJson,
/// bestFitness, canContinue, version, cannotContinueReason}`: `generation` is
/// the next one to evaluate (generations evaluated so far), `taskJson` and
/// `creatureJson` the embedded definitions as file text, `canContinue` false
/// for a version 1 file (`cannotContinueReason` says why). Throws an Error
/// naming the field and line:column of a bad file.
#[wasm_bindgen(js_name = describeRunFile)]
pub fn describe_run_file(text: &str) -> Result<String, JsError> {
    let run = RunFile::from_json(text, "run.json").map_err(js)?;
    let resume = run.resume.as_ref();
    let cannot = run.can_continue().err().map(|e| e.message);
    Ok(serde_json::json!({
        "taskName": run.task,
        "generation": run.generations,
        "seed": run.seed,
        "populationSize": run.config.population_size,
        "evaluatorSource": resume.map_or(run.task_definition.evaluator.as_str(), |r| r.evaluator_source.as_str()),
        "neatOverrides": resume.map_or("", |r| r.neat_overrides.as_str()),
        "taskJson": run.task_json(),
        "creatureJson": run.creature_json(),
        "bestFitness": run.champion.fitness,
        "canContinue": cannot.is_none(),
        "cannotContinueReason": cannot,
        "version": run.version,
    })
    .to_string())
}
