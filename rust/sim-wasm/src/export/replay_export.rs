//! A champion's recorded episode as a `.glb`, the one entry point the page
//! (`SimEnvironment.exportAnimation`, `SharedCreature.exportAnimation`) and
//! the `export` command share: the task gives the part shapes, the physics
//! step and the clip's name; the options come in the units people type.
//! A loop or an in-place clip is cut from the recording first
//! ([`super::clip_cut`]), as the rig writer cuts it.

use super::clip_cut::{root_part, shape_recording};
use super::export_options::{
    check_recording, ClipRecording, ClipSummary, ExportOptions, ExportSummary,
};
use super::gltf_animation::export_animations;
use super::keyframes::{refuse, ExportError};
use crate::evolution::EvolutionTask;

impl ExportOptions {
    /// Options as the page and the CLI take them: `fps` `None` keeps the
    /// physics rate; errors in millimetres and degrees (0 keeps every key);
    /// a blank `name` becomes "creature"; the whole episode, its travel kept
    /// (set `loop_clip` and `in_place` after).
    pub fn from_units(fps: Option<f64>, max_error_mm: f64, max_error_deg: f64, name: &str) -> Self {
        ExportOptions {
            fps,
            max_position_error_m: max_error_mm / 1000.0,
            max_rotation_error_deg: max_error_deg,
            name: if name.trim().is_empty() {
                "creature".to_string()
            } else {
                name.to_string()
            },
            loop_clip: false,
            in_place: false,
            absorb_deg: None,
        }
    }
}

/// The `.glb` of `poses` (a recorded episode on `task`: frames × parts × 7
/// floats, frame 0 the start), one node per part and one animation clip.
pub fn export_replay(
    task: &EvolutionTask,
    poses: &[f32],
    options: &ExportOptions,
) -> Result<ExportSummary, ExportError> {
    let (glb, mut clips) = export_replays(task, &[(poses, options)], &options.name)?;
    let clip = clips.pop().ok_or_else(|| refuse("no clip was written"))?;
    Ok(ExportSummary { glb, clip })
}

/// Several recorded episodes on `task` as one `.glb` (a variety pack):
/// one node per part, one clip per recording, each cut as its options ask
/// (a loop, in place); `name` names the root node and the scene.
pub fn export_replays(
    task: &EvolutionTask,
    recordings: &[(&[f32], &ExportOptions)],
    name: &str,
) -> Result<(Vec<u8>, Vec<ClipSummary>), ExportError> {
    let loaded = task.loaded();
    let parts = loaded.part_shapes();
    let dt = f64::from(loaded.dt());
    let root = root_part(loaded.creature());
    let mut shaped = Vec::with_capacity(recordings.len());
    for (poses, options) in recordings {
        check_recording(parts.len(), poses.len(), dt, options)?;
        shaped.push(shape_recording(
            poses,
            parts.len(),
            root,
            dt,
            (options.loop_clip, options.in_place),
        )?);
    }
    let clips: Vec<ClipRecording<'_>> = shaped
        .iter()
        .zip(recordings)
        .map(|((poses, _), (_, options))| ClipRecording { poses, options })
        .collect();
    let (glb, mut summaries) = export_animations(&parts, &clips, dt, name)?;
    for (s, ((_, cut), (_, options))) in summaries.iter_mut().zip(shaped.iter().zip(recordings)) {
        s.loop_cut = *cut;
        s.in_place = options.in_place;
    }
    Ok((glb, summaries))
}
