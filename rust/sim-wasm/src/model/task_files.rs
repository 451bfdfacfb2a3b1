//! Loading a whole task natively (not compiled for wasm32): a task file and
//! the creature file it names, from the built-in copies embedded in the
//! crate or from a folder, combined into a [`LoadedTask`]. Lives here rather
//! than in `files/` because the result is a model of the task, not a file.

use super::loaded_task::LoadedTask;
use crate::files::{
    builtin_named, builtin_tasks, checked_name, read_bounded, CreatureDef, LoadError, TaskDef,
    CREATURE_SUFFIX, TASK_SUFFIX,
};
use std::path::Path;

/// A task's two files as text, with the file names errors use: what a task
/// is rebuilt from on another process or machine (Python's `Task` keeps
/// it), wherever the files came from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TaskFiles {
    /// The task file's JSON.
    pub task_json: String,
    /// Its file name (`quadbot-stand.task.json`).
    pub task_file: String,
    /// The creature file's JSON.
    pub creature_json: String,
    /// Its file name (`quadbot.creature.json`).
    pub creature_file: String,
}

impl TaskFiles {
    /// The built-in task `name` and the built-in creature it names (the
    /// copies embedded at build time: no folder is read).
    pub fn builtin(name: &str) -> Result<TaskFiles, LoadError> {
        let (task_file, task_json) = builtin_named(name, TASK_SUFFIX)?;
        let creature = TaskDef::from_json(task_json, &task_file)?.creature;
        let (creature_file, creature_json) = builtin_named(&creature, CREATURE_SUFFIX)?;
        Ok(TaskFiles {
            task_json: task_json.to_string(),
            task_file,
            creature_json: creature_json.to_string(),
            creature_file,
        })
    }

    /// `<dir>/<name>.task.json` and the creature file it names, read from `dir`.
    pub fn in_dir(dir: &Path, name: &str) -> Result<TaskFiles, LoadError> {
        let task_file = checked_name(name, TASK_SUFFIX)?;
        let task_json = read_bounded(&dir.join(&task_file))?;
        let creature = TaskDef::from_json(&task_json, &task_file)?.creature;
        let creature_file = checked_name(&creature, CREATURE_SUFFIX)?;
        let creature_json = read_bounded(&dir.join(&creature_file))?;
        Ok(TaskFiles {
            task_json,
            task_file,
            creature_json,
            creature_file,
        })
    }

    /// A task given as a built-in name (`quadbot-stand`) or as a path to the
    /// user's `.task.json` file (its creature file is looked up next to it):
    /// the rule of `evolve --task` and Python's `Task.load`, with errors that
    /// say what to type instead.
    pub fn from_arg(arg: &str) -> Result<TaskFiles, LoadError> {
        let looks_like_path = arg.contains('/') || arg.contains('\\') || arg.ends_with(".json");
        if !looks_like_path {
            let known = builtin_tasks();
            if !known.contains(&arg) {
                return Err(LoadError::whole_file(
                    &format!("{arg}{TASK_SUFFIX}"),
                    format!(
                        "no built-in task named '{arg}' (built-in: {}); or give a path to a .task.json file",
                        known.join(", ")
                    ),
                ));
            }
            return TaskFiles::builtin(arg);
        }
        let path = Path::new(arg);
        let file = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let Some(name) = file.strip_suffix(TASK_SUFFIX) else {
            return Err(LoadError::whole_file(
                &file,
                format!("a task file's name ends with `{TASK_SUFFIX}`"),
            ));
        };
        let dir = path
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        TaskFiles::in_dir(dir, name)
    }

    /// Both files parsed, checked and combined.
    pub fn load(&self) -> Result<LoadedTask, LoadError> {
        let task = TaskDef::from_json(&self.task_json, &self.task_file)?;
        let creature = CreatureDef::from_json(&self.creature_json, &self.creature_file)?;
        LoadedTask::new(task, creature)
    }
}

/// Loads `<dir>/<name>.task.json` and the creature it names, and combines them.
pub fn load_task(dir: &Path, name: &str) -> Result<LoadedTask, LoadError> {
    TaskFiles::in_dir(dir, name)?.load()
}

/// Loads a built-in task by name (the embedded copies, see [`TaskFiles::builtin`]).
pub fn load_builtin_task(name: &str) -> Result<LoadedTask, LoadError> {
    TaskFiles::builtin(name)?.load()
}

/// Loads a task given as a built-in name or a path ([`TaskFiles::from_arg`]).
pub fn load_task_arg(arg: &str) -> Result<LoadedTask, LoadError> {
    TaskFiles::from_arg(arg)?.load()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The source folder the built-ins are embedded from (tests run in the checkout).
    const SOURCE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../web/public/creatures");

    #[test]
    fn task_arguments() {
        assert!(load_task_arg("quadbot-stand").is_ok());
        let path = format!("{SOURCE}/quadbot-stand.task.json");
        assert_eq!(
            TaskFiles::from_arg(&path).expect("by path"),
            TaskFiles::builtin("quadbot-stand").expect("built-in")
        );
        let e = load_task_arg("no-such-task").unwrap_err();
        assert!(e.to_string().contains("no-such-task.task.json"), "{e}");
        assert!(e.to_string().contains("quadbot-stand"), "{e}");
        let e = load_task_arg("x/quadbot.creature.json").unwrap_err();
        assert!(e.to_string().contains(".task.json"), "{e}");
    }
}
