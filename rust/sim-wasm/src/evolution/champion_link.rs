//! Sharing a champion: making the link of a run's champion, and opening a
//! link into a replay whose fitness is recomputed and compared bit for bit
//! with the stored one (the shared creature view, the CLI and Python all go
//! through here).
//!
//! A link names its task and creature files either as built-ins (the page's
//! own copies, pinned by a content hash) or embeds their text. Opening a
//! link that names built-ins takes the caller's copies of those files; when
//! their hash differs from the link's (the file changed since the link was
//! made), the replay still runs and [`OpenedLink::files_match`] says so, so a
//! mismatch is shown, never hidden.

use super::evolution_loop::{evaluation_seed, LastChampion};
use super::evolution_task::{config_with, EvolutionTask};
use super::genome_evaluator::{check_genome, evaluate, flags, Evaluation};
use super::run_file::RunFile;
use crate::files::{content_hash, FileRef, ShareLink, CREATURE_SUFFIX, TASK_SUFFIX};
use neat::Genome;

/// The files a run was made from, as the page knows them.
#[derive(Debug, Clone, Copy)]
pub struct RunFiles<'a> {
    /// The task file text handed to the engine.
    pub task_json: &'a str,
    /// The creature file text.
    pub creature_json: &'a str,
    /// The built-in task's name when `task_json` is that file unchanged
    /// (the link then carries the name and hash instead of the text).
    pub task_builtin: Option<&'a str>,
    /// Likewise for the creature file.
    pub creature_builtin: Option<&'a str>,
}

fn file_ref(text: &str, builtin: Option<&str>) -> FileRef {
    match builtin {
        Some(name) => FileRef::Builtin {
            name: name.to_string(),
            hash: content_hash(text),
        },
        None => FileRef::Embedded(text.to_string()),
    }
}

/// Loads a task from its two texts, naming the files in errors.
pub fn load_files(
    task_json: &str,
    task_name: &str,
    creature_json: &str,
    creature_name: &str,
) -> Result<EvolutionTask, String> {
    EvolutionTask::from_json(
        task_json,
        &format!("{task_name}{TASK_SUFFIX}"),
        creature_json,
        &format!("{creature_name}{CREATURE_SUFFIX}"),
    )
    .map_err(|e| e.to_string())
}

/// The link of `champion`, scored by `scoring` (the task and evaluator that
/// evaluated its generation). Its raw fitness is evaluated again here, so the
/// link stores exactly what opening it recomputes.
pub fn champion_link(
    files: RunFiles<'_>,
    scoring: &EvolutionTask,
    neat_overrides: &str,
    run_seed: u64,
    champion: &LastChampion,
) -> Result<ShareLink, String> {
    let from_files = load_files(
        files.task_json,
        files.task_builtin.unwrap_or("task"),
        files.creature_json,
        files.creature_builtin.unwrap_or("creature"),
    )?;
    let evaluator = (scoring.evaluator_source() != from_files.evaluator_source())
        .then(|| scoring.evaluator_source().to_string());
    let e = evaluate(&champion.genome, scoring, champion.seed, false).map_err(|e| e.to_string())?;
    Ok(ShareLink {
        task: file_ref(files.task_json, files.task_builtin),
        creature: file_ref(files.creature_json, files.creature_builtin),
        evaluator,
        neat_overrides: neat_overrides.to_string(),
        run_seed,
        generation: champion.generation,
        episode_seed: champion.seed,
        fitness: e.fitness,
        flags: e.flags,
        genome: champion.genome.clone(),
    })
}

/// A link opened against its files: the task it runs on and the recorded replay.
#[derive(Debug, Clone)]
pub struct OpenedLink {
    /// The link.
    pub link: ShareLink,
    /// The task text used (the embedded one, or the caller's built-in copy).
    pub task_json: String,
    /// The creature text used.
    pub creature_json: String,
    /// The task with the link's evaluator.
    pub task: EvolutionTask,
    /// The champion's episode, recorded (poses and activations).
    pub replay: Evaluation,
    /// Whether every built-in file has the hash the link was made with.
    pub files_match: bool,
    /// The fitness stored with the champion (a link's or a run file's);
    /// `None` for a plain genome file, which stores none.
    pub stored_fitness: Option<f64>,
}

impl OpenedLink {
    /// Whether the recomputed fitness has exactly the stored bits (false
    /// when nothing was stored).
    pub fn fitness_matches(&self) -> bool {
        self.stored_fitness
            .is_some_and(|f| self.replay.fitness.to_bits() == f.to_bits())
    }

    /// The check in words, as the shared creature view shows it.
    pub fn verdict(&self) -> String {
        let now = self.replay.fitness;
        match self.stored_fitness {
            None => format!(
                "a genome file stores no fitness: recomputed here {now} (nothing to compare)"
            ),
            Some(_) if self.fitness_matches() => {
                format!("the recomputed fitness {now} equals the stored one bit for bit")
            }
            Some(f) => format!(
                "MISMATCH: stored fitness {f}, recomputed here {now} (bits {:#018x} vs {:#018x})",
                f.to_bits(),
                now.to_bits()
            ),
        }
    }
}

/// The names of the built-in files a link needs the caller to supply
/// (task, creature); `None` where the link embeds the file.
pub fn builtin_names(link: &ShareLink) -> (Option<&str>, Option<&str>) {
    fn name(f: &FileRef) -> Option<&str> {
        match f {
            FileRef::Builtin { name, .. } => Some(name.as_str()),
            FileRef::Embedded(_) => None,
        }
    }
    (name(&link.task), name(&link.creature))
}

/// Opens `link`: `builtin_task` and `builtin_creature` are the caller's
/// copies of the built-in files the link names (ignored where it embeds
/// them). Checks the hashes, applies the evaluator, checks that the NEAT
/// overrides apply and the genome fits, and records the champion's episode.
pub fn open_link(
    link: ShareLink,
    builtin_task: &str,
    builtin_creature: &str,
) -> Result<OpenedLink, String> {
    let mut files_match = true;
    let mut pick = |f: &FileRef, builtin: &str| -> (String, String) {
        match f {
            FileRef::Builtin { name, hash } => {
                files_match &= content_hash(builtin) == *hash;
                (builtin.to_string(), name.clone())
            }
            FileRef::Embedded(text) => (text.clone(), "shared".to_string()),
        }
    };
    let stored_fitness = Some(link.fitness);
    let (task_json, task_name) = pick(&link.task, builtin_task);
    let (creature_json, creature_name) = pick(&link.creature, builtin_creature);
    let mut task = load_files(&task_json, &task_name, &creature_json, &creature_name)
        .map_err(|e| format!("the link's task does not load: {e}"))?;
    if let Some(source) = &link.evaluator {
        task = task.with_evaluator(source).map_err(|d| {
            format!(
                "the link's evaluator does not compile:\n{}",
                fitness_lang::render_all(&d, source)
            )
        })?;
    }
    config_with(&task, &link.neat_overrides)
        .map_err(|e| format!("the link's NEAT settings are refused: {e}"))?;
    check_genome(&link.genome, &task).map_err(|e| format!("the link's champion: {e}"))?;
    let replay = evaluate(&link.genome, &task, link.episode_seed, true)
        .map_err(|e| format!("the link's champion: {e}"))?;
    Ok(OpenedLink {
        link,
        task_json,
        creature_json,
        task,
        replay,
        files_match,
        stored_fitness,
    })
}

/// Opens a run file's champion like a link: its task and creature embedded,
/// the evaluator and NEAT overrides of its `resume` state (version 2; the
/// task file's for version 1), scored on its generation's episode seed; its
/// stored fitness is the run file's.
pub fn open_run_champion(run: &RunFile) -> Result<OpenedLink, String> {
    let champion = &run.champion;
    let episode_seed = run
        .statistics
        .iter()
        .find(|s| s.neat.generation == champion.generation)
        .map_or_else(
            || evaluation_seed(run.seed, champion.generation),
            |s| s.evaluation_seed,
        );
    let resume = run.resume.as_ref();
    let link = ShareLink {
        task: FileRef::Embedded(run.task_json()),
        creature: FileRef::Embedded(run.creature_json()),
        evaluator: resume
            .map(|r| r.evaluator_source.clone())
            .filter(|e| *e != run.task_definition.evaluator),
        neat_overrides: resume.map_or_else(String::new, |r| r.neat_overrides.clone()),
        run_seed: run.seed,
        generation: champion.generation,
        episode_seed,
        fitness: champion.fitness,
        flags: if champion.solved { flags::SOLVED } else { 0 },
        genome: champion.genome.0.clone(),
    };
    open_link(link, "", "").map_err(|e| e.replacen("the link's", "the run's", 1))
}

/// Opens a plain NEAT genome file on a task: the replay on `episode_seed`,
/// no stored fitness to compare (the verdict says so).
pub fn open_genome(
    genome_json: &str,
    task_json: &str,
    creature_json: &str,
    episode_seed: u64,
) -> Result<OpenedLink, String> {
    let genome = Genome::from_json(genome_json).map_err(|e| format!("the genome file: {e}"))?;
    let link = ShareLink {
        task: FileRef::Embedded(task_json.to_string()),
        creature: FileRef::Embedded(creature_json.to_string()),
        evaluator: None,
        neat_overrides: String::new(),
        run_seed: 0,
        generation: 0,
        episode_seed,
        // Not stored: `stored_fitness` is `None` below and nothing reads this.
        fitness: f64::NAN,
        flags: 0,
        genome,
    };
    let mut opened =
        open_link(link, "", "").map_err(|e| e.replacen("the link's", "the genome's", 1))?;
    opened.stored_fitness = None;
    Ok(opened)
}
