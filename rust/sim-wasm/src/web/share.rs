//! The shared creature view's bindings: a link described before anything is
//! loaded, then opened, replayed and checked (`SharedCreature`), and its
//! replay exported as an animation. Thin: the work is in
//! `crate::evolution::open_link`, `crate::files::ShareLink` and
//! `crate::export`. (The link of an environment's own champion is
//! `SimEnvironment.shareLink`.)

use super::convert::js;
use super::convert::seed_from_js;
use crate::evolution::{
    builtin_names, open_genome, open_link, open_run_champion, OpenedLink, RunFile,
};
use crate::export::{export_replay, export_rig_clip, ExportOptions};
use crate::files::{FileRef, ShareLink};
use wasm_bindgen::prelude::*;

/// Longest clip name the page may give (characters).
const MAX_CLIP_NAME_CHARS: usize = 100;

/// The clip the page asks for (`clip` JSON of the export methods): all
/// keys optional, unknown keys refused.
#[derive(Debug, Default, serde::Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase")]
struct ClipChoice {
    /// Cut a loop from the steady gait.
    #[serde(default, rename = "loop")]
    loop_clip: bool,
    /// Leave the root's horizontal travel out.
    #[serde(default)]
    in_place: bool,
    /// The clip's name (blank: the task's).
    #[serde(default)]
    name: String,
    /// How far a bone may turn to take up joint separations (degrees).
    #[serde(default)]
    absorb_deg: Option<f64>,
}

/// Export options from the page: `fps` 0 keeps the physics rate; `clip`
/// (JSON `{"loop", "inPlace", "name", "absorbDeg"}`, absent for the whole episode named
/// after the task) chooses the clip. Throws on a malformed `clip`.
pub(super) fn export_options(
    fps: f64,
    max_error_mm: f64,
    max_error_deg: f64,
    task_name: &str,
    clip: Option<&str>,
) -> Result<ExportOptions, JsError> {
    let choice: ClipChoice = match clip {
        Some(text) if !text.trim().is_empty() => serde_json::from_str(text)
            .map_err(|e| JsError::new(&format!("the clip options: {e}")))?,
        _ => ClipChoice::default(),
    };
    if choice.name.chars().count() > MAX_CLIP_NAME_CHARS {
        return Err(JsError::new(&format!(
            "a clip name has at most {MAX_CLIP_NAME_CHARS} characters"
        )));
    }
    let name = if choice.name.trim().is_empty() {
        task_name
    } else {
        choice.name.trim()
    };
    let mut o = ExportOptions::from_units(
        (fps > 0.0).then_some(fps),
        max_error_mm,
        max_error_deg,
        name,
    );
    o.loop_clip = choice.loop_clip;
    o.in_place = choice.in_place;
    o.absorb_deg = choice.absorb_deg;
    Ok(o)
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

/// The champion of a link in the binary genome format, without opening its
/// task: *Evolve from this* seeds a run on the farm's task, which may be
/// another one than the link's (`SimEnvironment.fromChampion` says when the
/// input and output counts do not fit). Throws an Error saying what is wrong
/// with a bad link.
#[wasm_bindgen(js_name = linkChampionBytes)]
pub fn link_champion_bytes(payload: &str) -> Result<Vec<u8>, JsError> {
    Ok(ShareLink::decode(payload).map_err(js)?.genome.to_bytes())
}

/// A shared champion opened in the page: its task, its recorded replay and
/// the check of its stored fitness against the one recomputed here.
#[wasm_bindgen]
pub struct SharedCreature {
    opened: OpenedLink,
    /// What the last export wrote (`exportReport`).
    note: String,
}

#[wasm_bindgen]
impl SharedCreature {
    /// Opens a link payload. `taskJson`/`creatureJson` are the page's copies
    /// of the built-in files the link names (`describeShareLink` says which;
    /// "" where it embeds them). Throws an Error naming what is wrong.
    #[wasm_bindgen(constructor)]
    pub fn new(
        payload: &str,
        task_json: &str,
        creature_json: &str,
    ) -> Result<SharedCreature, JsError> {
        let link = ShareLink::decode(payload).map_err(js)?;
        let (task_builtin, creature_builtin) = builtin_names(&link);
        if task_builtin.is_some() && task_json.trim().is_empty() {
            return Err(JsError::new(
                "the link names a built-in task file, but none was given",
            ));
        }
        if creature_builtin.is_some() && creature_json.trim().is_empty() {
            return Err(JsError::new(
                "the link names a built-in creature file, but none was given",
            ));
        }
        let opened = open_link(link, task_json, creature_json).map_err(|e| JsError::new(&e))?;
        Ok(SharedCreature {
            opened,
            note: String::new(),
        })
    }

    /// Opens a run file's champion (`#/play?src=….run.json`): replayed on
    /// its generation's episode with the run's evaluator, its stored fitness
    /// checked like a link's. Throws an Error naming the field and
    /// line:column of a bad file.
    #[wasm_bindgen(js_name = fromRunFile)]
    pub fn from_run_file(text: &str) -> Result<SharedCreature, JsError> {
        let run = RunFile::from_json(text, "run.json").map_err(js)?;
        let opened = open_run_champion(&run).map_err(|e| JsError::new(&e))?;
        Ok(SharedCreature {
            opened,
            note: String::new(),
        })
    }

    /// Opens a plain NEAT genome file (`#/play?src=….genome.json`) on a
    /// task, replayed on episode `seed`. A genome file stores no fitness:
    /// `hasStoredFitness` is false and `verdict` says so.
    #[wasm_bindgen(js_name = fromGenome)]
    pub fn from_genome(
        genome_json: &str,
        task_json: &str,
        creature_json: &str,
        seed: f64,
    ) -> Result<SharedCreature, JsError> {
        let seed = seed_from_js(seed)?;
        let opened = open_genome(genome_json, task_json, creature_json, seed)
            .map_err(|e| JsError::new(&e))?;
        Ok(SharedCreature {
            opened,
            note: String::new(),
        })
    }

    /// The fitness stored with the champion (NaN when none was: a genome file).
    #[wasm_bindgen(getter, js_name = storedFitness)]
    pub fn stored_fitness(&self) -> f64 {
        self.opened.stored_fitness.unwrap_or(f64::NAN)
    }

    /// Whether a fitness was stored to compare with (false for a genome file).
    #[wasm_bindgen(getter, js_name = hasStoredFitness)]
    pub fn has_stored_fitness(&self) -> bool {
        self.opened.stored_fitness.is_some()
    }

    /// The stored-versus-recomputed check in words (a mismatch is said).
    #[wasm_bindgen(getter)]
    pub fn verdict(&self) -> String {
        self.opened.verdict()
    }

    /// The fitness recomputed in this page.
    #[wasm_bindgen(getter, js_name = recomputedFitness)]
    pub fn recomputed_fitness(&self) -> f64 {
        self.opened.replay.fitness
    }

    /// Whether the two have the same bits (false when nothing was stored).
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
    /// `maxErrorMm` and `maxErrorDeg` of the recording (0 keeps every key);
    /// `clip` (JSON `{"loop": bool, "inPlace": bool, "name": text}`, every
    /// key optional) asks for a loop, in place, a name.
    #[wasm_bindgen(js_name = exportAnimation)]
    pub fn export_animation(
        &mut self,
        fps: f64,
        max_error_mm: f64,
        max_error_deg: f64,
        clip: Option<String>,
    ) -> Result<Vec<u8>, JsError> {
        let name = self.opened.task.name().to_string();
        let o = export_options(fps, max_error_mm, max_error_deg, &name, clip.as_deref())?;
        let summary =
            export_replay(&self.opened.task, &self.opened.replay.poses, &o).map_err(js)?;
        self.note = summary.report_json();
        Ok(summary.glb)
    }

    /// What the last export holds, as JSON (`ExportSummary::report_json`):
    /// `note`, the sentence the page shows (a loop's period and closure,
    /// where the travel went), and the loop cut in recorded frames.
    #[wasm_bindgen(js_name = exportReport)]
    pub fn export_report(&self) -> String {
        self.note.clone()
    }

    /// For an imported creature: the replay as one more clip on its original
    /// model (`model`, whose hash must match `source.hash`; options as
    /// `exportAnimation`).
    #[wasm_bindgen(js_name = exportRigAnimation)]
    pub fn export_rig_animation(
        &mut self,
        model: &[u8],
        fps: f64,
        max_error_mm: f64,
        max_error_deg: f64,
        clip: Option<String>,
    ) -> Result<Vec<u8>, JsError> {
        let name = self.opened.task.name().to_string();
        let o = export_options(fps, max_error_mm, max_error_deg, &name, clip.as_deref())?;
        let (task, poses) = (&self.opened.task, &self.opened.replay.poses);
        let summary = export_rig_clip(task, poses, model, &o).map_err(js)?;
        self.note = summary.report_json();
        Ok(summary.glb)
    }
}
