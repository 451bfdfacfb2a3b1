//! Scripted brains: fixed controllers for physics tests, benchmarks and demos.
//!
//! They stand in for NEAT networks where a known, repeatable motion is needed:
//! holding a pose, moving to a pose (e.g. standing up), or sine-wave flailing
//! to stress the solver.

use super::brain::Brain;
use crate::files::MotorMapping;
use crate::model::LoadedTask;

/// The output vector that makes the controlled joints target `angles`
/// (radians per joint, creature order) at zero velocity — the inverse of
/// `motors::targets`. Angles outside the limits are clamped.
pub fn outputs_for_pose(task: &LoadedTask, angles: &[[f32; 3]]) -> Vec<f32> {
    let mut out = vec![0.5f32; task.output_count()];
    let plan = task.body_plan();
    for (k, &j) in task.controlled_joints().iter().enumerate() {
        let base = task.output_offset(k).unwrap_or(0);
        let jp = &plan.joints[j];
        let driven = task.driven_axes(k);
        let mut slot = 0;
        for i in 0..3 {
            if !driven[i] {
                continue;
            }
            let [lo, hi] = jp.limits[i];
            let a = angles.get(j).map_or(0.0, |a| a[i]);
            let u = if hi > lo {
                ((a - lo) / (hi - lo)).clamp(0.0, 1.0)
            } else {
                0.5
            };
            let idx = match task.task().motor_mapping {
                MotorMapping::Paper => base + i,
                MotorMapping::Compact => {
                    let idx = base + 2 * slot;
                    slot += 1;
                    idx
                }
            };
            if let Some(o) = out.get_mut(idx) {
                *o = u;
            }
        }
    }
    out
}

/// Always returns the same outputs.
#[derive(Debug, Clone)]
pub struct ConstantBrain {
    /// The outputs returned every frame.
    pub outputs: Vec<f32>,
}

impl ConstantBrain {
    /// Holds the rest pose: what uncontrolled joints do anyway.
    pub fn hold_rest(task: &LoadedTask) -> Self {
        let rest: Vec<[f32; 3]> = task.body_plan().joints.iter().map(|j| j.rest).collect();
        ConstantBrain {
            outputs: outputs_for_pose(task, &rest),
        }
    }
    /// Targets the given joint angles (radians per joint).
    pub fn pose(task: &LoadedTask, angles: &[[f32; 3]]) -> Self {
        ConstantBrain {
            outputs: outputs_for_pose(task, angles),
        }
    }
}

impl Brain for ConstantBrain {
    fn activate(&mut self, _inputs: &[f32], outputs: &mut [f32]) {
        for (o, v) in outputs.iter_mut().zip(&self.outputs) {
            *o = *v;
        }
    }
}

/// Alternates between two output vectors: `first` for the first half of
/// every period, `second` for the rest (a known step pattern for gait tests).
#[derive(Debug, Clone)]
pub struct SquareBrain {
    /// Outputs of the first half period.
    pub first: Vec<f32>,
    /// Outputs of the second half period.
    pub second: Vec<f32>,
    /// Frames per period (at least 2).
    pub period_frames: u32,
    frame: u32,
}

impl SquareBrain {
    /// Switches every `period_frames / 2` frames, starting with `first`.
    pub fn new(first: Vec<f32>, second: Vec<f32>, period_frames: u32) -> Self {
        SquareBrain {
            first,
            second,
            period_frames: period_frames.max(2),
            frame: 0,
        }
    }
}

impl Brain for SquareBrain {
    fn activate(&mut self, _inputs: &[f32], outputs: &mut [f32]) {
        let phase = self.frame % self.period_frames;
        let src = if phase < self.period_frames / 2 {
            &self.first
        } else {
            &self.second
        };
        for (o, v) in outputs.iter_mut().zip(src) {
            *o = *v;
        }
        self.frame += 1;
    }
}

/// Output `i` is `0.5 + amplitude · sin(2π · frequency · t + i)`, t counted in frames.
#[derive(Debug, Clone)]
pub struct SineBrain {
    /// Amplitude around 0.5 (0.5 sweeps the full range).
    pub amplitude: f32,
    /// Frequency in Hz.
    pub frequency_hz: f32,
    /// Physics step in seconds.
    pub dt_s: f32,
    frame: u32,
}

impl SineBrain {
    /// A sine brain for a task (uses its dt).
    pub fn new(task: &LoadedTask, amplitude: f32, frequency_hz: f32) -> Self {
        SineBrain {
            amplitude,
            frequency_hz,
            dt_s: task.dt(),
            frame: 0,
        }
    }
}

impl Brain for SineBrain {
    fn activate(&mut self, _inputs: &[f32], outputs: &mut [f32]) {
        let t = self.frame as f32 * self.dt_s;
        let w = 2.0 * core::f32::consts::PI * self.frequency_hz;
        for (i, o) in outputs.iter_mut().enumerate() {
            *o = 0.5 + self.amplitude * libm::sinf(w * t + i as f32);
        }
        self.frame += 1;
    }
}
