//! Prints what a run's champion does, as text: every `--every` seconds the
//! root part's position and tilt and which parts touch the ground, so a gait
//! (or a fake one: sliding, vibrating, tumbling) can be judged without a
//! browser.
//!
//! `cargo run --release -p sim-wasm --example inspect_run -- runs/spider-walk-seed1.run.json [--first-solved] [--every 0.25]`
//! (`--genome FILE.genome.json --seed S`: that genome on the run's task and
//! episode seed `S` instead, e.g. an episode `evolve --flagged-genomes` saved).

use clap::Parser;
use sim::episode::Episode;
use sim::evolution::{evaluate, EvolutionTask, RunFile};
use sim::model::LoadedTask;

/// Prints what a run's champion does, as text.
#[derive(Debug, Parser)]
#[command(name = "inspect_run")]
struct Args {
    /// The run file (`evolve` writes it)
    #[arg(value_name = "FILE.run.json")]
    path: String,
    /// Show the champion of the first solved generation instead of the run's champion
    #[arg(long)]
    first_solved: bool,
    /// Seconds between two printed frames
    #[arg(long, value_name = "SECONDS", default_value_t = 0.5)]
    every: f64,
    /// Show this genome file on the run's task instead (e.g. one `evolve --flagged-genomes` saved)
    #[arg(long, value_name = "FILE.genome.json", requires = "seed")]
    genome: Option<String>,
    /// The episode seed to run `--genome` on (the saved file's name says it)
    #[arg(long, value_name = "S")]
    seed: Option<u64>,
}

fn main() {
    let args = Args::parse();
    let path = &args.path;
    let every = args.every;
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let run = RunFile::from_json(&text, path).unwrap_or_else(|e| panic!("{e}"));
    let loaded = LoadedTask::new(run.task_definition.clone(), run.creature_definition.clone())
        .unwrap_or_else(|e| panic!("{e}"));
    let task = EvolutionTask::new(loaded).unwrap_or_else(|e| panic!("{e}"));
    let (genome, generation, seed) = match (&args.genome, args.seed) {
        (Some(file), Some(seed)) => {
            let text = std::fs::read_to_string(file).unwrap_or_else(|e| panic!("{file}: {e}"));
            let genome = neat::Genome::from_json(&text).unwrap_or_else(|e| panic!("{file}: {e}"));
            (genome, None, seed)
        }
        _ => champion_of(&run, args.first_solved),
    };
    show(&task, &genome, generation, seed, every);
}

/// The run's champion (or first solved one), its generation and episode seed.
fn champion_of(run: &RunFile, first_solved: bool) -> (neat::Genome, Option<u64>, u64) {
    let entry = if first_solved {
        run.first_solved
            .clone()
            .unwrap_or_else(|| panic!("the run was never solved"))
    } else {
        run.champion.clone()
    };
    let seed = run
        .statistics
        .iter()
        .find(|s| s.neat.generation == entry.generation)
        .map_or(0, |s| s.evaluation_seed);
    (entry.genome.0, Some(entry.generation), seed)
}

/// Prints the episode of `genome` on `task` with episode seed `seed`.
fn show(
    task: &EvolutionTask,
    genome: &neat::Genome,
    generation: Option<u64>,
    seed: u64,
    every: f64,
) {
    let e = evaluate(genome, task, seed, true).unwrap_or_else(|e| panic!("{e}"));
    println!(
        "generation {} fitness {:.3} solved {} frames {} conditions {:?} broken {:?}",
        generation.map_or_else(|| "-".to_string(), |g| g.to_string()),
        e.fitness,
        e.solved(),
        e.frames,
        e.conditions_met,
        e.broken_reason
    );
    let creature = task.loaded().creature();
    let parts = creature.parts.len();
    let dt = task.loaded().dt() as f64;
    let step = ((every / dt).round() as usize).max(1);
    let names: Vec<String> = creature.parts.iter().map(|p| p.name.clone()).collect();
    println!("contact columns: {}", names.join(" "));
    // Contacts are not in the poses; re-run the episode frame by frame.
    let mut ep = Episode::new(task.loaded(), seed);
    let mut net = neat::Network::from_genome(genome).unwrap_or_else(|e| panic!("{e}"));
    let mut inputs = vec![0.0f32; ep.input_count()];
    let mut outputs = vec![0.5f32; ep.output_count()];
    let frames = e.poses.len() / (parts * 7);
    for f in 0..frames {
        if f % step == 0 {
            let p = &e.poses[f * parts * 7..f * parts * 7 + 7];
            let q = (p[3], p[4], p[5], p[6]);
            // World up of the root's local +y: second column of its rotation.
            let up_y = 1.0 - 2.0 * (q.0 * q.0 + q.2 * q.2);
            let contacts: String = (0..parts)
                .map(|i| if ep.part_contact(i) { '#' } else { '.' })
                .collect();
            println!(
                "t {:>5.2}  x {:>6.3} y {:>6.3} z {:>6.3} up_y {:>5.2}  {contacts}",
                f as f64 * dt,
                p[0],
                p[1],
                p[2],
                up_y
            );
        }
        if f + 1 < frames {
            ep.read_sensors(&mut inputs);
            neat::Network::activate(&mut net, &inputs, &mut outputs);
            ep.apply_outputs(&outputs);
            ep.step();
        }
    }
}
