//! Loading a whole task natively (not compiled for wasm32): a task file and
//! the creature file it names, read from a folder and combined into a
//! [`LoadedTask`]. Lives here rather than in `files/` because the result is
//! a model of the task, not a file.

use super::loaded_task::LoadedTask;
use crate::files::{creatures_dir, load_creature, read_bounded, LoadError, TaskDef, TASK_SUFFIX};
use std::path::Path;

/// Loads `<dir>/<name>.task.json` and the creature it names, and combines them.
pub fn load_task(dir: &Path, name: &str) -> Result<LoadedTask, LoadError> {
    let file = crate::files::checked_name(name, TASK_SUFFIX)?;
    let task = TaskDef::from_json(&read_bounded(&dir.join(&file))?, &file)?;
    let creature = load_creature(dir, &task.creature)?;
    LoadedTask::new(task, creature)
}

/// Loads a built-in task by name from [`creatures_dir`].
pub fn load_builtin_task(name: &str) -> Result<LoadedTask, LoadError> {
    load_task(&creatures_dir(), name)
}
