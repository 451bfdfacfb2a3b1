//! The imported figure and spider, as a user gets them (the size the
//! importer offers, the body detail it chooses), can evolve *stand* (hold
//! standing) for a few generations without a physics blow-up.

mod import_util;

use sim::episode::import_with_detail;
use sim::evolution::{Evolution, EvolutionTask};
use sim::files::CreatureDef;
use sim::model::ImportOptions;

fn stand_json(creature: &CreatureDef, seconds: f64, population: u32) -> String {
    let root = &creature.parts[0].name;
    format!(
        r#"{{
  "name": "{n}-stand",
  "description": "Hold standing: the root's height times the elapsed time.",
  "creature": "{n}",
  "episode_seconds": {seconds},
  "population": {population},
  "evaluator": "fitness += {root}.y * time",
  "sensors": [{{"type": "walk"}}, {{"type": "up", "part": "{root}"}}],
  "motor_mapping": "paper",
  "solved": {{"description": "root kept above half its start height", "all": [{{"type": "always", "slot": "{root}.up_y", "at_least": 0.5}}]}}
}}"#,
        n = creature.name
    )
}

fn evolve(file: &str, name: &str, scale: f64) {
    let bytes = import_util::model(file);
    let options = ImportOptions {
        name: name.to_string(),
        scale,
        ..ImportOptions::default()
    };
    let r = import_with_detail(&bytes, &options, None, None)
        .expect("imports")
        .imported
        .result;
    let creature = CreatureDef::from_json(&r.creature_json, "c.creature.json").expect("loads");
    let task = EvolutionTask::from_json(
        &stand_json(&creature, 3.0, 30),
        "t.task.json",
        &r.creature_json,
        "c.creature.json",
    )
    .unwrap_or_else(|e| panic!("{e:?}"));
    let mut broken = 0;
    for seed in [7, 8, 9] {
        let mut evo = Evolution::new(task.clone(), seed).expect("evolution");
        for g in 0..3 {
            for e in evo
                .evaluate()
                .expect("evaluate")
                .iter()
                .filter(|e| e.broken())
            {
                println!("  broken after {} frames: {:?}", e.frames, e.broken_reason);
            }
            let rep = evo.step().expect("generation");
            println!(
                "{file} gen {g}: best {:.3} mean {:.3} broken {}",
                rep.neat.best_fitness, rep.neat.mean_fitness, rep.broken_count
            );
            broken += rep.broken_count;
        }
    }
    assert_eq!(
        broken, 0,
        "{file}: {broken} episodes blew up in 3 generations"
    );
}

#[test]
fn figure_evolves_stand_without_blowups() {
    evolve("RiggedFigure.glb", "figure", 1.0);
}

#[test]
fn spider_evolves_stand_without_blowups() {
    // 0.157: 0.48 m across, the size the importer offers.
    evolve("spider-animations.glb", "spider", 0.157);
}
