//! `bench_import` (`npm run bench:import`): the importer over the example
//! models, then each imported creature holding rest and evolving the *stand*
//! template. The last line is one JSON object:
//! `{"models":[{"file","bones","weighted_bones","parts","joints","import_ms",
//! "rest_max_speed_m_s","stand_best_fitness_gen0","stand_best_fitness_gen10",
//! "creature_steps_per_second_per_core"}...]}`.
//!
//! - `import_ms`: median of 21 imports (parse, rig, ragdoll, JSON, and the
//!   creature file's and body plan's checks), native release build.
//! - `rest_max_speed_m_s`: the fastest body over the first second with every
//!   motor holding rest (the stand template's start).
//! - `stand_best_fitness_gen0/genN`: best fitness of generation 0 and of the
//!   last generation (`--generations`, default 10) of the stand template at
//!   its own population, seed `--seed`.
//! - `creature_steps_per_second_per_core`: physics steps of those
//!   generations divided by their wall time, on one thread.

use clap::Parser;
use sim::cli::{example_models_dir, read_models};
use sim::episode::hold_rest;
use sim::evolution::{with_threads, Evolution, EvolutionTask};
use sim::files::{TaskDef, TASK_SUFFIX};
use sim::model::{import_creature, task_template, ImportOptions, LoadedTask, TemplateKind};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

/// Benchmarks the glTF importer and its creatures.
#[derive(Debug, Parser)]
#[command(name = "bench_import")]
struct Args {
    /// Folder of .glb/.gltf models (default: web/public/models)
    #[arg(long, value_name = "DIR")]
    models: Option<PathBuf>,
    /// Generations of the stand template after generation 0
    #[arg(long, value_name = "N", default_value_t = 10)]
    generations: u64,
    /// Evolution seed
    #[arg(long, value_name = "S", default_value_t = 1)]
    seed: u64,
}

fn bench(file: &str, bytes: &[u8], args: &Args) -> Result<serde_json::Value, String> {
    let options = ImportOptions {
        name: file
            .split('.')
            .next()
            .unwrap_or("model")
            .to_ascii_lowercase(),
        file_name: file.to_string(),
        ..ImportOptions::default()
    };
    let mut times = Vec::new();
    let mut last = None;
    for _ in 0..21 {
        let t = Instant::now();
        let r = import_creature(bytes, &options);
        times.push(t.elapsed().as_secs_f64() * 1000.0);
        last = Some(r);
    }
    times.sort_by(f64::total_cmp);
    let imported = last.ok_or("no import ran")?.map_err(|e| e.to_string())?;
    let stand = task_template(
        TemplateKind::Stand,
        &imported.creature,
        &imported.plan,
        None,
    )?;
    let task_file = format!("{}{TASK_SUFFIX}", stand.name);
    // The stand task cut to its first second (its solved windows with it).
    let mut cut: serde_json::Value =
        serde_json::from_str(&stand.json).map_err(|e| e.to_string())?;
    cut["episode_seconds"] = serde_json::json!(1);
    if let Some(all) = cut["solved"]["all"].as_array_mut() {
        for c in all.iter_mut().filter(|c| c.get("last_seconds").is_some()) {
            c["last_seconds"] = serde_json::json!(1);
        }
    }
    let first_second =
        TaskDef::from_json(&cut.to_string(), &task_file).map_err(|e| e.to_string())?;
    let rest_task =
        LoadedTask::new(first_second, imported.creature.clone()).map_err(|e| e.to_string())?;
    let rest = hold_rest(&rest_task, args.seed);
    if let Some(why) = rest.broken {
        return Err(format!("broke holding rest: {why}"));
    }
    let task = EvolutionTask::from_json(
        &stand.json,
        &task_file,
        &imported.result.creature_json,
        "imported.creature.json",
    )
    .map_err(|e| format!("{e:?}"))?;
    let mut evo = Evolution::new(task, args.seed).map_err(|e| e.to_string())?;
    let (mut best, mut steps, mut seconds) = (Vec::new(), 0u64, 0.0f64);
    for _ in 0..=args.generations {
        let rep = evo.step().map_err(|e| e.to_string())?;
        best.push(rep.neat.best_fitness);
        steps += rep.creature_steps;
        seconds += rep.wall_seconds;
    }
    let r = &imported.result.report;
    eprintln!(
        "{file}: {} bones ({} weighted) -> {} parts, {} joints; import {:.2} ms; rest max {:.3} m/s; stand best {:.3} -> {:.3}; {:.0} steps/s/core",
        r.bones, r.weighted_bones, r.parts, r.joints, times[10], rest.max_speed_m_s,
        best[0], best[best.len() - 1], steps as f64 / seconds
    );
    Ok(serde_json::json!({
        "file": file,
        "bones": r.bones,
        "weighted_bones": r.weighted_bones,
        "parts": r.parts,
        "joints": r.joints,
        "import_ms": (times[10] * 1000.0).round() / 1000.0,
        "rest_max_speed_m_s": (rest.max_speed_m_s * 1000.0).round() / 1000.0,
        "stand_best_fitness_gen0": best[0],
        format!("stand_best_fitness_gen{}", args.generations): best[best.len() - 1],
        "creature_steps_per_second_per_core": (steps as f64 / seconds).round(),
    }))
}

fn main() -> ExitCode {
    let args = Args::parse();
    let dir = args.models.clone().unwrap_or_else(example_models_dir);
    let models = match read_models(&dir) {
        Ok(m) if !m.is_empty() => m,
        Ok(_) => {
            eprintln!("bench_import: no .glb/.gltf models in {}", dir.display());
            return ExitCode::from(2);
        }
        Err(e) => {
            eprintln!("bench_import: {e}");
            return ExitCode::from(2);
        }
    };
    let run = with_threads(1, || {
        models
            .iter()
            .map(|(file, bytes)| bench(file, bytes, &args).map_err(|e| format!("{file}: {e}")))
            .collect::<Result<Vec<_>, String>>()
    });
    match run.and_then(|r| r) {
        Ok(rows) => {
            println!("{}", serde_json::json!({ "models": rows }));
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("bench_import: {e}");
            ExitCode::FAILURE
        }
    }
}
