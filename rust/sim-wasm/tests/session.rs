//! The run session (`sim::evolution::Session`) the page's environment worker
//! and the Python package both host: an evaluator set mid-run waits for the
//! next generation, and the generation it arrived in is replayed and shared
//! with the evaluator that scored it; an invalid one leaves the last valid
//! one in force; a checkpoint carries the evaluator waiting to apply;
//! advancing drops the generation's watch; evaluating in ranges and
//! advancing is the same run, bit for bit, as `step`.

use sim::evolution::{open_link, EvolutionTask, RunFiles, Session};

const NEAT: &str = r#"{"population_size": 12}"#;

fn task() -> EvolutionTask {
    let loaded = sim::model::load_builtin_task("quadbot-stand").unwrap_or_else(|e| panic!("{e}"));
    EvolutionTask::new(loaded).unwrap_or_else(|e| panic!("{e}"))
}

fn session(seed: u64) -> Session {
    Session::start(task(), NEAT, seed, None).expect("session")
}

/// One generation evaluated in two ranges here, then advanced.
fn generation(s: &mut Session) -> sim::evolution::GenerationReport {
    s.begin_generation().expect("begins");
    let n = s.evolution().population().size();
    let mut a = s.evaluate_range(0, n / 2).expect("first half");
    let b = s.evaluate_range(n / 2, n).expect("second half");
    a.fitness.extend(b.fitness);
    a.flags.extend(b.flags);
    a.creature_steps += b.creature_steps;
    s.advance(&a.fitness, &a.flags, None, a.creature_steps)
        .expect("advances")
}

/// An evaluator that pays only for height, so its scores differ from the task's.
const HEIGHT_ONLY: &str = "fitness += body.y * dt";

#[test]
fn a_new_evaluator_waits_for_the_next_generation_and_replays_use_the_one_that_scored() {
    let mut s = session(4);
    let first = generation(&mut s);
    s.set_evaluator(HEIGHT_ONLY).expect("compiles");
    // The generation already scored replays and shares with the task's evaluator.
    let replay = s.replay().expect("replay").fitness;
    let champion = s.evolution().last_champion().expect("champion").fitness;
    assert_eq!(replay.to_bits(), champion.to_bits(), "replayed as scored");
    assert_eq!(first.neat.best_fitness.to_bits(), champion.to_bits());
    let files = RunFiles {
        task_json: &serde_json::to_string(s.evolution().task().loaded().task()).expect("json"),
        creature_json: &serde_json::to_string(s.evolution().task().loaded().creature())
            .expect("json"),
        task_builtin: None,
        creature_builtin: None,
    };
    let link = s.share_link(files).expect("link");
    let opened = open_link(link, "", "").expect("opens");
    assert!(opened.fitness_matches(), "{}", opened.verdict());
    // The checkpoint carries the evaluator that scores the next generation.
    let bytes = s.checkpoint();
    let mut restored = Session::restore(&bytes, task()).expect("restores");
    assert_eq!(restored.begin_generation().expect("begins"), HEIGHT_ONLY);
    // The next generation is scored with it.
    assert_eq!(s.begin_generation().expect("begins"), HEIGHT_ONLY);
    let second = generation(&mut s);
    let replay = s.replay().expect("replay").fitness;
    assert_eq!(replay.to_bits(), second.neat.best_fitness.to_bits());
    assert_eq!(s.scoring_task().evaluator_source(), HEIGHT_ONLY);
}

#[test]
fn an_invalid_evaluator_is_refused_and_the_last_valid_one_stays() {
    let mut s = session(2);
    let before = s.evolution().task().evaluator_source().to_string();
    let diagnostics = s
        .set_evaluator("fitness += nonsense_slot.y")
        .expect_err("refused");
    assert!(!diagnostics.is_empty());
    assert!(
        s.set_neat_overrides(r#"{"population_size": 30}"#).is_err(),
        "size is fixed"
    );
    assert_eq!(s.begin_generation().expect("begins"), before);
}

#[test]
fn advancing_drops_the_watch_of_the_generation_before() {
    let mut s = session(3);
    s.begin_generation().expect("begins");
    s.watch_begin().expect("watch");
    s.watch_mut().expect("watching").step(30);
    assert_eq!(s.watch().expect("watching").frame(), 30);
    generation(&mut s);
    assert!(s.watch().is_none(), "a watch belongs to one generation");
}

#[test]
fn ranges_and_advance_are_the_same_run_as_step() {
    let mut by_ranges = session(9);
    let mut stepped = session(9);
    for _ in 0..3 {
        let a = generation(&mut by_ranges);
        let b = stepped.step().expect("steps");
        assert_eq!(a.neat.best_fitness.to_bits(), b.neat.best_fitness.to_bits());
        assert_eq!(a.neat.mean_fitness.to_bits(), b.neat.mean_fitness.to_bits());
    }
    assert_eq!(by_ranges.checkpoint(), stepped.checkpoint());
    let file = by_ranges.run_file(0.0).expect("run file");
    let continued = Session::continuing(&file).expect("continues");
    assert_eq!(continued.checkpoint(), by_ranges.checkpoint());
}
