//! The built-in task and creature files (`web/public/creatures`), embedded
//! at build time by `build.rs` (native builds only): the command-line tools
//! and the Python package carry their own copies, so a built-in name works
//! wherever they run, with no folder beside them. A task given by path reads
//! the user's files instead (`native`).

use super::creature::CreatureDef;
use super::errors::LoadError;
use super::names::{checked_name, CREATURE_SUFFIX, TASK_SUFFIX};

/// (file name, text), sorted by name: written by `build.rs`.
static FILES: &[(&str, &str)] = include!(concat!(env!("OUT_DIR"), "/builtin_files.rs"));

/// Every built-in file as (file name, text), sorted by name.
pub fn builtin_files() -> &'static [(&'static str, &'static str)] {
    FILES
}

/// The text of the built-in file `file` (`quadbot.creature.json`), if there is one.
pub fn builtin_text(file: &str) -> Option<&'static str> {
    FILES
        .binary_search_by(|(name, _)| (*name).cmp(file))
        .ok()
        .map(|i| FILES[i].1)
}

/// Names of the built-in tasks (`quadbot-stand`, …), sorted.
pub fn builtin_tasks() -> Vec<&'static str> {
    FILES
        .iter()
        .filter_map(|(name, _)| name.strip_suffix(TASK_SUFFIX))
        .collect()
}

/// The text of built-in `<name><suffix>`, or an error naming that file.
pub(crate) fn builtin_named(name: &str, suffix: &str) -> Result<(String, &'static str), LoadError> {
    let file = checked_name(name, suffix)?;
    match builtin_text(&file) {
        Some(text) => Ok((file, text)),
        None => {
            let known: Vec<&str> = FILES
                .iter()
                .filter_map(|(n, _)| n.strip_suffix(suffix))
                .collect();
            Err(LoadError::whole_file(
                &file,
                format!(
                    "no built-in file of that name (built-in: {})",
                    known.join(", ")
                ),
            ))
        }
    }
}

/// The built-in creature `name`.
pub fn builtin_creature(name: &str) -> Result<CreatureDef, LoadError> {
    let (file, text) = builtin_named(name, CREATURE_SUFFIX)?;
    CreatureDef::from_json(text, &file)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn files_are_sorted_and_found_by_name() {
        assert!(FILES.windows(2).all(|w| w[0].0 < w[1].0));
        assert!(builtin_text("quadbot.creature.json").is_some_and(|t| t.contains("\"quadbot\"")));
        assert!(builtin_text("quadbot").is_none());
        assert!(builtin_tasks().contains(&"quadbot-stand"));
        assert!(builtin_creature("spider").is_ok());
        let e = builtin_creature("no-such-creature").unwrap_err();
        assert!(
            e.to_string().contains("no-such-creature.creature.json"),
            "{e}"
        );
        assert!(builtin_creature("../quadbot").is_err());
    }
}
