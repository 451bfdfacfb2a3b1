//! How much a run's statistics history costs, per generation: the heap the
//! kept reports hold (what a browser tab pays for `runFile()` to write the
//! whole run) and the bytes the run file's `statistics` take.
//!
//! `cargo run --release -p sim-wasm --example history_memory -- --task quadbot-stand --generations 30`
//! prints one JSON object: `{"task", "generations", "species_max",
//! "heap_bytes_per_generation", "heap_bytes_per_generation_max",
//! "json_bytes_per_generation", "run_file_bytes", "checkpoint_base64_bytes"}`.

use clap::Parser;
use neat::SpeciesStats;
use sim::evolution::{Continuation, Evolution, EvolutionTask, GenerationReport, RunFile};
use sim::model::load_task_arg;
use std::mem::size_of;

/// Measures the statistics history of a run.
#[derive(Debug, Parser)]
struct Args {
    /// Built-in task name or a .task.json path
    #[arg(long, default_value = "quadbot-stand")]
    task: String,
    /// Generations to run
    #[arg(long, default_value_t = 30)]
    generations: u64,
    /// Run seed
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

/// Heap bytes one kept report holds: the struct and its species list.
fn heap_bytes(r: &GenerationReport) -> usize {
    size_of::<GenerationReport>() + r.neat.species.capacity() * size_of::<SpeciesStats>()
}

fn main() -> Result<(), String> {
    let args = Args::parse();
    let loaded = load_task_arg(&args.task).map_err(|e| e.to_string())?;
    let task = EvolutionTask::new(loaded).map_err(|e| e.to_string())?;
    let mut evo = Evolution::new(task, args.seed).map_err(|e| e.to_string())?;
    for _ in 0..args.generations {
        evo.step().map_err(|e| e.to_string())?;
    }
    let history = evo.history();
    let n = history.len().max(1);
    let heap: usize = history.iter().map(heap_bytes).sum();
    let heap_max = history.iter().map(heap_bytes).max().unwrap_or(0);
    let json: usize = history
        .iter()
        .map(|r| serde_json::to_string(r).map_or(0, |t| t.len()))
        .sum();
    let c = Continuation {
        evaluator_source: evo.task().evaluator_source(),
        neat_overrides: "",
    };
    let file = RunFile::from_evolution(&evo, 0.0, c).map_err(|e| e.to_string())?;
    let checkpoint = file.resume.as_ref().map_or(0, |r| r.checkpoint.len());
    let out = serde_json::json!({
        "task": evo.task().name(),
        "generations": history.len(),
        "species_max": history.iter().map(|r| r.neat.species.len()).max().unwrap_or(0),
        "heap_bytes_per_generation": heap / n,
        "heap_bytes_per_generation_max": heap_max,
        "json_bytes_per_generation": json / n,
        "run_file_bytes": file.to_json().len(),
        "checkpoint_base64_bytes": checkpoint,
    });
    println!("{out}");
    Ok(())
}
