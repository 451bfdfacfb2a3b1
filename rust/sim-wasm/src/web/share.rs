//! Bindings for taking results home: the share link of an environment's
//! champion, the shared creature view (a link opened, replayed and checked),
//! and the animation export. Thin: the work is in `crate::shared`,
//! `crate::share_link` and `crate::gltf_animation`.

use super::{config_with, js, load_task, seed_from_js, SimEnvironment};
use crate::evaluate::check_genome;
use crate::evolution::Evolution;
use crate::gltf_animation::{export_animation, ExportOptions};
use crate::share_link::{FileRef, ShareLink};
use crate::shared::{builtin_names, champion_link, open_link, OpenedLink, RunFiles};
use neat::{Genome, Population};
use wasm_bindgen::prelude::*;

fn non_empty(s: &str) -> Option<&str> {
    (!s.trim().is_empty()).then_some(s)
}

/// Export options from the page: `fps` 0 keeps the physics rate.
fn options(fps: f64, max_error_mm: f64, max_error_deg: f64, name: &str) -> ExportOptions {
    ExportOptions {
        fps: (fps > 0.0).then_some(fps),
        max_position_error_m: max_error_mm / 1000.0,
        max_rotation_error_deg: max_error_deg,
        name: if name.trim().is_empty() {
            "creature".to_string()
        } else {
            name.to_string()
        },
    }
}

#[wasm_bindgen]
impl SimEnvironment {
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
        let task = load_task(task_json, creature_json)?;
        let seed = seed_from_js(seed)?;
        let cfg = config_with(&task, overrides_json)?;
        let genome = Genome::from_bytes(genome).map_err(js)?;
        check_genome(&genome, &task).map_err(js)?;
        let pop = Population::from_genome(cfg, &genome, seed).map_err(js)?;
        let mut evo = Evolution::from_parts(task, pop, seed);
        evo.set_keep_history(false);
        Ok(SimEnvironment::around(evo, overrides_json.to_string()))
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
        let champion = self
            .evo
            .last_champion()
            .ok_or_else(|| JsError::new("no generation has been evaluated yet: nothing to share"))?;
        let scoring = self.replay_task.as_ref().unwrap_or(self.evo.task());
        let files = RunFiles {
            task_json,
            creature_json,
            task_builtin: non_empty(task_builtin),
            creature_builtin: non_empty(creature_builtin),
        };
        let link = champion_link(files, scoring, &self.overrides, self.evo.seed(), champion)
            .map_err(|e| JsError::new(&e))?;
        Ok(link.encode())
    }

    /// The last evaluated generation's champion as a `.glb` animation clip
    /// (see `SharedCreature.exportAnimation` for the options).
    #[wasm_bindgen(js_name = exportAnimation)]
    pub fn export_animation(
        &mut self,
        fps: f64,
        max_error_mm: f64,
        max_error_deg: f64,
    ) -> Result<Vec<u8>, JsError> {
        let name = self.evo.task().name().to_string();
        let dt = f64::from(self.evo.task().loaded().dt());
        let parts = self.evo.task().loaded().part_shapes();
        let replay = self.record()?;
        let o = options(fps, max_error_mm, max_error_deg, &name);
        Ok(export_animation(&parts, &replay.poses, dt, &o)
            .map_err(js)?
            .glb)
    }
}

/// What a link says before anything is loaded, so the page knows which
/// built-in files to fetch: JSON `{"task": {"builtin": name} | {"embedded":
/// true}, "creature": …, "generation", "runSeed", "fitness", "flags",
/// "evaluatorEdited", "inputs", "outputs"}`. Throws an Error saying what is
/// wrong with a bad link.
#[wasm_bindgen(js_name = describeShareLink)]
pub fn describe_share_link(payload: &str) -> Result<String, JsError> {
    let link = ShareLink::decode(payload).map_err(js)?;
    let file = |f: &FileRef| match f {
        FileRef::Builtin { name, .. } => serde_json::json!({ "builtin": name }),
        FileRef::Embedded(_) => serde_json::json!({ "embedded": true }),
    };
    Ok(serde_json::json!({
        "task": file(&link.task),
        "creature": file(&link.creature),
        "generation": link.generation,
        "runSeed": link.run_seed,
        "fitness": link.fitness,
        "flags": link.flags,
        "evaluatorEdited": link.evaluator.is_some(),
        "inputs": link.genome.num_inputs(),
        "outputs": link.genome.num_outputs(),
    })
    .to_string())
}

/// A shared champion opened in the page: its task, its recorded replay and
/// the check of its stored fitness against the one recomputed here.
#[wasm_bindgen]
pub struct SharedCreature {
    opened: OpenedLink,
}

#[wasm_bindgen]
impl SharedCreature {
    /// Opens a link payload. `taskJson`/`creatureJson` are the page's copies
    /// of the built-in files the link names (`describeShareLink` says which;
    /// "" where it embeds them). Throws an Error naming what is wrong.
    #[wasm_bindgen(constructor)]
    pub fn new(payload: &str, task_json: &str, creature_json: &str) -> Result<SharedCreature, JsError> {
        let link = ShareLink::decode(payload).map_err(js)?;
        let (task_builtin, creature_builtin) = builtin_names(&link);
        if task_builtin.is_some() && task_json.trim().is_empty() {
            return Err(JsError::new("the link names a built-in task file, but none was given"));
        }
        if creature_builtin.is_some() && creature_json.trim().is_empty() {
            return Err(JsError::new("the link names a built-in creature file, but none was given"));
        }
        let opened = open_link(link, task_json, creature_json).map_err(|e| JsError::new(&e))?;
        Ok(SharedCreature { opened })
    }

    /// The fitness stored in the link.
    #[wasm_bindgen(getter, js_name = storedFitness)]
    pub fn stored_fitness(&self) -> f64 {
        self.opened.link.fitness
    }

    /// The fitness recomputed in this page.
    #[wasm_bindgen(getter, js_name = recomputedFitness)]
    pub fn recomputed_fitness(&self) -> f64 {
        self.opened.replay.fitness
    }

    /// Whether the two have the same bits.
    #[wasm_bindgen(getter, js_name = fitnessMatches)]
    pub fn fitness_matches(&self) -> bool {
        self.opened.fitness_matches()
    }

    /// Whether the page's built-in files are the ones the link was made with.
    #[wasm_bindgen(getter, js_name = filesMatch)]
    pub fn files_match(&self) -> bool {
        self.opened.files_match
    }

    /// The generation the champion was evaluated in.
    #[wasm_bindgen(getter)]
    pub fn generation(&self) -> f64 {
        self.opened.link.generation as f64
    }

    /// The run seed of the run it came from.
    #[wasm_bindgen(getter, js_name = runSeed)]
    pub fn run_seed(&self) -> f64 {
        self.opened.link.run_seed as f64
    }

    /// The task's name.
    #[wasm_bindgen(getter, js_name = taskName)]
    pub fn task_name(&self) -> String {
        self.opened.task.name().to_string()
    }

    /// The task file text the replay ran on.
    #[wasm_bindgen(getter, js_name = taskJson)]
    pub fn task_json(&self) -> String {
        self.opened.task_json.clone()
    }

    /// The creature file text.
    #[wasm_bindgen(getter, js_name = creatureJson)]
    pub fn creature_json(&self) -> String {
        self.opened.creature_json.clone()
    }

    /// The evaluator source in force (the link's, or the task file's).
    #[wasm_bindgen(getter, js_name = evaluatorSource)]
    pub fn evaluator_source(&self) -> String {
        self.opened.task.evaluator_source().to_string()
    }

    /// The NEAT overrides JSON the run used ("" for none).
    #[wasm_bindgen(getter, js_name = neatOverrides)]
    pub fn neat_overrides(&self) -> String {
        self.opened.link.neat_overrides.clone()
    }

    /// Evaluation flags of the replay (1 solved, 2 broken, 4 ended early, 8 non-finite score).
    #[wasm_bindgen(getter)]
    pub fn flags(&self) -> u8 {
        self.opened.replay.flags
    }

    /// Rigid parts per creature (7 pose floats each).
    #[wasm_bindgen(getter, js_name = partCount)]
    pub fn part_count(&self) -> u32 {
        self.opened.task.loaded().creature().parts.len() as u32
    }

    /// Seconds per physics frame.
    #[wasm_bindgen(getter, js_name = dtSeconds)]
    pub fn dt_seconds(&self) -> f64 {
        f64::from(self.opened.task.loaded().dt())
    }

    /// Part shapes for the renderer (as `SimEnvironment.partShapesJson`).
    #[wasm_bindgen(js_name = partShapesJson)]
    pub fn part_shapes_json(&self) -> String {
        self.opened.task.loaded().part_shapes_json()
    }

    /// The world's static boxes for the renderer.
    #[wasm_bindgen(js_name = worldShapesJson)]
    pub fn world_shapes_json(&self) -> String {
        serde_json::to_string(&self.opened.task.loaded().world_shapes())
            .unwrap_or_else(|_| "[]".to_string())
    }

    /// The replay: frames × parts × 7 floats (frame 0 = start).
    pub fn poses(&self) -> Vec<f32> {
        self.opened.replay.poses.clone()
    }

    /// The network's node values per recorded frame, in `championJson`'s node order.
    pub fn activations(&self) -> Vec<f32> {
        self.opened.replay.activations.clone()
    }

    /// The champion as genome-file JSON (for the network diagram and Download).
    #[wasm_bindgen(js_name = championJson)]
    pub fn champion_json(&self) -> String {
        self.opened.link.genome.to_json()
    }

    /// The champion in the binary genome format (for *Evolve from this*).
    #[wasm_bindgen(js_name = championBytes)]
    pub fn champion_bytes(&self) -> Vec<u8> {
        self.opened.link.genome.to_bytes()
    }

    /// The replay as a `.glb` with one animation clip: `fps` 0 keeps the
    /// physics rate; keys are dropped while the clip stays within
    /// `maxErrorMm` and `maxErrorDeg` of the recording (0 keeps every key).
    #[wasm_bindgen(js_name = exportAnimation)]
    pub fn export_animation(
        &self,
        fps: f64,
        max_error_mm: f64,
        max_error_deg: f64,
    ) -> Result<Vec<u8>, JsError> {
        let loaded = self.opened.task.loaded();
        let o = options(fps, max_error_mm, max_error_deg, self.opened.task.name());
        Ok(export_animation(
            &loaded.part_shapes(),
            &self.opened.replay.poses,
            f64::from(loaded.dt()),
            &o,
        )
        .map_err(js)?
        .glb)
    }
}
