//! `map`: a quality-diversity run (MAP-Elites over NEAT genomes) on a task,
//! headless: the best genome of every cell of a grid of behaviour measures.
//!
//! `npm run map -- --task quadbot-walk --evaluations 30000 --seed 1`
//! (= `cargo run --release -p sim-wasm --bin map -- ...`). Prints one line
//! per iteration (coverage, QD score, solved cells, distinct solved elites),
//! writes the map file (`runs/<task>-seed<seed>.map.json` unless `--out`;
//! `sim::variety::MapFile`) and, with `--svg`, the map as a picture.
//! `--baseline` also fills the archive a plain NEAT run makes as a
//! by-product at the same number of evaluations and prints both.
//! `--resume FILE.map.json --evaluations N` continues a map for N more
//! evaluations, bit for bit as the uninterrupted run. Results do not depend
//! on `--threads`.

use clap::Parser;
use sim::cli::progress_bar;
use sim::evolution::with_threads;
use sim::evolution::EvolutionTask;
use sim::files::read_bounded_to;
use sim::model::load_task_arg;
use sim::variety::{
    byproduct_archive, map_svg, IterationEntry, MapFigures, MapFile, MapRun, MapSpec,
    MAX_MAP_FILE_BYTES, MEASURE_NAMES,
};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

/// Fills a map of distinct motions for one task (MAP-Elites over NEAT genomes).
#[derive(Debug, Parser)]
#[command(name = "map", after_help = measures_help())]
struct Args {
    /// Built-in task name (quadbot-walk, spiderbot-walk, …) or a .task.json path
    #[arg(long, value_name = "NAME|PATH", required_unless_present = "resume")]
    task: Option<String>,
    /// Genomes to evaluate in all (with --resume: more), in batches of the task's population size
    #[arg(long, value_name = "N", default_value_t = 10_000,
          value_parser = clap::value_parser!(u64).range(1..=100_000_000))]
    evaluations: u64,
    /// Run seed, a whole number (with --resume: the file's)
    #[arg(long, value_name = "S", default_value_t = 1, conflicts_with = "resume")]
    seed: u64,
    /// Worker threads (default: all cores); results do not depend on it
    #[arg(long, value_name = "T", value_parser = clap::value_parser!(u64).range(1..=1024))]
    threads: Option<u64>,
    /// Map file to write (default runs/<task>-seed<seed>.map.json)
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// Also write the map as an SVG picture
    #[arg(long, value_name = "FILE.svg")]
    svg: Option<PathBuf>,
    /// The grid, a JSON object like a task file's `variety` section (default: the task's)
    #[arg(long, value_name = "JSON", conflicts_with = "resume")]
    grid: Option<String>,
    /// Also fill the archive of a plain NEAT run at the same evaluations, and compare
    #[arg(long)]
    baseline: bool,
    /// Continue a map file
    #[arg(long, value_name = "FILE.map.json", conflicts_with = "task")]
    resume: Option<PathBuf>,
}

fn measures_help() -> String {
    let mut s =
        String::from("Measures an axis can read (a task file's `variety.axes[].measure`):\n");
    for (name, what) in MEASURE_NAMES {
        s.push_str(&format!("  {name:<20} {what}\n"));
    }
    s.push_str("  <joint>.mean_<axis>  a controlled joint's mean angle, −1 at its lower limit, +1 at its upper\n");
    s
}

fn figures_line(f: &MapFigures) -> String {
    format!(
        "coverage {:5.1}%  qd {:10.2}  solved cells {:4}  distinct solved {:3}",
        100.0 * f.coverage,
        f.qd_score,
        f.solved_cells,
        f.distinct_solved
    )
}

fn figures_json(f: &MapFigures) -> serde_json::Value {
    serde_json::json!({
        "coverage": f.coverage,
        "qd_score": f.qd_score,
        "solved_cells": f.solved_cells,
        "distinct_solved": f.distinct_solved,
    })
}

fn start(args: &Args) -> Result<(MapRun, Vec<IterationEntry>), String> {
    if let Some(path) = &args.resume {
        let text = read_bounded_to(path, MAX_MAP_FILE_BYTES).map_err(|e| e.to_string())?;
        let shown = path.display().to_string();
        let file = MapFile::from_json(&text, &shown).map_err(|e| e.to_string())?;
        println!(
            "continuing {shown}: task {}, seed {}, {} evaluations, {} cells filled",
            file.task,
            file.seed,
            file.evaluations,
            file.cells.len()
        );
        return file.resume(&shown);
    }
    let name = args.task.as_deref().unwrap_or_default();
    let loaded = load_task_arg(name).map_err(|e| e.to_string())?;
    let spec = match &args.grid {
        Some(json) => {
            let def = serde_json::from_str(json).map_err(|e| format!("--grid: {e}"))?;
            MapSpec::resolve(&def, &loaded)
                .map_err(|i| format!("--grid: {}: {}", i.path, i.reason))?
        }
        None => MapSpec::for_task(&loaded).map_err(|e| e.to_string())?,
    };
    let task = EvolutionTask::new(loaded).map_err(|e| match e {
        sim::evolution::TaskError::Evaluator(ev) => ev.render(),
        other => other.to_string(),
    })?;
    let cfg = task.neat_config().clone();
    let run = MapRun::new(task, spec, cfg, args.seed).map_err(|e| e.to_string())?;
    Ok((run, Vec::new()))
}

fn run(args: &Args) -> Result<(), String> {
    let (mut map, mut history) = start(args)?;
    let t0 = Instant::now();
    let target = map.evaluations() + args.evaluations;
    let task = map.task().name().to_string();
    let axes: Vec<String> = map
        .archive()
        .spec()
        .axes
        .iter()
        .map(|a| format!("{} {}…{} ({} bins)", a.name, a.min, a.max, a.bins))
        .collect();
    println!(
        "map of {task}: {}; {} cells",
        axes.join(" × "),
        map.archive().spec().cells()
    );
    let bar = progress_bar(target - map.evaluations());
    while map.evaluations() < target {
        let neat_before = map.breeds_with_neat();
        let report = map.step().map_err(|e| e.to_string())?;
        bar.suspend(|| {
            println!(
                "iteration {:4}  evaluations {:7}  placed {:3}  {}  best {:.3}",
                report.iteration,
                report.evaluations,
                report.placed,
                figures_line(&report.figures),
                report.best_fitness
            );
            if neat_before && !map.breeds_with_neat() {
                println!(
                    "  the first solved elite: from iteration {} on, the archive's offspring and NEAT's generations take turns (NEAT bred every batch until now)",
                    report.iteration + 1
                );
            }
        });
        bar.set_position(report.evaluations.min(target) - (target - args.evaluations));
        history.push(IterationEntry::from(&report));
    }
    bar.finish_and_clear();
    let wall = t0.elapsed().as_secs_f64();
    let figures = map.figures();
    let file = MapFile::of(&map, &history);
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("runs/{task}-seed{}.map.json", file.seed)));
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(&out, file.to_json()).map_err(|e| format!("{}: {e}", out.display()))?;
    println!(
        "map: {}  ({} evaluations, {wall:.1} s) -> {}",
        figures_line(&figures),
        map.evaluations(),
        out.display()
    );
    if let Some(svg) = &args.svg {
        let title = format!(
            "{task}, seed {}: {} evaluations",
            file.seed,
            map.evaluations()
        );
        std::fs::write(svg, map_svg(map.archive(), map.floor(), &title))
            .map_err(|e| format!("{}: {e}", svg.display()))?;
        println!("picture -> {}", svg.display());
    }
    println!(
        "take its most different elites home as clips: npm run export -- --map {} --pack 6 (docs/variety.md, The variety pack)",
        out.display()
    );
    let mut json = serde_json::json!({
        "task": task,
        "seed": file.seed,
        "evaluations": map.evaluations(),
        "qd": figures_json(&figures),
        "wall_seconds": wall,
    });
    if args.baseline {
        let generations = map
            .evaluations()
            .div_ceil(map.config().population_size as u64);
        let (archive, floor) = byproduct_archive(
            map.task().clone(),
            map.archive().spec().clone(),
            map.config().clone(),
            file.seed,
            generations,
        )
        .map_err(|e| e.to_string())?;
        let base = archive.figures(floor);
        println!(
            "NEAT by-product ({generations} generations): {}",
            figures_line(&base)
        );
        json["neat_byproduct"] = figures_json(&base);
    }
    println!("{json}");
    Ok(())
}

fn main() -> ExitCode {
    let args = Args::parse();
    let threads = args
        .threads
        .map(|t| t as usize)
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    match with_threads(threads, || run(&args)) {
        Ok(Ok(())) => ExitCode::SUCCESS,
        Ok(Err(e)) | Err(e) => {
            eprintln!("map: {e}");
            ExitCode::FAILURE
        }
    }
}
