//! File names of tasks and creatures: `<name>.task.json`,
//! `<name>.creature.json`, names of lower-case letters, digits and `-`. One
//! rule for the native loader (a name cannot escape its folder) and for the
//! names the browser's errors show.

use super::bounds::MAX_NAME_LEN;
#[cfg(not(target_arch = "wasm32"))]
use super::errors::LoadError;

/// Suffix of task files.
pub const TASK_SUFFIX: &str = ".task.json";
/// Suffix of creature files.
pub const CREATURE_SUFFIX: &str = ".creature.json";

/// Whether `name` is a valid task or creature name.
fn is_valid_name(name: &str) -> bool {
    !name.is_empty()
        && name.len() <= MAX_NAME_LEN
        && name
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
}

/// `<name><suffix>`, or an error for a name that is not valid (native loading).
#[cfg(not(target_arch = "wasm32"))]
pub(crate) fn checked_name(name: &str, suffix: &str) -> Result<String, LoadError> {
    if is_valid_name(name) {
        Ok(format!("{name}{suffix}"))
    } else {
        Err(LoadError::whole_file(
            &format!("{name}{suffix}"),
            "names are lower-case letters, digits and '-'".to_string(),
        ))
    }
}

/// The file name errors show for a file's `text`: `<name><suffix>` when the
/// text is JSON naming itself validly, else `fallback` (the browser has
/// texts, not files).
pub fn file_name_for(text: &str, suffix: &str, fallback: &str) -> String {
    serde_json::from_str::<serde_json::Value>(text)
        .ok()
        .and_then(|v| v.get("name").and_then(|n| n.as_str()).map(str::to_string))
        .filter(|n| is_valid_name(n))
        .map_or_else(|| fallback.to_string(), |n| format!("{n}{suffix}"))
}
