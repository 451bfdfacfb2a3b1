//! How still a creature stays when its motors hold the rest pose: the check
//! that an imported ragdoll does not blast itself apart on the first step
//! (no two bodies overlapping, motors strong enough for the load), and
//! whether it carries its own weight standing at rest ([`rest_sag`]).

use super::creature_world::Episode;
use super::episode_run::{run_episode_with, RunOptions};
use super::scripted::ConstantBrain;
use crate::files::{CreatureDef, TaskDef};
use crate::model::{
    body_figures, task_template_with, BodyPlan, LoadedTask, TemplateKind, TemplateOptions,
};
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

/// How a creature carries its own weight while every motor holds rest.
#[derive(Debug, Clone, PartialEq)]
pub struct RestSag {
    /// Largest angle any free joint axis reached away from rest, degrees.
    pub max_joint_error_deg: f64,
    /// The joint that gave most (index), if any moved.
    pub worst_joint: Option<usize>,
    /// How far the root's up axis turned from where it started, degrees.
    pub tilt_deg: f64,
}

/// Runs `task`'s creature (its world and start) for `seconds` with every
/// motor holding the rest pose and measures how far it gives: a built-in
/// creature stays within a degree (the quad bot 0.8°); an imported rig that
/// sags or teeters onto its head by tens of degrees cannot be asked to walk
/// (docs/tasks.md, *Imported rigs do not hold their rest pose*).
pub fn rest_sag(task: &LoadedTask, seconds: f32) -> RestSag {
    let frames = (seconds / task.dt()).round().max(1.0) as u32;
    let mut ep = Episode::new(task, 0);
    let mut brain = ConstantBrain::hold_rest(task);
    let mut inputs = vec![0.0; task.input_count()];
    let mut outputs = vec![0.5; task.output_count()];
    let up = |ep: &Episode| {
        ep.part_pose(0).map_or(rapier3d::math::Vector::Y, |p| {
            p.rotation * rapier3d::math::Vector::Y
        })
    };
    let start_up = up(&ep);
    let plan = task.body_plan();
    let rest: Vec<[f32; 3]> = plan.joints.iter().map(|j| j.rest).collect();
    let (mut worst, mut max) = (None, 0.0f32);
    for _ in 0..frames {
        ep.step_with(&mut brain, &mut inputs, &mut outputs);
        if ep.is_broken() {
            break;
        }
        let (e, j) = largest_joint_error(&ep, plan, &rest);
        if e > max {
            (max, worst) = (e, j);
        }
    }
    let cos = f64::from(start_up.dot(up(&ep))).clamp(-1.0, 1.0);
    RestSag {
        max_joint_error_deg: f64::from(max).to_degrees(),
        worst_joint: worst,
        tilt_deg: libm::acos(cos).to_degrees(),
    }
}

/// The largest difference (radians) between any free joint axis of `ep`
/// and `target` (radians per joint and axis), and the joint it is on.
pub fn largest_joint_error(
    ep: &Episode,
    plan: &BodyPlan,
    target: &[[f32; 3]],
) -> (f32, Option<usize>) {
    let (mut max, mut worst) = (0.0f32, None);
    for (j, (jp, t)) in plan.joints.iter().zip(target).enumerate() {
        let a = ep.joint_angles(j);
        for i in (0..3).filter(|&i| jp.free[i]) {
            let e = (a[i] - t[i]).abs();
            if e > max {
                (max, worst) = (e, Some(j));
            }
        }
    }
    (max, worst)
}

/// Joint give beyond which a creature standing at rest is said to sag, degrees.
pub const SAG_JOINT_DEG: f64 = 10.0;
/// Body tilt beyond which a creature on three or more legs is said to tip, degrees.
pub const SAG_TILT_DEG: f64 = 15.0;

/// A warning for the import when `task`'s creature (standing at its rest
/// pose, `legs` feet) does not carry its own weight over 3 s: a joint gives
/// more than [`SAG_JOINT_DEG`] or, on three or more legs, the body tips more
/// than [`SAG_TILT_DEG`]. A creature on fewer legs is warned of only when a
/// joint gives while the body stays upright: a biped cannot stand without
/// balancing, so its fall (and the bends of its landing) is not the rig's
/// fault. `None` when it stands.
pub fn rest_sag_warning(task: &LoadedTask, legs: usize) -> Option<String> {
    let sag = rest_sag(task, 3.0);
    let tipped = sag.tilt_deg > SAG_TILT_DEG;
    let gives = sag.max_joint_error_deg > SAG_JOINT_DEG;
    let sags = if legs >= 3 {
        gives || tipped
    } else {
        gives && !tipped // a fallen biped bends on impact: not the rig's fault
    };
    if !sags {
        return None;
    }
    let joint = sag
        .worst_joint
        .map_or("-", |j| task.creature().joints[j].name.as_str());
    Some(format!(
        "holding its rest pose for 3 s, joint '{joint}' gives {:.0}° and the body tips {:.0}°: the rig does not carry its own weight at rest, so stand up, walk and turn are unlikely to be learned on it (docs/tasks.md, \"Imported rigs do not hold their rest pose\")",
        sag.max_joint_error_deg, sag.tilt_deg
    ))
}

/// [`rest_sag_warning`] for an imported creature (the CLI `import` and the
/// page's `importGltf` both add it to the importer's warnings): its stand
/// template started upright at rest, with the feet chosen (`None`: detected).
/// `None` also when no such task can be made (the import's other checks say why).
pub fn imported_rest_warning(
    creature: &CreatureDef,
    plan: &BodyPlan,
    feet: Option<&[String]>,
) -> Option<String> {
    let figures = body_figures(creature, plan, feet).ok()?;
    let options = TemplateOptions {
        raise_part: None,
        feet: feet.map(<[String]>::to_vec),
        stand_tip_deg: None,
    };
    let stand = task_template_with(TemplateKind::Stand, creature, plan, &options).ok()?;
    let mut task = TaskDef::from_json(&stand.json, "stand.task.json").ok()?;
    task.start = Default::default();
    let loaded = LoadedTask::new(task, creature.clone()).ok()?;
    rest_sag_warning(&loaded, figures.legs())
}
