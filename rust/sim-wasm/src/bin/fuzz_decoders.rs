//! `fuzz_decoders`: feeds random and mutated inputs to every decoder of
//! untrusted input (share links, genome files, genome lists, run files,
//! creature and task files, environment checkpoints, rigged glTF models for
//! the importer) and counts panics,
//! with the longest time and the most memory one input took.
//!
//! `cargo run --release -p sim-wasm --bin fuzz_decoders -- --iterations 1000000`
//! splits the iterations evenly over the targets (rounding up). Seeds are real inputs: the
//! built-in creature and task files, and a short run of `quadbot-stand`
//! (its champion's link, genome, run file in versions 2 and 1, and the
//! environment checkpoint), and the glTF models in `--models` (default `web/public/models`:
//! every `.glb`/`.gltf` there; an import that succeeds must also load as a
//! creature, or it counts as a panic). Inputs are never cut below the largest
//! seed, so a model is mutated, not just truncated. The last line is one JSON object:
//! `{"inputs", "panics", "targets": [{"name", "inputs", "accepted", "panics",
//! "max_ms", "max_memory_bytes"}...]}`. Exit code 1 when anything panicked.

use clap::Parser;
use sim::cli::{example_models_dir, read_models, run_target, MemoryProbe, Target};
use sim::evolution::{
    champion_link, load_files, read_checkpoint, write_checkpoint, Continuation, Evolution, RunFile,
    RunFiles,
};
use sim::files::{
    builtin_files, genome_list, CreatureDef, ShareLink, TaskDef, CREATURE_SUFFIX, TASK_SUFFIX,
};
use sim::model::{import_creature, BodyPlan, ImportFailure, ImportOptions, TaskFiles};
use std::alloc::{GlobalAlloc, Layout, System};
use std::process::ExitCode;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Counts the heap in use and its peak, so each input's memory is measured.
struct CountingAllocator;

static IN_USE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call forwards to the system allocator unchanged; the
// counters are plain atomics and never affect what is allocated.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract is passed on to System.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let now = IN_USE.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
            PEAK.fetch_max(now, Ordering::Relaxed);
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: as above.
        unsafe { System.dealloc(ptr, layout) };
        IN_USE.fetch_sub(layout.size(), Ordering::Relaxed);
    }
}

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

fn reset_peak() -> usize {
    let now = IN_USE.load(Ordering::Relaxed);
    PEAK.store(now, Ordering::Relaxed);
    now
}

fn peak() -> usize {
    PEAK.load(Ordering::Relaxed)
}

/// Fuzzes every decoder of untrusted input and counts panics.
#[derive(Debug, Parser)]
#[command(name = "fuzz_decoders")]
struct Args {
    /// Inputs in total, split evenly over the decoders
    #[arg(long, value_name = "N", default_value_t = 100_000)]
    iterations: u64,
    /// Seed of the mutation RNG (a run is reproducible from it)
    #[arg(long, value_name = "S", default_value_t = 1)]
    seed: u64,
    /// Longest input fed, in bytes
    #[arg(long, value_name = "BYTES", default_value_t = 1 << 16)]
    max_len: usize,
    /// Folder of `.glb`/`.gltf` models seeding the importer target
    #[arg(long, value_name = "DIR")]
    models: Option<std::path::PathBuf>,
}

/// The real inputs the mutations start from.
struct Seeds {
    tasks: Vec<Vec<u8>>,
    creatures: Vec<Vec<u8>>,
    link: String,
    genome_json: String,
    genome_bin: Vec<u8>,
    genome_list: Vec<u8>,
    run_files: Vec<String>,
    checkpoint: Vec<u8>,
    task_json: String,
    creature_json: String,
}

fn seeds() -> Result<Seeds, String> {
    let mut tasks = Vec::new();
    let mut creatures = Vec::new();
    for (name, text) in builtin_files() {
        if name.ends_with(TASK_SUFFIX) {
            tasks.push(text.as_bytes().to_vec());
        } else if name.ends_with(CREATURE_SUFFIX) {
            creatures.push(text.as_bytes().to_vec());
        }
    }
    let quadbot = TaskFiles::builtin("quadbot-stand").map_err(|e| e.to_string())?;
    let (task_json, creature_json) = (quadbot.task_json, quadbot.creature_json);
    let task = load_files(&task_json, "quadbot-stand", &creature_json, "quadbot")?;
    let mut cfg = task.neat_config().clone();
    cfg.population_size = 8;
    let mut evo = Evolution::with_config(task, cfg, 1).map_err(|e| e.to_string())?;
    evo.step().map_err(|e| e.to_string())?;
    let champion = evo.last_champion().ok_or("no champion")?.clone();
    let files = RunFiles {
        task_json: &task_json,
        creature_json: &creature_json,
        task_builtin: Some("quadbot-stand"),
        creature_builtin: Some("quadbot"),
    };
    let link = champion_link(files, evo.task(), "", evo.seed(), &champion)?.encode();
    let continuation = Continuation {
        evaluator_source: evo.task().evaluator_source(),
        neat_overrides: r#"{"population_size": 8}"#,
    };
    let run = RunFile::from_evolution(&evo, 0.0, continuation).map_err(|e| e.to_string())?;
    // Version 2 (with the population checkpoint) and the same run as version 1.
    let mut v1 = run.clone();
    v1.version = sim::evolution::RUN_VERSION_LOOK_ONLY;
    v1.resume = None;
    Ok(Seeds {
        tasks,
        creatures,
        link,
        genome_json: champion.genome.to_json(),
        genome_bin: champion.genome.to_bytes(),
        genome_list: genome_list::encode(evo.population().genomes()),
        run_files: vec![run.to_json(), v1.to_json()],
        checkpoint: write_checkpoint(&evo, evo.task().evaluator_source(), ""),
        task_json,
        creature_json,
    })
}

fn text(bytes: &[u8]) -> Option<&str> {
    std::str::from_utf8(bytes).ok()
}

fn main() -> ExitCode {
    let args = Args::parse();
    let s = match seeds() {
        Ok(s) => s,
        Err(e) => {
            eprintln!("fuzz_decoders: could not build the seed inputs: {e}");
            return ExitCode::from(2);
        }
    };
    let base = match load_files(&s.task_json, "quadbot-stand", &s.creature_json, "quadbot") {
        Ok(t) => t,
        Err(e) => {
            eprintln!("fuzz_decoders: {e}");
            return ExitCode::from(2);
        }
    };
    let models_dir = args.models.clone().unwrap_or_else(example_models_dir);
    let models = match read_models(&models_dir) {
        Ok(m) if !m.is_empty() => m,
        Ok(_) => {
            eprintln!(
                "fuzz_decoders: no .glb/.gltf models in {} (pass --models DIR)",
                models_dir.display()
            );
            return ExitCode::from(2);
        }
        Err(e) => {
            eprintln!("fuzz_decoders: {e}");
            return ExitCode::from(2);
        }
    };
    let link_record = ShareLink::decode(&s.link)
        .map(|l| l.to_record())
        .unwrap_or_default();
    let targets: Vec<Target> = vec![
        Target {
            name: "share link (text)",
            seeds: vec![s.link.clone().into_bytes()],
            text: true,
            decode: Box::new(|b: &[u8]| text(b).is_some_and(|t| ShareLink::decode(t).is_ok())),
        },
        Target {
            name: "share link (record)",
            seeds: vec![link_record],
            text: false,
            decode: Box::new(|b: &[u8]| ShareLink::from_record(b).is_ok()),
        },
        Target {
            name: "genome file (JSON)",
            seeds: vec![s.genome_json.clone().into_bytes()],
            text: true,
            decode: Box::new(|b: &[u8]| {
                text(b).is_some_and(|t| neat::Genome::from_json(t).is_ok())
            }),
        },
        Target {
            name: "genome (binary)",
            seeds: vec![s.genome_bin.clone()],
            text: false,
            decode: Box::new(|b: &[u8]| neat::Genome::from_bytes(b).is_ok()),
        },
        Target {
            name: "genome list",
            seeds: vec![s.genome_list.clone()],
            text: false,
            decode: Box::new(|b: &[u8]| genome_list::decode(b).is_ok()),
        },
        Target {
            name: "run file",
            seeds: s.run_files.iter().map(|t| t.clone().into_bytes()).collect(),
            text: true,
            decode: Box::new(|b: &[u8]| {
                text(b).is_some_and(|t| RunFile::from_json(t, "fuzz.run.json").is_ok())
            }),
        },
        Target {
            name: "creature file",
            seeds: s.creatures.clone(),
            text: true,
            decode: Box::new(|b: &[u8]| {
                // The file's own checks, then the body plan's geometric ones.
                text(b).is_some_and(|t| {
                    CreatureDef::from_json(t, "fuzz.creature.json")
                        .is_ok_and(|c| BodyPlan::of(&c).is_ok())
                })
            }),
        },
        Target {
            name: "task file",
            seeds: s.tasks.clone(),
            text: true,
            decode: Box::new(|b: &[u8]| {
                text(b).is_some_and(|t| TaskDef::from_json(t, "fuzz.task.json").is_ok())
            }),
        },
        Target {
            name: "environment checkpoint",
            seeds: vec![s.checkpoint.clone()],
            text: false,
            decode: Box::new(|b: &[u8]| read_checkpoint(b, base.clone()).is_ok()),
        },
        Target {
            name: "glTF model (import)",
            seeds: models.into_iter().map(|(_, bytes)| bytes).collect(),
            text: false,
            decode: Box::new(|b: &[u8]| {
                // An accepted import must be a valid creature: a failure here
                // is the importer's bug, so it is counted as a panic.
                match import_creature(b, &ImportOptions::default()) {
                    Ok(_) => true,
                    Err(ImportFailure::Import(_)) => false,
                    Err(ImportFailure::Invalid(e)) => {
                        panic!("import gave an invalid creature: {e}")
                    }
                }
            }),
        },
    ];
    let per = args.iterations.div_ceil(targets.len() as u64).max(1);
    let probe = MemoryProbe {
        reset: reset_peak,
        peak,
    };
    // Panics are caught and counted; their default report would drown the output.
    std::panic::set_hook(Box::new(|_| {}));
    let mut rows = Vec::new();
    let (mut inputs, mut panics) = (0u64, 0u64);
    for (i, t) in targets.iter().enumerate() {
        let longest_seed = t.seeds.iter().map(Vec::len).max().unwrap_or(0);
        let r = run_target(
            t,
            per,
            args.seed.wrapping_add(i as u64),
            args.max_len.max(longest_seed),
            Some(probe),
        );
        println!(
            "{:<24} {:>9} inputs {:>9} accepted {:>4} panics  max {:>8.3} ms  max {:>9} bytes held",
            t.name,
            r.inputs,
            r.accepted,
            r.panics,
            r.max_time.as_secs_f64() * 1000.0,
            r.max_memory_bytes
        );
        if let Some(p) = &r.first_panic {
            println!(
                "  first panicking input ({} bytes): {:02x?}",
                p.len(),
                &p[..p.len().min(64)]
            );
        }
        inputs += r.inputs;
        panics += r.panics;
        rows.push(serde_json::json!({
            "name": t.name,
            "inputs": r.inputs,
            "accepted": r.accepted,
            "panics": r.panics,
            "max_ms": r.max_time.as_secs_f64() * 1000.0,
            "max_memory_bytes": r.max_memory_bytes,
        }));
    }
    let _ = std::panic::take_hook();
    println!(
        "{}",
        serde_json::json!({"inputs": inputs, "panics": panics, "targets": rows})
    );
    if panics > 0 {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    }
}
