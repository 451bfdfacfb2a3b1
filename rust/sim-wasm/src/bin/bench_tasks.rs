//! `bench_tasks`: evolves every built-in task over several seeds and reports
//! how many generations each needs to be solved, and how fast it runs.
//!
//! `npm run bench:tasks` (= `cargo run --release -p sim-wasm --bin bench_tasks --`)
//! runs 5 seeds per task on 2 threads, each until the generation's champion
//! meets the task's solved criterion or a cap (the paper's generations where
//! the paper gives them, else 100). `--quick`: one seed, at most 20
//! generations, for development. Progress goes to stderr; a table, then as
//! the **last line** one JSON object:
//!
//! ```text
//! {"tasks":[{"task":"quadbot-stand","seeds":5,"solved":N,"generations_to_solve":[...],
//!   "paper_generations":null,"creature_steps_per_second_per_core":S,
//!   "wall_seconds_per_generation":W}, ...]}
//! ```
//!
//! `generations_to_solve` lists, per seed, the 0-based generation whose
//! champion first met the criterion (0 = the initial random population), or
//! `null` when the cap was reached. Steps per second per core = creature
//! physics steps of the whole benchmark / wall seconds / threads.

use clap::Parser;
use serde::Serialize;
use sim::cli::{load_task_arg, with_threads};
use sim::evolution::{Evolution, EvolutionTask};
use std::process::ExitCode;

/// The built-in tasks and the generations the paper needed (section 5).
const TASKS: [(&str, Option<u64>); 4] = [
    ("quadbot-stand", None),
    ("spiderbot-stand", Some(45)),
    ("humanoid-arm", Some(19)),
    ("spider-walk", Some(400)),
];
/// Cap for tasks without a paper figure.
const DEFAULT_CAP: u64 = 100;
/// Cap in `--quick` mode.
const QUICK_CAP: u64 = 20;

/// Evolves each task over several seeds: generations to solve, physics speed, time per generation.
#[derive(Debug, Parser)]
#[command(name = "bench_tasks")]
struct Args {
    /// One seed and at most 20 generations per task (development)
    #[arg(long)]
    quick: bool,
    /// Seeds per task, 1..N (default 5, --quick 1)
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=1000))]
    seeds: Option<u64>,
    /// Comma-separated task names or paths (default: the four built-in tasks)
    #[arg(long, value_name = "A,B")]
    tasks: Option<String>,
    /// Worker threads (default 2, both cores of the reference machine)
    #[arg(long, value_name = "T", default_value_t = 2,
          value_parser = clap::value_parser!(u64).range(1..=1024))]
    threads: u64,
    /// Generation cap for every task (default: the paper's, else 100; --quick 20)
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=1_000_000))]
    generations: Option<u64>,
}

/// One line of the final JSON.
#[derive(Serialize)]
struct TaskResult {
    task: String,
    seeds: u64,
    solved: usize,
    generations_to_solve: Vec<Option<u64>>,
    paper_generations: Option<u64>,
    creature_steps_per_second_per_core: f64,
    wall_seconds_per_generation: f64,
}

#[derive(Serialize)]
struct Output {
    tasks: Vec<TaskResult>,
}

fn run(args: &Args) -> Result<(), String> {
    let quick = args.quick;
    let seeds = args.seeds.unwrap_or(if quick { 1 } else { 5 });
    let threads = args.threads as usize;
    let cap_override = args.generations;
    let tasks: Vec<(String, Option<u64>)> = match &args.tasks {
        Some(list) => list
            .split(',')
            .filter(|s| !s.is_empty())
            .map(|name| {
                let paper = TASKS.iter().find(|(n, _)| *n == name).and_then(|t| t.1);
                (name.to_string(), paper)
            })
            .collect(),
        None => TASKS.iter().map(|(n, p)| (n.to_string(), *p)).collect(),
    };
    if tasks.is_empty() {
        return Err("`--tasks` lists no task".to_string());
    }
    let mut results = Vec::new();
    for (name, paper) in &tasks {
        let loaded = load_task_arg(name).map_err(|e| e.to_string())?;
        let task = EvolutionTask::new(loaded).map_err(|e| e.to_string())?;
        let mut cap = cap_override.unwrap_or(paper.unwrap_or(DEFAULT_CAP));
        if quick && cap_override.is_none() {
            cap = cap.min(QUICK_CAP);
        }
        let (mut steps, mut wall, mut generations) = (0u64, 0.0f64, 0u64);
        let mut solved_at = Vec::new();
        for seed in 1..=seeds {
            let mut evolution = Evolution::new(task.clone(), seed).map_err(|e| e.to_string())?;
            let mut solved = None;
            for g in 0..cap {
                let report = with_threads(threads, || evolution.step())?
                    .map_err(|e| format!("{name} seed {seed} generation {g}: {e}"))?;
                steps += report.creature_steps;
                wall += report.wall_seconds;
                generations += 1;
                if report.champion_solved {
                    solved = Some(report.neat.generation);
                    break;
                }
            }
            eprintln!(
                "{name} seed {seed}: {} ({} generations, {:.1} s so far)",
                solved.map_or_else(
                    || format!("not solved within {cap}"),
                    |g| format!("solved in generation {g}")
                ),
                evolution.history().len(),
                wall
            );
            solved_at.push(solved);
        }
        results.push(TaskResult {
            task: task.name().to_string(),
            seeds,
            solved: solved_at.iter().filter(|s| s.is_some()).count(),
            generations_to_solve: solved_at,
            paper_generations: *paper,
            creature_steps_per_second_per_core: if wall > 0.0 {
                (steps as f64 / wall / threads as f64).round()
            } else {
                0.0
            },
            wall_seconds_per_generation: if generations > 0 {
                (wall / generations as f64 * 1000.0).round() / 1000.0
            } else {
                0.0
            },
        });
    }
    println!(
        "{:<18} {:>6} {:>7} {:>22} {:>6} {:>12} {:>8}",
        "task", "seeds", "solved", "generations to solve", "paper", "steps/s/core", "s/gen"
    );
    for r in &results {
        let gens: Vec<String> = r
            .generations_to_solve
            .iter()
            .map(|g| g.map_or("-".to_string(), |g| g.to_string()))
            .collect();
        println!(
            "{:<18} {:>6} {:>7} {:>22} {:>6} {:>12} {:>8.3}",
            r.task,
            r.seeds,
            r.solved,
            gens.join(","),
            r.paper_generations
                .map_or("-".to_string(), |p| p.to_string()),
            r.creature_steps_per_second_per_core,
            r.wall_seconds_per_generation
        );
    }
    let json = serde_json::to_string(&Output { tasks: results }).map_err(|e| e.to_string())?;
    println!("{json}");
    Ok(())
}

fn main() -> ExitCode {
    match run(&Args::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bench_tasks: {e}");
            eprintln!("run `bench_tasks --help` for the flags");
            ExitCode::FAILURE
        }
    }
}
