//! What an export is asked for and what it wrote: the options in the units
//! people type (rate, tolerances, loop, in place), the bounds they are
//! checked against, a recording to write, and the summary of each clip
//! written. Both writers (part shapes and the original rig) share them.

use super::clip_cut::LoopCut;
use super::keyframes::{refuse, ExportError, POSE_FLOATS};

/// How to write the clip.
#[derive(Debug, Clone, PartialEq)]
pub struct ExportOptions {
    /// Clip frame rate (frames per second); `None` keeps the physics rate.
    pub fps: Option<f64>,
    /// Largest position error a dropped key may leave (m); 0 keeps every key.
    pub max_position_error_m: f64,
    /// Largest rotation error a dropped key may leave (degrees); 0 keeps every key.
    pub max_rotation_error_deg: f64,
    /// Name of the clip, the root node and the scene.
    pub name: String,
    /// Cut a loop from the episode's steady part ([`super::clip_cut`]).
    pub loop_clip: bool,
    /// Leave the root's horizontal travel out (root motion for the engine).
    pub in_place: bool,
    /// On an original rig: how far (degrees) a bone may turn from its
    /// body's rotation to take up the joints' separations (its followed
    /// children's heads nearer their bodies); `None`: half the rotation
    /// tolerance, the other half going to keyframe reduction.
    pub absorb_deg: Option<f64>,
}

impl Default for ExportOptions {
    /// The physics rate, reduced to about 1 mm and 0.5 degrees (the issue's
    /// defaults; Unity's rotation tolerance is 0.5 degrees too).
    fn default() -> Self {
        ExportOptions {
            fps: None,
            max_position_error_m: 0.001,
            max_rotation_error_deg: 0.5,
            name: "creature".to_string(),
            loop_clip: false,
            in_place: false,
            absorb_deg: None,
        }
    }
}

/// Lowest and highest clip rate accepted (frames per second).
pub const FPS_RANGE: (f64, f64) = (1.0, 240.0);
/// Largest tolerances accepted (coarser ones make a clip that no longer shows the motion).
pub const MAX_POSITION_ERROR_M: f64 = 0.1;
/// See [`MAX_POSITION_ERROR_M`].
pub const MAX_ROTATION_ERROR_DEG: f64 = 10.0;

/// What the export wrote, for the UI and the benchmark.
#[derive(Debug, Clone, PartialEq)]
pub struct ExportSummary {
    /// The `.glb` bytes.
    pub glb: Vec<u8>,
    /// Its one clip.
    pub clip: ClipSummary,
}

/// One clip of a written file (a file of several clips, a variety pack,
/// has one each).
#[derive(Debug, Clone, PartialEq)]
pub struct ClipSummary {
    /// The clip's name.
    pub name: String,
    /// Clip length (s).
    pub duration_s: f64,
    /// Keys per channel before reduction.
    pub frames: usize,
    /// Keys written over all channels.
    pub keys_written: usize,
    /// Keys there would be without reduction (frames x channels).
    pub keys_sampled: usize,
    /// The loop the clip holds, when one was asked for.
    pub loop_cut: Option<LoopCut>,
    /// Whether the root's horizontal travel was left out.
    pub in_place: bool,
    /// Recording frame time (s): a loop's start and period in seconds.
    pub frame_s: f64,
}

/// One recording to write as a clip: `poses` holds `frames x parts x 7`
/// floats (frame 0 = the start), already cut as `options` ask.
#[derive(Debug, Clone, Copy)]
pub struct ClipRecording<'a> {
    /// The recorded (or cut) poses.
    pub poses: &'a [f32],
    /// The clip's name, rate and tolerances.
    pub options: &'a ExportOptions,
}

/// Refuses a recording or options no clip can be written from: no parts,
/// not whole frames, a frame time outside (0, 1] s, a rate or tolerances
/// out of range. Both writers (shapes and the original rig) check with it.
pub(super) fn check_recording(
    parts: usize,
    floats: usize,
    frame_seconds: f64,
    options: &ExportOptions,
) -> Result<(), ExportError> {
    if parts == 0 {
        return Err(refuse("the creature has no parts"));
    }
    let per_frame = parts * POSE_FLOATS;
    if floats < 2 * per_frame || floats % per_frame != 0 {
        return Err(refuse(format!(
            "the recording has {floats} floats, not a whole number (at least 2) of frames of {parts} parts x 7"
        )));
    }
    if !(frame_seconds.is_finite() && frame_seconds > 0.0 && frame_seconds <= 1.0) {
        return Err(refuse(format!(
            "the frame time must be between 0 and 1 s, got {frame_seconds}"
        )));
    }
    if let Some(fps) = options.fps {
        if !(FPS_RANGE.0..=FPS_RANGE.1).contains(&fps) {
            return Err(refuse(format!(
                "the frame rate must be between {} and {} frames per second, got {fps}",
                FPS_RANGE.0, FPS_RANGE.1
            )));
        }
    }
    if !(0.0..=MAX_POSITION_ERROR_M).contains(&options.max_position_error_m) {
        return Err(refuse(format!(
            "the position tolerance must be between 0 and {MAX_POSITION_ERROR_M} m, got {}",
            options.max_position_error_m
        )));
    }
    if !(0.0..=MAX_ROTATION_ERROR_DEG).contains(&options.max_rotation_error_deg) {
        return Err(refuse(format!(
            "the rotation tolerance must be between 0 and {MAX_ROTATION_ERROR_DEG} degrees, got {}",
            options.max_rotation_error_deg
        )));
    }
    Ok(())
}
