//! Naming a task on the command line: a built-in name (`quadbot-stand`) or a
//! path to a `.task.json` file, with errors that say what to type instead.

use crate::files;
use crate::files::LoadError;
use crate::model::LoadedTask;
use std::path::Path;

/// Loads a task given as a built-in name (`quadbot-stand`) or as a path to a
/// `.task.json` file (its creature is looked up next to it).
pub fn load_task_arg(arg: &str) -> Result<LoadedTask, LoadError> {
    let looks_like_path = arg.contains('/') || arg.contains('\\') || arg.ends_with(".json");
    if !looks_like_path {
        let dir = files::creatures_dir();
        if !dir.join(format!("{arg}{}", files::TASK_SUFFIX)).is_file() {
            let known = files::list_tasks(&dir);
            return Err(LoadError {
                file: format!("{arg}{}", files::TASK_SUFFIX),
                path: String::new(),
                line: 0,
                column: 0,
                reason: format!(
                    "no built-in task named '{arg}' (built-in: {}); or give a path to a .task.json file",
                    known.join(", ")
                ),
            });
        }
        return crate::model::load_builtin_task(arg);
    }
    let path = Path::new(arg);
    let file = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let Some(name) = file.strip_suffix(files::TASK_SUFFIX) else {
        return Err(LoadError {
            file,
            path: String::new(),
            line: 0,
            column: 0,
            reason: format!("a task file's name ends with `{}`", files::TASK_SUFFIX),
        });
    };
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    crate::model::load_task(dir, name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn task_arguments() {
        assert!(load_task_arg("quadbot-stand").is_ok());
        let dir = files::creatures_dir().join("quadbot-stand.task.json");
        assert!(load_task_arg(&dir.to_string_lossy()).is_ok());
        let e = load_task_arg("no-such-task").unwrap_err();
        assert!(e.to_string().contains("no-such-task.task.json"), "{e}");
        let e = load_task_arg("x/quadbot.creature.json").unwrap_err();
        assert!(e.to_string().contains(".task.json"), "{e}");
    }
}
