//! The two-stage task `quadbot-wave` (issue 9 §5, the paper's evolving on
//! top of old behaviour): it takes a `quadbot-stand` champion as it is (same
//! inputs and outputs), that champion already stands on it but does not
//! wave (so the task asks for new behaviour on top of the old), and a run
//! seeded from it starts where the stand left off: its first generation
//! holds the champion unchanged, so it scores at least what the champion
//! scores.
//!
//! The stand champion is the 30-generation one of the share-link fixture
//! (`tests/links/quadbot-stand.link`). How much the seeding saves is measured
//! by `npm run bench:share` (its `incremental` entry), not here.

use neat::Genome;
use sim::evolution::{evaluate_genomes, load_files, Evolution, EvolutionTask};
use sim::files::{builtin_text, ShareLink, TaskGroup};

fn builtin(file: &str) -> String {
    builtin_text(file)
        .unwrap_or_else(|| panic!("{file}: not built in"))
        .to_string()
}

/// `quadbot-wave` scored as it is, or with another task's solved criterion.
fn wave(solved_from: Option<&str>) -> EvolutionTask {
    let mut text = builtin("quadbot-wave.task.json");
    if let Some(other) = solved_from {
        let mut wave: serde_json::Value = serde_json::from_str(&text).expect("JSON");
        let other: serde_json::Value = serde_json::from_str(&builtin(other)).expect("JSON");
        wave["solved"] = other["solved"].clone();
        text = wave.to_string();
    }
    load_files(
        &text,
        "quadbot-wave",
        &builtin("quadbot.creature.json"),
        "quadbot",
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

/// The fixture's stand champion and the episode seed it was scored on.
fn stand_champion() -> (Genome, u64) {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/links/quadbot-stand.link");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let link = ShareLink::decode(text.trim()).unwrap_or_else(|e| panic!("{e}"));
    (link.genome, link.episode_seed)
}

#[test]
fn wave_is_a_two_stage_task_a_stand_champion_fits() {
    let task = wave(None);
    assert_eq!(task.loaded().task().group, TaskGroup::TwoStage);
    let stand = load_files(
        &builtin("quadbot-stand.task.json"),
        "quadbot-stand",
        &builtin("quadbot.creature.json"),
        "quadbot",
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(task.loaded().input_count(), stand.loaded().input_count());
    assert_eq!(task.loaded().output_count(), stand.loaded().output_count());
    assert!(task
        .loaded()
        .task()
        .solved
        .description
        .contains("front-right"));
}

#[test]
fn the_stand_champion_stands_on_the_wave_task_but_does_not_wave() {
    let (genome, seed) = stand_champion();
    let waved =
        &evaluate_genomes(&wave(None), std::slice::from_ref(&genome), seed).expect("evaluates")[0];
    assert!(
        !waved.solved(),
        "the stand champion already waves: the task asks for nothing new"
    );
    assert!(!waved.broken());
    let stood = &evaluate_genomes(&wave(Some("quadbot-stand.task.json")), &[genome], seed)
        .expect("evaluates")[0];
    assert!(
        stood.solved(),
        "the stand champion does not stand through the wave's episode"
    );
}

#[test]
fn a_seeded_run_starts_from_the_champion_unchanged() {
    let (genome, _) = stand_champion();
    let task = wave(None);
    let cfg = task.neat_config().clone();
    let mut evo = Evolution::from_champion(task, cfg, &genome, 7).expect("the stand champion fits");
    let seed = evo.evaluation_seed();
    let own = evaluate_genomes(evo.task(), &[genome], seed).expect("evaluates")[0].fitness;
    let report = evo.step().expect("a generation");
    assert!(
        report.neat.best_fitness >= own,
        "best {} of the seeded generation is below the champion's own {own}",
        report.neat.best_fitness
    );
    // Mutated copies, not clones: the generation is not one fitness repeated.
    assert!(report.neat.mean_fitness < report.neat.best_fitness);
}
