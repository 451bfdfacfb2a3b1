//! Run files of version 2: written and read back unchanged, continued bit for
//! bit (a run stopped and continued from its file gives the uninterrupted
//! run's statistics and champion), version 1 still opening (looking and
//! replays, continuing refused with the reason), hostile edits refused with
//! the field and line:column, and a run file's champion and a plain genome
//! opened like a share link.

mod support;

use sim::evolution::{
    open_genome, open_run_champion, Continuation, Evolution, EvolutionTask, RunFile, RUN_VERSION,
};
use support::unclocked;

const OVERRIDES: &str = r#"{"population_size": 8}"#;

/// A small quad-bot run (population 8) so the tests stay quick.
fn run(seed: u64) -> Evolution {
    let loaded = sim::model::load_builtin_task("quadbot-stand").unwrap_or_else(|e| panic!("{e}"));
    let task = EvolutionTask::new(loaded).unwrap_or_else(|e| panic!("{e}"));
    let mut cfg = task.neat_config().clone();
    cfg.apply_overrides_json(OVERRIDES)
        .unwrap_or_else(|e| panic!("{e}"));
    Evolution::with_config(task, cfg, seed).unwrap_or_else(|e| panic!("{e}"))
}

fn steps(evo: &mut Evolution, n: usize) {
    for _ in 0..n {
        evo.step().unwrap_or_else(|e| panic!("{e}"));
    }
}

fn file_of(evo: &Evolution) -> RunFile {
    let c = Continuation {
        evaluator_source: evo.task().evaluator_source(),
        neat_overrides: OVERRIDES,
    };
    RunFile::from_evolution(evo, 0.0, c).unwrap_or_else(|e| panic!("{e}"))
}

fn v1_text(json: &str) -> String {
    let mut value: serde_json::Value = serde_json::from_str(json).expect("json");
    value["version"] = serde_json::json!(1);
    value
        .as_object_mut()
        .expect("object")
        .remove("resume")
        .expect("resume present");
    serde_json::to_string_pretty(&value).expect("json")
}

#[test]
fn version_2_round_trips_and_continues_bit_for_bit() {
    let mut whole = run(3);
    steps(&mut whole, 4);

    let mut first = run(3);
    steps(&mut first, 2);
    let json = file_of(&first).to_json();
    let back = RunFile::from_json(&json, "x.run.json").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(back.version, RUN_VERSION);
    assert_eq!(back.to_json(), json, "written and read back unchanged");
    let resume = back.resume.as_ref().expect("resume state");
    assert_eq!(resume.neat_overrides, OVERRIDES);
    assert_eq!(resume.evaluator_source, whole.task().evaluator_source());

    let restored = back.continue_run().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(restored.overrides, OVERRIDES);
    let mut continued = restored.evolution;
    assert_eq!(continued.generation(), 2);
    assert_eq!(
        continued.history().len(),
        2,
        "the file's statistics are the history"
    );
    steps(&mut continued, 2);

    assert_eq!(unclocked(continued.history()), unclocked(whole.history()));
    let best = |e: &Evolution| {
        e.population()
            .champion_record()
            .map(|c| c.fitness.to_bits())
    };
    assert_eq!(best(&continued), best(&whole));
    let a = file_of(&continued);
    let b = file_of(&whole);
    assert_eq!(a.champion, b.champion);
    assert_eq!(a.species_champions, b.species_champions);
    assert_eq!(a.resume, b.resume, "the same population to continue from");
}

#[test]
fn version_1_opens_but_does_not_continue() {
    let mut evo = run(5);
    steps(&mut evo, 1);
    let text = v1_text(&file_of(&evo).to_json());
    let v1 = RunFile::from_json(&text, "old.run.json").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(v1.version, 1);
    assert!(v1.resume.is_none());
    let e = v1.continue_run().expect_err("v1 cannot continue");
    assert!(e.message.contains("version 1"), "{e}");
    assert!(e.message.contains("not the population"), "{e}");
    // Looking and replays still work: its champion replays with its stored fitness.
    let opened = open_run_champion(&v1).unwrap_or_else(|e| panic!("{e}"));
    assert!(opened.fitness_matches(), "{}", opened.verdict());
}

#[test]
fn hostile_run_files_are_refused_with_a_location() {
    let mut evo = run(7);
    steps(&mut evo, 1);
    let json = file_of(&evo).to_json();
    let value: serde_json::Value = serde_json::from_str(&json).expect("json");
    let refuse = |edit: &dyn Fn(&mut serde_json::Value), path: &str, words: &str| {
        let mut v = value.clone();
        edit(&mut v);
        let text = serde_json::to_string_pretty(&v).expect("json");
        let e = RunFile::from_json(&text, "bad.run.json").expect_err(path);
        assert_eq!(e.path, path, "{e}");
        assert!(e.to_string().contains(words), "{e}");
        assert!(e.line > 0, "located: {e}");
    };
    refuse(
        &|v| v["resume"]["checkpoint"] = serde_json::json!("not base64!"),
        "resume.checkpoint",
        "not valid base64",
    );
    let truncated = {
        let c = value["resume"]["checkpoint"].as_str().expect("text");
        c[..c.len() / 2 / 4 * 4].to_string()
    };
    refuse(
        &|v| v["resume"]["checkpoint"] = serde_json::json!(truncated),
        "resume.checkpoint",
        "environment checkpoint",
    );
    refuse(
        &|v| v["seed"] = serde_json::json!(8),
        "seed",
        "checkpoint's run seed",
    );
    refuse(
        &|v| v["generations"] = serde_json::json!(5),
        "generations",
        "checkpoint's generation",
    );
    refuse(
        &|v| v["resume"]["neat_overrides"] = serde_json::json!(""),
        "resume.neat_overrides",
        "differs",
    );
    refuse(
        &|v| v["resume"]["evaluator_source"] = serde_json::json!("fitness += 1"),
        "resume.evaluator_source",
        "differs",
    );
    refuse(
        &|v| v["resume"]["extra"] = serde_json::json!(1),
        "resume.extra",
        "unknown field",
    );
    refuse(
        &|v| {
            v.as_object_mut().expect("object").remove("resume");
        },
        "version",
        "needs `resume`",
    );
    refuse(
        &|v| v["version"] = serde_json::json!(1),
        "resume",
        "only version 2",
    );
    refuse(
        &|v| v["version"] = serde_json::json!(3),
        "version",
        "unsupported version 3",
    );
    refuse(
        &|v| v["statistics"][0]["neat"]["generation"] = serde_json::json!(4),
        "statistics[0].neat.generation",
        "out of order",
    );
    // A checkpoint of a population with other output counts does not fit.
    let compact = {
        let loaded =
            sim::model::load_builtin_task("quadbot-stand").unwrap_or_else(|e| panic!("{e}"));
        let task = EvolutionTask::new(loaded)
            .and_then(|t| t.with_mapping(sim::files::MotorMapping::Compact))
            .unwrap_or_else(|e| panic!("{e}"));
        let mut cfg = task.neat_config().clone();
        cfg.apply_overrides_json(OVERRIDES).expect("overrides");
        let mut e = Evolution::with_config(task, cfg, 7).expect("evolution");
        e.step().expect("step");
        file_of(&e).resume.expect("resume").checkpoint
    };
    refuse(
        &|v| v["resume"]["checkpoint"] = serde_json::json!(compact),
        "resume.checkpoint",
        "outputs but the task needs",
    );
}

#[test]
fn a_run_champion_and_a_genome_file_open_like_links() {
    let mut evo = run(11);
    steps(&mut evo, 2);
    let file = file_of(&evo);
    let opened = open_run_champion(&file).unwrap_or_else(|e| panic!("{e}"));
    assert!(opened.fitness_matches(), "{}", opened.verdict());
    assert!(opened.verdict().contains("bit for bit"));
    assert_eq!(
        opened.replay.fitness.to_bits(),
        file.champion.fitness.to_bits()
    );
    // A tampered stored fitness is said, not hidden.
    let mut tampered = file.clone();
    tampered.champion.fitness += 1.0;
    let opened = open_run_champion(&tampered).unwrap_or_else(|e| panic!("{e}"));
    assert!(!opened.fitness_matches());
    assert!(
        opened.verdict().starts_with("MISMATCH"),
        "{}",
        opened.verdict()
    );
    // A plain genome file: replayed, nothing stored to compare with.
    let genome = file.champion.genome.0.to_json();
    let seed = file.statistics[file.champion.generation as usize].evaluation_seed;
    let g = open_genome(&genome, &file.task_json(), &file.creature_json(), seed)
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(g.stored_fitness, None);
    assert!(!g.fitness_matches());
    assert!(g.verdict().contains("stores no fitness"), "{}", g.verdict());
    assert_eq!(g.replay.fitness.to_bits(), file.champion.fitness.to_bits());
    // A genome for another task's counts is refused with the reason.
    let mut one_leg = file.task_definition.clone();
    one_leg.controlled_joints = Some(vec!["hip_fr".to_string()]);
    let one_leg = serde_json::to_string(&one_leg).expect("json");
    let Err(e) = open_genome(&genome, &one_leg, &file.creature_json(), seed) else {
        panic!("a genome with other output counts was accepted");
    };
    assert!(e.contains("the genome's champion"), "{e}");
}
