//! The effort slots and gait descriptors on real physics, against values
//! worked out by hand: a motor pushing at its torque limit (torque, power,
//! effort = the kinetic energy it gave), touch-down times, and a scripted
//! leg stepping at a known rate (step frequency, duty factor).

mod support;

use sim::episode::{run_episode, Brain, Episode, SquareBrain};
use sim::model::LoadedTask;
use sim::scoring::ValueTimesTime;
use support::{pendulum, scene, step_with, task};

const NO_GRAVITY: &str = r#", "world": {"gravity": 0}"#;
/// A damping-only motor whose torque limit (0.05 N·m) binds: it asks for
/// 2 N·m·s/rad × 1.57 rad/s ≈ 3.1 N·m.
const WEAK_MOTOR: &str =
    r#"{"stiffness": 0, "damping": 2, "max_torque": 0.05, "max_speed_deg": 90}"#;

fn slot(t: &LoadedTask, name: &str) -> usize {
    t.slot_index(name)
        .unwrap_or_else(|| panic!("no slot {name}"))
}

#[test]
fn a_motor_at_its_torque_limit_does_work_equal_to_the_energy_it_gives() {
    let t = scene(
        &pendulum("", WEAK_MOTOR),
        &task("pendulum", r#"[{"type": "walk"}]"#, NO_GRAVITY),
    );
    let mut ep = Episode::new(&t, 0);
    let start_energy = ep.mechanical_energy_j();
    assert_eq!(start_energy, 0.0, "at rest without gravity");
    // Every output 1: target velocity +90°/s, so the motor pushes at +max_torque.
    let outputs = vec![1.0f32; t.output_count()];
    let mut slots = vec![0.0f64; t.slot_names().len()];
    let mut by_hand = 0.0f64;
    for _ in 0..30 {
        let before = ep.joint_spin(0)[0] as f64;
        step_with(&mut ep, &outputs, 1);
        ep.fill_slots(&mut slots);
        let torque = slots[slot(&t, "hinge.torque_x")];
        // The mean of the spins before and after the step.
        let spin = 0.5 * (before + ep.joint_spin(0)[0] as f64);
        assert!(
            (torque - 0.05).abs() < 1e-4,
            "saturated torque, got {torque}"
        );
        assert_eq!(slots[slot(&t, "hinge.torque_y")], 0.0, "locked axis");
        let power = slots[slot(&t, "hinge.power_x")];
        assert!((power - torque * spin).abs() < 1e-6);
        assert!(power > 0.0, "the motor drives the arm");
        by_hand += (torque * spin).abs() * f64::from(t.dt());
        assert!(
            (slots[slot(&t, "frame_effort")] - (torque * spin).abs() * f64::from(t.dt())).abs()
                < 1e-9
        );
    }
    let effort = slots[slot(&t, "effort")];
    assert!((effort - by_hand).abs() < 1e-9, "{effort} vs {by_hand}");
    // Work–energy: without gravity or contact, all motor work is kinetic energy.
    let gained = ep.mechanical_energy_j() - start_energy;
    assert!(gained > 1e-3, "the arm spun up: {gained} J");
    assert!(
        (effort - gained).abs() < 0.005 * gained,
        "effort {effort} J vs kinetic energy {gained} J"
    );
    assert!(
        (ep.motor_work_j() - effort).abs() < 1e-9,
        "all positive work"
    );
}

#[test]
fn since_contact_and_contact_seconds_count_seconds_off_and_on_the_ground() {
    let t = scene(
        &pendulum("", support::MOTOR),
        &task("pendulum", r#"[{"type": "walk"}]"#, ""),
    );
    let mut ep = Episode::new(&t, 0);
    let hold = vec![0.5f32; t.output_count()];
    let mut slots = vec![0.0f64; t.slot_names().len()];
    ep.fill_slots(&mut slots);
    assert_eq!(slots[slot(&t, "base.since_contact")], 0.0, "frame 0: t = 0");
    step_with(&mut ep, &hold, 60);
    ep.fill_slots(&mut slots);
    // The base landed (spawned 5 mm up) and stays: 0 s since contact.
    assert_eq!(slots[slot(&t, "base.contact")], 1.0);
    assert_eq!(slots[slot(&t, "base.since_contact")], 0.0);
    // The arm never touched: the clock runs from the start, 60 frames.
    let expected = 60.0 * f64::from(t.dt());
    assert!((slots[slot(&t, "arm.since_contact")] - expected).abs() < 1e-5);
    // The other half of the clock: the arm was never down, the base has been
    // down since it landed (within the first frames).
    assert_eq!(slots[slot(&t, "arm.contact_seconds")], 0.0);
    let planted = slots[slot(&t, "base.contact_seconds")];
    assert!(
        planted > expected - 0.1 && planted <= expected + 1e-5,
        "{planted} s"
    );
}

#[test]
fn a_leg_stepping_once_a_second_has_a_step_frequency_of_one_hertz() {
    // Hinge limits 0…130°: at 130° the arm reaches past the base onto the ground.
    let creature = pendulum(r#", "limits_deg": {"x": [0, 130]}"#, support::MOTOR);
    let frames_per_s = 60u32;
    let t = scene(
        &creature,
        &task("pendulum", r#"[{"type": "walk"}]"#, "")
            .replace(r#""episode_seconds": 2"#, r#""episode_seconds": 5"#),
    );
    let up = vec![0.5f32; t.output_count()];
    let mut down = up.clone();
    down[0] = 0.0; // angle target: lower limit (0°, arm up)
    let mut lift = up.clone();
    lift[0] = 1.0; // upper limit: 130°, the arm's tip on the ground
                   // Arm up for 0.5 s, down for 0.5 s: one touch-down per second.
    let mut brain = SquareBrain::new(down, lift, frames_per_s);
    // Count touch-downs and contact frames by hand from the contact slot.
    let mut replay = brain.clone();
    let mut ep = Episode::new(&t, 0);
    let contact = slot(&t, "arm.contact");
    let mut slots = vec![0.0f64; t.slot_names().len()];
    let (mut inputs, mut outputs) = (vec![0.0; t.input_count()], vec![0.5; t.output_count()]);
    let (mut was, mut downs, mut first, mut touching) = (false, 0u32, None, 0u32);
    for frame in 1..=t.frames() {
        ep.read_sensors(&mut inputs);
        replay.activate(&inputs, &mut outputs);
        ep.apply_outputs(&outputs);
        ep.step();
        ep.fill_slots(&mut slots);
        let now = slots[contact] > 0.5;
        if now {
            touching += 1;
            if !was {
                downs += 1;
                first.get_or_insert(frame);
            }
        }
        was = now;
    }
    assert_eq!(downs, 5, "one touch-down in each of the 5 seconds");
    let first = first.expect("touched");
    let span_s = f64::from(t.frames() - first) * f64::from(t.dt());
    let hand_hz = f64::from(downs - 1) / span_s;
    let hand_duty = f64::from(touching) / f64::from(t.frames());
    let result = run_episode(&t, &mut brain, &mut ValueTimesTime::new(0), 0, false);
    let foot = result
        .gait
        .feet
        .iter()
        .find(|f| f.part == "arm")
        .expect("the arm is a foot");
    assert!(
        (foot.step_frequency_hz - hand_hz).abs() < 1e-6,
        "{} vs {hand_hz} ({downs} downs, first {first}, duty {} vs {hand_duty})",
        foot.step_frequency_hz,
        foot.duty_factor
    );
    assert!((foot.duty_factor - hand_duty).abs() < 1e-12);
    assert!(
        (0.85..=1.0).contains(&foot.step_frequency_hz),
        "about 1 Hz: {}",
        foot.step_frequency_hz
    );
    assert!(foot.duty_factor > 0.1 && foot.duty_factor < 0.5);
    assert_eq!(result.gait.step_frequency_hz, foot.step_frequency_hz);
    // The base (the root) is never a foot; it barely moved: no cost of transport.
    assert!(result.gait.feet.iter().all(|f| f.part != "base"));
    assert!(result.gait.effort_j > 0.0);
}

#[test]
fn gait_conditions_judge_the_whole_episode() {
    let creature = pendulum(r#", "limits_deg": {"x": [0, 130]}"#, support::MOTOR);
    let with = |condition: &str| {
        let t = task("pendulum", r#"[{"type": "walk"}]"#, "")
            .replace(r#""episode_seconds": 2"#, r#""episode_seconds": 5"#)
            .replace(
                r#"{"type": "always", "slot": "time", "at_least": 0}"#,
                condition,
            );
        scene(&creature, &t)
    };
    let run = |t: &LoadedTask| {
        let up = vec![0.5f32; t.output_count()];
        let (mut a, mut b) = (up.clone(), up);
        a[0] = 0.0;
        b[0] = 1.0;
        let mut brain = SquareBrain::new(a, b, 60);
        run_episode(t, &mut brain, &mut ValueTimesTime::new(0), 0, false)
    };
    // About 0.9 Hz: at most 3 Hz holds, at most 0.5 Hz does not.
    let walk = with(r#"{"type": "gait_at_most", "measure": "step_frequency_hz", "value": 3}"#);
    assert!(run(&walk).solved);
    let slow = with(r#"{"type": "gait_at_most", "measure": "step_frequency_hz", "value": 0.5}"#);
    assert!(!run(&slow).solved);
    let busy = with(r#"{"type": "gait_at_least", "measure": "duty_factor", "value": 0.1}"#);
    assert!(run(&busy).solved);
    // The base stays put: a cost of transport is undefined, so a bound on it fails.
    let cot = with(r#"{"type": "gait_at_most", "measure": "cost_of_transport", "value": 1e6}"#);
    assert!(!run(&cot).solved);
    // Per foot: the arm steps at about 0.9 Hz, so at least 0.5 Hz holds and
    // at least 2 Hz does not; the base (it never touches down) counts 0 Hz.
    let each = |parts: &str, hz: f64| {
        with(&format!(
            r#"{{"type": "gait_each_foot_at_least", "measure": "step_frequency_hz", "parts": {parts}, "value": {hz}}}"#
        ))
    };
    assert!(run(&each(r#"["arm"]"#, 0.5)).solved);
    assert!(!run(&each(r#"["arm"]"#, 2.0)).solved);
    assert!(!run(&each(r#"["arm", "base"]"#, 0.5)).solved);
    let duty = with(
        r#"{"type": "gait_each_foot_at_least", "measure": "duty_factor", "parts": ["arm"], "value": 0.1}"#,
    );
    assert!(run(&duty).solved);
    // An unknown part is an error naming it, at its index; no parts at all too.
    let bad_part = task("pendulum", r#"[{"type": "walk"}]"#, "").replace(
        r#"{"type": "always", "slot": "time", "at_least": 0}"#,
        r#"{"type": "gait_each_foot_at_least", "measure": "step_frequency_hz", "parts": ["arm", "leg"], "value": 0.5}"#,
    );
    let c = sim::files::CreatureDef::from_json(&creature, "test.creature.json")
        .unwrap_or_else(|e| panic!("{e}"));
    let t = sim::files::TaskDef::from_json(&bad_part, "bad.task.json")
        .unwrap_or_else(|e| panic!("{e}"));
    let e = LoadedTask::new(t, c).unwrap_err();
    assert!(e.to_string().contains("solved.all[0].parts[1]"), "{e}");
    assert!(e.to_string().contains("no part is named 'leg'"), "{e}");
    let no_parts = task("pendulum", r#"[{"type": "walk"}]"#, "").replace(
        r#"{"type": "always", "slot": "time", "at_least": 0}"#,
        r#"{"type": "gait_each_foot_at_least", "measure": "step_frequency_hz", "parts": [], "value": 0.5}"#,
    );
    let e = sim::files::TaskDef::from_json(&no_parts, "bad.task.json").unwrap_err();
    assert!(e.to_string().contains("solved.all[0].parts"), "{e}");
    // An unknown measure is an error at its field.
    let bad = task("pendulum", r#"[{"type": "walk"}]"#, "").replace(
        r#"{"type": "always", "slot": "time", "at_least": 0}"#,
        r#"{"type": "gait_at_most", "measure": "stride", "value": 3}"#,
    );
    let e = sim::files::TaskDef::from_json(&bad, "bad.task.json").unwrap_err();
    assert!(e.to_string().contains("stride"), "{e}");
}
