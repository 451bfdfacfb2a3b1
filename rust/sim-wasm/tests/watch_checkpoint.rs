//! Watch mode and the environment checkpoint, natively: a watched generation
//! ends with the same fitness and flag bits as batch evaluation, and a run
//! restored from a checkpoint continues bit for bit.

use sim::evolution::Watch;
use sim::evolution::{read_checkpoint, write_checkpoint, Evaluator, Evolution, EvolutionTask};

/// A small quad-bot run (population 8), so the test stays quick.
fn run(seed: u64) -> Evolution {
    let loaded = sim::model::load_builtin_task("quadbot-stand").unwrap_or_else(|e| panic!("{e}"));
    let task = EvolutionTask::new(loaded).unwrap_or_else(|e| panic!("{e}"));
    let mut cfg = task.neat_config().clone();
    cfg.apply_overrides_json(r#"{"population_size": 8}"#)
        .unwrap_or_else(|e| panic!("{e}"));
    Evolution::with_config(task, cfg, seed).unwrap_or_else(|e| panic!("{e}"))
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|f| f.to_bits()).collect()
}

#[test]
fn watch_gives_the_bits_of_batch_evaluation() {
    let mut evo = run(5);
    evo.step().expect("generation 0");
    let seed = evo.evaluation_seed();
    let genomes = evo.population().genomes();
    let batch = Evaluator::new(evo.task())
        .evaluate_list(genomes, seed, 0)
        .expect("batch");
    let mut watch = Watch::begin(evo.task(), genomes, seed).expect("watch");
    let parts = evo.task().loaded().creature().parts.len();
    let mut poses = Vec::new();
    watch.write_poses(&mut poses);
    assert_eq!(poses.len(), genomes.len() * parts * 7, "poses at rest");
    while !watch.done() {
        watch.step(7);
    }
    assert_eq!(bits(&watch.fitness()), bits(&batch.fitness));
    assert_eq!(watch.flags(), batch.flags);
    assert_eq!(watch.creature_steps(), batch.creature_steps);
    poses.clear();
    watch.write_poses(&mut poses);
    assert_eq!(poses.len(), genomes.len() * parts * 7, "final poses");
}

#[test]
fn checkpoint_round_trip_continues_bit_identically() {
    let mut evo = run(9);
    evo.step().expect("generation 0");
    let source = evo.task().evaluator_source().to_string();
    let bytes = write_checkpoint(&evo, &source, r#"{"population_size": 8}"#);
    let base = EvolutionTask::new(
        sim::model::load_builtin_task("quadbot-stand").unwrap_or_else(|e| panic!("{e}")),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let restored = read_checkpoint(&bytes, base).expect("restores");
    assert_eq!(restored.overrides, r#"{"population_size": 8}"#);
    let mut again = restored.evolution;
    assert_eq!(
        write_checkpoint(&again, &source, &restored.overrides),
        bytes,
        "the same bytes again"
    );
    evo.set_keep_history(false);
    for _ in 0..2 {
        let a = evo.step().expect("original");
        let b = again.step().expect("restored");
        assert_eq!(a.neat, b.neat);
        assert_eq!(a.creature_steps, b.creature_steps);
    }
    assert_eq!(evo.population().to_bytes(), again.population().to_bytes());

    let mut bad = bytes.clone();
    bad[0] = b'X';
    let base = evo.task().clone();
    assert!(read_checkpoint(&bad, base).is_err(), "bad magic refused");
}

#[test]
fn the_web_report_has_the_shape_the_page_reads() {
    let mut evo = run(2);
    let report = evo.step().expect("generation 0");
    let view = serde_json::to_value(sim::evolution::ReportView::from(&report)).expect("json");
    let keys: Vec<&str> = view
        .as_object()
        .expect("object")
        .keys()
        .map(String::as_str)
        .collect();
    let mut want = vec![
        "generation",
        "best",
        "mean",
        "bestEver",
        "species",
        "championIndex",
        "championNodes",
        "championHidden",
        "championConnections",
        "evaluations",
        "solvedCount",
        "brokenCount",
        "energyFlaggedCount",
        "championSolved",
        "firstSolvedGeneration",
        "evaluationSeed",
        "creatureSteps",
    ];
    let mut got = keys.clone();
    got.sort_unstable();
    want.sort_unstable();
    assert_eq!(got, want);
    let species = &view["species"][0];
    let mut sk: Vec<&str> = species
        .as_object()
        .expect("species")
        .keys()
        .map(String::as_str)
        .collect();
    sk.sort_unstable();
    assert_eq!(sk, ["best", "id", "size", "stagnation"]);
    assert_eq!(view["creatureSteps"], report.creature_steps);
    assert_eq!(
        report.creature_steps,
        8 * u64::from(evo.task().loaded().frames())
    );
}
