//! Results as files other tools open: a recorded episode as a glTF 2.0
//! animation (`.glb`) that plays without the physics (Blender, game engines,
//! three.js), with keyframe reduction to a stated error.

mod gltf_animation;
mod keyframes;
mod part_meshes;
mod replay_export;

pub use gltf_animation::{
    export_animation, ExportOptions, ExportSummary, FPS_RANGE, MAX_POSITION_ERROR_M,
    MAX_ROTATION_ERROR_DEG,
};
pub use keyframes::{ExportError, POSE_FLOATS};
pub use replay_export::export_replay;
