//! The energy audit: honest motor work passes within the tolerance, energy
//! from nowhere (a kick no motor gave, as a physics glitch would) stops the
//! episode as broken with the free-energy reason, and a glitch evolution
//! found in issue 12's long reproduction run stays flagged.

mod support;

use sim::episode::{run_episode, Broken, ConstantBrain, Episode};
use sim::evolution::{evaluate, evaluation_seed, flags, EvolutionTask};
use sim::model::load_builtin_task;
use sim::scoring::ValueTimesTime;
use support::{pendulum, scene, step_with, task};

#[test]
fn a_motor_lifting_an_arm_passes_the_audit_and_pays_for_the_lift() {
    // The arm starts horizontal (rest 90°) and the motor raises it upright
    // (0°): its centre, 0.2 m from the hinge, rises by 0.2 m.
    let creature = pendulum(
        r#", "limits_deg": {"x": [-10, 100]}, "rest_deg": {"x": 90}"#,
        support::MOTOR,
    );
    let t = scene(&creature, &task("pendulum", r#"[{"type": "walk"}]"#, ""));
    let mut brain = ConstantBrain::pose(&t, &[[0.0, 0.0, 0.0]]);
    let mut ep = Episode::new(&t, 0);
    let hold = ConstantBrain::hold_rest(&t).outputs;
    // Let the creature land and settle in its rest pose first.
    step_with(&mut ep, &hold, 30);
    let (e0, w0) = (ep.mechanical_energy_j(), ep.motor_work_j());
    let mut outputs = vec![0.5f32; t.output_count()];
    let mut inputs = vec![0.0f32; t.input_count()];
    for _ in 0..90 {
        ep.read_sensors(&mut inputs);
        sim::episode::Brain::activate(&mut brain, &inputs, &mut outputs);
        ep.apply_outputs(&outputs);
        ep.step();
    }
    assert!(!ep.is_broken(), "{:?}", ep.broken_reason());
    assert!(ep.joint_angles(0)[0].abs() < 0.05, "the arm is up");
    let arm_kg = 500.0
        * (std::f64::consts::PI * 0.03f64.powi(2) * 0.4
            + 4.0 / 3.0 * std::f64::consts::PI * 0.03f64.powi(3));
    let lift_j = arm_kg * 9.81 * 0.2;
    let gained = ep.mechanical_energy_j() - e0;
    assert!(
        (gained - lift_j).abs() < 0.1 * lift_j,
        "gained {gained} J, the lift is {lift_j} J"
    );
    let work = ep.motor_work_j() - w0;
    assert!(
        work >= 0.9 * gained,
        "the motor paid for it: {work} J for {gained} J"
    );
    assert!(
        ep.worst_energy_excess_j() < 0.25 * ep.energy_tolerance_j(),
        "well inside the tolerance: {} of {} J",
        ep.worst_energy_excess_j(),
        ep.energy_tolerance_j()
    );
}

#[test]
fn energy_from_nowhere_is_flagged_as_free_energy() {
    let t = load_builtin_task("quadbot-stand").unwrap_or_else(|e| panic!("{e}"));
    let hold = ConstantBrain::hold_rest(&t).outputs;
    let mut ep = Episode::new(&t, 0);
    step_with(&mut ep, &hold, 60);
    assert!(!ep.is_broken());
    // A 10 m/s kick upwards to the body, the launch speed of issue 12's
    // glitch: far below the explosion check (100 m/s), but about 280 J no
    // motor supplied (the tolerance for the 12 kg bot is about 2 × its
    // weight × its size, near 120 J).
    ep.nudge_part(0, [0.0, 10.0, 0.0]);
    step_with(&mut ep, &hold, 1);
    match ep.broken_reason() {
        Some(Broken::FreeEnergy { excess_j, .. }) => assert!(*excess_j > 0.0),
        other => panic!("expected free energy, got {other:?}"),
    }
    assert!(ep
        .broken_reason()
        .is_some_and(|b| b.to_string().contains("free energy")));
}

#[test]
fn the_built_in_tasks_hold_and_scripted_flailing_pass_the_audit() {
    for name in [
        "quadbot-stand",
        "spiderbot-stand",
        "spider-walk",
        "humanoid-arm",
    ] {
        let t = load_builtin_task(name).unwrap_or_else(|e| panic!("{e}"));
        for f in [1.0f32, 4.0] {
            let mut brain = sim::episode::SineBrain::new(&t, 0.5, f);
            let r = run_episode(&t, &mut brain, &mut ValueTimesTime::new(0), 0, false);
            assert!(!r.free_energy, "{name} sine {f} Hz: {:?}", r.broken_reason);
        }
    }
}

/// The first episode the audit flagged in issue 12's reproduction
/// (`evolve --task quadbot-stand --seed 1 --generations 945
/// --flagged-genomes DIR`): genome 66 of generation 115. It throws itself
/// 0.69 m up, lands on its side and at 1.15 s gains 379 J more than its
/// motors put in (214.5 J in the whole episode so far), about three times
/// the bot's tolerance; without the audit it would have been scored like
/// any other episode.
const GLITCH_GENOME: &str =
    include_str!("fixtures/quadbot-stand-seed1-gen115-free-energy.genome.json");

#[test]
fn the_glitch_evolution_found_in_the_long_run_is_flagged_as_free_energy() {
    let task =
        EvolutionTask::new(load_builtin_task("quadbot-stand").unwrap_or_else(|e| panic!("{e}")))
            .unwrap_or_else(|e| panic!("{e}"));
    let genome = neat::Genome::from_json(GLITCH_GENOME).unwrap_or_else(|e| panic!("{e}"));
    let seed = evaluation_seed(1, 115);
    assert_eq!(
        seed, 715_906_005_767_701,
        "the episode the run evaluated it on"
    );
    let e = evaluate(&genome, &task, seed, false).unwrap_or_else(|e| panic!("{e}"));
    assert_ne!(
        e.flags & flags::FREE_ENERGY,
        0,
        "flagged: {:?}",
        e.broken_reason
    );
    assert!(e.broken() && !e.solved());
    let reason = e.broken_reason.unwrap_or_default();
    assert!(reason.starts_with("free energy at 1.15 s"), "{reason}");
    // Stopped where the energy appeared, not 5 s later.
    assert_eq!(e.frames, 69);
    // Replayed step by step: the excess is far beyond the tolerance, not a borderline case.
    let mut ep = Episode::new(task.loaded(), seed);
    let mut net = neat::Network::from_genome(&genome).unwrap_or_else(|e| panic!("{e}"));
    let (mut inputs, mut outputs) = (
        vec![0.0f32; ep.input_count()],
        vec![0.5f32; ep.output_count()],
    );
    while !ep.is_broken() && ep.frame() < 300 {
        ep.read_sensors(&mut inputs);
        neat::Network::activate(&mut net, &inputs, &mut outputs);
        ep.apply_outputs(&outputs);
        ep.step();
    }
    match ep.broken_reason() {
        Some(Broken::FreeEnergy { excess_j, .. }) => assert!(
            *excess_j > 2.0 * ep.energy_tolerance_j(),
            "{excess_j} J over, tolerance {} J",
            ep.energy_tolerance_j()
        ),
        other => panic!("expected free energy, got {other:?}"),
    }
}
