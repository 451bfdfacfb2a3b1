//! Why an import failed, in words a person can act on.
//!
//! Every problem of the input file is an [`ImportError`] naming what is wrong
//! (and where: buffer, accessor, node, bone). The importer never panics on
//! input; the page shows the message and keeps working.

use core::fmt;

/// A failed import.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ImportError {
    /// What kind of problem (for tests and callers that branch on it).
    pub kind: ErrorKind,
    /// The message for people.
    pub message: String,
}

/// Kinds of import failure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// Larger than the size cap.
    TooLarge,
    /// Not a glTF file at all (neither GLB nor glTF JSON).
    NotGltf,
    /// A GLB container whose header or chunks are cut short or inconsistent.
    BadContainer,
    /// JSON that is not valid glTF 2.0 (syntax, schema, dangling indices).
    InvalidGltf,
    /// A buffer or image outside the file (`uri` to another file or a URL).
    ExternalResource,
    /// A required extension we cannot read (geometry compression).
    UnsupportedExtension,
    /// Accessor data out of bounds, of the wrong type, NaN or huge.
    BadData,
    /// Neither a skin nor a hierarchy of mesh nodes to build bodies from.
    NothingToArticulate,
    /// More bones than the importer accepts.
    TooManyBones,
    /// Bones of zero length or geometry collapsed to a point/line.
    Degenerate,
    /// More significant bones than the creature limit even at raised thresholds.
    TooManyParts,
    /// The options themselves are out of range.
    BadOptions,
}

impl ImportError {
    /// A new error.
    pub fn new(kind: ErrorKind, message: impl Into<String>) -> ImportError {
        ImportError {
            kind,
            message: message.into(),
        }
    }
}

impl fmt::Display for ImportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ImportError {}

/// Shorthand for results of this crate.
pub type Result<T> = core::result::Result<T, ImportError>;
