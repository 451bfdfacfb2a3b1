//! Native helpers that load tasks by name from `web/public/creatures/`.
//!
//! The browser fetches the same files and passes their text to
//! [`TaskDef::from_json`] / [`CreatureDef::from_json`]; this module is the
//! native equivalent for the CLI, benchmarks and tests (it compiles for
//! wasm32 too, where reading files simply fails with an error). Names are
//! checked before touching the file system, so a name cannot escape the folder.

use crate::bounds::MAX_FILE_BYTES;
use crate::creature::CreatureDef;
use crate::error::LoadError;
use crate::loaded::LoadedTask;
use crate::task::TaskDef;
use std::path::{Path, PathBuf};

/// Suffix of task files.
pub const TASK_SUFFIX: &str = ".task.json";
/// Suffix of creature files.
pub const CREATURE_SUFFIX: &str = ".creature.json";

/// The repository's creature folder (`web/public/creatures`), found from this crate's location.
pub fn creatures_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../web/public/creatures")
}

fn whole_file_error(file: &str, reason: String) -> LoadError {
    LoadError {
        file: file.to_string(),
        path: String::new(),
        line: 0,
        column: 0,
        reason,
    }
}

/// Reads a file's text, refusing anything above [`MAX_FILE_BYTES`].
pub fn read_bounded(path: &Path) -> Result<String, LoadError> {
    let shown = path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    let meta = std::fs::metadata(path)
        .map_err(|e| whole_file_error(&shown, format!("cannot read file: {e}")))?;
    if meta.len() > MAX_FILE_BYTES as u64 {
        return Err(whole_file_error(
            &shown,
            format!(
                "file is {} bytes, more than the {MAX_FILE_BYTES} allowed",
                meta.len()
            ),
        ));
    }
    std::fs::read_to_string(path)
        .map_err(|e| whole_file_error(&shown, format!("cannot read file: {e}")))
}

fn checked_name(name: &str, suffix: &str) -> Result<String, LoadError> {
    let ok = !name.is_empty()
        && name.len() <= crate::bounds::MAX_NAME_LEN
        && name
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-');
    if ok {
        Ok(format!("{name}{suffix}"))
    } else {
        Err(whole_file_error(
            &format!("{name}{suffix}"),
            "names are lower-case letters, digits and '-'".to_string(),
        ))
    }
}

/// Loads `<dir>/<name>.creature.json`.
pub fn load_creature(dir: &Path, name: &str) -> Result<CreatureDef, LoadError> {
    let file = checked_name(name, CREATURE_SUFFIX)?;
    CreatureDef::from_json(&read_bounded(&dir.join(&file))?, &file)
}

/// Loads `<dir>/<name>.task.json` and the creature it names, and combines them.
pub fn load_task(dir: &Path, name: &str) -> Result<LoadedTask, LoadError> {
    let file = checked_name(name, TASK_SUFFIX)?;
    let task = TaskDef::from_json(&read_bounded(&dir.join(&file))?, &file)?;
    let creature = load_creature(dir, &task.creature)?;
    LoadedTask::new(task, creature)
}

/// Loads a built-in task by name from [`creatures_dir`].
pub fn load_builtin_task(name: &str) -> Result<LoadedTask, LoadError> {
    load_task(&creatures_dir(), name)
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
