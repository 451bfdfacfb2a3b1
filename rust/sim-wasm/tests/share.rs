//! Share links of real champions: made from a run, opened against the
//! built-in files, replayed with the stored fitness bits; changed files and
//! hostile links are said, not hidden; the animation export of the replay.

use sim::evolution::{champion_link, load_files, open_link, Evolution, RunFiles};
use sim::export::{export_animation, ExportOptions};
use sim::files::{FileRef, ShareLink};
use std::path::PathBuf;

fn builtin(name: &str) -> String {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../web/public/creatures")
        .join(name);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// A small run of a built-in task: `generations` generations, population 12
/// (the task text changes, so links embed it; the creature stays built-in).
fn run(task: &str, creature: &str, generations: u32) -> (String, String, Evolution) {
    let mut def: serde_json::Value =
        serde_json::from_str(&builtin(&format!("{task}.task.json"))).expect("task JSON");
    def["population"] = serde_json::json!(12);
    let task_json = serde_json::to_string_pretty(&def).expect("JSON");
    let creature_json = builtin(&format!("{creature}.creature.json"));
    let t =
        load_files(&task_json, task, &creature_json, creature).unwrap_or_else(|e| panic!("{e}"));
    let mut evo = Evolution::new(t, 5).unwrap_or_else(|e| panic!("{e}"));
    for _ in 0..generations {
        evo.step().unwrap_or_else(|e| panic!("{e}"));
    }
    (task_json, creature_json, evo)
}

/// The link of `evo`'s last champion, scored by its task in force.
fn link_of(
    evo: &Evolution,
    task_json: &str,
    creature_json: &str,
    creature_builtin: Option<&str>,
    overrides: &str,
) -> ShareLink {
    let champion = evo.last_champion().expect("champion").clone();
    let files = RunFiles {
        task_json,
        creature_json,
        task_builtin: None,
        creature_builtin,
    };
    champion_link(files, evo.task(), overrides, evo.seed(), &champion).expect("link")
}

#[test]
fn a_champion_link_replays_with_the_stored_fitness_bits() {
    let (task_json, creature_json, evo) = run("quadbot-stand", "quadbot", 2);
    let link = link_of(&evo, &task_json, &creature_json, Some("quadbot"), "");
    assert!(matches!(link.task, FileRef::Embedded(_)));
    assert!(matches!(link.creature, FileRef::Builtin { .. }));
    assert_eq!(link.evaluator, None);
    let text = link.encode();
    assert!(text.len() < 4000, "{} characters", text.len());

    let opened = open_link(
        ShareLink::decode(&text).expect("decodes"),
        "",
        &creature_json,
    )
    .expect("opens");
    assert!(opened.files_match);
    assert!(
        opened.fitness_matches(),
        "{} vs {}",
        opened.replay.fitness,
        opened.link.fitness
    );
    assert_eq!(opened.replay.fitness.to_bits(), link.fitness.to_bits());
    let parts = opened.task.loaded().creature().parts.len();
    assert_eq!(
        opened.replay.poses.len(),
        (opened.task.loaded().frames() as usize + 1) * parts * 7
    );

    // A changed built-in creature file is said (the replay still runs).
    let changed = creature_json.replacen("\"density\": 400", "\"density\": 401", 1);
    assert_ne!(changed, creature_json);
    let opened =
        open_link(ShareLink::decode(&text).expect("decodes"), "", &changed).expect("opens");
    assert!(!opened.files_match);
    assert!(!opened.fitness_matches());
}

#[test]
fn an_edited_evaluator_travels_with_the_link() {
    let (task_json, creature_json, mut evo) = run("quadbot-stand", "quadbot", 1);
    let edited = evo
        .task()
        .with_evaluator("fitness += body.y * time * 2")
        .expect("compiles");
    evo.set_task(edited).expect("same task");
    evo.step().expect("generation");
    let link = link_of(
        &evo,
        &task_json,
        &creature_json,
        None,
        "{\"weight_mutate_prob\": 0.5}",
    );
    assert_eq!(
        link.evaluator.as_deref(),
        Some("fitness += body.y * time * 2")
    );
    let opened =
        open_link(ShareLink::decode(&link.encode()).expect("decodes"), "", "").expect("opens");
    assert!(opened.fitness_matches());
    assert_eq!(
        opened.task.evaluator_source(),
        "fitness += body.y * time * 2"
    );
}

#[test]
fn links_that_do_not_fit_their_task_are_refused_with_a_reason() {
    let (task_json, creature_json, evo) = run("quadbot-stand", "quadbot", 1);
    let good = link_of(&evo, &task_json, &creature_json, None, "");

    // A genome for another task (31 inputs): refused, naming the counts.
    let mut other = good.clone();
    other.task = FileRef::Embedded(builtin("spider-walk.task.json"));
    other.creature = FileRef::Embedded(builtin("spider.creature.json"));
    let e = open_link(other, "", "").expect_err("refused");
    assert!(e.contains("inputs") && e.contains("outputs"), "{e}");

    let mut bad = good.clone();
    bad.evaluator = Some("fitness += nosuch.y".into());
    let e = open_link(bad, "", "").expect_err("refused");
    assert!(
        e.contains("evaluator does not compile") && e.contains("nosuch"),
        "{e}"
    );

    let mut bad = good.clone();
    bad.neat_overrides = "{\"weight_mutate_prob\": 7}".into();
    let e = open_link(bad, "", "").expect_err("refused");
    assert!(e.contains("NEAT settings are refused"), "{e}");

    let mut bad = good;
    bad.task = FileRef::Embedded("{\"name\": 3}".into());
    let e = open_link(bad, "", "").expect_err("refused");
    assert!(e.contains("task does not load"), "{e}");
}

#[test]
fn the_replay_exports_as_an_animation() {
    let (task_json, creature_json, evo) = run("spider-walk", "spider", 1);
    let link = link_of(&evo, &task_json, &creature_json, Some("spider"), "");
    let opened = open_link(link, "", &creature_json).expect("opens");
    let loaded = opened.task.loaded();
    let s = export_animation(
        &loaded.part_shapes(),
        &opened.replay.poses,
        f64::from(loaded.dt()),
        &ExportOptions::default(),
    )
    .expect("exports");
    let g = gltf::Gltf::from_slice(&s.glb).expect("valid glTF");
    assert_eq!(g.nodes().count(), loaded.creature().parts.len() + 1);
    assert_eq!(
        g.animations().next().map(|a| a.channels().count()),
        Some(2 * loaded.creature().parts.len())
    );
    assert!(s.clip.keys_written < s.clip.keys_sampled);
}
