//! NEAT tied to physics: determinism of `evaluate` and of whole generations
//! (stored fitness bits, 1 and 2 threads), evaluator errors found at load
//! time, a short evolution that improves, broken creatures flagged and
//! penalised without stopping the run, and run files that round-trip.

use neat::{Genome, Population};
use sim::evolution::evaluate_genomes;
use sim::evolution::{evaluate, flags, Continuation, Evolution, EvolutionTask, RunFile, TaskError};
use sim::files;

fn builtin(name: &str) -> EvolutionTask {
    let loaded = sim::model::load_builtin_task(name).unwrap_or_else(|e| panic!("{e}"));
    EvolutionTask::new(loaded).unwrap_or_else(|e| panic!("{e}"))
}

/// A task with a smaller population, so tests stay fast (documented where used).
fn small(name: &str, population: u32) -> EvolutionTask {
    let text = files::builtin_text(&format!("{name}.task.json")).expect("task file");
    let mut value: serde_json::Value = serde_json::from_str(text).expect("json");
    value["population"] = serde_json::json!(population);
    let task_text = serde_json::to_string_pretty(&value).expect("json");
    let creature = value["creature"].as_str().expect("creature").to_string();
    let creature_text =
        files::builtin_text(&format!("{creature}.creature.json")).expect("creature");
    EvolutionTask::from_json(
        &task_text,
        &format!("{name}.task.json"),
        creature_text,
        &format!("{creature}.creature.json"),
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

/// Genomes of the initial population of `task` drawn from a fixed seed.
fn fixed_genomes(task: &EvolutionTask, seed: u64) -> Vec<Genome> {
    let l = task.loaded();
    let pop = Population::new(
        task.neat_config().clone(),
        l.input_count(),
        l.output_count(),
        seed,
    )
    .expect("population");
    pop.genomes().to_vec()
}

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool")
}

#[test]
fn evaluation_is_deterministic_with_stored_bits() {
    let task = builtin("quadbot-stand");
    let genomes = fixed_genomes(&task, 7);
    let a = evaluate(&genomes[3], &task, 11, false).expect("evaluate");
    let b = evaluate(&genomes[3], &task, 11, true).expect("evaluate");
    assert_eq!(
        a.fitness.to_bits(),
        b.fitness.to_bits(),
        "recording changes nothing"
    );
    assert_eq!(a.behaviour, b.behaviour);
    // Stored once; any change in physics, network, evaluator or seeding shows here.
    assert_eq!(
        a.fitness.to_bits(),
        STORED_QUADBOT_FITNESS_BITS,
        "fitness {}",
        a.fitness
    );
    // Parallel evaluation of a whole population: same bits with 1 and 2 threads.
    let small_set = &genomes[..8];
    let one = pool(1)
        .install(|| evaluate_genomes(&task, small_set, 11))
        .expect("1 thread");
    let two = pool(2)
        .install(|| evaluate_genomes(&task, small_set, 11))
        .expect("2 threads");
    let bits = |v: &[sim::evolution::Evaluation]| {
        v.iter().map(|e| e.fitness.to_bits()).collect::<Vec<_>>()
    };
    assert_eq!(bits(&one), bits(&two));
    assert_eq!(one[3].fitness.to_bits(), STORED_QUADBOT_FITNESS_BITS);
    for (e, g) in one.iter().zip(small_set) {
        let alone = evaluate(g, &task, 11, false).expect("evaluate");
        assert_eq!(alone.fitness.to_bits(), e.fitness.to_bits());
        assert_eq!(alone.flags, e.flags);
    }
}

/// `fitness` of genome 3 of the seed-7 initial quadbot-stand population, episode seed 11.
const STORED_QUADBOT_FITNESS_BITS: u64 = 4640652068232792877;

#[test]
fn recording_keeps_poses_and_activations_per_frame() {
    let task = builtin("humanoid-arm");
    let genomes = fixed_genomes(&task, 3);
    let e = evaluate(&genomes[0], &task, 0, true).expect("evaluate");
    let parts = task.loaded().creature().parts.len();
    let frames = e.poses.len() / (parts * 7);
    assert_eq!(frames as u32, e.frames + 1, "frame 0 plus every step");
    assert_eq!(e.activation_width, genomes[0].nodes().len());
    assert_eq!(e.activations.len(), frames * e.activation_width);
    // The bias node (after the inputs) reads 1 once the network ran.
    let bias = task.loaded().input_count();
    assert_eq!(e.activations[e.activation_width + bias], 1.0);
    assert!(e.activations.iter().all(|v| v.is_finite()));
}

#[test]
fn generations_do_not_depend_on_thread_count() {
    // A population of 12 instead of 77 keeps the test fast; 3 generations.
    let task = small("quadbot-stand", 12);
    let run = |threads: usize| {
        let mut ev = Evolution::new(task.clone(), 5).expect("evolution");
        let bits: Vec<u64> = (0..3)
            .map(|_| {
                let r = pool(threads).install(|| ev.step()).expect("step");
                r.neat.best_fitness.to_bits() ^ r.neat.mean_fitness.to_bits().rotate_left(1)
            })
            .collect();
        (bits, ev.population().champion().cloned())
    };
    let (a, ca) = run(1);
    let (b, cb) = run(2);
    assert_eq!(a, b);
    assert_eq!(ca, cb);
    assert!(ca.is_some());
}

#[test]
fn a_short_evolution_improves_quadbot_stand() {
    // Population 20 (not the task's 77) and 5 generations, to stay fast.
    let task = small("quadbot-stand", 20);
    let mut ev = Evolution::new(task, 2).expect("evolution");
    let first = ev.step().expect("step").neat.best_fitness;
    let mut last = None;
    for _ in 0..4 {
        last = Some(ev.step().expect("step"));
    }
    let last = last.expect("ran");
    assert!(
        last.neat.best_ever_fitness > first,
        "best {} after 5 generations, {first} at first",
        last.neat.best_ever_fitness
    );
    assert_eq!(ev.history().len(), 5);
    assert_eq!(
        ev.species_champions().iter().map(|c| c.size).sum::<usize>(),
        20
    );
    for c in ev.species_champions() {
        assert_eq!(c.behaviour.len(), ev.task().loaded().behaviour_spec().len());
    }
}

#[test]
fn evaluator_errors_name_the_task_file_and_position() {
    let task_text = files::builtin_text("quadbot-stand.task.json").expect("task file");
    let creature_text = files::builtin_text("quadbot.creature.json").expect("creature file");
    let bad = task_text.replacen(
        "\"evaluator\": \"fitness += body.y * time\"",
        "\"evaluator\": \"fitness += bdy.y * time\\nfitness += (1\"",
        1,
    );
    assert_ne!(bad, task_text, "the evaluator line was found");
    let err = EvolutionTask::from_json(
        &bad,
        "quadbot-stand.task.json",
        creature_text,
        "quadbot.creature.json",
    )
    .unwrap_err();
    let TaskError::Evaluator(ev) = &err else {
        panic!("expected an evaluator error, got {err}");
    };
    let line = bad
        .lines()
        .position(|l| l.contains("\"evaluator\""))
        .expect("line")
        + 1;
    let text = err.to_string();
    assert!(
        text.starts_with(&format!("quadbot-stand.task.json:{line}:")),
        "{text}"
    );
    assert!(
        text.contains("evaluator line 1, column 12: unknown name 'bdy.y'"),
        "{text}"
    );
    assert!(text.contains("evaluator line 2"), "{text}");
    assert_eq!(ev.diagnostics.len(), 2, "{text}");
    // A bad NEAT override is located too.
    let bad_neat = task_text.replacen("\"neat\": {}", "\"neat\": {\"add_node_prob\": 3}", 1);
    let err = EvolutionTask::from_json(
        &bad_neat,
        "quadbot-stand.task.json",
        creature_text,
        "quadbot.creature.json",
    )
    .unwrap_err()
    .to_string();
    assert!(err.contains("neat.add_node_prob"), "{err}");
    assert!(err.starts_with("quadbot-stand.task.json:"), "{err}");
}

/// quadbot-stand with the creature spawned 0.3 m inside the ground: the
/// contact solver blasts it out faster than any creature can move.
fn buried_quadbot() -> EvolutionTask {
    let task_text = files::builtin_text("quadbot-stand.task.json").expect("task file");
    let mut value: serde_json::Value = serde_json::from_str(task_text).expect("json");
    value["population"] = serde_json::json!(10);
    value["start"] = serde_json::json!({"position": [0, -0.3, 0]});
    let creature_text = files::builtin_text("quadbot.creature.json").expect("creature file");
    EvolutionTask::from_json(
        &value.to_string(),
        "buried.task.json",
        creature_text,
        "quadbot.creature.json",
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn broken_creatures_are_flagged_and_get_the_worst_fitness() {
    let buried = buried_quadbot();
    // Genome 1 of this seed is blasted out of the ground (others pop out intact).
    let g = &fixed_genomes(&buried, 1)[1];
    let e = evaluate(g, &buried, 0, true).expect("evaluate");
    assert!(e.broken(), "flags {}", e.flags);
    assert!(!e.solved());
    assert!(
        e.frames < buried.loaded().frames(),
        "stopped early at {}",
        e.frames
    );
    let reason = e.broken_reason.clone().expect("reason");
    assert!(reason.contains("impossibly fast"), "{reason}");
    let parts = buried.loaded().creature().parts.len();
    // Frames 0..frames-1 are recorded; the step that broke is not (its poses may be NaN).
    assert_eq!(e.poses.len(), e.frames as usize * parts * 7);
    assert!(e.poses.iter().all(|v| v.is_finite()));
    assert_eq!(e.activations.len(), e.frames as usize * e.activation_width);
    // A generation with exploding creatures still advances, and they never win.
    let mut ev = Evolution::new(buried, 1).expect("evolution");
    let report = ev.step().expect("a generation with broken creatures runs");
    assert_eq!(
        report.broken_count, 2,
        "genomes 1 and 2 of this seed explode"
    );
    assert!(
        report.neat.champion_index > 2,
        "{}",
        report.neat.champion_index
    );
    assert_eq!(ev.generation(), 1);

    // In a generation: the broken genome's fitness becomes the worst and the run goes on.
    let task = small("quadbot-stand", 10);
    let mut ev = Evolution::new(task.clone(), 1).expect("evolution");
    let mut results =
        sim::evolution::evaluate_genomes(&task, ev.population().genomes(), ev.evaluation_seed())
            .expect("evaluate");
    let mut raw: Vec<f64> = results.iter().map(|r| r.fitness).collect();
    let mut fl: Vec<u8> = results.iter().map(|r| r.flags).collect();
    // Pretend genome 0 exploded after scoring higher than everyone.
    raw[0] = 1.0e6;
    fl[0] |= flags::BROKEN;
    results.clear();
    let report = ev.advance(&raw, &fl, None, 0).expect("advance");
    assert_eq!(report.broken_count, 1);
    assert!(
        report.neat.best_fitness < 1.0e6,
        "the broken genome did not win"
    );
    assert_ne!(report.neat.champion_index, 0);
    assert_eq!(ev.generation(), 1, "the run went on");
    ev.step().expect("next generation runs");
}

#[test]
fn evaluator_nan_is_flagged() {
    let task = small("quadbot-stand", 10)
        .with_evaluator("fitness += body.y * time\nfitness += 1 / (time - time)")
        .expect("compiles");
    let g = &fixed_genomes(&task, 1)[0];
    let e = evaluate(g, &task, 0, false).expect("evaluate");
    assert!(e.flags & flags::SCORE_NON_FINITE != 0, "flags {}", e.flags);
    assert!(e.fitness.is_finite());
}

#[test]
fn run_files_round_trip_and_are_validated() {
    let task = small("quadbot-stand", 10);
    let mut ev = Evolution::new(task, 4).expect("evolution");
    for _ in 0..2 {
        ev.step().expect("step");
    }
    let continuation = Continuation {
        evaluator_source: ev.task().evaluator_source(),
        neat_overrides: "",
    };
    let run = RunFile::from_evolution(&ev, 1.5, continuation).expect("run file");
    let json = run.to_json();
    let back = RunFile::from_json(&json, "x.run.json").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(back.to_json(), json);
    assert_eq!(
        back.champion.genome.0,
        *ev.population().champion().expect("champion")
    );
    assert_eq!(back.statistics, ev.history());
    assert_eq!(back.species_champions.len(), ev.species_champions().len());
    assert_eq!(
        back.behaviour.variety.matrix.len(),
        back.species_champions.len()
    );
    // Hostile edits are refused with a located error.
    let tampered = json.replacen(
        "\"format\": \"creature-farm/run\"",
        "\"format\": \"other\"",
        1,
    );
    let e = RunFile::from_json(&tampered, "x.run.json").unwrap_err();
    assert_eq!(e.path, "format");
    assert!(e.line > 0);
    let tampered = json.replacen("\"seed\": 4", "\"seed\": -4", 1);
    assert!(RunFile::from_json(&tampered, "x.run.json").is_err());
    let mut value: serde_json::Value = serde_json::from_str(&json).expect("json");
    value["champion"]["genome"]["connections"][0]["to"] = serde_json::json!(99_999);
    let e = RunFile::from_json(&value.to_string(), "x.run.json").unwrap_err();
    assert!(e.to_string().contains("champion.genome"), "{e}");
    let mut value: serde_json::Value = serde_json::from_str(&json).expect("json");
    value["task_definition"]["sensors"] = serde_json::json!([{"type": "walk"}, {"type": "walk"}]);
    let e = RunFile::from_json(&value.to_string(), "x.run.json").unwrap_err();
    assert!(e.to_string().contains("champion.genome"), "{e}");
}
