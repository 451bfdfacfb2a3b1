//! How still a creature stays when its motors hold the rest pose: the check
//! that an imported ragdoll does not blast itself apart on the first step
//! (no two bodies overlapping, motors strong enough for the load).

use super::episode_run::{run_episode_with, RunOptions};
use super::scripted::ConstantBrain;
use crate::model::LoadedTask;
use crate::scoring::Scorer;

/// What holding rest for one episode of `task` showed.
#[derive(Debug, Clone, PartialEq)]
pub struct RestHold {
    /// Fastest any body moved between two frames, m/s.
    pub max_speed_m_s: f64,
    /// Frames stepped.
    pub frames: u32,
    /// Why the physics was judged broken, if it was.
    pub broken: Option<String>,
}

/// A scorer that scores nothing: only the motion matters here.
struct Unscored;

impl Scorer for Unscored {
    fn step(&mut self, _current: &[f64], _last: &[f64]) -> bool {
        false
    }
    fn fitness(&self) -> f64 {
        0.0
    }
}

/// Runs one episode of `task` (its length and start) with every motor
/// holding the rest angles, and measures the fastest body.
pub fn hold_rest(task: &LoadedTask, seed: u64) -> RestHold {
    let mut brain = ConstantBrain::hold_rest(task);
    let opts = RunOptions {
        record_poses: true,
        record_activations: false,
    };
    let r = run_episode_with(task, &mut brain, &mut Unscored, seed, opts);
    let parts = task.body_plan().parts.len();
    let stride = parts * 7;
    let dt = f64::from(task.dt());
    let mut max = 0.0f64;
    let recorded = r.poses.len().checked_div(stride).unwrap_or(0);
    for f in 1..recorded {
        for p in 0..parts {
            let (a, b) = ((f - 1) * stride + p * 7, f * stride + p * 7);
            let d: f64 = (0..3)
                .map(|i| f64::from(r.poses[b + i] - r.poses[a + i]).powi(2))
                .sum::<f64>()
                .sqrt();
            max = max.max(d / dt);
        }
    }
    RestHold {
        max_speed_m_s: max,
        frames: r.frames,
        broken: r.broken_reason.or_else(|| r.broken.then(String::new)),
    }
}
