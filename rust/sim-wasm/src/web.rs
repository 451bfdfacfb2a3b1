//! The thin wasm-bindgen layer (feature `web`): what the playground's
//! workers call, exactly as docs/playground-design.md lists it.
//!
//! - `SimEnvironment` (environment worker): a population on a task; turbo
//!   (`evaluateAll` or helpers + `advance`), watch (`watchBegin`,
//!   `watchStep`…), champion replays, checkpoints.
//! - `SimEvaluator` (helper workers): evaluates binary genome lists.
//! - `checkEvaluator`, `builtinFunctionsJson`, `slotNamesJson`: the editor.
//! - `NeatPopulation` is re-exported from NEAT's own bindings, so the one
//!   module the browser loads has both.
//!
//! Panics: a hook installed when the module starts (`#[wasm_bindgen(start)]`)
//! writes the panic message to `console.error` (which the workers capture
//! just before the trap) and keeps it for `lastPanicMessage()`. No logic
//! lives here; errors become `Error`s carrying the core's message.
#![deny(clippy::unwrap_used)]

use crate::evaluate::{check_genome, Evaluation, Evaluator};
use crate::evaluator::{compile_evaluator, ProgramScorer};
use crate::evolution::{Evolution, FirstSolved, LastChampion, MAX_JS_SEED};
use crate::genome_list;
use crate::run::{EpisodeRun, RunOptions};
use crate::setup::EvolutionTask;
use fitness_lang::Diagnostic;
use neat::binary::{ByteReader, ByteWriter};
use neat::{Genome, NeatConfig, Network, Population};
use std::sync::Mutex;
use wasm_bindgen::prelude::*;

pub use neat::web::NeatPopulation;

// ------------------------------------------------------------------ panics

static LAST_PANIC: Mutex<String> = Mutex::new(String::new());

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = console, js_name = error)]
    fn console_error(message: &str);
}

/// Installs the panic hook (runs once when the module is instantiated).
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        let message = format!("Rust panic in the simulation: {info}");
        if let Ok(mut last) = LAST_PANIC.lock() {
            last.clear();
            last.push_str(&message);
        }
        console_error(&message);
    }));
}

/// The message of the last Rust panic in this module instance ("" if none).
/// After a panic the instance has trapped and must not be used except for this.
#[wasm_bindgen(js_name = lastPanicMessage)]
pub fn last_panic_message() -> String {
    LAST_PANIC.lock().map(|m| m.clone()).unwrap_or_default()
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
    if (0.0..=MAX_JS_SEED as f64).contains(&seed) && seed.fract() == 0.0 {
        Ok(seed as u64)
    } else {
        Err(JsError::new(&format!(
            "seed must be a whole number between 0 and 2^53 - 1, got {seed}"
        )))
    }
}

/// The task's NEAT config with user overrides (a JSON object, `""` for none).
fn config_with(task: &EvolutionTask, overrides: &str) -> Result<NeatConfig, String> {
    let mut cfg = task.neat_config().clone();
    if !overrides.trim().is_empty() {
        cfg.apply_overrides_json(overrides)
            .map_err(|e| e.to_string())?;
    }
    Ok(cfg)
}

// ------------------------------------------------------------------ watch

/// One creature stepped frame by frame in watch mode.
struct Watched {
    run: Option<EpisodeRun>,
    net: Network,
    scorer: ProgramScorer,
    result: Option<Evaluation>,
    last_poses: Vec<f32>,
}

/// A generation being watched.
struct Watch {
    creatures: Vec<Watched>,
    frame: u32,
}

impl Watch {
    fn done(&self) -> bool {
        self.creatures.iter().all(|c| c.run.is_none())
    }
}

// ------------------------------------------------------------------ environment

/// One evolution environment: a population evolving on a task.
#[wasm_bindgen]
pub struct SimEnvironment {
    evo: Evolution,
    /// Evaluator accepted by `setEvaluator`, applied from the next generation.
    pending: Option<EvolutionTask>,
    /// The task that evaluated the last advanced generation (for replays).
    replay_task: Option<EvolutionTask>,
    overrides: String,
    last_flags: Vec<u8>,
    watch: Option<Watch>,
    replay: Option<Evaluation>,
}

const CHECKPOINT_MAGIC: &[u8; 4] = b"CFSE";
const CHECKPOINT_VERSION: u64 = 1;
const CHECKPOINT_WHAT: &str = "environment checkpoint";
const MAX_TEXT: usize = 1 << 20;
const MAX_BLOB: usize = 256 << 20;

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
        let cfg = config_with(&task, overrides_json).map_err(|e| JsError::new(&e))?;
        let mut evo = Evolution::with_config(task, cfg, seed).map_err(js)?;
        evo.set_keep_history(false);
        Ok(SimEnvironment {
            evo,
            pending: None,
            replay_task: None,
            overrides: overrides_json.to_string(),
            last_flags: Vec::new(),
            watch: None,
            replay: None,
        })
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

    /// Starts the current generation when its genomes are evaluated outside
    /// this object (helper workers, or a `SimEvaluator` in this worker): an
    /// evaluator accepted by `setEvaluator` is in force from here, and the
    /// replay of this generation's champion is scored with it. Call it once,
    /// before the first `genomesBinary` of the generation, and give the
    /// evaluators the same source: `genomesBinary` itself never switches the
    /// evaluator, so one arriving while chunks are handed out waits for the
    /// next generation. (`evaluateAll` and `watchBegin` start a generation
    /// themselves.)
    #[wasm_bindgen(js_name = beginGeneration)]
    pub fn begin_generation(&mut self) -> Result<(), JsError> {
        self.apply_pending()
    }

    /// Genomes `start..end` of the current generation (all when omitted) as a
    /// binary genome list for helper workers.
    #[wasm_bindgen(js_name = genomesBinary)]
    pub fn genomes_binary(&self, start: Option<u32>, end: Option<u32>) -> Result<Vec<u8>, JsError> {
        let genomes = self.evo.population().genomes();
        let s = start.unwrap_or(0) as usize;
        let e = end.map_or(genomes.len(), |e| e as usize);
        if s > e || e > genomes.len() {
            return Err(JsError::new(&format!(
                "genome range {s}..{e} is outside the population of {}",
                genomes.len()
            )));
        }
        Ok(genome_list::encode(&genomes[s..e]))
    }

    fn apply_pending(&mut self) -> Result<(), JsError> {
        if let Some(task) = self.pending.take() {
            self.evo.set_task(task).map_err(js)?;
        }
        Ok(())
    }

    /// Evaluates every genome here (no helpers); returns the raw fitness per
    /// genome (flags via `lastFlags()`).
    #[wasm_bindgen(js_name = evaluateAll)]
    pub fn evaluate_all(&mut self) -> Result<Vec<f64>, JsError> {
        self.apply_pending()?;
        let results = self.evo.evaluate().map_err(js)?;
        self.last_flags = results.iter().map(|r| r.flags).collect();
        Ok(results.iter().map(|r| r.fitness).collect())
    }

    /// Flags of the last `evaluateAll` (bit 1 solved, 2 broken, 4 ended early,
    /// 8 evaluator caught a non-finite value).
    #[wasm_bindgen(js_name = lastFlags)]
    pub fn last_flags(&self) -> Vec<u8> {
        self.last_flags.clone()
    }

    /// Takes one raw fitness and one flag byte per genome (broken creatures
    /// get the worst fitness), speciates and reproduces; returns statistics
    /// JSON: `{"neat": GenerationStats, "solved_count", "broken_count",
    /// "champion_solved", "first_solved_generation", "evaluation_seed",
    /// "creature_steps", "wall_seconds"}`.
    pub fn advance(&mut self, fitness: &[f64], flags: &[u8]) -> Result<String, JsError> {
        let report = self.evo.advance(fitness, flags, None).map_err(js)?;
        // The task that started this generation scored it: replays use it.
        self.replay_task = Some(self.evo.task().clone());
        self.replay = None;
        self.watch = None;
        serde_json::to_string(&report).map_err(js)
    }

    /// Species id of every genome of the current generation (for colours).
    #[wasm_bindgen(js_name = speciesOfGenomes)]
    pub fn species_of_genomes(&self) -> Vec<u32> {
        let pop = self.evo.population();
        let mut out = vec![0u32; pop.size()];
        for sp in pop.species() {
            for &m in &sp.members {
                if let Some(slot) = out.get_mut(m) {
                    *slot = sp.id;
                }
            }
        }
        out
    }

    /// Compiles a new evaluator; returns diagnostics JSON (`[]` when valid).
    /// A valid one applies from the next generation started (`evaluateAll`,
    /// `watchBegin` or `beginGeneration`); an invalid one leaves the last
    /// valid one in force.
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
    /// top of the task's config); returns an error message or `""`. Applies
    /// from the next generation; `population_size` cannot change in a run.
    #[wasm_bindgen(js_name = setNeatOverrides)]
    pub fn set_neat_overrides(&mut self, json: &str) -> String {
        let cfg = match config_with(self.evo.task(), json) {
            Ok(c) => c,
            Err(e) => return e,
        };
        match self.evo.population_mut().set_config(cfg) {
            Ok(()) => {
                self.overrides = json.to_string();
                String::new()
            }
            Err(e) => e.to_string(),
        }
    }

    /// Starts watching the current generation: one episode per genome, all
    /// at frame 0.
    #[wasm_bindgen(js_name = watchBegin)]
    pub fn watch_begin(&mut self) -> Result<(), JsError> {
        self.apply_pending()?;
        let task = self.evo.task().clone();
        let seed = self.evo.evaluation_seed();
        let mut creatures = Vec::with_capacity(self.evo.population().size());
        for g in self.evo.population().genomes() {
            check_genome(g, &task).map_err(js)?;
            let net = Network::from_genome(g).map_err(js)?;
            creatures.push(Watched {
                run: Some(EpisodeRun::new(task.loaded(), seed, RunOptions::NONE)),
                net,
                scorer: ProgramScorer::new(task.program_arc()),
                result: None,
                last_poses: Vec::new(),
            });
        }
        self.watch = Some(Watch {
            creatures,
            frame: 0,
        });
        Ok(())
    }

    /// Steps every watched creature `frames` frames (finished ones stay put);
    /// returns all creatures' poses after the last step: 7 floats per part
    /// (x, y, z, qx, qy, qz, qw), creature after creature.
    #[wasm_bindgen(js_name = watchStep)]
    pub fn watch_step(&mut self, frames: u32) -> Result<Vec<f32>, JsError> {
        let parts = self.part_count() as usize;
        let w = self
            .watch
            .as_mut()
            .ok_or_else(|| JsError::new("watchStep before watchBegin"))?;
        let mut poses = Vec::with_capacity(w.creatures.len() * parts * 7);
        for c in &mut w.creatures {
            if let Some(run) = c.run.as_mut() {
                for _ in 0..frames {
                    if !run.step(&mut c.net, &mut c.scorer) {
                        break;
                    }
                }
                if run.is_finished() {
                    if let Some(run) = c.run.take() {
                        c.last_poses.clear();
                        run.write_poses(&mut c.last_poses);
                        let result = run.finish(&mut c.net, &c.scorer);
                        c.result = Some(Evaluation::from_episode(result));
                    }
                }
            }
            match &c.run {
                Some(run) => run.write_poses(&mut poses),
                None => poses.extend_from_slice(&c.last_poses),
            }
        }
        w.frame = w.frame.saturating_add(frames);
        Ok(poses)
    }

    /// Frames stepped since `watchBegin`.
    #[wasm_bindgen(js_name = watchFrame)]
    pub fn watch_frame(&self) -> u32 {
        self.watch.as_ref().map_or(0, |w| w.frame)
    }

    /// Whether every watched episode is over.
    #[wasm_bindgen(js_name = watchDone)]
    pub fn watch_done(&self) -> bool {
        self.watch.as_ref().is_some_and(Watch::done)
    }

    /// Raw fitness of every watched creature (final once `watchDone`), the
    /// same bits `evaluateAll` gives.
    #[wasm_bindgen(js_name = watchFitness)]
    pub fn watch_fitness(&self) -> Vec<f64> {
        use crate::run::Scorer;
        self.watch.as_ref().map_or_else(Vec::new, |w| {
            w.creatures
                .iter()
                .map(|c| {
                    c.result
                        .as_ref()
                        .map_or_else(|| c.scorer.fitness(), |r| r.fitness)
                })
                .collect()
        })
    }

    /// Flags of every watched creature (0 while still running).
    #[wasm_bindgen(js_name = watchFlags)]
    pub fn watch_flags(&self) -> Vec<u8> {
        self.watch.as_ref().map_or_else(Vec::new, |w| {
            w.creatures
                .iter()
                .map(|c| c.result.as_ref().map_or(0, |r| r.flags))
                .collect()
        })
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
        let mut w = ByteWriter::new();
        w.bytes(CHECKPOINT_MAGIC);
        w.varint(CHECKPOINT_VERSION);
        w.u64(self.evo.seed());
        let task = self.pending.as_ref().unwrap_or(self.evo.task());
        w.str(task.evaluator_source());
        w.str(&self.overrides);
        w.blob(&self.evo.population().to_bytes());
        w.u8(self.evo.champion_flags());
        match self.evo.first_solved() {
            Some(f) => {
                w.u8(1);
                w.varint(f.generation);
                w.f64(f.fitness);
                w.blob(&f.genome.to_bytes());
            }
            None => w.u8(0),
        }
        match self.evo.last_champion() {
            Some(c) => {
                w.u8(1);
                w.varint(c.generation);
                w.u64(c.seed);
                w.f64(c.fitness);
                w.u8(c.flags);
                w.blob(&c.genome.to_bytes());
            }
            None => w.u8(0),
        }
        w.into_bytes()
    }

    /// Restores an environment from `checkpoint()` bytes and the same task
    /// and creature files.
    pub fn restore(
        bytes: &[u8],
        task_json: &str,
        creature_json: &str,
    ) -> Result<SimEnvironment, JsError> {
        let base = load_task(task_json, creature_json)?;
        let mut r = ByteReader::new(bytes, CHECKPOINT_WHAT);
        r.expect_bytes(CHECKPOINT_MAGIC, "magic").map_err(js)?;
        let v = r.varint("version").map_err(js)?;
        if v != CHECKPOINT_VERSION {
            return Err(JsError::new(&format!(
                "{CHECKPOINT_WHAT}: unsupported version {v}"
            )));
        }
        let seed = r.u64("seed").map_err(js)?;
        let source = r.str("evaluator", MAX_TEXT).map_err(js)?.to_string();
        let overrides = r.str("overrides", MAX_TEXT).map_err(js)?.to_string();
        let pop =
            Population::from_bytes(r.blob("population", MAX_BLOB).map_err(js)?).map_err(js)?;
        let champion_flags = r.u8("champion_flags").map_err(js)?;
        let task = if source == base.evaluator_source() {
            base
        } else {
            base.with_evaluator(&source).map_err(|d| {
                JsError::new(&format!(
                    "{CHECKPOINT_WHAT}: its evaluator no longer compiles: {}",
                    fitness_lang::render_all(&d, &source)
                ))
            })?
        };
        let (i, o) = (task.loaded().input_count(), task.loaded().output_count());
        if pop.num_inputs() != i || pop.num_outputs() != o {
            return Err(JsError::new(&format!(
                "{CHECKPOINT_WHAT}: the population has {} inputs and {} outputs but the task needs {i} and {o}",
                pop.num_inputs(),
                pop.num_outputs()
            )));
        }
        let mut evo = Evolution::from_parts(task, pop, seed);
        evo.set_keep_history(false);
        evo.set_champion_flags(champion_flags);
        if r.bool("first_solved").map_err(js)? {
            let generation = r.varint("first_solved.generation").map_err(js)?;
            let fitness = r.f64("first_solved.fitness").map_err(js)?;
            let genome = Genome::from_bytes(r.blob("first_solved.genome", MAX_BLOB).map_err(js)?)
                .map_err(js)?;
            evo.set_first_solved(Some(FirstSolved {
                generation,
                fitness,
                genome,
            }));
        }
        if r.bool("last_champion").map_err(js)? {
            let generation = r.varint("last_champion.generation").map_err(js)?;
            let seed = r.u64("last_champion.seed").map_err(js)?;
            let fitness = r.f64("last_champion.fitness").map_err(js)?;
            let flags = r.u8("last_champion.flags").map_err(js)?;
            let genome = Genome::from_bytes(r.blob("last_champion.genome", MAX_BLOB).map_err(js)?)
                .map_err(js)?;
            check_genome(&genome, evo.task()).map_err(js)?;
            evo.set_last_champion(Some(LastChampion {
                generation,
                seed,
                fitness,
                flags,
                genome,
            }));
        }
        r.finish().map_err(js)?;
        Ok(SimEnvironment {
            evo,
            pending: None,
            replay_task: None,
            overrides,
            last_flags: Vec::new(),
            watch: None,
            replay: None,
        })
    }
}

// ------------------------------------------------------------------ helpers' evaluator

/// Evaluates genome lists for an environment (in a helper worker).
#[wasm_bindgen]
pub struct SimEvaluator {
    evaluator: Evaluator,
    flags: Vec<u8>,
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
        let mut task = load_task(task_json, creature_json)?;
        if !evaluator_source.trim().is_empty() && evaluator_source != task.evaluator_source() {
            task = task.with_evaluator(evaluator_source).map_err(|d| {
                JsError::new(&format!(
                    "the evaluator does not compile:\n{}",
                    fitness_lang::render_all(&d, evaluator_source)
                ))
            })?;
        }
        Ok(SimEvaluator {
            evaluator: Evaluator::new(&task),
            flags: Vec::new(),
        })
    }

    /// Evaluates every genome of a binary genome list with episode seed
    /// `seed`; returns one raw fitness per genome (flags via `lastFlags()`).
    pub fn evaluate(&mut self, genomes: &[u8], seed: f64) -> Result<Vec<f64>, JsError> {
        let seed = seed_from_js(seed)?;
        let list = genome_list::decode(genomes).map_err(js)?;
        let mut fitness = Vec::with_capacity(list.len());
        self.flags.clear();
        for (i, g) in list.iter().enumerate() {
            let e = self
                .evaluator
                .evaluate(g, seed, false)
                .map_err(|e| JsError::new(&format!("genome {i}: {e}")))?;
            fitness.push(e.fitness);
            self.flags.push(e.flags);
        }
        Ok(fitness)
    }

    /// Flags of the last `evaluate`, one byte per genome.
    #[wasm_bindgen(js_name = lastFlags)]
    pub fn last_flags(&self) -> Vec<u8> {
        self.flags.clone()
    }

    /// Replaces the evaluator; returns diagnostics JSON (`[]` when valid, and
    /// then it is in force for the next `evaluate`).
    #[wasm_bindgen(js_name = setEvaluator)]
    pub fn set_evaluator(&mut self, source: &str) -> String {
        match self.evaluator.task().with_evaluator(source) {
            Ok(task) => {
                self.evaluator = Evaluator::new(&task);
                "[]".to_string()
            }
            Err(d) => diagnostics_json(&d),
        }
    }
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
