//! File formats and their validation: creature and task files, their
//! `solved` section, the binary genome list, share links, the errors that name file,
//! field and line:column, and (natively) the built-in files embedded at build
//! time and reading files from a folder.
//!
//! Everything here checks one file on its own; what needs a creature and a
//! task together (joint names, slot names, the body plan's geometry) is
//! checked when `model` builds a `model::LoadedTask`. `bounds` and
//! `genome_list` stay modules: a namespace of limits and a codec's
//! `encode`/`decode`.

pub mod bounds;
#[cfg(not(target_arch = "wasm32"))]
mod builtin;
mod check;
mod creature;
mod driven_axes;
mod errors;
pub mod genome_list;
mod locate;
mod model_source;
mod names;
#[cfg(not(target_arch = "wasm32"))]
mod native;
mod share_link;
mod solved;
mod task;
mod variety;

#[cfg(not(target_arch = "wasm32"))]
pub(crate) use builtin::builtin_named;
#[cfg(not(target_arch = "wasm32"))]
pub use builtin::{builtin_creature, builtin_files, builtin_tasks, builtin_text};
pub use creature::{
    AxisAngles, AxisLimits, CreatureDef, JointDef, JointKind, MotorDef, PartDef, SelfCollision,
    ShapeDef, DEFAULT_LIMIT_DEG,
};
pub(crate) use errors::parse_json_bounded;
pub use errors::{Issue, LoadError, Source};
pub use model_source::{
    BoneDef, MergedBoneDef, ModelSourceDef, RigidTransformDef, MAX_BONE_NODE, MAX_MERGED_BONES,
    MAX_SOURCE_FILE_BYTES, MAX_SOURCE_NAME_BYTES, SCALE_RANGE, UNIT_QUATERNION_TOLERANCE,
};
#[cfg(not(target_arch = "wasm32"))]
pub(crate) use names::checked_name;
pub use names::{file_name_for, CREATURE_SUFFIX, TASK_SUFFIX};
#[cfg(not(target_arch = "wasm32"))]
pub use native::{read_bounded, read_bounded_to};
pub use share_link::{
    content_hash, FileRef, LinkError, ShareLink, LINK_VERSION, MAX_INFLATED_BYTES, MAX_LINK_CHARS,
};
pub use solved::{ConditionDef, FootMeasure, GaitMeasure, SolvedDef, MAX_FOOT_PARTS};
pub use task::{
    AngleScale, GroundDef, MotorMapping, SensorDef, StartDef, TaskDef, TaskGroup, WorldDef,
    WorldObjectDef,
};
pub use variety::{
    MapAxisDef, VarietyDef, MAX_MAP_AXES, MAX_MAP_BINS, MAX_MAP_CELLS, MIN_MAP_AXES,
};
