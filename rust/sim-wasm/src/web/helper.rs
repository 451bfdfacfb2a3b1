//! `SimEvaluator`: evaluates binary genome lists in a helper worker, with the
//! evaluator the environment forwards.

use super::batch::EvaluationBatch;
use super::convert::{compiled, js, load_task, seed_from_js};
use crate::evolution::Evaluator;
use crate::files::genome_list;
use wasm_bindgen::prelude::*;

/// Evaluates genome lists for an environment (in a helper worker).
#[wasm_bindgen]
pub struct SimEvaluator {
    evaluator: Evaluator,
}

#[wasm_bindgen]
impl SimEvaluator {
    /// `new SimEvaluator(taskJson, creatureJson, evaluatorSource)`; an empty
    /// source means the task's own evaluator. Throws if anything is invalid.
    #[wasm_bindgen(constructor)]
    pub fn new(
        task_json: &str,
        creature_json: &str,
        evaluator_source: &str,
    ) -> Result<SimEvaluator, JsError> {
        let task = load_task(task_json, creature_json)?;
        let mut evaluator = Evaluator::new(&task);
        if !evaluator_source.trim().is_empty() && evaluator_source != task.evaluator_source() {
            evaluator.set_task(&compiled(&task, evaluator_source)?);
        }
        Ok(SimEvaluator { evaluator })
    }

    /// Evaluates every genome of a binary genome list with episode seed `seed`.
    pub fn evaluate(&mut self, genomes: &[u8], seed: f64) -> Result<EvaluationBatch, JsError> {
        let seed = seed_from_js(seed)?;
        let list = genome_list::decode(genomes).map_err(js)?;
        let scores = self.evaluator.evaluate_list(&list, seed, 0).map_err(js)?;
        Ok(EvaluationBatch { scores })
    }

    /// Replaces the evaluator program (the task is not reloaded); throws the
    /// rendered diagnostics when `source` does not compile.
    #[wasm_bindgen(js_name = setEvaluator)]
    pub fn set_evaluator(&mut self, source: &str) -> Result<(), JsError> {
        let task = compiled(self.evaluator.task(), source)?;
        self.evaluator.set_task(&task);
        Ok(())
    }
}
