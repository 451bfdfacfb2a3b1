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
//! - `NeatPopulation` is re-exported from NEAT's own bindings, so the one
//!   module the browser loads has both.
//!
//! Panics: a hook installed when the module starts (`#[wasm_bindgen(start)]`)
//! writes the panic message to `console.error`, which the workers capture
//! just before the trap (the only way a panic message crosses). No logic
//! lives here: every fallible export throws an `Error` carrying the core's
//! message.
#![deny(clippy::unwrap_used)]

use crate::checkpoint;
use crate::evaluate::{Evaluation, Evaluator, Scores};
use crate::evaluator::compile_evaluator;
use crate::evolution::{Evolution, ReportView, MAX_JS_SEED};
use crate::genome_list;
use crate::setup::EvolutionTask;
use crate::watch::Watch;
use fitness_lang::Diagnostic;
use neat::{Genome, NeatConfig};
use wasm_bindgen::prelude::*;

mod share;
pub use share::{describe_share_link, SharedCreature};

pub use neat::web::{xor_config_json, NeatPopulation};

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

// ------------------------------------------------------------------ helpers

fn js(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// A file name for errors: `<name>.task.json` when the text names itself.
fn file_name(text: &str, suffix: &str, fallback: &str) -> String {
    serde_json::from_str::<serde_json::Value>(text)
        .ok()
        .and_then(|v| v.get("name").and_then(|n| n.as_str()).map(str::to_string))
        .filter(|n| {
            !n.is_empty()
                && n.len() <= crate::bounds::MAX_NAME_LEN
                && n.chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
        })
        .map_or_else(|| fallback.to_string(), |n| format!("{n}{suffix}"))
}

/// The file names errors name for a task text and a creature text.
fn file_names(task_json: &str, creature_json: &str) -> (String, String) {
    (
        file_name(task_json, crate::files::TASK_SUFFIX, "task.json"),
        file_name(
            creature_json,
            crate::files::CREATURE_SUFFIX,
            "creature.json",
        ),
    )
}

fn load_task(task_json: &str, creature_json: &str) -> Result<EvolutionTask, JsError> {
    let (tf, cf) = file_names(task_json, creature_json);
    EvolutionTask::from_json(task_json, &tf, creature_json, &cf).map_err(js)
}

/// Diagnostics as the editor reads them: `[{line, column, endLine, endColumn, message}]`.
fn diagnostics_json(d: &[Diagnostic]) -> String {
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

fn seed_from_js(seed: f64) -> Result<u64, JsError> {
    whole_from_js(seed, "seed")
}

/// A whole number in `[0, 2^53)` from JS (`what` names it in the error).
fn whole_from_js(value: f64, what: &str) -> Result<u64, JsError> {
    if (0.0..=MAX_JS_SEED as f64).contains(&value) && value.fract() == 0.0 {
        Ok(value as u64)
    } else {
        Err(JsError::new(&format!(
            "{what} must be a whole number between 0 and 2^53 - 1, got {value}"
        )))
    }
}

/// The task's NEAT config with user overrides (a JSON object, `""` for none).
fn config_with(task: &EvolutionTask, overrides: &str) -> Result<NeatConfig, JsError> {
    let mut cfg = task.neat_config().clone();
    if !overrides.trim().is_empty() {
        cfg.apply_overrides_json(overrides).map_err(js)?;
    }
    Ok(cfg)
}

// ------------------------------------------------------------------ batch

/// The raw fitness and flags of evaluated genomes, one value per genome
/// (flag bits 1 solved, 2 broken, 4 ended early, 8 evaluator caught a
/// non-finite value).
#[wasm_bindgen]
pub struct EvaluationBatch {
    scores: Scores,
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
}

// ------------------------------------------------------------------ environment

/// One evolution environment: a population evolving on a task.
#[wasm_bindgen]
pub struct SimEnvironment {
    evo: Evolution,
    /// Evaluates genomes here (`evaluateRange`), with the task in force.
    evaluator: Evaluator,
    /// Evaluator accepted by `setEvaluator`, applied by the next `beginGeneration`.
    pending: Option<EvolutionTask>,
    /// The task that evaluated the last advanced generation (for replays).
    replay_task: Option<EvolutionTask>,
    overrides: String,
    watch: Option<Watch>,
    replay: Option<Evaluation>,
}

impl SimEnvironment {
    fn around(evo: Evolution, overrides: String) -> SimEnvironment {
        SimEnvironment {
            evaluator: Evaluator::new(evo.task()),
            evo,
            pending: None,
            replay_task: None,
            overrides,
            watch: None,
            replay: None,
        }
    }

    fn record(&mut self) -> Result<&Evaluation, JsError> {
        if self.replay.is_none() {
            let last = self
                .evo
                .last_champion()
                .ok_or_else(|| JsError::new("no generation has been evaluated yet"))?;
            let task = self.replay_task.as_ref().unwrap_or(self.evo.task());
            let e = Evaluator::new(task)
                .evaluate(&last.genome, last.seed, true)
                .map_err(js)?;
            self.replay = Some(e);
        }
        self.replay
            .as_ref()
            .ok_or_else(|| JsError::new("no replay recorded"))
    }
}

#[wasm_bindgen]
impl SimEnvironment {
    /// `new SimEnvironment(taskJson, creatureJson, seed, overridesJson)`: the
    /// task's evaluator and NEAT config (plus the JSON object of overrides,
    /// `""` for none). Throws an Error naming file, field and line:column.
    #[wasm_bindgen(constructor)]
    pub fn new(
        task_json: &str,
        creature_json: &str,
        seed: f64,
        overrides_json: &str,
    ) -> Result<SimEnvironment, JsError> {
        let task = load_task(task_json, creature_json)?;
        let seed = seed_from_js(seed)?;
        let cfg = config_with(&task, overrides_json)?;
        let mut evo = Evolution::with_config(task, cfg, seed).map_err(js)?;
        evo.set_keep_history(false);
        Ok(SimEnvironment::around(evo, overrides_json.to_string()))
    }

    /// Network inputs per frame.
    #[wasm_bindgen(js_name = inputCount)]
    pub fn input_count(&self) -> u32 {
        self.evo.task().loaded().input_count() as u32
    }

    /// Network outputs per frame.
    #[wasm_bindgen(js_name = outputCount)]
    pub fn output_count(&self) -> u32 {
        self.evo.task().loaded().output_count() as u32
    }

    /// Genomes per generation.
    #[wasm_bindgen(js_name = populationSize)]
    pub fn population_size(&self) -> u32 {
        self.evo.population().size() as u32
    }

    /// The generation awaiting evaluation.
    pub fn generation(&self) -> f64 {
        self.evo.generation() as f64
    }

    /// Physics frames per episode (from the task file).
    pub fn frames(&self) -> u32 {
        self.evo.task().loaded().frames()
    }

    /// Seconds per physics frame (from the task file).
    #[wasm_bindgen(js_name = dtSeconds)]
    pub fn dt_seconds(&self) -> f64 {
        f64::from(self.evo.task().loaded().dt())
    }

    /// Rigid parts per creature (7 pose floats each).
    #[wasm_bindgen(js_name = partCount)]
    pub fn part_count(&self) -> u32 {
        self.evo.task().loaded().creature().parts.len() as u32
    }

    /// Part names, shapes, sizes and colours for the renderer (pose order).
    #[wasm_bindgen(js_name = partShapesJson)]
    pub fn part_shapes_json(&self) -> String {
        self.evo.task().loaded().part_shapes_json()
    }

    /// The world's static boxes (ground and objects) for the renderer.
    #[wasm_bindgen(js_name = worldShapesJson)]
    pub fn world_shapes_json(&self) -> String {
        serde_json::to_string(&self.evo.task().loaded().world_shapes())
            .unwrap_or_else(|_| "[]".to_string())
    }

    /// The episode seed every genome of the current generation is evaluated
    /// with (pass it to `SimEvaluator.evaluate`).
    #[wasm_bindgen(js_name = evaluationSeed)]
    pub fn evaluation_seed(&self) -> f64 {
        self.evo.evaluation_seed() as f64
    }

    /// Starts the current generation, turbo or watch: an evaluator accepted by
    /// `setEvaluator` since the last generation is in force from here (and
    /// scores this generation's champion replay). Returns the evaluator
    /// source in force, for the helpers. Nothing else switches evaluators.
    #[wasm_bindgen(js_name = beginGeneration)]
    pub fn begin_generation(&mut self) -> Result<String, JsError> {
        if let Some(task) = self.pending.take() {
            self.evo.set_task(task).map_err(js)?;
            self.evaluator.set_task(self.evo.task());
        }
        Ok(self.evo.task().evaluator_source().to_string())
    }

    /// Genomes `start..end` of the current generation (all when omitted) as a
    /// binary genome list for helper workers.
    #[wasm_bindgen(js_name = genomesBinary)]
    pub fn genomes_binary(&self, start: Option<u32>, end: Option<u32>) -> Result<Vec<u8>, JsError> {
        let n = self.evo.population().size();
        let s = start.map_or(0, |s| s as usize);
        let e = end.map_or(n, |e| e as usize);
        Ok(genome_list::encode(self.evo.genomes_in(s, e).map_err(js)?))
    }

    /// Evaluates genomes `start..end` of the current generation here, with
    /// the evaluator in force (no helpers).
    #[wasm_bindgen(js_name = evaluateRange)]
    pub fn evaluate_range(&mut self, start: u32, end: u32) -> Result<EvaluationBatch, JsError> {
        let (s, e) = (start as usize, end as usize);
        let genomes = self.evo.genomes_in(s, e).map_err(js)?;
        let seed = self.evo.evaluation_seed();
        let scores = self.evaluator.evaluate_list(genomes, seed, s).map_err(js)?;
        Ok(EvaluationBatch { scores })
    }

    /// Takes one raw fitness and one flag byte per genome (broken creatures
    /// get the worst fitness) and the physics steps the evaluation took,
    /// speciates and reproduces; returns the report JSON the page reads
    /// (camelCase: `generation`, `best`, `mean`, `bestEver`, `species`,
    /// `championIndex`, … `creatureSteps`).
    pub fn advance(
        &mut self,
        fitness: &[f64],
        flags: &[u8],
        creature_steps: f64,
    ) -> Result<String, JsError> {
        let steps = whole_from_js(creature_steps, "creature steps")?;
        let report = self.evo.advance(fitness, flags, None, steps).map_err(js)?;
        // The task that started this generation scored it: replays use it.
        self.replay_task = Some(self.evo.task().clone());
        self.replay = None;
        self.watch = None;
        serde_json::to_string(&ReportView::from(&report)).map_err(js)
    }

    /// Species id of every genome of the current generation (for colours).
    #[wasm_bindgen(js_name = speciesOfGenomes)]
    pub fn species_of_genomes(&self) -> Vec<u32> {
        self.evo.species_of_genomes()
    }

    /// Compiles a new evaluator; returns diagnostics JSON (`[]` when valid).
    /// A valid one applies from the next `beginGeneration`; an invalid one
    /// leaves the last valid one in force.
    #[wasm_bindgen(js_name = setEvaluator)]
    pub fn set_evaluator(&mut self, source: &str) -> String {
        match self.evo.task().with_evaluator(source) {
            Ok(task) => {
                self.pending = Some(task);
                "[]".to_string()
            }
            Err(d) => diagnostics_json(&d),
        }
    }

    /// Replaces the user's NEAT overrides (a JSON object; `""` for none, on
    /// top of the task's config); throws when refused. Applies from the next
    /// generation; `population_size` cannot change in a run.
    #[wasm_bindgen(js_name = setNeatOverrides)]
    pub fn set_neat_overrides(&mut self, json: &str) -> Result<(), JsError> {
        let cfg = config_with(self.evo.task(), json)?;
        self.evo.population_mut().set_config(cfg).map_err(js)?;
        self.overrides = json.to_string();
        Ok(())
    }

    /// Starts watching the current generation: one episode per genome, all
    /// at frame 0, with the evaluator in force.
    #[wasm_bindgen(js_name = watchBegin)]
    pub fn watch_begin(&mut self) -> Result<(), JsError> {
        let genomes = self.evo.population().genomes();
        let watch = Watch::begin(self.evo.task(), genomes, self.evo.evaluation_seed());
        self.watch = Some(watch.map_err(js)?);
        Ok(())
    }

    /// Steps every watched creature `frames` frames (finished ones stay put).
    #[wasm_bindgen(js_name = watchStep)]
    pub fn watch_step(&mut self, frames: u32) -> Result<(), JsError> {
        let w = self
            .watch
            .as_mut()
            .ok_or_else(|| JsError::new("watchStep before watchBegin"))?;
        w.step(frames);
        Ok(())
    }

    /// All watched creatures' current poses: 7 floats per part (x, y, z, qx,
    /// qy, qz, qw), creature after creature.
    #[wasm_bindgen(js_name = watchPoses)]
    pub fn watch_poses(&self) -> Result<Vec<f32>, JsError> {
        let w = self
            .watch
            .as_ref()
            .ok_or_else(|| JsError::new("watchPoses before watchBegin"))?;
        let parts = self.part_count() as usize;
        let mut poses = Vec::with_capacity(self.evo.population().size() * parts * 7);
        w.write_poses(&mut poses);
        Ok(poses)
    }

    /// Frames stepped since `watchBegin`.
    #[wasm_bindgen(js_name = watchFrame)]
    pub fn watch_frame(&self) -> u32 {
        self.watch.as_ref().map_or(0, Watch::frame)
    }

    /// Whether every watched episode is over.
    #[wasm_bindgen(js_name = watchDone)]
    pub fn watch_done(&self) -> bool {
        self.watch.as_ref().is_some_and(Watch::done)
    }

    /// Raw fitness of every watched creature (final once `watchDone`), the
    /// same bits `evaluateRange` gives.
    #[wasm_bindgen(js_name = watchFitness)]
    pub fn watch_fitness(&self) -> Vec<f64> {
        self.watch.as_ref().map_or_else(Vec::new, Watch::fitness)
    }

    /// Flags of every watched creature (0 while still running).
    #[wasm_bindgen(js_name = watchFlags)]
    pub fn watch_flags(&self) -> Vec<u8> {
        self.watch.as_ref().map_or_else(Vec::new, Watch::flags)
    }

    /// Records the last evaluated generation's champion: frames × parts × 7
    /// floats (frame 0 = start), the episode it was scored on.
    #[wasm_bindgen(js_name = recordChampion)]
    pub fn record_champion(&mut self) -> Result<Vec<f32>, JsError> {
        Ok(self.record()?.poses.clone())
    }

    /// The recorded champion's network node values per frame: frames ×
    /// nodes floats, nodes in `championJson()`'s `nodes` order.
    #[wasm_bindgen(js_name = championActivations)]
    pub fn champion_activations(&mut self) -> Result<Vec<f32>, JsError> {
        Ok(self.record()?.activations.clone())
    }

    /// The last evaluated generation's champion as genome-file JSON (the
    /// genome `recordChampion` replays); `"null"` before the first `advance`.
    #[wasm_bindgen(js_name = championJson)]
    pub fn champion_json(&self) -> String {
        self.evo
            .last_champion()
            .map_or_else(|| "null".to_string(), |c| c.genome.to_json())
    }

    /// The run's best genome so far as genome-file JSON, `"null"` before the first `advance`.
    #[wasm_bindgen(js_name = bestGenomeJson)]
    pub fn best_genome_json(&self) -> String {
        self.evo
            .population()
            .champion()
            .map_or_else(|| "null".to_string(), Genome::to_json)
    }

    /// The whole environment state (population, evaluator, overrides,
    /// solved record) as bytes; `SimEnvironment.restore` continues bit for bit.
    pub fn checkpoint(&self) -> Vec<u8> {
        let task = self.pending.as_ref().unwrap_or(self.evo.task());
        checkpoint::write(&self.evo, task.evaluator_source(), &self.overrides)
    }

    /// Restores an environment from `checkpoint()` bytes and the same task
    /// and creature files.
    pub fn restore(
        bytes: &[u8],
        task_json: &str,
        creature_json: &str,
    ) -> Result<SimEnvironment, JsError> {
        let base = load_task(task_json, creature_json)?;
        let restored = checkpoint::read(bytes, base).map_err(js)?;
        Ok(SimEnvironment::around(
            restored.evolution,
            restored.overrides,
        ))
    }
}

// ------------------------------------------------------------------ helpers' evaluator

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

/// `task` with the evaluator `source`, or an Error with its rendered diagnostics.
fn compiled(task: &EvolutionTask, source: &str) -> Result<EvolutionTask, JsError> {
    task.with_evaluator(source).map_err(|d| {
        JsError::new(&format!(
            "the evaluator does not compile:\n{}",
            fitness_lang::render_all(&d, source)
        ))
    })
}

// ------------------------------------------------------------------ editor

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

fn loaded_only(task_json: &str, creature_json: &str) -> Result<crate::LoadedTask, JsError> {
    let (tf, cf) = file_names(task_json, creature_json);
    let t = crate::TaskDef::from_json(task_json, &tf).map_err(js)?;
    let c = crate::CreatureDef::from_json(creature_json, &cf).map_err(js)?;
    crate::LoadedTask::new(t, c).map_err(js)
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
