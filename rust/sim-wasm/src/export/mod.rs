//! Results as files other tools open: a recorded episode as a glTF 2.0
//! animation (`.glb`) that plays without the physics (Blender, game engines,
//! three.js), with keyframe reduction to a stated error; for an imported
//! creature, its original model with one more clip that drives its bones;
//! either as the whole episode or a loop cut from it, its travel kept or
//! left out (in place).

mod clip_cut;
mod export_note;
mod export_options;
mod glb_parts;
mod gltf_animation;
mod keyframes;
mod part_meshes;
mod replay_export;
mod rig_clip;
mod rig_pose;

pub use clip_cut::{LoopCut, CLOSURE_DEG, CLOSURE_M};
pub use export_options::{
    ClipRecording, ClipSummary, ExportOptions, ExportSummary, FPS_RANGE, MAX_POSITION_ERROR_M,
    MAX_ROTATION_ERROR_DEG,
};
pub use gltf_animation::{export_animation, export_animations};
pub use keyframes::{ExportError, POSE_FLOATS};
pub use replay_export::{export_replay, export_replays};
pub use rig_clip::{export_rig_clip, model_hash, MAX_ABSORB_DEG};
