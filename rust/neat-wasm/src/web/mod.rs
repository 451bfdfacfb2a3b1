//! The thin wasm-bindgen layer over [`Population`] (feature `web`): the class
//! `NeatPopulation` that the evolution workers call (see docs/architecture.md),
//! `xorConfigJson` for the XOR page and `neatDefaultsJson` for the farm's
//! NEAT panel.
//! No logic lives here; errors become `JsError`s carrying the engine's message.
#![deny(clippy::unwrap_used)]

use crate::{NeatConfig, Network, Population};
use wasm_bindgen::prelude::*;

/// The engine's XOR experiment config as `NeatConfig` JSON (the one
/// `npm run bench:neat` uses), so the XOR page runs exactly those settings.
#[wasm_bindgen(js_name = xorConfigJson)]
pub fn xor_config_json() -> String {
    crate::experiments::xor::config().to_json()
}

/// `NeatConfig::default()` as JSON: the engine's defaults, which the farm's
/// NEAT panel offers as "restore defaults" (tests/neat-params.test.ts checks
/// that the panel's table equals them).
#[wasm_bindgen(js_name = neatDefaultsJson)]
pub fn neat_defaults_json() -> String {
    NeatConfig::default().to_json()
}

/// A NEAT population living in WASM memory.
#[wasm_bindgen]
pub struct NeatPopulation {
    pop: Population,
    /// Reused between `activateBatch` calls so decoding does not allocate.
    net: Network,
}

/// Largest seed JS can pass exactly (2^53 - 1).
const MAX_SAFE_SEED: f64 = 9_007_199_254_740_991.0;

#[wasm_bindgen]
impl NeatPopulation {
    /// `new NeatPopulation(configJson, inputs, outputs, seed)`: `configJson` is a
    /// (possibly partial) JSON object of config keys; empty means defaults.
    #[wasm_bindgen(constructor)]
    pub fn new(
        config_json: &str,
        inputs: u32,
        outputs: u32,
        seed: f64,
    ) -> Result<NeatPopulation, JsError> {
        let cfg = if config_json.trim().is_empty() {
            NeatConfig::default()
        } else {
            NeatConfig::from_json(config_json).map_err(|e| JsError::new(&e.to_string()))?
        };
        if !((0.0..=MAX_SAFE_SEED).contains(&seed) && seed.fract() == 0.0) {
            return Err(JsError::new(&format!(
                "seed must be a whole number between 0 and 2^53 - 1, got {seed}"
            )));
        }
        let pop = Population::new(cfg, inputs as usize, outputs as usize, seed as u64)
            .map_err(|e| JsError::new(&e.to_string()))?;
        Ok(NeatPopulation {
            pop,
            net: Network::default(),
        })
    }

    /// Number of genomes.
    pub fn size(&self) -> u32 {
        self.pop.size() as u32
    }

    /// The generation awaiting evaluation.
    pub fn generation(&self) -> f64 {
        self.pop.generation() as f64
    }

    /// Runs genome `index`'s network on `n_cases` rows of `inputs` (row-major,
    /// `inputs` values per row) and returns `n_cases * outputs` values.
    /// Feed-forward networks are reset before every row; recurrent ones only
    /// before the first, so rows are consecutive ticks.
    #[wasm_bindgen(js_name = activateBatch)]
    pub fn activate_batch(
        &mut self,
        index: u32,
        inputs: &[f32],
        n_cases: u32,
    ) -> Result<Vec<f32>, JsError> {
        let genome = self.pop.genomes().get(index as usize).ok_or_else(|| {
            JsError::new(&format!(
                "genome index {index} is out of range (population of {})",
                self.pop.size()
            ))
        })?;
        let (ni, no, n) = (
            self.pop.num_inputs(),
            self.pop.num_outputs(),
            n_cases as usize,
        );
        if inputs.len() != n.saturating_mul(ni) {
            return Err(JsError::new(&format!(
                "expected {n} rows of {ni} inputs ({} values), got {} values",
                n.saturating_mul(ni),
                inputs.len()
            )));
        }
        let net = &mut self.net;
        net.decode(genome)
            .map_err(|e| JsError::new(&e.to_string()))?;
        let mut out = vec![0.0f32; n * no];
        let recurrent = net.is_recurrent();
        for row in 0..n {
            if !recurrent {
                net.reset();
            }
            net.activate(
                &inputs[row * ni..(row + 1) * ni],
                &mut out[row * no..(row + 1) * no],
            );
        }
        Ok(out)
    }

    /// Takes one fitness per genome, speciates and reproduces; returns the
    /// evaluated generation's statistics as JSON.
    pub fn advance(&mut self, fitness: &[f64]) -> Result<String, JsError> {
        let stats = self
            .pop
            .advance(fitness)
            .map_err(|e| JsError::new(&e.to_string()))?;
        serde_json::to_string(&stats).map_err(|e| JsError::new(&e.to_string()))
    }

    /// The run's best genome as genome-file JSON (nodes and connections for
    /// drawing), or `null` before the first `advance`.
    #[wasm_bindgen(js_name = championJson)]
    pub fn champion_json(&self) -> String {
        self.pop
            .champion()
            .map_or_else(|| "null".to_string(), |g| g.to_json())
    }

    /// Genome `index` of the current generation as genome-file JSON.
    #[wasm_bindgen(js_name = genomeJson)]
    pub fn genome_json(&self, index: u32) -> Result<String, JsError> {
        self.pop
            .genomes()
            .get(index as usize)
            .map(|g| g.to_json())
            .ok_or_else(|| JsError::new(&format!("genome index {index} is out of range")))
    }

    /// The last generation's statistics as JSON, or `null` before the first
    /// `advance`.
    #[wasm_bindgen(js_name = statsJson)]
    pub fn stats_json(&self) -> String {
        self.pop
            .last_stats()
            .and_then(|s| serde_json::to_string(s).ok())
            .unwrap_or_else(|| "null".to_string())
    }

    /// The whole run state in the binary checkpoint form.
    pub fn checkpoint(&self) -> Vec<u8> {
        self.pop.to_bytes()
    }

    /// Restores a population from `checkpoint()` bytes; it continues exactly
    /// where it was saved.
    pub fn restore(bytes: &[u8]) -> Result<NeatPopulation, JsError> {
        let pop = Population::from_bytes(bytes).map_err(|e| JsError::new(&e.to_string()))?;
        Ok(NeatPopulation {
            pop,
            net: Network::default(),
        })
    }
}
