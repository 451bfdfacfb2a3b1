//! A task ready to evolve: the loaded task, its compiled evaluator and its
//! NEAT configuration, all checked before a run starts.
//!
//! [`EvolutionTask::new`] is where "task loading compiles the evaluator"
//! happens: a typo in the evaluator or a bad key in the task's `neat`
//! overrides is an error naming the task file and the line:column, not a
//! surprise in generation 30. The NEAT config of a task is
//! [`neat::NeatConfig::default`] (tuned for creatures) with the task's
//! `population` and `initial_hidden_nodes`, then its `neat` overrides.

use crate::files::CreatureDef;
use crate::files::{Issue, LoadError};
use crate::files::{MotorMapping, TaskDef};
use crate::model::LoadedTask;
use crate::scoring::{compile_evaluator, EvaluatorError};
use fitness_lang::{Diagnostic, Program};
use neat::NeatConfig;
use std::sync::Arc;

/// Why a task cannot be evolved.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TaskError {
    /// A task or creature file is malformed or inconsistent (including a bad
    /// `neat` override, located at `neat.<key>`).
    #[error("{0}")]
    Load(#[from] LoadError),
    /// The evaluator does not compile.
    #[error("{0}")]
    Evaluator(EvaluatorError),
}

/// NEAT keys a task sets through its own fields, not through `neat`.
const TASK_OWNED_KEYS: [(&str, &str); 2] = [
    ("population_size", "population"),
    ("initial_hidden", "initial_hidden_nodes"),
];

/// The NEAT config of `task`: defaults, the task's population and initial
/// hidden nodes, then its `neat` overrides. Errors are located in the task file.
pub fn neat_config_for(task: &TaskDef) -> Result<NeatConfig, LoadError> {
    let mut cfg = NeatConfig {
        population_size: task.population as usize,
        initial_hidden: task.initial_hidden_nodes as usize,
        ..NeatConfig::default()
    };
    if let Some(map) = task.neat.as_object() {
        for (key, field) in TASK_OWNED_KEYS {
            if map.contains_key(key) {
                return Err(task.source.error(Issue::new(
                    format!("neat.{key}"),
                    format!("set this with the task's `{field}` field"),
                )));
            }
        }
    }
    cfg.apply_overrides(&task.neat).map_err(|e| {
        let e = e.with_key_prefix("neat");
        task.source.error(Issue::new(e.key, e.message))
    })?;
    Ok(cfg)
}

/// A loaded task with its compiled evaluator and NEAT config; cheap to clone
/// and shareable between threads.
#[derive(Debug, Clone)]
pub struct EvolutionTask {
    task: LoadedTask,
    program: Arc<Program>,
    evaluator: Arc<str>,
    neat: NeatConfig,
}

impl EvolutionTask {
    /// Compiles the task's evaluator and builds its NEAT config.
    pub fn new(task: LoadedTask) -> Result<EvolutionTask, TaskError> {
        let source = task.task().evaluator.clone();
        let program = compile_evaluator(&task, &source)
            .map_err(|d| TaskError::Evaluator(EvaluatorError::new(&task, &source, d)))?;
        let neat = neat_config_for(task.task())?;
        neat.check_io(task.input_count(), task.output_count())
            .map_err(|e| {
                task.task()
                    .source
                    .error(Issue::new("sensors", format!("the network {e}")))
            })?;
        Ok(EvolutionTask {
            task,
            program: Arc::new(program),
            evaluator: source.into(),
            neat,
        })
    }

    /// Parses, validates and combines a task file and its creature file, then
    /// compiles as [`EvolutionTask::new`]. The file names are used in errors.
    pub fn from_json(
        task_json: &str,
        task_file: &str,
        creature_json: &str,
        creature_file: &str,
    ) -> Result<EvolutionTask, TaskError> {
        let task = TaskDef::from_json(task_json, task_file)?;
        let creature = CreatureDef::from_json(creature_json, creature_file)?;
        EvolutionTask::new(LoadedTask::new(task, creature)?)
    }

    /// The same task with another motor mapping (a different output count).
    pub fn with_mapping(&self, mapping: MotorMapping) -> Result<EvolutionTask, TaskError> {
        if mapping == self.task.task().motor_mapping {
            return Ok(self.clone());
        }
        let mut def = self.task.task().clone();
        def.motor_mapping = mapping;
        let loaded = LoadedTask::new(def, self.task.creature().clone())?;
        let mut out = EvolutionTask::new(loaded)?;
        if *self.evaluator != *out.task.task().evaluator {
            out = out.with_evaluator(&self.evaluator).map_err(|d| {
                TaskError::Evaluator(EvaluatorError::new(&out.task, &self.evaluator, d))
            })?;
        }
        Ok(out)
    }

    /// The same task scored by another evaluator text (typed in the playground).
    pub fn with_evaluator(&self, source: &str) -> Result<EvolutionTask, Vec<Diagnostic>> {
        let program = compile_evaluator(&self.task, source)?;
        Ok(EvolutionTask {
            task: self.task.clone(),
            program: Arc::new(program),
            evaluator: source.into(),
            neat: self.neat.clone(),
        })
    }

    /// The loaded task (creature, sensors, slots, solved criterion).
    pub fn loaded(&self) -> &LoadedTask {
        &self.task
    }

    /// The compiled evaluator, shared (for scorers that outlive a borrow).
    pub fn program_arc(&self) -> Arc<Program> {
        Arc::clone(&self.program)
    }

    /// The evaluator text in force.
    pub fn evaluator_source(&self) -> &str {
        &self.evaluator
    }

    /// The task's NEAT config (before any user overrides).
    pub fn neat_config(&self) -> &NeatConfig {
        &self.neat
    }

    /// The task's name.
    pub fn name(&self) -> &str {
        &self.task.task().name
    }
}

/// The task's NEAT config with a user's overrides (a JSON object; blank for
/// none), or why they are refused.
pub fn config_with(task: &EvolutionTask, overrides: &str) -> Result<NeatConfig, String> {
    let mut cfg = task.neat_config().clone();
    if !overrides.trim().is_empty() {
        cfg.apply_overrides_json(overrides)
            .map_err(|e| e.to_string())?;
    }
    Ok(cfg)
}
