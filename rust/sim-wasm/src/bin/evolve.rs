//! `evolve`: runs NEAT on a task headless and writes the run to a JSON file.
//!
//! `npm run evolve -- --task quadbot-stand --generations 60 --seed 1`
//! (= `cargo run --release -p sim-wasm --bin evolve -- ...`). Prints one line
//! of statistics per generation on stdout, a progress bar on stderr (when it
//! is a terminal), and at the end the species, their champions' behaviour
//! descriptors and the distances between them. The run file
//! (`runs/<task>-seed<seed>.run.json` unless `--out`) holds the task, config,
//! seed, champion genome, per-generation statistics and species champions
//! (`sim::evolution::RunFile`, version 2: it can continue). Results do not
//! depend on `--threads`.
//!
//! `--resume FILE.run.json --generations 5` continues a run file for 5 more
//! generations, bit for bit as the uninterrupted run (and writes the whole
//! run again); `--from FILE` (a run file, a genome file or a share link's
//! text) or `--from-link TEXT` starts a new run on `--task` whose first
//! population is that champion plus mutated copies; `--neat JSON` overrides
//! NEAT settings (kept in the run file, so a continued run keeps them).
//! `--flagged-genomes DIR` saves, per generation, the first genome whose
//! episode the energy audit broke (free energy) as a genome file, so the
//! glitch can be replayed (`inspect_run RUN --genome FILE --seed S`, or the
//! page's `#/play?src=FILE&task=T&seed=S`).

use clap::Parser;
use neat::Genome;
use sim::cli::{gait_summary, generation_line, progress_bar, variety_summary, MappingArg};
use sim::evolution::{
    champion_from_file, champion_from_link, config_with, flags, with_threads, Continuation,
    Evaluation, Evolution, EvolutionTask, RunFile, SavedChampion, MAX_RUN_FILE_BYTES,
};
use sim::files::read_bounded_to;
use sim::model::load_task_arg;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

/// Evolves a creature controller with NEAT on a task, headless, and saves the run.
#[derive(Debug, Parser)]
#[command(name = "evolve")]
struct Args {
    /// Built-in task name (any `<name>.task.json` of web/public/creatures, built into the binary: quadbot-stand, quadbot-walk, spider-steps, …) or the path of your own .task.json (its creature file beside it)
    #[arg(long, value_name = "NAME|PATH", required_unless_present = "resume")]
    task: Option<String>,
    /// Generations to run at most (with --resume: generations more)
    #[arg(long, value_name = "N", default_value_t = 60,
          value_parser = clap::value_parser!(u64).range(1..=1_000_000))]
    generations: u64,
    /// Run seed, a whole number (with --resume: the file's)
    #[arg(long, value_name = "S", default_value_t = 1, conflicts_with = "resume")]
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
    #[arg(long, value_enum, conflicts_with = "resume")]
    mapping: Option<MappingArg>,
    /// NEAT overrides on top of the task's config, a JSON object (e.g. '{"population_size": 30}'); kept in the run file
    #[arg(long, value_name = "JSON", conflicts_with = "resume")]
    neat: Option<String>,
    /// Continue a version 2 run file from its last generation (its task, seed, evaluator and overrides)
    #[arg(long, value_name = "FILE.run.json", conflicts_with_all = ["task", "from", "from_link"])]
    resume: Option<PathBuf>,
    /// Start from a saved champion plus mutated copies: a run file, a genome file or a file holding a share link
    #[arg(long, value_name = "FILE", conflicts_with = "from_link")]
    from: Option<PathBuf>,
    /// Start from the champion of a share link (the URL or the payload after c=)
    #[arg(long, value_name = "TEXT")]
    from_link: Option<String>,
    /// Save the first episode per generation the energy audit flagged: its genome file in DIR, named with generation, index and episode seed
    #[arg(long, value_name = "DIR")]
    flagged_genomes: Option<PathBuf>,
}

/// A run ready to evaluate its next generation, with what its file keeps.
struct Started {
    evolution: Evolution,
    /// The user's NEAT overrides JSON ("" for none).
    overrides: String,
    /// Wall seconds of the generations before (a continued run file's).
    wall_before: f64,
}

/// The task `--task` names, with `--mapping` applied.
fn task_of(args: &Args, name: &str) -> Result<EvolutionTask, String> {
    let loaded = load_task_arg(name).map_err(|e| e.to_string())?;
    let task = EvolutionTask::new(loaded).map_err(|e| match e {
        sim::evolution::TaskError::Evaluator(ev) => ev.render(),
        other => other.to_string(),
    })?;
    match args.mapping {
        Some(mapping) => task.with_mapping(mapping.into()).map_err(|e| e.to_string()),
        None => Ok(task),
    }
}

/// Continues the run file at `path`.
fn resumed(path: &Path) -> Result<Started, String> {
    let text = read_bounded_to(path, MAX_RUN_FILE_BYTES).map_err(|e| e.to_string())?;
    let shown = path.display().to_string();
    let run = RunFile::from_json(&text, &shown).map_err(|e| e.to_string())?;
    let restored = run
        .continue_run()
        .map_err(|e| format!("{shown}: cannot continue: {e}"))?;
    println!(
        "continuing {shown}: generation {} of task {}, seed {}",
        run.generations, run.task, run.seed
    );
    Ok(Started {
        evolution: restored.evolution,
        overrides: restored.overrides,
        wall_before: run.wall_seconds,
    })
}

/// A new run of `--task`, from scratch or from a saved champion.
fn fresh(args: &Args, name: &str) -> Result<Started, String> {
    let task = task_of(args, name)?;
    let overrides = args.neat.clone().unwrap_or_default();
    let cfg = config_with(&task, &overrides).map_err(|e| format!("--neat: {e}"))?;
    let saved: Option<SavedChampion> = match (&args.from, &args.from_link) {
        (Some(path), _) => Some(champion_from_file(path)?),
        (None, Some(text)) => {
            Some(champion_from_link(text).map_err(|e| format!("--from-link: {e}"))?)
        }
        (None, None) => None,
    };
    let evolution = match saved {
        Some(saved) => {
            println!("starting from {} plus mutated copies", saved.origin);
            Evolution::from_champion(task, cfg, &saved.genome, args.seed)
                .map_err(|e| format!("--from: {e}"))?
        }
        None => Evolution::with_config(task, cfg, args.seed).map_err(|e| e.to_string())?,
    };
    Ok(Started {
        evolution,
        overrides,
        wall_before: 0.0,
    })
}

fn run(args: &Args) -> Result<(), String> {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get()) as u64;
    let threads = args.threads.unwrap_or(cores) as usize;
    let generations = args.generations;
    let started = match (&args.resume, &args.task) {
        (Some(path), _) => resumed(path)?,
        (None, Some(name)) => fresh(args, name)?,
        (None, None) => return Err("give --task (or --resume FILE)".to_string()),
    };
    let Started {
        mut evolution,
        overrides,
        wall_before,
    } = started;
    let seed = evolution.seed();
    let task = evolution.task();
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
        evolution.population().size(),
        loaded.frames(),
        loaded.task().motor_mapping,
    );
    println!("solved when: {}", loaded.task().solved.description);
    let clock = Instant::now();
    let bar = progress_bar(generations);
    bar.set_message(format!("evaluating generation {}", evolution.generation()));
    for k in 0..generations {
        let g = evolution.generation();
        let episode_seed = evolution.evaluation_seed();
        let mut flagged = None;
        let report = with_threads(threads, || {
            evolution.step_inspecting(|genomes, results| {
                flagged = first_flagged(genomes, results);
            })
        })?
        .map_err(|e| format!("generation {g}: {e}"))?;
        bar.suspend(|| println!("{}", generation_line(&report)));
        if let (Some(dir), Some((index, genome, reason))) = (&args.flagged_genomes, flagged) {
            let name = format!(
                "{}-seed{seed}-gen{g}-genome{index}-episode{episode_seed}.genome.json",
                evolution.task().name()
            );
            let path = dir.join(name);
            std::fs::create_dir_all(dir)
                .and_then(|()| std::fs::write(&path, genome.to_json()))
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
            bar.suspend(|| {
                println!(
                    "  flagged: genome {index} of generation {g} ({reason}), saved to {}; episode seed {episode_seed}",
                    path.display()
                )
            });
        }
        bar.set_position(k + 1);
        bar.set_message(format!(
            "best {:.3}, {} species",
            report.neat.best_fitness, report.neat.species_count
        ));
        if args.until_solved && report.champion_solved {
            break;
        }
    }
    bar.finish_and_clear();
    let wall = clock.elapsed().as_secs_f64();
    match evolution.first_solved() {
        Some(f) => println!(
            "solved in generation {} (after {} generations evaluated, {wall:.1} s)",
            f.generation,
            evolution.generation()
        ),
        None => println!(
            "not solved in {} generations ({wall:.1} s)",
            evolution.generation()
        ),
    }
    if let Some(report) = champion_report(&evolution) {
        println!("{report}");
    }
    print!("{}", variety_summary(&evolution));
    let continuation = Continuation {
        evaluator_source: evolution.task().evaluator_source(),
        neat_overrides: &overrides,
    };
    let file = RunFile::from_evolution(&evolution, wall_before + wall, continuation)
        .map_err(|e| e.to_string())?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    std::fs::write(&out, file.to_json())
        .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    println!("run written to {}", out.display());
    Ok(())
}

/// The first genome of a generation whose episode the energy audit broke:
/// its index, the genome and the reason.
fn first_flagged(genomes: &[Genome], results: &[Evaluation]) -> Option<(usize, Genome, String)> {
    let i = results
        .iter()
        .position(|e| e.flags & flags::FREE_ENERGY != 0)?;
    let reason = results[i].broken_reason.clone().unwrap_or_default();
    Some((i, genomes.get(i)?.clone(), reason))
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
    let loaded = evolution.task().loaded();
    let verdict = if e.frames < loaded.frames() && !e.broken() {
        // Every condition is judged on the whole episode, so listing each
        // as "NOT met" would hide the one reason.
        format!(
            "its episode ended at {:.2} s of {:.2} s (one of the evaluator's `end if` rules), so no condition is judged",
            f64::from(e.frames) * f64::from(loaded.dt()),
            f64::from(loaded.frames()) * f64::from(loaded.dt())
        )
    } else {
        loaded
            .task()
            .solved
            .all
            .iter()
            .zip(&e.conditions_met)
            .map(|(c, met)| format!("{} {}", c.summary(), if *met { "met" } else { "NOT met" }))
            .collect::<Vec<_>>()
            .join("; ")
    };
    Some(format!(
        "champion (generation {}, fitness {:.3}): {}\n{}",
        champion.generation,
        e.fitness,
        verdict,
        gait_summary(&e.gait)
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
