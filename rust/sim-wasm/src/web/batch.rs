//! What an evaluation returns to JS: one raw fitness and one flag byte per genome.

use crate::evolution::Scores;
use wasm_bindgen::prelude::*;

/// The raw fitness and flags of evaluated genomes, one value per genome
/// (flag bits 1 solved, 2 broken, 4 ended early, 8 evaluator caught a
/// non-finite value).
#[wasm_bindgen]
pub struct EvaluationBatch {
    pub(super) scores: Scores,
}

#[wasm_bindgen]
impl EvaluationBatch {
    /// Raw fitness per genome (before the broken-creature penalty).
    #[wasm_bindgen(getter)]
    pub fn fitness(&self) -> Vec<f64> {
        self.scores.fitness.clone()
    }

    /// Flag bits per genome.
    #[wasm_bindgen(getter)]
    pub fn flags(&self) -> Vec<u8> {
        self.scores.flags.clone()
    }

    /// Physics steps the evaluation took (the episodes' frames summed), what
    /// `advance` records as the generation's `creatureSteps`, as `evolve` does.
    #[wasm_bindgen(getter, js_name = creatureSteps)]
    pub fn creature_steps(&self) -> f64 {
        self.scores.creature_steps as f64
    }
}
