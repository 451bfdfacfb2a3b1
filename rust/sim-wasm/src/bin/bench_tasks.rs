//! `bench_tasks`: evolves every built-in task over several seeds and reports
//! how many generations each needs to be solved, and how fast it runs.
//!
//! `npm run bench:tasks` (= `cargo run --release -p sim-wasm --bin bench_tasks --`)
//! runs 5 seeds per task on 2 threads, each until the generation's champion
//! meets the task's solved criterion or a cap: for the paper's four tasks the
//! paper's generations where the paper gives them, else 100; for the six
//! challenge tasks 150 (`--group paper|challenge|all` picks them, default
//! all). `--quick`: one seed, at most 20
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
//!
//! Also per task (issue 12): `gen0_solved` (seeds whose generation-0
//! champion already met the criterion), `best_fitness_at` (the run's best
//! fitness so far at generations 0, 10, 25, 50, 100, mean over the seeds
//! that got there; `null` where none did: runs stop at the first solve
//! unless `--full`), `step_frequency_hz` and `cost_of_transport` (the last
//! champion's gait, mean over seeds; `null` when undefined for every seed),
//! `wall_seconds_to_solve` (mean over solved seeds) and
//! `energy_flagged_episodes` (episodes the energy audit broke, all
//! generations of all seeds), `champion_disagrees_share` (generations in
//! which some genome met the criterion but the champion did not, over all
//! generations run), `foot_step_frequency_hz` (the last champion's step rate
//! per foot-like part, mean over seeds) and `champion_mean_up_y` (its root's
//! mean up axis; `npm run bench:templates` reads these three). A learning curve per task (best fitness so far
//! per generation, one line per seed) is written as plain SVG to
//! `<svg-dir>/learning-curve-<task>.svg` (default `docs/`).

use clap::Parser;
use serde::Serialize;
use sim::evolution::{evaluate, with_threads, Evolution, EvolutionTask};
use sim::model::load_task_arg;
use std::path::PathBuf;
use std::process::ExitCode;

/// Generations at which `best_fitness_at` samples the learning curve.
const CURVE_POINTS: [u64; 5] = [0, 10, 25, 50, 100];

/// The paper's tasks and the generations the paper needed (section 5).
const PAPER_TASKS: [(&str, Option<u64>); 4] = [
    ("quadbot-stand", None),
    ("spiderbot-stand", Some(45)),
    ("humanoid-arm", Some(19)),
    ("spider-walk", Some(400)),
];
/// The challenge tasks (issue 12), each capped at [`CHALLENGE_CAP`] generations.
const CHALLENGE_TASKS: [&str; 6] = [
    "quadbot-walk",
    "quadbot-jump",
    "spiderbot-walk",
    "spider-walk-smooth",
    "spider-steps",
    "humanoid-stand",
];
/// Generations a challenge task is given: its target is every seed solved within 150.
const CHALLENGE_CAP: u64 = 150;
/// Cap for other tasks (a path or a built-in outside both tables).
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
    /// Comma-separated task names or paths (default: every task of `--group`)
    #[arg(long, value_name = "A,B")]
    tasks: Option<String>,
    /// Which built-in tasks run when `--tasks` is absent: the paper's, the challenges or both
    #[arg(long, value_enum, default_value_t = Group::All)]
    group: Group,
    /// Worker threads (default 2, both cores of the reference machine)
    #[arg(long, value_name = "T", default_value_t = 2,
          value_parser = clap::value_parser!(u64).range(1..=1024))]
    threads: u64,
    /// Generation cap for every task (default: the paper's, else 100; --quick 20)
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=1_000_000))]
    generations: Option<u64>,
    /// Run every seed to the cap instead of stopping at the first solve (full learning curves)
    #[arg(long)]
    full: bool,
    /// Folder for the learning-curve SVGs
    #[arg(long, value_name = "DIR", default_value = "docs")]
    svg_dir: PathBuf,
}

/// The `--group` choices.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Group {
    Paper,
    Challenge,
    All,
}

/// The built-in tasks of a group with their caps before `--quick`/`--generations`,
/// and the paper's generations where it gives them.
fn group_tasks(group: Group) -> Vec<(String, u64, Option<u64>)> {
    let paper = PAPER_TASKS
        .iter()
        .map(|(n, p)| (n.to_string(), p.unwrap_or(DEFAULT_CAP), *p));
    let challenge = CHALLENGE_TASKS
        .iter()
        .map(|n| (n.to_string(), CHALLENGE_CAP, None));
    match group {
        Group::Paper => paper.collect(),
        Group::Challenge => challenge.collect(),
        Group::All => paper.chain(challenge).collect(),
    }
}

/// The cap and paper figure of a task named on `--tasks` (a built-in's own, else the default).
fn named_task(name: &str) -> (String, u64, Option<u64>) {
    group_tasks(Group::All)
        .into_iter()
        .find(|(n, _, _)| n == name)
        .unwrap_or((name.to_string(), DEFAULT_CAP, None))
}

/// An axis end value: whole numbers above 10, one decimal below, never "-0".
fn axis_label(v: f64) -> String {
    let text = if v.abs() >= 10.0 {
        format!("{v:.0}")
    } else {
        format!("{v:.1}")
    };
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0".to_string()
    } else {
        text
    }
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
    gen0_solved: usize,
    best_fitness_at: std::collections::BTreeMap<String, Option<f64>>,
    step_frequency_hz: Option<f64>,
    cost_of_transport: Option<f64>,
    wall_seconds_to_solve: Option<f64>,
    energy_flagged_episodes: usize,
    /// Share of all generations run in which some genome met the criterion
    /// but the champion did not (fitness and criterion disagree).
    champion_disagrees_share: f64,
    /// The last champion's step frequency per foot-like part (Hz), mean over
    /// the seeds whose champion touched the ground with it.
    foot_step_frequency_hz: std::collections::BTreeMap<String, f64>,
    /// The last champion's mean root up axis (vertical component), mean over seeds.
    champion_mean_up_y: Option<f64>,
}

/// Each foot's step frequency, mean over the gaits that list it.
fn foot_rates(gaits: &[sim::scoring::Gait]) -> std::collections::BTreeMap<String, f64> {
    let mut sums: std::collections::BTreeMap<String, (f64, u32)> = Default::default();
    for foot in gaits.iter().flat_map(|g| &g.feet) {
        let e = sums.entry(foot.part.clone()).or_default();
        e.0 += foot.step_frequency_hz;
        e.1 += 1;
    }
    sums.into_iter()
        .map(|(k, (s, n))| (k, s / f64::from(n)))
        .collect()
}

/// The mean of the present values (`None` when there are none).
fn mean(values: impl Iterator<Item = Option<f64>>) -> Option<f64> {
    let v: Vec<f64> = values.flatten().filter(|x| x.is_finite()).collect();
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

/// A plain SVG of best-fitness-so-far curves, one polyline per seed, with a
/// dot where a seed's champion first met the criterion (`solved_at`) and a
/// legend naming the seeds.
fn learning_curve_svg(task: &str, curves: &[Vec<f64>], solved_at: &[Option<u64>]) -> String {
    let (w, h, pad) = (640.0f64, 360.0f64, 48.0f64);
    let longest = curves.iter().map(Vec::len).max().unwrap_or(1).max(2) as f64 - 1.0;
    let values = curves.iter().flatten().copied().filter(|v| v.is_finite());
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    let (lo, hi) = if lo.is_finite() && hi > lo {
        (lo, hi)
    } else {
        (0.0, 1.0)
    };
    let x = |g: usize| pad + (g as f64 / longest) * (w - 2.0 * pad);
    let y = |v: f64| h - pad - (v - lo) / (hi - lo) * (h - 2.0 * pad);
    let colours = [
        "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
    ];
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"{pad}\" y=\"20\">{task}: best fitness so far per generation, one line per seed (npm run bench:tasks)</text>\n<line x1=\"{pad}\" y1=\"{b}\" x2=\"{r}\" y2=\"{b}\" stroke=\"black\"/>\n<line x1=\"{pad}\" y1=\"{pad}\" x2=\"{pad}\" y2=\"{b}\" stroke=\"black\"/>\n<text x=\"{pad}\" y=\"{lb}\">0</text><text x=\"{r}\" y=\"{lb}\" text-anchor=\"end\">generation {longest}</text>\n<text x=\"4\" y=\"{b}\">{lo}</text><text x=\"4\" y=\"{pad}\">{hi}</text>\n",
        b = h - pad,
        r = w - pad,
        lb = h - pad + 16.0,
        lo = axis_label(lo),
        hi = axis_label(hi),
    );
    for (k, curve) in curves.iter().enumerate() {
        let points: Vec<String> = curve
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .map(|(g, v)| format!("{:.1},{:.1}", x(g), y(*v)))
            .collect();
        let colour = colours[k % colours.len()];
        out.push_str(&format!(
            "<polyline fill=\"none\" stroke=\"{colour}\" stroke-width=\"1.5\" points=\"{}\"/>\n",
            points.join(" ")
        ));
        let solved = solved_at.get(k).copied().flatten();
        if let Some((g, v)) = solved.and_then(|g| Some((g as usize, curve.get(g as usize)?))) {
            out.push_str(&format!(
                "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"4\" fill=\"{colour}\"/>\n",
                x(g),
                y(*v)
            ));
        }
        let first = solved.map_or_else(|| "not solved".to_string(), |g| format!("solved at {g}"));
        out.push_str(&format!(
            "<text x=\"{:.0}\" y=\"{:.0}\" fill=\"{colour}\">seed {}: {first}</text>\n",
            pad + 8.0,
            pad + 14.0 * (k as f64 + 1.0),
            k + 1
        ));
    }
    out.push_str("</svg>\n");
    out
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
    let tasks: Vec<(String, u64, Option<u64>)> = match &args.tasks {
        Some(list) => list
            .split(',')
            .filter(|s| !s.is_empty())
            .map(named_task)
            .collect(),
        None => group_tasks(args.group),
    };
    if tasks.is_empty() {
        return Err("`--tasks` lists no task".to_string());
    }
    let mut results = Vec::new();
    for (name, default_cap, paper) in &tasks {
        let loaded = load_task_arg(name).map_err(|e| e.to_string())?;
        let task = EvolutionTask::new(loaded).map_err(|e| e.to_string())?;
        let mut cap = cap_override.unwrap_or(*default_cap);
        if quick && cap_override.is_none() {
            cap = cap.min(QUICK_CAP);
        }
        let (mut steps, mut wall, mut generations) = (0u64, 0.0f64, 0u64);
        let mut solved_at = Vec::new();
        let (mut curves, mut gaits, mut solve_walls) = (Vec::new(), Vec::new(), Vec::new());
        let (mut gen0_solved, mut flagged, mut disagree) = (0usize, 0usize, 0u64);
        let mut up_ys = Vec::new();
        for seed in 1..=seeds {
            let mut evolution = Evolution::new(task.clone(), seed).map_err(|e| e.to_string())?;
            let mut solved = None;
            let (mut curve, mut seed_wall) = (Vec::new(), 0.0f64);
            for g in 0..cap {
                let report = with_threads(threads, || evolution.step())?
                    .map_err(|e| format!("{name} seed {seed} generation {g}: {e}"))?;
                steps += report.creature_steps;
                wall += report.wall_seconds;
                seed_wall += report.wall_seconds;
                generations += 1;
                flagged += report.energy_flagged_count;
                if report.solved_count > 0 && !report.champion_solved {
                    disagree += 1;
                }
                curve.push(report.neat.best_ever_fitness);
                if report.champion_solved && solved.is_none() {
                    solved = Some(report.neat.generation);
                    solve_walls.push(seed_wall);
                    if report.neat.generation == 0 {
                        gen0_solved += 1;
                    }
                    if !args.full {
                        break;
                    }
                }
            }
            if let Some(champion) = evolution.last_champion() {
                let e = evaluate(&champion.genome, evolution.task(), champion.seed, false)
                    .map_err(|e| e.to_string())?;
                let up = sim::model::FIXED_COMPONENTS
                    .iter()
                    .position(|c| *c == "root.mean_up_y");
                up_ys.push(up.and_then(|i| e.behaviour.get(i).copied()));
                gaits.push(e.gait);
            }
            curves.push(curve);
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
        std::fs::create_dir_all(&args.svg_dir)
            .map_err(|e| format!("cannot create {}: {e}", args.svg_dir.display()))?;
        let svg = args
            .svg_dir
            .join(format!("learning-curve-{}.svg", task.name()));
        std::fs::write(&svg, learning_curve_svg(task.name(), &curves, &solved_at))
            .map_err(|e| format!("cannot write {}: {e}", svg.display()))?;
        eprintln!("learning curve written to {}", svg.display());
        let best_fitness_at = CURVE_POINTS
            .iter()
            .map(|&g| {
                let at = curves.iter().map(|c| c.get(g as usize).copied());
                (g.to_string(), mean(at))
            })
            .collect();
        results.push(TaskResult {
            gen0_solved,
            best_fitness_at,
            step_frequency_hz: mean(gaits.iter().map(|g| Some(g.step_frequency_hz))),
            cost_of_transport: mean(gaits.iter().map(|g| g.cost_of_transport)),
            wall_seconds_to_solve: mean(solve_walls.iter().map(|w| Some(*w))),
            energy_flagged_episodes: flagged,
            champion_disagrees_share: disagree as f64 / generations.max(1) as f64,
            foot_step_frequency_hz: foot_rates(&gaits),
            champion_mean_up_y: mean(up_ys.into_iter()),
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
