//! Rigged glTF 2.0 import with an automatic ragdoll: a `.glb` (or a
//! self-contained `.gltf`) becomes a Creature Farm creature file.
//!
//! [`import_gltf`] reads the file without fetching anything ([`container`]),
//! finds the rig ([`source`]: the skin moving the most vertices, or a
//! hierarchy of rigid mesh nodes), converts units and axes (metres, y up,
//! facing +x), picks the significant bones and merges the rest into them,
//! fits a shape per body to the vertices it moves, places joints at bone
//! heads with limits and motors, shrinks parts until no two non-adjacent ones
//! touch at rest ([`ragdoll`]), and writes an ordinary creature file
//! ([`emit`]). The bone each part follows and the offsets needed to drive the
//! skinned mesh from the bodies come back beside it in [`ImportResult::parts`]
//! (the creature format has no field for them yet).
//!
//! The crate depends on no simulation code: the sim crate depends on it (the
//! CLI `import`, the page's `importGltf` binding and the fuzzer all call this
//! one importer), and its integration tests live in `rust/sim-wasm/tests`
//! (`import_*.rs`), where they validate the output with the real loader.

#![deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

pub mod accessor;
pub mod balance;
pub mod container;
pub mod emit;
pub mod error;
pub mod fit;
pub mod joints;
pub mod math;
pub mod naming;
pub mod overlap;
pub mod ragdoll;
pub mod scene;
pub mod select;
pub mod source;
pub mod units;

pub use error::{ErrorKind, ImportError};

/// Knobs of the automatic ragdoll (the page's panel edits these).
#[derive(Debug, Clone, PartialEq)]
pub struct ImportOptions {
    /// A bone gets its own body only if it dominates at least this share of
    /// the vertices (0.02 = 2 %); smaller bones merge into their parent.
    pub min_weight_share: f64,
    /// …and only if its vertices (with those merged into it) extend at least
    /// this share of the model's height (or half its largest horizontal
    /// side, if more) along their principal axis. The default 0.11 is
    /// Unreal's 20 cm minimum body size on a 1.8 m character.
    pub min_length_ratio: f64,
    /// Density of every body, kg/m³ (light bodies may be made denser to keep
    /// neighbour mass ratios within [`ragdoll::MAX_MASS_RATIO`]).
    pub density_kg_m3: f64,
    /// Creature name (file-style after cleaning: `a-z`, `0-9`, `-`).
    pub name: String,
    /// Most bodies (the creature format allows 64); thresholds are raised
    /// until the significant bones fit.
    pub max_parts: usize,
    /// Every joint limit is multiplied by this (1 = the importer's limits;
    /// 0.25 to 4), then kept within ±180° and at least
    /// [`joints::MIN_RANGE_DEG`] wide.
    pub limit_scale: f64,
    /// The model's file name as the user gave it (`hero.glb`), written to the
    /// creature's `source.file` so the page can pair the two again.
    pub file_name: String,
    /// The user's scale on top of the unit the importer infers (1 = as
    /// inferred; 0.001 to 1000): for a model built far larger or smaller
    /// than the creature it stands for (a 4.5 m cat).
    pub scale: f64,
}

impl Default for ImportOptions {
    fn default() -> Self {
        ImportOptions {
            min_weight_share: 0.02,
            min_length_ratio: 0.11,
            density_kg_m3: 1000.0,
            name: "imported".to_string(),
            max_parts: 64,
            limit_scale: 1.0,
            file_name: "model.glb".to_string(),
            scale: 1.0,
        }
    }
}

/// Where one creature part comes from, and how to drive its bone from it.
#[derive(Debug, Clone, PartialEq)]
pub struct PartSource {
    /// The creature part's name.
    pub part: String,
    /// glTF node index of the bone the part follows.
    pub bone_node: usize,
    /// That node's name in the file.
    pub bone_name: String,
    /// Bones merged into this part (node index, name): they ride with it and
    /// keep their rest local transforms.
    pub merged: Vec<(usize, String)>,
    /// The bone's rest pose relative to the body, in the body's frame
    /// (metres): translation…
    pub bone_offset_translation: [f64; 3],
    /// …and rotation `[x, y, z, w]`. Each frame `boneWorld = body · offset`
    /// (in creature space; map back with [`ModelTransform`]).
    pub bone_offset_rotation: [f64; 4],
    /// The bone's world scale in the file (rigid bodies carry none; restore it).
    pub bone_world_scale: [f64; 3],
}

/// The map from the file's world space to creature space:
/// `p_creature = rotation · (scale · p_file) + translation`.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelTransform {
    /// Unit factor (0.01 for a centimetre model).
    pub scale: f64,
    /// Rotation `[x, y, z, w]`: glTF's front (+z) to the creature's (+x).
    pub rotation: [f64; 4],
    /// Translation, metres (puts the root body's centre at the origin).
    pub translation: [f64; 3],
}

/// Figures about an import, for people and benchmarks.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ImportReport {
    /// Bones (skin joints, or mesh nodes of a rigid hierarchy).
    pub bones: usize,
    /// Bones that move at least one vertex.
    pub weighted_bones: usize,
    /// Creature parts (bodies).
    pub parts: usize,
    /// Creature joints.
    pub joints: usize,
    /// Of those, hinges.
    pub hinges: usize,
    /// Whether the rig was a skin (else a rigid mesh hierarchy).
    pub skinned: bool,
    /// Unit factor applied (1 = metres, 0.01 = centimetres).
    pub unit_scale: f64,
    /// Why that factor.
    pub scale_reason: String,
    /// Model size after scaling, metres (largest bounding-box side).
    pub size_m: f64,
    /// Thresholds finally used (weight share, length ratio).
    pub thresholds: (f64, f64),
    /// Total mass, kg.
    pub mass_kg: f64,
    /// Vertices considered.
    pub vertices: usize,
    /// Things a person should know (merged skins, raised thresholds, …).
    pub warnings: Vec<String>,
}

/// A finished import.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportResult {
    /// The creature file text (validates with `sim::CreatureDef::from_json`).
    pub creature_json: String,
    /// Per creature part, in file order: its bone and bind offsets.
    pub parts: Vec<PartSource>,
    /// File space → creature space.
    pub model_transform: ModelTransform,
    /// Figures and warnings.
    pub report: ImportReport,
}

/// Imports a rigged `.glb` / self-contained `.gltf` as a creature.
///
/// Never panics on input and never fetches anything: every problem is an
/// [`ImportError`] saying what is wrong.
pub fn import_gltf(bytes: &[u8], options: &ImportOptions) -> Result<ImportResult, ImportError> {
    check_options(options)?;
    let container = container::parse(bytes)?;
    let scene = scene::build(&container.root)?;
    let model = source::extract(&container, &scene)?;
    let doll = ragdoll::build(&model, options)?;
    Ok(emit::emit(&model, &doll, options, bytes))
}

/// 64-bit FNV-1a of `bytes`: the content hash of a model in the creature's
/// `source.hash` (and of the built-in files in share links, which call this
/// one). Not a security measure: it tells whether a model is the one a
/// creature was imported from.
pub fn content_hash(bytes: &[u8]) -> u64 {
    const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
    const PRIME: u64 = 0x0000_0100_0000_01b3;
    bytes
        .iter()
        .fold(OFFSET, |h, &b| (h ^ u64::from(b)).wrapping_mul(PRIME))
}

fn check_options(o: &ImportOptions) -> Result<(), ImportError> {
    let bad = |m: String| Err(ImportError::new(ErrorKind::BadOptions, m));
    if !(0.0..=0.5).contains(&o.min_weight_share) {
        return bad(format!(
            "min_weight_share {} must be within 0 to 0.5",
            o.min_weight_share
        ));
    }
    if !(0.0..=0.5).contains(&o.min_length_ratio) {
        return bad(format!(
            "min_length_ratio {} must be within 0 to 0.5",
            o.min_length_ratio
        ));
    }
    if !(10.0..=20_000.0).contains(&o.density_kg_m3) {
        return bad(format!(
            "density {} kg/m³ must be within 10 to 20000",
            o.density_kg_m3
        ));
    }
    if !(0.25..=4.0).contains(&o.limit_scale) {
        return bad(format!(
            "limit_scale {} must be within 0.25 to 4",
            o.limit_scale
        ));
    }
    if !(0.001..=1000.0).contains(&o.scale) {
        return bad(format!("scale {} must be within 0.001 to 1000", o.scale));
    }
    if o.file_name.is_empty()
        || o.file_name.len() > 256
        || o.file_name.chars().any(char::is_control)
    {
        return bad(format!(
            "file name '{}' must be 1 to 256 bytes without control characters",
            o.file_name.escape_debug()
        ));
    }
    if !(1..=64).contains(&o.max_parts) {
        return bad(format!(
            "max_parts {} must be within 1 to 64 (the creature limit)",
            o.max_parts
        ));
    }
    Ok(())
}
