//! Measures Rapier impulse joints against multibody joints on the built-in creatures.
//!
//! For each creature, joint formulation and solver iteration count it runs
//! three 10 s scenarios with scripted brains and reports stability and speed:
//! - `hold`: motors hold the idle pose (the pose should not drift or jitter);
//! - `pose`: motors move to a new pose and hold it (bots stand up, the
//!   humanoid raises its right arm, the spider crouches);
//! - `sine`: every output follows a full-range 1 Hz sine (stress).
//!
//! Columns: `broken` (explosion detected), `drift` (horizontal root travel, m),
//! `err°` (largest joint angle error from the target over the last 5 s, deg),
//! `jitter` (mean part speed over the last 5 s, m/s; 0 = perfectly still),
//! `steps/s` (creature-steps per second on one core).
//!
//! Run: `cargo run --release -p sim-wasm --bin joint_choice` (the built-in
//! creatures), or `-- --task FILE.task.json` (repeatable) for any task's
//! creature, e.g. an imported model's template: does its rest pose hold?

use clap::Parser;
use sim::episode::{largest_joint_error, ConstantBrain, SineBrain};
use sim::episode::{Brain, Episode};
use sim::model::{JointBackend, LoadedTask, PhysicsSettings};
use std::time::Instant;

const SECONDS: f32 = 10.0;

/// The built-in tasks measured without `--task`.
const DEFAULT_TASKS: [&str; 4] = [
    "quadbot-stand",
    "spiderbot-stand",
    "spider-walk",
    "humanoid-arm",
];

/// (joint formulation, solver iterations, PGS iterations) to compare.
const CONFIGS: [(JointBackend, usize, usize); 7] = [
    (JointBackend::Impulse, 4, 1),
    (JointBackend::Impulse, 4, 2),
    (JointBackend::Impulse, 4, 4),
    (JointBackend::Impulse, 3, 4),
    (JointBackend::Impulse, 2, 8),
    (JointBackend::Impulse, 8, 1),
    (JointBackend::Multibody, 4, 1),
];

/// A named scenario: its brain and the joint angles it should hold (if any).
type Scenario = (&'static str, Box<dyn Scripted>, Option<Vec<[f32; 3]>>);

/// A scripted brain that can be restarted for a repeated run.
trait Scripted: Brain {
    fn clone_box(&self) -> Box<dyn Brain>;
}
impl<T: Brain + Clone + 'static> Scripted for T {
    fn clone_box(&self) -> Box<dyn Brain> {
        Box::new(self.clone())
    }
}

struct Stats {
    broken: bool,
    drift: f32,
    err_deg: f32,
    /// The joint with the largest angle error.
    worst: Option<usize>,
    jitter: f32,
    steps_per_s: f64,
    root_y: f32,
    up_y: f32,
}

fn run(task: &LoadedTask, brain: &mut dyn Brain, target: Option<&[[f32; 3]]>) -> Stats {
    let frames = (SECONDS / task.dt()).round() as u32;
    let mut ep = Episode::new(task, 0);
    let mut inputs = vec![0.0; task.input_count()];
    let mut outputs = vec![0.5; task.output_count()];
    let start = ep.part_pose(0).map(|p| p.translation).unwrap_or_default();
    let plan = task.body_plan();
    let parts = plan.parts.len();
    let (mut err, mut speed_sum, mut speed_n) = (0.0f32, 0.0f64, 0u64);
    let mut worst = None;
    let t0 = Instant::now();
    for f in 0..frames {
        ep.step_with(brain, &mut inputs, &mut outputs);
        if ep.is_broken() {
            break;
        }
        if f >= frames / 2 {
            if let Some(target) = target {
                let (e, j) = largest_joint_error(&ep, plan, target);
                if e > err {
                    (err, worst) = (e, j);
                }
            }
            for i in 0..parts {
                speed_sum += ep.part_velocity(i).map_or(0.0, |v| v.length()) as f64;
                speed_n += 1;
            }
        }
    }
    let elapsed = t0.elapsed().as_secs_f64();
    let end_pose = ep.part_pose(0);
    let end = end_pose.map(|p| p.translation).unwrap_or_default();
    let up_y = end_pose.map_or(1.0, |p| (p.rotation * rapier3d::math::Vector::Y).y);
    Stats {
        broken: ep.is_broken(),
        drift: ((end.x - start.x).powi(2) + (end.z - start.z).powi(2)).sqrt(),
        err_deg: err.to_degrees(),
        worst,
        jitter: (speed_sum / speed_n.max(1) as f64) as f32,
        steps_per_s: ep.frame() as f64 / elapsed,
        root_y: end.y,
        up_y,
    }
}

/// The `pose` scenario's target angles per task.
fn pose_target(name: &str, task: &LoadedTask) -> Vec<[f32; 3]> {
    let plan = task.body_plan();
    let mut t: Vec<[f32; 3]> = plan.joints.iter().map(|j| j.rest).collect();
    match name {
        "humanoid-arm" => {
            if let Some(j) = task.creature().joint_index("shoulder_r") {
                t[j] = [-150f32.to_radians(), 0.0, 0.0];
            }
        }
        _ => t.iter_mut().for_each(|a| *a = [0.0; 3]),
    }
    t
}

/// Measures Rapier impulse joints against multibody joints on the built-in creatures.
#[derive(Debug, Parser)]
#[command(name = "joint_choice")]
struct Args {
    /// A built-in task name or a .task.json path whose creature to measure
    /// (repeatable; default: quadbot-stand, spiderbot-stand, spider-walk, humanoid-arm)
    #[arg(long, value_name = "NAME|PATH")]
    task: Vec<String>,
}

fn main() {
    let args = Args::parse();
    let tasks = if args.task.is_empty() {
        DEFAULT_TASKS.iter().map(|t| t.to_string()).collect()
    } else {
        args.task
    };
    println!("| task | joints | iters×pgs | scenario | broken | drift m | err° (worst joint) | jitter m/s | root y m | root up_y | steps/s |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for name in &tasks {
        let name = name.as_str();
        let base = match sim::model::load_task_arg(name) {
            Ok(t) => t,
            Err(e) => {
                eprintln!("{e}");
                continue;
            }
        };
        for (joints, iters, pgs) in CONFIGS {
            {
                let task = base.with_settings(PhysicsSettings {
                    joints,
                    solver_iterations: iters,
                    pgs_iterations: pgs,
                });
                // Scenarios use all joints as the target reference; uncontrolled ones hold rest.
                let rest: Vec<[f32; 3]> = task.body_plan().joints.iter().map(|j| j.rest).collect();
                let mut pose = pose_target(name, &task);
                let controlled = task.controlled_joints().to_vec();
                for (j, a) in pose.iter_mut().enumerate() {
                    if !controlled.contains(&j) {
                        *a = rest[j];
                    }
                }
                let scenarios: [Scenario; 3] = [
                    (
                        "hold",
                        Box::new(ConstantBrain::hold_rest(&task)),
                        Some(rest.clone()),
                    ),
                    (
                        "pose",
                        Box::new(ConstantBrain::pose(&task, &pose)),
                        Some(pose.clone()),
                    ),
                    ("sine", Box::new(SineBrain::new(&task, 0.5, 1.0)), None),
                ];
                for (label, brain, target) in scenarios {
                    // Best of two runs: the machine is shared, the minimum is the least disturbed.
                    let mut s = run(&task, brain.clone_box().as_mut(), target.as_deref());
                    let again = run(&task, brain.clone_box().as_mut(), target.as_deref());
                    s.steps_per_s = s.steps_per_s.max(again.steps_per_s);
                    println!(
                        "| {name} | {joints:?} | {iters}×{pgs} | {label} | {} | {:.3} | {} | {:.4} | {:.3} | {:.2} | {:.0} |",
                        if s.broken { "YES" } else { "no" },
                        s.drift,
                        match (&target, s.worst) {
                            (Some(_), Some(j)) => format!("{:.1} ({})", s.err_deg, task.creature().joints[j].name),
                            (Some(_), None) => format!("{:.1}", s.err_deg),
                            (None, _) => "-".to_string(),
                        },
                        s.jitter,
                        s.root_y,
                        s.up_y,
                        s.steps_per_s
                    );
                }
            }
        }
    }
}
