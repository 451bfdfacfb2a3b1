//! `evolve`: runs NEAT on a task headless and writes the run to a JSON file.
//!
//! `npm run evolve -- --task quadbot-stand --generations 60 --seed 1`
//! (= `cargo run --release -p sim-wasm --bin evolve -- ...`). Prints one line
//! of statistics per generation on stdout, a progress bar on stderr (when it
//! is a terminal), and at the end the species, their champions' behaviour
//! descriptors and the distances between them. The run file
//! (`runs/<task>-seed<seed>.run.json` unless `--out`) holds the task, config,
//! seed, champion genome, per-generation statistics and species champions
//! (`sim::evolution::RunFile`). Results do not depend on `--threads`.

use clap::Parser;
use sim::cli::{
    generation_line, load_task_arg, progress_bar, variety_summary, with_threads, MappingArg,
};
use sim::evolution::{Continuation, Evolution, EvolutionTask, RunFile};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

/// Evolves a creature controller with NEAT on a task, headless, and saves the run.
#[derive(Debug, Parser)]
#[command(name = "evolve")]
struct Args {
    /// Built-in task name (quadbot-stand, spiderbot-stand, spider-walk, humanoid-arm) or a .task.json path
    #[arg(long, value_name = "NAME|PATH")]
    task: String,
    /// Generations to run at most
    #[arg(long, value_name = "N", default_value_t = 60,
          value_parser = clap::value_parser!(u64).range(1..=1_000_000))]
    generations: u64,
    /// Run seed, a whole number
    #[arg(long, value_name = "S", default_value_t = 1)]
    seed: u64,
    /// Worker threads (default: all cores); results do not depend on it
    #[arg(long, value_name = "T", value_parser = clap::value_parser!(u64).range(1..=1024))]
    threads: Option<u64>,
    #[arg(
        long,
        value_name = "FILE",
        help = "Run file to write (default runs/<task>-seed<seed>.run.json)"
    )]
    out: Option<PathBuf>,
    /// Stop at the first generation whose champion meets the task's solved criterion
    #[arg(long)]
    until_solved: bool,
    /// Motor mapping: paper = 6 outputs per joint (eq. 1), compact = 2 per DOF (default: the task's)
    #[arg(long, value_enum)]
    mapping: Option<MappingArg>,
}

fn run(args: &Args) -> Result<(), String> {
    let seed = args.seed;
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get()) as u64;
    let threads = args.threads.unwrap_or(cores) as usize;
    let generations = args.generations;
    let loaded = load_task_arg(&args.task).map_err(|e| e.to_string())?;
    let mut task = EvolutionTask::new(loaded).map_err(|e| match e {
        sim::evolution::TaskError::Evaluator(ev) => ev.render(),
        other => other.to_string(),
    })?;
    if let Some(mapping) = args.mapping {
        task = task
            .with_mapping(mapping.into())
            .map_err(|e| e.to_string())?;
    }
    let out = args.out.clone().unwrap_or_else(|| {
        PathBuf::from("runs").join(format!("{}-seed{seed}.run.json", task.name()))
    });
    let loaded = task.loaded();
    println!(
        "task {} ({}): {} inputs, {} outputs, population {}, {} frames per episode, mapping {:?}, seed {seed}, {threads} thread(s)",
        task.name(),
        loaded.creature().name,
        loaded.input_count(),
        loaded.output_count(),
        task.neat_config().population_size,
        loaded.frames(),
        loaded.task().motor_mapping,
    );
    println!("solved when: {}", loaded.task().solved.description);
    let mut evolution = Evolution::new(task, seed).map_err(|e| e.to_string())?;
    let started = Instant::now();
    let bar = progress_bar(generations);
    bar.set_message("evaluating generation 0");
    for g in 0..generations {
        let report = with_threads(threads, || evolution.step())?
            .map_err(|e| format!("generation {g}: {e}"))?;
        bar.suspend(|| println!("{}", generation_line(&report)));
        bar.set_position(g + 1);
        bar.set_message(format!(
            "best {:.3}, {} species",
            report.neat.best_fitness, report.neat.species_count
        ));
        if args.until_solved && report.champion_solved {
            break;
        }
    }
    bar.finish_and_clear();
    let wall = started.elapsed().as_secs_f64();
    match evolution.first_solved() {
        Some(f) => println!(
            "solved in generation {} (after {} generations evaluated, {wall:.1} s)",
            f.generation,
            evolution.history().len()
        ),
        None => println!(
            "not solved in {} generations ({wall:.1} s)",
            evolution.history().len()
        ),
    }
    if let Some(report) = champion_report(&evolution) {
        println!("{report}");
    }
    print!("{}", variety_summary(&evolution));
    let continuation = Continuation {
        evaluator_source: evolution.task().evaluator_source(),
        neat_overrides: "",
    };
    let file =
        RunFile::from_evolution(&evolution, wall, continuation).map_err(|e| e.to_string())?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    std::fs::write(&out, file.to_json())
        .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    println!("run written to {}", out.display());
    Ok(())
}

/// Which solved conditions the run's champion met (one re-run of its episode).
fn champion_report(evolution: &Evolution) -> Option<String> {
    let champion = evolution.population().champion_record()?;
    let last = evolution
        .history()
        .iter()
        .find(|r| r.neat.generation == champion.generation)?;
    let e = sim::evolution::evaluate(
        &champion.genome,
        evolution.task(),
        last.evaluation_seed,
        false,
    )
    .ok()?;
    let def = &evolution.task().loaded().task().solved;
    let conditions: Vec<String> = def
        .all
        .iter()
        .zip(&e.conditions_met)
        .map(|(c, met)| format!("{} {}", c.summary(), if *met { "met" } else { "NOT met" }))
        .collect();
    Some(format!(
        "champion (generation {}, fitness {:.3}): {}",
        champion.generation,
        e.fitness,
        conditions.join("; ")
    ))
}

fn main() -> ExitCode {
    match run(&Args::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("evolve: {e}");
            if !e.contains('\n') {
                eprintln!("run `evolve --help` for the flags");
            }
            ExitCode::FAILURE
        }
    }
}
