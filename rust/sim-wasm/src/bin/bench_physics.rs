//! Physics speed of every built-in creature: creature-steps per second on one core.
//!
//! Runs whole episodes of each built-in task with two scripted brains (`hold`:
//! motors hold the idle pose; `sine`: every output a full-range 1 Hz sine, so
//! legs swing and hit the ground) under the default engine settings and, with
//! `--all`, the alternatives measured in docs/creatures.md. Time is the thread's
//! CPU time where Linux provides it (`/proc/thread-self/schedstat`), so other
//! processes sharing the machine disturb the figures less; wall time otherwise.
//!
//! Run: `cargo run --release -p sim-wasm --bin bench_physics -- [--all] [--seconds S]
//! [--task NAME] [--dir FOLDER] [--settings ITERSxPGS]`

use clap::Parser;
use sim::episode::{run_episode, Brain};
use sim::episode::{ConstantBrain, SineBrain};
use sim::model::{JointBackend, LoadedTask, PhysicsSettings};
use sim::scoring::ValueTimesTime;
use std::path::PathBuf;
use std::time::Instant;

/// Builds a fresh scripted brain for each episode.
type MakeBrain = Box<dyn Fn() -> Box<dyn Brain>>;

/// CPU nanoseconds used by this thread, if the OS reports them.
fn thread_cpu_ns() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    text.split_whitespace().next()?.parse().ok()
}

/// Seconds spent in `f`: thread CPU time when available, else wall time.
fn timed(f: impl FnOnce()) -> (f64, &'static str) {
    let cpu0 = thread_cpu_ns();
    let t0 = Instant::now();
    f();
    let wall = t0.elapsed().as_secs_f64();
    match (cpu0, thread_cpu_ns()) {
        (Some(a), Some(b)) if b > a => ((b - a) as f64 * 1e-9, "cpu"),
        _ => (wall, "wall"),
    }
}

fn bench(
    task: &LoadedTask,
    make: &dyn Fn() -> Box<dyn Brain>,
    min_seconds: f64,
) -> (f64, f64, &'static str) {
    let slot = task
        .slot_index(&format!("{}.y", task.creature().parts[0].name))
        .unwrap_or(0);
    let mut steps = 0u64;
    let mut episodes = 0u64;
    let mut total = 0.0;
    let mut clock = "wall";
    while total < min_seconds {
        let mut brain = make();
        let mut scorer = ValueTimesTime::new(slot);
        let (secs, c) = timed(|| {
            let r = run_episode(task, brain.as_mut(), &mut scorer, episodes, false);
            steps += r.frames as u64;
        });
        clock = c;
        total += secs;
        episodes += 1;
    }
    let per_s = steps as f64 / total;
    let ms_per_episode = 1e3 * total / episodes as f64;
    (per_s, ms_per_episode, clock)
}

/// Physics speed of every built-in creature: creature-steps per second on one core.
#[derive(Debug, Parser)]
#[command(name = "bench_physics")]
struct Args {
    /// Also measure the alternative engine settings of docs/creatures.md
    #[arg(long)]
    all: bool,
    /// Seconds of episodes per measurement (at least)
    #[arg(long, value_name = "S", default_value_t = 1.5)]
    seconds: f64,
    /// Only this task
    #[arg(long, value_name = "NAME")]
    task: Option<String>,
    /// Folder of the task and creature files (default: the built-in ones, embedded)
    #[arg(long, value_name = "FOLDER")]
    dir: Option<PathBuf>,
    /// Solver and PGS iterations of the default settings, e.g. 4x1
    #[arg(long, value_name = "ITERSxPGS")]
    settings: Option<String>,
}

fn main() {
    let args = Args::parse();
    let all = args.all;
    let min_seconds = args.seconds;
    let dir = args.dir.clone();
    let only = args.task.clone();
    let mut default = PhysicsSettings::default();
    if let Some((i, p)) = args.settings.as_deref().and_then(|s| s.split_once('x')) {
        default.solver_iterations = i.parse().unwrap_or(default.solver_iterations);
        default.pgs_iterations = p.parse().unwrap_or(default.pgs_iterations);
    }
    let mut configs = vec![default];
    if all {
        for (joints, solver_iterations, pgs_iterations) in [
            (JointBackend::Impulse, 4, 1),
            (JointBackend::Impulse, 4, 2),
            (JointBackend::Impulse, 4, 4),
            (JointBackend::Impulse, 3, 4),
            (JointBackend::Impulse, 2, 8),
            (JointBackend::Impulse, 8, 1),
            (JointBackend::Multibody, 4, 1),
        ] {
            let s = PhysicsSettings {
                joints,
                solver_iterations,
                pgs_iterations,
            };
            if s != default {
                configs.push(s);
            }
        }
    }
    println!("| task | parts | joints | settings | brain | creature-steps/s (1 core) | ms per episode | frames | clock |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for name in [
        "quadbot-stand",
        "spiderbot-stand",
        "spider-walk",
        "humanoid-arm",
    ] {
        if only.as_deref().is_some_and(|o| o != name) {
            continue;
        }
        let loaded = match &dir {
            Some(dir) => sim::model::load_task(dir, name),
            None => sim::model::load_builtin_task(name),
        };
        let base = match loaded {
            Ok(t) => t,
            Err(e) => {
                eprintln!("{e}");
                continue;
            }
        };
        for s in &configs {
            let task = base.with_settings(*s);
            let hold = ConstantBrain::hold_rest(&task);
            let t2 = task.clone();
            let brains: [(&str, MakeBrain); 2] = [
                (
                    "hold",
                    Box::new(move || Box::new(hold.clone()) as Box<dyn Brain>),
                ),
                (
                    "sine",
                    Box::new(move || Box::new(SineBrain::new(&t2, 0.5, 1.0)) as Box<dyn Brain>),
                ),
            ];
            for (label, make) in brains.iter() {
                let (per_s, ms, clock) = bench(&task, make.as_ref(), min_seconds);
                println!(
                    "| {name} | {} | {} | {:?} {}×{}{} | {label} | {per_s:.0} | {ms:.1} | {} | {clock} |",
                    task.creature().parts.len(),
                    task.creature().joints.len(),
                    s.joints,
                    s.solver_iterations,
                    s.pgs_iterations,
                    if *s == default { " (default)" } else { "" },
                    task.frames()
                );
            }
        }
    }
}
