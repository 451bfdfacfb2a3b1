//! `bench_share`: how long the share links of real champions are.
//!
//! For each built-in task (or `--tasks a,b`) it evolves `--generations`
//! generations (default 30) from `--seed` (default 1) on `--threads` threads
//! and makes the link of the last champion twice: naming the built-in task
//! and creature files (what the page's *Share* gives for an unchanged task),
//! and embedding both texts (what a custom creature or an edited task gives).
//! Issue 9 sets the limits: 4,000 characters for the first, 16,000 for the
//! second. `--out DIR` writes each link as `DIR/<task>.link` and
//! `DIR/<task>.embedded.link` (the fixtures `tests/link_sizes.rs` pins, and
//! the input of `npm run bench:share`'s export and replay checks).
//!
//! `--custom PATH.task.json` (repeatable) adds a task of a custom creature,
//! its creature file beside it (e.g. what `npm run import -- --task-templates`
//! writes for a rigged model): its link always embeds both texts, as the
//! page's *Share* does for an imported creature, and is written as
//! `DIR/<task>.embedded.link`.
//!
//! Progress goes to stderr; the **last line** is one JSON object:
//! `{"generations":30,"seed":1,"links":{"<task>":chars,...},"embedded":{"<task>":chars,...},"custom":{"<task>":chars,...},"custom_creature":max}`
//! (`custom_creature`: the longest embedded link, built-in or custom).

use clap::Parser;
use sim::evolution::{champion_link, load_files, with_threads, Evolution, RunFiles};
use sim::files::{builtin_tasks, LoadError, CREATURE_SUFFIX, TASK_SUFFIX};
use sim::model::TaskFiles;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

/// Evolves each built-in task and measures its champion's share link.
#[derive(Debug, Parser)]
#[command(name = "bench_share")]
struct Args {
    /// Generations to evolve before taking the champion
    #[arg(long, value_name = "N", default_value_t = 30,
          value_parser = clap::value_parser!(u64).range(1..=100_000))]
    generations: u64,
    /// Run seed
    #[arg(long, value_name = "S", default_value_t = 1)]
    seed: u64,
    /// Comma-separated built-in task names (default: every built-in task; "" for none)
    #[arg(long, value_name = "A,B")]
    tasks: Option<String>,
    /// Worker threads
    #[arg(long, value_name = "T", default_value_t = 2,
          value_parser = clap::value_parser!(u64).range(1..=1024))]
    threads: u64,
    /// Folder to write the links into (`<task>.link`, `<task>.embedded.link`)
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// A custom creature's task file (its creature file in the same folder); repeatable
    #[arg(long, value_name = "PATH")]
    custom: Vec<PathBuf>,
}

/// The two links of one task's champion.
struct Links {
    builtin: String,
    embedded: String,
}

/// The links of the champion of the task `task_name` of `files` (built-in or custom).
fn links_of(
    files: Result<TaskFiles, LoadError>,
    task_name: &str,
    args: &Args,
) -> Result<Links, String> {
    let files = files.map_err(|e| e.to_string())?;
    let (task_json, creature_json) = (files.task_json, files.creature_json);
    let creature_name = files
        .creature_file
        .strip_suffix(CREATURE_SUFFIX)
        .unwrap_or_default()
        .to_string();
    let task = load_files(&task_json, task_name, &creature_json, &creature_name)?;
    let mut evo = Evolution::new(task, args.seed).map_err(|e| e.to_string())?;
    for g in 0..args.generations {
        with_threads(args.threads as usize, || evo.step())?
            .map_err(|e| format!("{task_name} generation {g}: {e}"))?;
    }
    let champion = evo.last_champion().ok_or("no champion")?.clone();
    let link = |builtin: bool| {
        let files = RunFiles {
            task_json: &task_json,
            creature_json: &creature_json,
            task_builtin: builtin.then_some(task_name),
            creature_builtin: builtin.then_some(creature_name.as_str()),
        };
        champion_link(files, evo.task(), "", evo.seed(), &champion).map(|l| l.encode())
    };
    Ok(Links {
        builtin: link(true)?,
        embedded: link(false)?,
    })
}

fn run(args: &Args) -> Result<(), String> {
    let tasks: Vec<String> = match &args.tasks {
        // `--tasks ""`: none (only `--custom` files).
        Some(list) => list
            .split(',')
            .map(|s| s.trim().to_string())
            .filter(|s| !s.is_empty())
            .collect(),
        None => builtin_tasks().into_iter().map(str::to_string).collect(),
    };
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let write = |name: &str, suffix: &str, link: &str| -> Result<(), String> {
        let Some(dir) = &args.out else { return Ok(()) };
        let path = dir.join(format!("{name}.{suffix}"));
        std::fs::write(&path, format!("{link}\n")).map_err(|e| format!("{}: {e}", path.display()))
    };
    let mut builtin = BTreeMap::new();
    let mut embedded = BTreeMap::new();
    for name in &tasks {
        let started = Instant::now();
        let links = links_of(TaskFiles::builtin(name), name, args)?;
        eprintln!(
            "{name}: {} characters naming the built-in files, {} embedding them ({:.1} s)",
            links.builtin.len(),
            links.embedded.len(),
            started.elapsed().as_secs_f64()
        );
        write(name, "link", &links.builtin)?;
        write(name, "embedded.link", &links.embedded)?;
        builtin.insert(name.clone(), links.builtin.len());
        embedded.insert(name.clone(), links.embedded.len());
    }
    let mut custom = BTreeMap::new();
    for path in &args.custom {
        let started = Instant::now();
        let file = path
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or_default();
        let name = file
            .strip_suffix(TASK_SUFFIX)
            .ok_or_else(|| format!("{}: not a {TASK_SUFFIX} file", path.display()))?;
        let dir = path.parent().unwrap_or(Path::new("."));
        let links = links_of(TaskFiles::in_dir(dir, name), name, args)?;
        eprintln!(
            "{name} (custom creature): {} characters embedding its files ({:.1} s)",
            links.embedded.len(),
            started.elapsed().as_secs_f64()
        );
        write(name, "embedded.link", &links.embedded)?;
        custom.insert(name.to_string(), links.embedded.len());
    }
    let longest = embedded
        .values()
        .chain(custom.values())
        .copied()
        .max()
        .unwrap_or(0);
    let summary = serde_json::json!({
        "generations": args.generations,
        "seed": args.seed,
        "links": builtin,
        "embedded": embedded,
        "custom": custom,
        "custom_creature": longest,
    });
    println!("{summary}");
    Ok(())
}

fn main() -> ExitCode {
    match run(&Args::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bench_share: {e}");
            ExitCode::FAILURE
        }
    }
}
