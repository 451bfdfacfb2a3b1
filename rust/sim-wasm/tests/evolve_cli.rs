//! The `evolve` command end to end: a run stopped after 10 generations and
//! continued with `--resume` for 5 more gives the champion fitness bits, the
//! statistics and the population of 15 uninterrupted generations (other
//! thread counts, too); `--from` starts a new run from a run file's or a
//! genome file's champion; a version 1 file is refused by `--resume` with the
//! reason; `--flagged-genomes` saves an episode the energy audit broke; a
//! champion whose episode ended early is reported as such, not as every
//! condition unmet.

mod support;

use sim::evolution::{evaluate, evaluation_seed, RunFile};
use std::path::{Path, PathBuf};
use support::unclocked;

const NEAT: &str = r#"{"population_size": 12}"#;
/// The small quadbot-stand run every test evolves.
const STAND: [&str; 4] = ["--task", "quadbot-stand", "--neat", NEAT];

fn scratch(name: &str) -> PathBuf {
    support::scratch("evolve-cli", name)
}

/// Runs `evolve` with `args`; returns (success, stdout + stderr).
fn evolve(args: &[&str]) -> (bool, String) {
    support::run_command(env!("CARGO_BIN_EXE_evolve"), args)
}

fn ok(args: &[&str]) -> String {
    let (success, text) = evolve(args);
    assert!(success, "evolve {args:?} failed:\n{text}");
    text
}

fn read(path: &Path) -> RunFile {
    let text = std::fs::read_to_string(path).expect("run file written");
    RunFile::from_json(&text, &path.display().to_string()).unwrap_or_else(|e| panic!("{e}"))
}

/// One generation of quadbot-stand (seed 9) started from the champion in `from`.
fn seeded_from(from: &Path, out: &Path) -> String {
    ok(&[
        &STAND[..],
        &[
            "--seed",
            "9",
            "--generations",
            "1",
            "--from",
            s(from),
            "--out",
            s(out),
        ],
    ]
    .concat())
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

#[test]
fn ten_then_five_more_equals_fifteen() {
    let dir = scratch("resume");
    let (first, more, whole) = (
        dir.join("a.run.json"),
        dir.join("b.run.json"),
        dir.join("c.run.json"),
    );
    let common = [&STAND[..], &["--seed", "3"]].concat();
    ok(&[
        &common[..],
        &["--generations", "10", "--threads", "1", "--out", s(&first)],
    ]
    .concat());
    let log = ok(&[
        "--resume",
        s(&first),
        "--generations",
        "5",
        "--threads",
        "2",
        "--out",
        s(&more),
    ]);
    assert!(log.contains("continuing"), "{log}");
    ok(&[&common[..], &["--generations", "15", "--out", s(&whole)]].concat());

    let (b, c) = (read(&more), read(&whole));
    assert_eq!(b.generations, 15);
    assert_eq!(
        b.champion.fitness.to_bits(),
        c.champion.fitness.to_bits(),
        "champion fitness bits"
    );
    assert_eq!(b.champion, c.champion);
    assert_eq!(unclocked(&b.statistics), unclocked(&c.statistics));
    assert_eq!(b.resume, c.resume, "the same population to continue from");
    assert_eq!(b.species_champions, c.species_champions);
    assert_eq!(
        b.resume.as_ref().map(|r| r.neat_overrides.as_str()),
        Some(NEAT)
    );
    assert!(
        b.wall_seconds >= read(&first).wall_seconds,
        "wall times add up"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn from_starts_a_new_run_on_a_saved_champion() {
    let dir = scratch("from");
    let (source, seeded, genome, from_genome) = (
        dir.join("a.run.json"),
        dir.join("b.run.json"),
        dir.join("champion.genome.json"),
        dir.join("c.run.json"),
    );
    ok(&[
        &STAND[..],
        &["--seed", "5", "--generations", "3", "--out", s(&source)],
    ]
    .concat());
    let a = read(&source);
    let champion = &a.champion.genome.0;
    let log = seeded_from(&source, &seeded);
    assert!(
        log.contains("starting from the champion of run file"),
        "{log}"
    );
    let b = read(&seeded);
    // Generation 0 is the champion and copies with other weights: the same
    // structure, and at least as fit as the exact copy among them.
    let first = &b.statistics[0].neat;
    assert_eq!(first.champion_nodes, champion.nodes().len());
    let task = sim::evolution::EvolutionTask::new(
        sim::model::load_builtin_task("quadbot-stand").unwrap_or_else(|e| panic!("{e}")),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let copy = evaluate(champion, &task, evaluation_seed(9, 0), false).expect("evaluates");
    assert!(
        first.best_fitness >= copy.fitness,
        "{} < {}",
        first.best_fitness,
        copy.fitness
    );
    // A plain genome file works the same way.
    std::fs::write(&genome, champion.to_json()).expect("genome file");
    let log = seeded_from(&genome, &from_genome);
    assert!(log.contains("starting from the genome file"), "{log}");
    assert_eq!(
        unclocked(&read(&from_genome).statistics),
        unclocked(&b.statistics),
        "the same champion and seed give the same run"
    );
    // A genome that does not fit the task is refused with the counts.
    let (success, text) = evolve(&[
        "--task",
        "spider-walk",
        "--generations",
        "1",
        "--from",
        s(&genome),
        "--out",
        s(&dir.join("x.run.json")),
    ]);
    assert!(!success);
    assert!(
        text.contains("inputs and") && text.contains("outputs"),
        "{text}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn resume_refuses_a_version_1_file_with_the_reason() {
    let dir = scratch("v1");
    let path = dir.join("a.run.json");
    ok(&[
        "--task",
        "quadbot-stand",
        "--neat",
        NEAT,
        "--generations",
        "1",
        "--out",
        s(&path),
    ]);
    let mut value: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).expect("file")).expect("json");
    value["version"] = serde_json::json!(1);
    value.as_object_mut().expect("object").remove("resume");
    std::fs::write(&path, value.to_string()).expect("write");
    let (success, text) = evolve(&["--resume", s(&path), "--generations", "1"]);
    assert!(!success);
    assert!(
        text.contains("version 1 run file") && text.contains("evolve --from"),
        "{text}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn flagged_genomes_saves_the_episode_the_audit_broke() {
    let dir = scratch("flagged");
    let saved = dir.join("flagged");
    // The glitch of tests/energy_audit.rs (quadbot-stand's episode seed does
    // not change its start, so it breaks in generation 0 too): the first
    // genome of a population started from it is the genome itself.
    let glitch = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/quadbot-stand-seed1-gen115-free-energy.genome.json");
    let text = ok(&[
        &STAND[..],
        &[
            "--seed",
            "3",
            "--generations",
            "1",
            "--from",
            s(&glitch),
            "--flagged-genomes",
            s(&saved),
            "--out",
            s(&dir.join("run.json")),
        ],
    ]
    .concat());
    let episode = evaluation_seed(3, 0);
    let name = format!("quadbot-stand-seed3-gen0-genome0-episode{episode}.genome.json");
    assert!(
        text.contains("flagged: genome 0 of generation 0 (free energy at 1.15 s"),
        "{text}"
    );
    assert!(text.contains(&name), "{text}");
    let written = std::fs::read_to_string(saved.join(&name)).expect("genome file written");
    let genome = neat::Genome::from_json(&written).unwrap_or_else(|e| panic!("{e}"));
    let fixture = std::fs::read_to_string(&glitch).expect("fixture");
    assert_eq!(
        genome,
        neat::Genome::from_json(&fixture).unwrap_or_else(|e| panic!("{e}"))
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_champion_whose_episode_ended_early_is_reported_so() {
    let dir = scratch("ended-early");
    let creatures = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../web/public/creatures");
    let mut task: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(creatures.join("quadbot-stand.task.json")).expect("task"),
    )
    .expect("task JSON");
    task["name"] = serde_json::json!("stand-briefly");
    task["evaluator"] = serde_json::json!("fitness += body.y\nend if time >= 0.5");
    let path = dir.join("stand-briefly.task.json");
    std::fs::write(&path, task.to_string()).expect("write task");
    std::fs::copy(
        creatures.join("quadbot.creature.json"),
        dir.join("quadbot.creature.json"),
    )
    .expect("copy creature");
    let text = ok(&[
        "--task",
        s(&path),
        "--neat",
        NEAT,
        "--generations",
        "1",
        "--out",
        s(&dir.join("run.json")),
    ]);
    assert!(
        text.contains("its episode ended at 0.50 s of 5.00 s") && !text.contains("NOT met"),
        "{text}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
