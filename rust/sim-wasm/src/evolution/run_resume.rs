//! What a version 2 run file adds so the run can continue, not just be looked
//! at: the whole population checkpoint (`CFSE` bytes, base64), the evaluator
//! text in force for the next generation and the user's NEAT overrides, and
//! continuing from it ([`continue_run`]).
//!
//! The checkpoint carries the run seed, the evaluator, the overrides and the
//! population (with its NEAT config, random generator state and generation);
//! the readable fields beside it let a page set up its views without decoding
//! the bytes, and continuing refuses a file whose fields and bytes disagree.
//! The task and creature are the run file's own definitions, so a run file
//! continues on any machine without the original files.

use super::checkpoint::{read_checkpoint, write_checkpoint, Restored};
use super::evolution_loop::Evolution;
use super::evolution_task::{EvolutionTask, TaskError};
use super::report::GenerationReport;
use crate::files::{CreatureDef, TaskDef};
use crate::model::LoadedTask;
use base64::engine::general_purpose::STANDARD;
use base64::Engine as _;
use serde::{Deserialize, Serialize};

/// The state a version 2 run file continues from (`resume` in the file).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResumeState {
    /// The evaluator text in force for the next generation (the task file's
    /// unless the user edited it).
    pub evaluator_source: String,
    /// The user's NEAT overrides as a JSON object text (`""` for none), on
    /// top of the task's config.
    pub neat_overrides: String,
    /// The environment checkpoint (`CFSE`: the whole population, its random
    /// generator and innovation counters, the solved record), standard base64.
    pub checkpoint: String,
}

/// What continuing needs from the writer: the evaluator in force for the next
/// generation and the user's NEAT overrides (`""` for none).
#[derive(Debug, Clone, Copy)]
pub struct Continuation<'a> {
    /// Evaluator text for the next generation.
    pub evaluator_source: &'a str,
    /// The user's NEAT overrides JSON.
    pub neat_overrides: &'a str,
}

impl ResumeState {
    /// The resume state of `evolution` as it stands (the generation awaiting
    /// evaluation is the one a continued run evaluates first).
    pub fn of(evolution: &Evolution, c: Continuation<'_>) -> ResumeState {
        let bytes = write_checkpoint(evolution, c.evaluator_source, c.neat_overrides);
        ResumeState {
            evaluator_source: c.evaluator_source.to_string(),
            neat_overrides: c.neat_overrides.to_string(),
            checkpoint: STANDARD.encode(bytes),
        }
    }
}

/// Why a run file cannot continue: the field path and what is wrong.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{path}: {message}")]
pub struct ResumeError {
    /// Field path in the run file (`resume.checkpoint`).
    pub path: String,
    /// What is wrong.
    pub message: String,
}

fn fail(path: &str, message: impl Into<String>) -> ResumeError {
    ResumeError {
        path: path.to_string(),
        message: message.into(),
    }
}

/// What [`continue_run`] reads from a run file.
#[derive(Debug, Clone, Copy)]
pub struct RunParts<'a> {
    /// `task_definition`.
    pub task: &'a TaskDef,
    /// `creature_definition`.
    pub creature: &'a CreatureDef,
    /// `seed`.
    pub seed: u64,
    /// `generations`: generations evaluated, so the one awaiting evaluation.
    pub generations: u64,
    /// `statistics`, restored as the continued run's history.
    pub statistics: &'a [GenerationReport],
    /// `resume`.
    pub resume: &'a ResumeState,
}

/// The run a version 2 file describes, ready to evaluate its next generation
/// bit for bit as the uninterrupted run would, its statistics kept as history.
pub fn continue_run(run: RunParts<'_>) -> Result<Restored, ResumeError> {
    let resume = run.resume;
    let loaded = LoadedTask::new(run.task.clone(), run.creature.clone())
        .map_err(|e| fail("task_definition", e.to_string()))?;
    let base = EvolutionTask::new(loaded).map_err(|e| match e {
        TaskError::Evaluator(ev) => fail("task_definition.evaluator", ev.render()),
        TaskError::Load(l) => fail("task_definition", l.to_string()),
    })?;
    let bytes = STANDARD
        .decode(resume.checkpoint.as_bytes())
        .map_err(|e| fail("resume.checkpoint", format!("not valid base64 ({e})")))?;
    let mut restored =
        read_checkpoint(&bytes, base).map_err(|e| fail("resume.checkpoint", e.message))?;
    let evo = &mut restored.evolution;
    let check =
        |ok: bool, path: &str, what: String| if ok { Ok(()) } else { Err(fail(path, what)) };
    check(
        evo.seed() == run.seed,
        "seed",
        format!(
            "{} differs from the checkpoint's run seed {}",
            run.seed,
            evo.seed()
        ),
    )?;
    check(
        evo.generation() == run.generations,
        "generations",
        format!(
            "{} differs from the checkpoint's generation {}",
            run.generations,
            evo.generation()
        ),
    )?;
    check(
        evo.task().evaluator_source() == resume.evaluator_source,
        "resume.evaluator_source",
        "differs from the checkpoint's evaluator".to_string(),
    )?;
    check(
        restored.overrides == resume.neat_overrides,
        "resume.neat_overrides",
        "differs from the checkpoint's overrides".to_string(),
    )?;
    let mut last = None;
    for (k, s) in run.statistics.iter().enumerate() {
        let g = s.neat.generation;
        check(
            g < run.generations && last.is_none_or(|l| g > l),
            &format!("statistics[{k}].neat.generation"),
            format!(
                "generation {g} is out of order (the run evaluated generations 0..{})",
                run.generations
            ),
        )?;
        last = Some(g);
    }
    evo.set_keep_history(true);
    evo.set_history(run.statistics.to_vec());
    Ok(restored)
}
