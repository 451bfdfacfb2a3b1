//! `bench_variety`: quality-diversity maps against the archive a plain NEAT
//! run fills as a by-product, at the same number of evaluations.
//!
//! `npm run bench:variety` (= `cargo run --release -p sim-wasm --bin
//! bench_variety --`) runs, per task and seed, a map run (`sim::variety`,
//! the task's grid) for a budget of `--generations` × the task's population
//! evaluations, and a NEAT run of `--generations` generations whose every
//! evaluated genome is offered to an archive over the same grid. Defaults:
//! quadbot-walk and spiderbot-walk, 5 seeds, 100 generations, 2 threads
//! (`--tasks a,b` also takes `.task.json` paths, e.g. an imported model's
//! walk template). Progress goes to stderr; a table, then as the **last
//! line** one JSON object:
//!
//! ```text
//! {"budget":"…","tasks":[{"task","seeds","evaluations","qd":{"coverage","qd_score",
//!   "solved_cells","distinct_solved"},"neat_byproduct":{…},"qd_per_seed":[…],
//!   "neat_byproduct_per_seed":[…],"archive_hashes":[…],"wall_seconds"}]}
//! ```
//!
//! Figures are means over the seeds; `archive_hashes` are the map files'
//! content hashes per seed (a WASM or Ray run of the same seed must give
//! the same); `wall_seconds` is the map runs' mean wall time per seed.

use clap::Parser;
use serde::Serialize;
use sim::evolution::with_threads;
use sim::evolution::EvolutionTask;
use sim::model::load_task_arg;
use sim::variety::{byproduct_archive, IterationEntry, MapFigures, MapFile, MapRun, MapSpec};
use std::process::ExitCode;
use std::time::Instant;

/// Compares quality-diversity maps with NEAT's by-product archive.
#[derive(Debug, Parser)]
#[command(name = "bench_variety")]
struct Args {
    /// Tasks, comma-separated: built-in names or .task.json paths
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "quadbot-walk,spiderbot-walk"
    )]
    tasks: Vec<String>,
    /// Seeds 1..=N per task
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u64).range(1..=1000))]
    seeds: u64,
    /// Budget: this many NEAT generations, i.e. generations × population evaluations per mode
    #[arg(long, default_value_t = 100, value_parser = clap::value_parser!(u64).range(1..=100_000))]
    generations: u64,
    /// Worker threads; results do not depend on it
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u64).range(1..=1024))]
    threads: u64,
}

#[derive(Debug, Serialize)]
struct TaskResult {
    task: String,
    seeds: u64,
    evaluations: u64,
    qd: Mean,
    neat_byproduct: Mean,
    qd_per_seed: Vec<MapFigures>,
    neat_byproduct_per_seed: Vec<MapFigures>,
    archive_hashes: Vec<String>,
    wall_seconds: f64,
}

/// Figures averaged over seeds.
#[derive(Debug, Serialize)]
struct Mean {
    coverage: f64,
    qd_score: f64,
    solved_cells: f64,
    distinct_solved: f64,
}

fn mean(figures: &[MapFigures]) -> Mean {
    let n = figures.len().max(1) as f64;
    let sum = |f: &dyn Fn(&MapFigures) -> f64| figures.iter().map(f).sum::<f64>() / n;
    Mean {
        coverage: sum(&|f| f.coverage),
        qd_score: sum(&|f| f.qd_score),
        solved_cells: sum(&|f| f.solved_cells as f64),
        distinct_solved: sum(&|f| f.distinct_solved as f64),
    }
}

fn bench_task(name: &str, args: &Args) -> Result<TaskResult, String> {
    let loaded = load_task_arg(name).map_err(|e| e.to_string())?;
    let spec = MapSpec::for_task(&loaded).map_err(|e| e.to_string())?;
    let task = EvolutionTask::new(loaded).map_err(|e| e.to_string())?;
    let cfg = task.neat_config().clone();
    let budget = args.generations * cfg.population_size as u64;
    let (mut qd, mut base, mut hashes, mut wall) = (Vec::new(), Vec::new(), Vec::new(), 0.0);
    for seed in 1..=args.seeds {
        let t0 = Instant::now();
        let mut map = MapRun::new(task.clone(), spec.clone(), cfg.clone(), seed)
            .map_err(|e| e.to_string())?;
        let mut history: Vec<IterationEntry> = Vec::new();
        while map.evaluations() < budget {
            let report = map.step().map_err(|e| e.to_string())?;
            history.push((&report).into());
        }
        wall += t0.elapsed().as_secs_f64();
        let text = MapFile::of(&map, &history).to_json();
        hashes.push(format!("{:016x}", sim::files::content_hash(&text)));
        let (archive, floor) = byproduct_archive(
            task.clone(),
            spec.clone(),
            cfg.clone(),
            seed,
            args.generations,
        )
        .map_err(|e| e.to_string())?;
        let (q, b) = (map.figures(), archive.figures(floor));
        eprintln!(
            "{name} seed {seed}: map {} solved cells, {} distinct, coverage {:.0}% | NEAT by-product {} solved, {} distinct, coverage {:.0}%",
            q.solved_cells,
            q.distinct_solved,
            100.0 * q.coverage,
            b.solved_cells,
            b.distinct_solved,
            100.0 * b.coverage
        );
        qd.push(q);
        base.push(b);
    }
    Ok(TaskResult {
        task: task.name().to_string(),
        seeds: args.seeds,
        evaluations: budget,
        qd: mean(&qd),
        neat_byproduct: mean(&base),
        qd_per_seed: qd,
        neat_byproduct_per_seed: base,
        archive_hashes: hashes,
        wall_seconds: wall / args.seeds as f64,
    })
}

fn run(args: &Args) -> Result<(), String> {
    let mut results = Vec::new();
    for name in &args.tasks {
        results.push(bench_task(name, args)?);
    }
    println!(
        "{:<22} {:>7} | {:>8} {:>8} {:>8} {:>9} | {:>8} {:>8} {:>8} {:>9} | ratio",
        "task",
        "evals",
        "coverage",
        "qd",
        "solved",
        "distinct",
        "coverage",
        "qd",
        "solved",
        "distinct"
    );
    for r in &results {
        let ratio = if r.neat_byproduct.solved_cells > 0.0 {
            format!("{:.1}x", r.qd.solved_cells / r.neat_byproduct.solved_cells)
        } else {
            "-".into()
        };
        println!(
            "{:<22} {:>7} | {:>7.1}% {:>8.1} {:>8.1} {:>9.1} | {:>7.1}% {:>8.1} {:>8.1} {:>9.1} | {ratio}",
            r.task,
            r.evaluations,
            100.0 * r.qd.coverage,
            r.qd.qd_score,
            r.qd.solved_cells,
            r.qd.distinct_solved,
            100.0 * r.neat_byproduct.coverage,
            r.neat_byproduct.qd_score,
            r.neat_byproduct.solved_cells,
            r.neat_byproduct.distinct_solved
        );
    }
    let json = serde_json::json!({
        "budget": format!("{} generations x the task's population, per mode and seed", args.generations),
        "distinct_distance": sim::variety::DISTINCT_DISTANCE,
        "tasks": results,
    });
    println!("{json}");
    Ok(())
}

fn main() -> ExitCode {
    let args = Args::parse();
    match with_threads(args.threads as usize, || run(&args)) {
        Ok(Ok(())) => ExitCode::SUCCESS,
        Ok(Err(e)) | Err(e) => {
            eprintln!("bench_variety: {e}");
            ExitCode::FAILURE
        }
    }
}
