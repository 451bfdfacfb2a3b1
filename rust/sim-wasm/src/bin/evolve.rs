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

use sim::cli::{
    generation_line, load_task_arg, usage, variety_summary, with_threads, FlagSpec, Flags,
    ProgressBar,
};
use sim::evolution::{Evolution, EvolutionTask, RunFile};
use sim::files::MotorMapping;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

const SPEC: [FlagSpec; 8] = [
    FlagSpec {
        name: "--task",
        value: Some("NAME|PATH"),
        help: "built-in task name (quadbot-stand, spiderbot-stand, spider-walk, humanoid-arm) or a .task.json path",
    },
    FlagSpec {
        name: "--generations",
        value: Some("N"),
        help: "generations to run at most (default 60)",
    },
    FlagSpec {
        name: "--seed",
        value: Some("S"),
        help: "run seed, a whole number (default 1)",
    },
    FlagSpec {
        name: "--threads",
        value: Some("T"),
        help: "worker threads (default: all cores); results do not depend on it",
    },
    FlagSpec {
        name: "--out",
        value: Some("FILE"),
        help: "run file to write (default runs/<task>-seed<seed>.run.json)",
    },
    FlagSpec {
        name: "--until-solved",
        value: None,
        help: "stop at the first generation whose champion meets the task's solved criterion",
    },
    FlagSpec {
        name: "--mapping",
        value: Some("paper|compact"),
        help: "motor mapping: paper = 6 outputs per joint (eq. 1), compact = 2 per DOF (default: the task's)",
    },
    FlagSpec {
        name: "--help",
        value: None,
        help: "show this help",
    },
];

const ABOUT: &str =
    "Evolves a creature controller with NEAT on a task, headless, and saves the run.";

fn run(args: &[String]) -> Result<(), String> {
    let flags = Flags::parse(args, &SPEC)?;
    if flags.has("--help") {
        print!("{}", usage("evolve", ABOUT, &SPEC));
        return Ok(());
    }
    let task_arg = flags
        .get("--task")
        .ok_or("`--task` is required, e.g. --task quadbot-stand")?;
    let generations = flags.number("--generations", 60, 1, 1_000_000)?;
    let seed = flags.number("--seed", 1, 0, u64::MAX)?;
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get()) as u64;
    let threads = flags.number("--threads", cores, 1, 1024)? as usize;
    let until_solved = flags.has("--until-solved");
    let loaded = load_task_arg(task_arg).map_err(|e| e.to_string())?;
    let mut task = EvolutionTask::new(loaded).map_err(|e| match e {
        sim::evolution::TaskError::Evaluator(ev) => ev.render(),
        other => other.to_string(),
    })?;
    if let Some(m) = flags.get("--mapping") {
        let mapping = match m {
            "paper" => MotorMapping::Paper,
            "compact" => MotorMapping::Compact,
            other => {
                return Err(format!(
                    "`--mapping` must be `paper` or `compact`, got `{other}`"
                ))
            }
        };
        task = task.with_mapping(mapping).map_err(|e| e.to_string())?;
    }
    let out = flags.get("--out").map(PathBuf::from).unwrap_or_else(|| {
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
    let mut bar = ProgressBar::new(generations);
    bar.set(0, "evaluating generation 0");
    for g in 0..generations {
        let report = with_threads(threads, || evolution.step())?
            .map_err(|e| format!("generation {g}: {e}"))?;
        bar.clear();
        println!("{}", generation_line(&report));
        bar.set(
            g + 1,
            &format!(
                "best {:.3}, {} species",
                report.neat.best_fitness, report.neat.species_count
            ),
        );
        if until_solved && report.champion_solved {
            break;
        }
    }
    bar.clear();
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
    let file = RunFile::from_evolution(&evolution, wall).map_err(|e| e.to_string())?;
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
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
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
