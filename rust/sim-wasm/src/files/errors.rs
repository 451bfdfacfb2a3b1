//! Load errors that name the file, the field path, the line:column and the reason.
//!
//! Everything a user can type or link (creature and task files) is untrusted,
//! so every problem found while loading becomes a [`LoadError`] the playground
//! can show next to the text, e.g.
//! `quadbot.creature.json:41:17: joints[3].limits_deg.x: lower limit 50° is above upper limit 10°`.

use super::locate::locate_path;
use core::fmt;

/// A problem found in a file, located as precisely as the text allows.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LoadError {
    /// The file (or link) name the text came from, as given by the caller.
    pub file: String,
    /// The field path in `serde_path_to_error` style (`joints[3].limits_deg.x`);
    /// empty when the problem concerns the whole file.
    pub path: String,
    /// 1-based line of the offending value; 0 when unknown (e.g. a definition built in code).
    pub line: usize,
    /// 1-based column (in characters) of the offending value; 0 when unknown.
    pub column: usize,
    /// What is wrong, in words a person can act on.
    pub reason: String,
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if self.line > 0 {
            write!(f, ":{}:{}", self.line, self.column)?;
        }
        if !self.path.is_empty() {
            write!(f, ": {}", self.path)?;
        }
        write!(f, ": {}", self.reason)
    }
}

impl std::error::Error for LoadError {}

#[cfg(not(target_arch = "wasm32"))]
impl LoadError {
    /// An error about a whole file (no field, no position).
    pub(crate) fn whole_file(file: &str, reason: String) -> LoadError {
        LoadError {
            file: file.to_string(),
            path: String::new(),
            line: 0,
            column: 0,
            reason,
        }
    }
}

/// A validation problem before it is located in a file: the field path and the reason.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Issue {
    /// Field path, same syntax as [`LoadError::path`].
    pub path: String,
    /// What is wrong.
    pub reason: String,
}

impl Issue {
    /// An issue at `path` (anything displayable, typically a `format!` result).
    pub fn new(path: impl Into<String>, reason: impl Into<String>) -> Self {
        Issue {
            path: path.into(),
            reason: reason.into(),
        }
    }
}

/// The text a definition was loaded from, kept so later cross-file checks
/// (a task naming a joint its creature lacks) can still point at a line.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Source {
    /// File name as given to `from_json`.
    pub file: String,
    /// The full text (bounded by [`super::bounds::MAX_FILE_BYTES`]).
    pub text: String,
}

impl Source {
    /// Turns an issue into a located error for this source.
    pub fn error(&self, issue: Issue) -> LoadError {
        let (line, column) = if self.text.is_empty() {
            (0, 0)
        } else {
            locate_path(&self.text, &issue.path)
        };
        LoadError {
            file: if self.file.is_empty() {
                "<definition>".to_string()
            } else {
                self.file.clone()
            },
            path: issue.path,
            line,
            column,
            reason: issue.reason,
        }
    }
}

/// Parses JSON text into `T` with size bound, unknown-key rejection (via the
/// types' `deny_unknown_fields`), the failing field's path and its line:column.
pub(crate) fn parse_json<T: serde::de::DeserializeOwned>(
    text: &str,
    file: &str,
) -> Result<T, LoadError> {
    parse_json_bounded(text, file, super::bounds::MAX_FILE_BYTES)
}

/// [`parse_json`] with another size bound (run files hold whole runs).
pub(crate) fn parse_json_bounded<T: serde::de::DeserializeOwned>(
    text: &str,
    file: &str,
    max_bytes: usize,
) -> Result<T, LoadError> {
    let whole = |reason: String| LoadError {
        file: file.to_string(),
        path: String::new(),
        line: 0,
        column: 0,
        reason,
    };
    if text.len() > max_bytes {
        return Err(whole(format!(
            "file is {} bytes, more than the {max_bytes} allowed",
            text.len(),
        )));
    }
    let mut de = serde_json::Deserializer::from_str(text);
    let value: T = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        // "." is the document root and "?" an unknown position (syntax errors).
        let path = if path == "." || path.contains('?') {
            String::new()
        } else {
            path
        };
        json_error(file, path, &inner)
    })?;
    de.end().map_err(|e| json_error(file, String::new(), &e))?;
    Ok(value)
}

/// A serde_json error as a [`LoadError`], with its own position and the
/// " at line L column C" suffix removed from the message (we print it once, up front).
fn json_error(file: &str, path: String, e: &serde_json::Error) -> LoadError {
    let mut reason = e.to_string();
    if let Some(cut) = reason.rfind(" at line ") {
        reason.truncate(cut);
    }
    LoadError {
        file: file.to_string(),
        path,
        line: e.line(),
        column: e.column(),
        reason,
    }
}
