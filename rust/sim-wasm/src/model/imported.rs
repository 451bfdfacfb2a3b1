//! Bring your own creature: a rigged glTF model through the one importer
//! (`gltf_import`), then the creature file's own checks and the body plan's,
//! so whatever the CLI writes or the page evolves is a valid creature.
//!
//! The CLI `import`, the page's `importGltf` binding and the fuzzer all call
//! [`import_creature`]; none of them has its own path to the importer.

use super::body_plan::BodyPlan;
use crate::files::{CreatureDef, LoadError, CREATURE_SUFFIX};
pub use gltf_import::{ImportError, ImportOptions, ImportReport, ImportResult, PartSource};

/// An imported creature, validated.
#[derive(Debug, Clone)]
pub struct ImportedCreature {
    /// What the importer produced (creature text, bone map, report).
    pub result: ImportResult,
    /// The creature text parsed and checked.
    pub creature: CreatureDef,
    /// Its body plan (anchors, rest pose, overlaps checked).
    pub plan: BodyPlan,
}

/// Why an import gave no creature.
#[derive(Debug, Clone)]
pub enum ImportFailure {
    /// The model was refused (not glTF, truncated, external URIs, too large,
    /// too many bones...): the user's file is at fault.
    Import(ImportError),
    /// The importer wrote a creature the loader rejects: the importer's bug.
    Invalid(LoadError),
}

impl std::fmt::Display for ImportFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ImportFailure::Import(e) => write!(f, "{e}"),
            ImportFailure::Invalid(e) => {
                write!(f, "the importer produced an invalid creature (a bug): {e}")
            }
        }
    }
}

impl std::error::Error for ImportFailure {}

/// Imports `bytes` (a `.glb` or self-contained `.gltf`) and validates the
/// creature it gives. Never panics on input and never fetches anything.
pub fn import_creature(
    bytes: &[u8],
    options: &ImportOptions,
) -> Result<ImportedCreature, ImportFailure> {
    let result = gltf_import::import_gltf(bytes, options).map_err(ImportFailure::Import)?;
    let file = format!("{}{CREATURE_SUFFIX}", options.name);
    let creature =
        CreatureDef::from_json(&result.creature_json, &file).map_err(ImportFailure::Invalid)?;
    let plan = BodyPlan::of(&creature).map_err(ImportFailure::Invalid)?;
    Ok(ImportedCreature {
        result,
        creature,
        plan,
    })
}
