//! Native file access (not compiled for wasm32): reading a user's task,
//! creature or run file with a size bound (the built-in files are embedded,
//! see `builtin`; loading by name or path is `model::TaskFiles`).
//!
//! The browser fetches the same files and passes their text to
//! [`TaskDef::from_json`] / [`CreatureDef::from_json`]; this module is the
//! native equivalent for the CLI, benchmarks and tests.

use super::bounds::MAX_FILE_BYTES;
#[cfg(doc)]
use super::creature::CreatureDef;
use super::errors::LoadError;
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
