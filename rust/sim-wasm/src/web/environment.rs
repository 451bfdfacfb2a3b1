//! `SimEnvironment`: one evolution environment (a population on a task) for
//! the environment worker. Turbo, watch, replays and checkpoints, each a call
//! into `crate::evolution`; the link of its champion, its animation export,
//! and a run seeded from a shared champion.

use super::batch::EvaluationBatch;
use super::convert::{diagnostics_json, js, load_task, seed_from_js, whole_from_js};
use super::share::export_options;
use crate::evolution::{EvolutionTask, ReportView, RunFile, RunFiles, Session, Watch};
use crate::export::{export_replay, export_rig_clip, ExportError, ExportOptions, ExportSummary};
use crate::files::genome_list;
use neat::Genome;
use wasm_bindgen::prelude::*;

/// One evolution environment: a population evolving on a task (its state
/// is `evolution::Session`'s; this converts at the JS boundary).
#[wasm_bindgen]
pub struct SimEnvironment {
    session: Session,
    /// What the last export wrote (`exportReport`).
    note: String,
}

/// A session error as a JS `Error`.
fn err(e: String) -> JsError {
    JsError::new(&e)
}

impl SimEnvironment {
    fn around(session: Session) -> SimEnvironment {
        SimEnvironment {
            session,
            note: String::new(),
        }
    }

    /// The last champion's replay written by `write` (either export), on
    /// the task that scored the champion's generation.
    fn export_with(
        &mut self,
        fps: f64,
        max_error_mm: f64,
        max_error_deg: f64,
        clip: Option<&str>,
        write: impl FnOnce(&EvolutionTask, &[f32], &ExportOptions) -> Result<ExportSummary, ExportError>,
    ) -> Result<Vec<u8>, JsError> {
        let name = self.session.evolution().task().name().to_string();
        let o = export_options(fps, max_error_mm, max_error_deg, &name, clip)?;
        let summary = self
            .session
            .with_replay(|task, replay| write(task, &replay.poses, &o))
            .map_err(err)?
            .map_err(js)?;
        self.note = summary.report_json();
        Ok(summary.glb)
    }

    /// What `new` and `fromChampion` share: the texts loaded, the seed and
    /// overrides checked, then a population from the seed or from the
    /// champion's bytes (`Some`) and mutated copies of it.
    fn start(
        task_json: &str,
        creature_json: &str,
        seed: f64,
        overrides_json: &str,
        champion: Option<&[u8]>,
    ) -> Result<SimEnvironment, JsError> {
        let task = load_task(task_json, creature_json)?;
        let seed = seed_from_js(seed)?;
        let genome = match champion {
            Some(bytes) => Some(Genome::from_bytes(bytes).map_err(js)?),
            None => None,
        };
        let session = Session::start(task, overrides_json, seed, genome.as_ref()).map_err(err)?;
        Ok(SimEnvironment::around(session))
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
        SimEnvironment::start(task_json, creature_json, seed, overrides_json, None)
    }

    /// Network inputs per frame.
    #[wasm_bindgen(js_name = inputCount)]
    pub fn input_count(&self) -> u32 {
        self.session.evolution().task().loaded().input_count() as u32
    }

    /// Network outputs per frame.
    #[wasm_bindgen(js_name = outputCount)]
    pub fn output_count(&self) -> u32 {
        self.session.evolution().task().loaded().output_count() as u32
    }

    /// Genomes per generation.
    #[wasm_bindgen(js_name = populationSize)]
    pub fn population_size(&self) -> u32 {
        self.session.evolution().population().size() as u32
    }

    /// The generation awaiting evaluation.
    pub fn generation(&self) -> f64 {
        self.session.evolution().generation() as f64
    }

    /// Physics frames per episode (from the task file).
    pub fn frames(&self) -> u32 {
        self.session.evolution().task().loaded().frames()
    }

    /// Seconds per physics frame, as the task file gives it (the f64 value,
    /// not the f32 the physics steps with, so `frames × dt` is the episode).
    #[wasm_bindgen(js_name = dtSeconds)]
    pub fn dt_seconds(&self) -> f64 {
        self.session.evolution().task().loaded().task().dt_seconds
    }

    /// Rigid parts per creature (7 pose floats each).
    #[wasm_bindgen(js_name = partCount)]
    pub fn part_count(&self) -> u32 {
        self.session
            .evolution()
            .task()
            .loaded()
            .creature()
            .parts
            .len() as u32
    }

    /// Part names, shapes, sizes and colours for the renderer (pose order).
    #[wasm_bindgen(js_name = partShapesJson)]
    pub fn part_shapes_json(&self) -> String {
        self.session.evolution().task().loaded().part_shapes_json()
    }

    /// The world's static boxes (ground and objects) for the renderer.
    #[wasm_bindgen(js_name = worldShapesJson)]
    pub fn world_shapes_json(&self) -> String {
        serde_json::to_string(&self.session.evolution().task().loaded().world_shapes())
            .unwrap_or_else(|_| "[]".to_string())
    }

    /// The episode seed every genome of the current generation is evaluated
    /// with (pass it to `SimEvaluator.evaluate`).
    #[wasm_bindgen(js_name = evaluationSeed)]
    pub fn evaluation_seed(&self) -> f64 {
        self.session.evolution().evaluation_seed() as f64
    }

    /// Starts the current generation, turbo or watch: an evaluator accepted by
    /// `setEvaluator` since the last generation is in force from here (and
    /// scores this generation's champion replay). Returns the evaluator
    /// source in force, for the helpers. Nothing else switches evaluators.
    #[wasm_bindgen(js_name = beginGeneration)]
    pub fn begin_generation(&mut self) -> Result<String, JsError> {
        Ok(self.session.begin_generation().map_err(err)?.to_string())
    }

    /// Genomes `start..end` of the current generation (all when omitted) as a
    /// binary genome list for helper workers.
    #[wasm_bindgen(js_name = genomesBinary)]
    pub fn genomes_binary(&self, start: Option<u32>, end: Option<u32>) -> Result<Vec<u8>, JsError> {
        let n = self.session.evolution().population().size();
        let s = start.map_or(0, |s| s as usize);
        let e = end.map_or(n, |e| e as usize);
        Ok(genome_list::encode(
            self.session.genomes_in(s, e).map_err(err)?,
        ))
    }

    /// Evaluates genomes `start..end` of the current generation here, with
    /// the evaluator in force (no helpers).
    #[wasm_bindgen(js_name = evaluateRange)]
    pub fn evaluate_range(&mut self, start: u32, end: u32) -> Result<EvaluationBatch, JsError> {
        let scores = self
            .session
            .evaluate_range(start as usize, end as usize)
            .map_err(err)?;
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
        let report = self
            .session
            .advance(fitness, flags, None, steps)
            .map_err(err)?;
        serde_json::to_string(&ReportView::from(&report)).map_err(js)
    }

    /// Species id of every genome of the current generation (for colours).
    #[wasm_bindgen(js_name = speciesOfGenomes)]
    pub fn species_of_genomes(&self) -> Vec<u32> {
        self.session.evolution().species_of_genomes()
    }

    /// Compiles a new evaluator; returns diagnostics JSON (`[]` when valid).
    /// A valid one applies from the next `beginGeneration`; an invalid one
    /// leaves the last valid one in force.
    #[wasm_bindgen(js_name = setEvaluator)]
    pub fn set_evaluator(&mut self, source: &str) -> String {
        match self.session.set_evaluator(source) {
            Ok(()) => "[]".to_string(),
            Err(d) => diagnostics_json(&d),
        }
    }

    /// Replaces the user's NEAT overrides (a JSON object; `""` for none, on
    /// top of the task's config); throws when refused. Applies from the next
    /// generation; `population_size` cannot change in a run.
    #[wasm_bindgen(js_name = setNeatOverrides)]
    pub fn set_neat_overrides(&mut self, json: &str) -> Result<(), JsError> {
        self.session.set_neat_overrides(json).map_err(err)
    }

    /// Starts watching the current generation: one episode per genome, all
    /// at frame 0, with the evaluator in force.
    #[wasm_bindgen(js_name = watchBegin)]
    pub fn watch_begin(&mut self) -> Result<(), JsError> {
        self.session.watch_begin().map_err(err)
    }

    /// Steps every watched creature `frames` frames (finished ones stay put).
    #[wasm_bindgen(js_name = watchStep)]
    pub fn watch_step(&mut self, frames: u32) -> Result<(), JsError> {
        let w = self
            .session
            .watch_mut()
            .ok_or_else(|| JsError::new("watchStep before watchBegin"))?;
        w.step(frames);
        Ok(())
    }

    /// All watched creatures' current poses: 7 floats per part (x, y, z, qx,
    /// qy, qz, qw), creature after creature.
    #[wasm_bindgen(js_name = watchPoses)]
    pub fn watch_poses(&self) -> Result<Vec<f32>, JsError> {
        let w = self
            .session
            .watch()
            .ok_or_else(|| JsError::new("watchPoses before watchBegin"))?;
        let parts = self.part_count() as usize;
        let mut poses =
            Vec::with_capacity(self.session.evolution().population().size() * parts * 7);
        w.write_poses(&mut poses);
        Ok(poses)
    }

    /// Frames stepped since `watchBegin`.
    #[wasm_bindgen(js_name = watchFrame)]
    pub fn watch_frame(&self) -> u32 {
        self.session.watch().map_or(0, Watch::frame)
    }

    /// Whether every watched episode is over.
    #[wasm_bindgen(js_name = watchDone)]
    pub fn watch_done(&self) -> bool {
        self.session.watch().is_some_and(Watch::done)
    }

    /// Raw fitness of every watched creature (final once `watchDone`), the
    /// same bits `evaluateRange` gives.
    #[wasm_bindgen(js_name = watchFitness)]
    pub fn watch_fitness(&self) -> Vec<f64> {
        self.session.watch().map_or_else(Vec::new, Watch::fitness)
    }

    /// Flags of every watched creature (0 while still running).
    #[wasm_bindgen(js_name = watchFlags)]
    pub fn watch_flags(&self) -> Vec<u8> {
        self.session.watch().map_or_else(Vec::new, Watch::flags)
    }

    /// Records the last evaluated generation's champion: frames × parts × 7
    /// floats (frame 0 = start), the episode it was scored on.
    #[wasm_bindgen(js_name = recordChampion)]
    pub fn record_champion(&mut self) -> Result<Vec<f32>, JsError> {
        Ok(self.session.replay().map_err(err)?.poses.clone())
    }

    /// The recorded champion's network node values per frame: frames ×
    /// nodes floats, nodes in `championJson()`'s `nodes` order.
    #[wasm_bindgen(js_name = championActivations)]
    pub fn champion_activations(&mut self) -> Result<Vec<f32>, JsError> {
        Ok(self.session.replay().map_err(err)?.activations.clone())
    }

    /// The gait of the champion `recordChampion` replays (the same episode,
    /// recorded once for both): step frequency and duty factor per foot,
    /// mean speed, effort and cost of transport, as JSON in the run files'
    /// `champion.gait` shape (snake_case, `cost_of_transport` null when it
    /// barely moved). Throws before the first `advance`.
    #[wasm_bindgen(js_name = championGaitJson)]
    pub fn champion_gait_json(&mut self) -> Result<String, JsError> {
        serde_json::to_string(&self.session.replay().map_err(err)?.gait).map_err(js)
    }

    /// The last evaluated generation's champion as genome-file JSON (the
    /// genome `recordChampion` replays); `"null"` before the first `advance`.
    #[wasm_bindgen(js_name = championJson)]
    pub fn champion_json(&self) -> String {
        self.session
            .evolution()
            .last_champion()
            .map_or_else(|| "null".to_string(), |c| c.genome.to_json())
    }

    /// The run's best genome so far as genome-file JSON, `"null"` before the first `advance`.
    #[wasm_bindgen(js_name = bestGenomeJson)]
    pub fn best_genome_json(&self) -> String {
        self.session
            .evolution()
            .population()
            .champion()
            .map_or_else(|| "null".to_string(), Genome::to_json)
    }

    /// The whole environment state (population, evaluator, overrides,
    /// solved record) as bytes; `SimEnvironment.restore` continues bit for bit.
    pub fn checkpoint(&self) -> Vec<u8> {
        self.session.checkpoint()
    }

    /// Restores an environment from `checkpoint()` bytes and the same task
    /// and creature files.
    pub fn restore(
        bytes: &[u8],
        task_json: &str,
        creature_json: &str,
    ) -> Result<SimEnvironment, JsError> {
        let base = load_task(task_json, creature_json)?;
        Ok(SimEnvironment::around(
            Session::restore(bytes, base).map_err(err)?,
        ))
    }

    /// The run as version 2 run-file text, the format `npm run evolve`
    /// writes (statistics of every generation, the population to continue
    /// from, the evaluator in force for the next generation and the NEAT
    /// overrides). Throws before the first `advance`. Wall time is not
    /// measured here (0).
    #[wasm_bindgen(js_name = runFile)]
    pub fn run_file(&self) -> Result<String, JsError> {
        Ok(self.session.run_file(0.0).map_err(err)?.to_json())
    }

    /// Continues a run file (version 2) from its last generation: the next
    /// `beginGeneration` evaluates generation `generations` bit for bit as
    /// the uninterrupted run would, on the file's own task and creature.
    /// Throws an Error with the decoder's message (file, field,
    /// line:column), or saying why a version 1 file cannot continue.
    #[wasm_bindgen(js_name = fromRunFile)]
    pub fn from_run_file(text: &str) -> Result<SimEnvironment, JsError> {
        let run = RunFile::from_json(text, "run.json").map_err(js)?;
        Ok(SimEnvironment::around(
            Session::continuing(&run).map_err(err)?,
        ))
    }

    /// Every generation's report so far (those of a run file it continues
    /// included), as a JSON array of what `advance` returns, for the charts.
    #[wasm_bindgen(js_name = historyJson)]
    pub fn history_json(&self) -> String {
        let views: Vec<ReportView> = self
            .session
            .evolution()
            .history()
            .iter()
            .map(ReportView::from)
            .collect();
        serde_json::to_string(&views).unwrap_or_else(|_| "[]".to_string())
    }

    // ------------------------------------------------------------ taking it home
    /// A new run whose first population is `genome` (a shared champion, in
    /// the binary genome format) plus copies of it with mutated weights, the
    /// innovation counters starting above its ids (*Evolve from this*). The
    /// task may be another one than the genome's, as long as the input and
    /// output counts fit. Throws an Error saying what does not fit.
    #[wasm_bindgen(js_name = fromChampion)]
    pub fn from_champion(
        task_json: &str,
        creature_json: &str,
        genome: &[u8],
        seed: f64,
        overrides_json: &str,
    ) -> Result<SimEnvironment, JsError> {
        SimEnvironment::start(task_json, creature_json, seed, overrides_json, Some(genome))
    }

    /// The share link payload (base64url text for `#/play?c=`) of the last
    /// evaluated generation's champion. `taskJson`/`creatureJson` are the
    /// files this environment was made from; `taskBuiltin`/`creatureBuiltin`
    /// name the built-in files they are unchanged copies of ("" when the user
    /// changed them: the link then embeds the text).
    #[wasm_bindgen(js_name = shareLink)]
    pub fn share_link(
        &self,
        task_json: &str,
        creature_json: &str,
        task_builtin: &str,
        creature_builtin: &str,
    ) -> Result<String, JsError> {
        let files = RunFiles {
            task_json,
            creature_json,
            task_builtin: Some(task_builtin).filter(|n| !n.trim().is_empty()),
            creature_builtin: Some(creature_builtin).filter(|n| !n.trim().is_empty()),
        };
        Ok(self.session.share_link(files).map_err(err)?.encode())
    }

    /// The last evaluated generation's champion as a `.glb` animation clip
    /// (see `SharedCreature.exportAnimation` for the options).
    #[wasm_bindgen(js_name = exportAnimation)]
    pub fn export_animation(
        &mut self,
        fps: f64,
        max_error_mm: f64,
        max_error_deg: f64,
        clip: Option<String>,
    ) -> Result<Vec<u8>, JsError> {
        self.export_with(
            fps,
            max_error_mm,
            max_error_deg,
            clip.as_deref(),
            export_replay,
        )
    }

    /// What the last export holds, as JSON (see `SharedCreature.exportReport`).
    #[wasm_bindgen(js_name = exportReport)]
    pub fn export_report(&self) -> String {
        self.note.clone()
    }

    /// For an imported creature: its original model (`model`, the bytes the
    /// import panel read; its hash must match `source.hash`) with one more
    /// clip that drives its bones with the last champion's replay (options
    /// as `exportAnimation`).
    #[wasm_bindgen(js_name = exportRigAnimation)]
    pub fn export_rig_animation(
        &mut self,
        model: &[u8],
        fps: f64,
        max_error_mm: f64,
        max_error_deg: f64,
        clip: Option<String>,
    ) -> Result<Vec<u8>, JsError> {
        self.export_with(
            fps,
            max_error_mm,
            max_error_deg,
            clip.as_deref(),
            |task, poses, o| export_rig_clip(task, poses, model, o),
        )
    }
}
