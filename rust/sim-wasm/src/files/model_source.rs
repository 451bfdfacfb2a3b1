//! Where an imported creature came from: the optional top-level `source`
//! (the glTF model's file name, size, content hash, unit scale and the map
//! from its space into the creature's) and each part's optional `bone` (the
//! skeleton node the part follows, its bind offset, the bones merged into it).
//!
//! The physics ignores both; the page uses them to pair a creature with its
//! model again, draw the original mesh over the bodies and drive its bones.
//! They are validated like every other field: unknown keys are errors, and
//! numbers must be finite and in range.

use super::bounds::{MAX_LOCAL_COORD_M, MAX_WORLD_COORD_M};
use super::check;
use super::errors::Issue;
use serde::{Deserialize, Serialize};

/// Longest model file or bone name kept in a creature file, in bytes.
pub const MAX_SOURCE_NAME_BYTES: usize = 256;
/// Largest model file a creature can come from, in bytes (the importer's cap).
pub const MAX_SOURCE_FILE_BYTES: u64 = 64 * 1024 * 1024;
/// Largest glTF node index a bone may name.
pub const MAX_BONE_NODE: u32 = 100_000;
/// Most bones merged into one part (the importer accepts at most 256 bones).
pub const MAX_MERGED_BONES: usize = 256;
/// How far a quaternion's length may be from 1 and still count as a rotation.
pub const UNIT_QUATERNION_TOLERANCE: f64 = 1.0e-3;
/// Range of unit scales (file units to metres) and bone world scales: wide,
/// since the importer rescales tiny and gigantic models to 0.5 m / 2 m.
pub const SCALE_RANGE: (f64, f64) = (1.0e-12, 1.0e12);

/// The model a creature was imported from (top-level `source`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelSourceDef {
    /// The model's file name as the user gave it (`hero.glb`).
    pub file: String,
    /// Its size in bytes.
    pub bytes: u64,
    /// 64-bit FNV-1a of its bytes, 16 lower-case hex digits.
    pub hash: String,
    /// File units to metres (0.01 for a centimetre model).
    pub unit_scale: f64,
    /// File space (after `unit_scale`) to creature space.
    pub transform: RigidTransformDef,
}

/// A rotation then a translation: `p' = rotation · p + translation`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RigidTransformDef {
    /// Unit quaternion `[x, y, z, w]`.
    pub rotation: [f64; 4],
    /// Metres.
    pub translation: [f64; 3],
}

/// The skeleton bone a part follows (per-part `bone`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoneDef {
    /// glTF node index of the bone.
    pub node: u32,
    /// The node's name in the model.
    pub name: String,
    /// The bone's rest pose in the part's frame: `boneWorld = part · offset`.
    pub offset: RigidTransformDef,
    /// The bone's world scale in the model (bodies carry none; restore it).
    pub scale: [f64; 3],
    /// Bones that ride with this part, keeping their rest local transforms.
    #[serde(default)]
    pub merged: Vec<MergedBoneDef>,
}

/// A bone merged into a part's bone.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MergedBoneDef {
    /// glTF node index.
    pub node: u32,
    /// The node's name in the model.
    pub name: String,
}

impl ModelSourceDef {
    /// Checks the `source` object (`at` is its path, `source`).
    pub(crate) fn check(&self, at: &str) -> Result<(), Issue> {
        source_name(&format!("{at}.file"), &self.file, false)?;
        if self.bytes == 0 || self.bytes > MAX_SOURCE_FILE_BYTES {
            return Err(Issue::new(
                format!("{at}.bytes"),
                format!(
                    "{} bytes is out of range; allowed 1 to {MAX_SOURCE_FILE_BYTES}",
                    self.bytes
                ),
            ));
        }
        let hex = self.hash.len() == 16
            && self
                .hash
                .chars()
                .all(|c| c.is_ascii_digit() || ('a'..='f').contains(&c));
        if !hex {
            return Err(Issue::new(
                format!("{at}.hash"),
                format!(
                    "hash '{}' must be 16 lower-case hex digits (64-bit FNV-1a of the model)",
                    self.hash.escape_debug()
                ),
            ));
        }
        check::positive(
            &format!("{at}.unit_scale"),
            self.unit_scale,
            SCALE_RANGE.0,
            SCALE_RANGE.1,
            "",
        )?;
        self.transform
            .check(&format!("{at}.transform"), MAX_WORLD_COORD_M)
    }
}

impl RigidTransformDef {
    fn check(&self, at: &str, max_coord: f64) -> Result<(), Issue> {
        let q = self.rotation;
        let path = format!("{at}.rotation");
        for (i, c) in q.iter().enumerate() {
            check::in_range(&format!("{path}[{i}]"), *c, -1.01, 1.01, "")?;
        }
        let len = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
        if (len - 1.0).abs() > UNIT_QUATERNION_TOLERANCE {
            return Err(Issue::new(
                path,
                format!("a rotation quaternion [x, y, z, w] must have length 1, not {len:.4}"),
            ));
        }
        check::vec3(
            &format!("{at}.translation"),
            self.translation,
            max_coord,
            " m",
        )
    }
}

impl BoneDef {
    /// Checks one part's `bone` (`at` is its path, `parts[i].bone`) and
    /// claims its nodes in `used` (a node followed by two parts is an error).
    pub(crate) fn check(&self, at: &str, used: &mut Vec<(u32, String)>) -> Result<(), Issue> {
        claim_node(used, self.node, &format!("{at}.node"))?;
        source_name(&format!("{at}.name"), &self.name, true)?;
        self.offset
            .check(&format!("{at}.offset"), MAX_LOCAL_COORD_M)?;
        for (i, s) in self.scale.iter().enumerate() {
            check::positive(
                &format!("{at}.scale[{i}]"),
                *s,
                SCALE_RANGE.0,
                SCALE_RANGE.1,
                "",
            )?;
        }
        if self.merged.len() > MAX_MERGED_BONES {
            return Err(Issue::new(
                format!("{at}.merged"),
                format!(
                    "{} merged bones; at most {MAX_MERGED_BONES} allowed",
                    self.merged.len()
                ),
            ));
        }
        for (i, m) in self.merged.iter().enumerate() {
            claim_node(used, m.node, &format!("{at}.merged[{i}].node"))?;
            source_name(&format!("{at}.merged[{i}].name"), &m.name, true)?;
        }
        Ok(())
    }
}

fn claim_node(used: &mut Vec<(u32, String)>, node: u32, path: &str) -> Result<(), Issue> {
    if node > MAX_BONE_NODE {
        return Err(Issue::new(
            path,
            format!("node {node} is out of range; at most {MAX_BONE_NODE}"),
        ));
    }
    if let Some((_, first)) = used.iter().find(|(n, _)| *n == node) {
        return Err(Issue::new(
            path,
            format!("node {node} is already followed at {first}; each bone belongs to one part"),
        ));
    }
    used.push((node, path.to_string()));
    Ok(())
}

/// A file or bone name: bounded, no control characters (bones may be unnamed).
fn source_name(path: &str, name: &str, may_be_empty: bool) -> Result<(), Issue> {
    if name.is_empty() && !may_be_empty {
        return Err(Issue::new(path, "name must not be empty"));
    }
    check::text_len(path, name, MAX_SOURCE_NAME_BYTES)?;
    if name.chars().any(char::is_control) {
        return Err(Issue::new(path, "name must not contain control characters"));
    }
    Ok(())
}
