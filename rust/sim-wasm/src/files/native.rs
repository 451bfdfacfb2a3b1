//! Native file access (not compiled for wasm32): reading task and creature
//! files by name from a folder (the user's; the built-in files are embedded,
//! see `builtin`).
//!
//! The browser fetches the same files and passes their text to
//! [`TaskDef::from_json`] / [`CreatureDef::from_json`]; this module is the
//! native equivalent for the CLI, benchmarks and tests. Names are checked
//! before touching the file system, so a name cannot escape the folder.
//! Combining a task with its creature is `model::load_task`.

use super::bounds::MAX_FILE_BYTES;
use super::creature::CreatureDef;
use super::errors::LoadError;
use super::names::{checked_name, CREATURE_SUFFIX, TASK_SUFFIX};
#[cfg(doc)]
use super::task::TaskDef;
use std::path::Path;

/// Reads a file's text, refusing anything above [`MAX_FILE_BYTES`].
pub fn read_bounded(path: &Path) -> Result<String, LoadError> {
    read_bounded_to(path, MAX_FILE_BYTES)
}

/// Reads a file's text, refusing anything above `max_bytes` (run files have
/// their own, larger bound).
pub fn read_bounded_to(path: &Path, max_bytes: usize) -> Result<String, LoadError> {
    let shown = path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    let meta = std::fs::metadata(path)
        .map_err(|e| LoadError::whole_file(&shown, format!("cannot read file: {e}")))?;
    if meta.len() > max_bytes as u64 {
        return Err(LoadError::whole_file(
            &shown,
            format!(
                "file is {} bytes, more than the {max_bytes} allowed",
                meta.len()
            ),
        ));
    }
    std::fs::read_to_string(path)
        .map_err(|e| LoadError::whole_file(&shown, format!("cannot read file: {e}")))
}

/// Loads `<dir>/<name>.creature.json`.
pub fn load_creature(dir: &Path, name: &str) -> Result<CreatureDef, LoadError> {
    let file = checked_name(name, CREATURE_SUFFIX)?;
    CreatureDef::from_json(&read_bounded(&dir.join(&file))?, &file)
}

/// Names of the tasks in `dir`, sorted.
pub fn list_tasks(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| {
            e.file_name()
                .to_str()
                .and_then(|n| n.strip_suffix(TASK_SUFFIX))
                .map(str::to_string)
        })
        .collect();
    names.sort();
    names
}
