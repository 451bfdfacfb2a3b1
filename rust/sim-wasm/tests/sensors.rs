//! Each sensor and the motor mapping on tiny scenes with known answers.

mod support;

use sim::episode::outputs_for_pose;
use sim::episode::Episode;
use support::{inputs, pendulum, scene, step_with, task, MOTOR};

const NO_GRAVITY: &str = r#", "world": {"gravity": 0}"#;

fn close(a: f32, b: f32, tol: f32) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn walk_sensor_is_one() {
    let t = scene(
        &pendulum("", MOTOR),
        &task("pendulum", r#"[{"type": "walk"}]"#, ""),
    );
    let ep = Episode::new(&t, 0);
    assert_eq!(inputs(&ep), vec![1.0]);
}

#[test]
fn eye_reads_distance_over_range_and_one_when_nothing_is_hit() {
    // Base centre at x = 0; the obstacle's near face at x = 1.8; range 4 → 0.45.
    let sensors = r#"[
        {"type": "eye", "part": "base", "direction": [1, 0, 0], "range": 4},
        {"type": "eye", "part": "base", "direction": [-1, 0, 0], "range": 4},
        {"type": "eye", "part": "base", "origin": [0, 0.05, 0], "direction": [0, 1, 0], "range": 4},
        {"type": "eye", "part": "base", "direction": [0, -1, 0], "range": 1}
    ]"#;
    let world = r#", "world": {"objects": [{"type": "box", "position": [2.3, 0.5, 0], "size": [1, 1, 1]}]}"#;
    let t = scene(&pendulum("", MOTOR), &task("pendulum", sensors, world));
    let mut ep = Episode::new(&t, 0);
    for frame in [0, 30] {
        step_with(&mut ep, &[0.5; 6], frame);
        let v = inputs(&ep);
        assert!(close(v[0], 0.45, 1e-4), "frame {frame}: forward eye {v:?}");
        assert_eq!(v[1], 1.0, "nothing behind");
        // Straight up runs through the creature's own arm: own parts are not seen.
        assert_eq!(v[2], 1.0, "own parts are invisible");
    }
    // Looking down from the base centre: the ground is 0.1 m below once it has settled.
    assert!(close(inputs(&ep)[3], 0.1, 2e-3), "{:?}", inputs(&ep));
}

#[test]
fn orientation_of_a_hinge_at_a_known_angle() {
    let sensors = r#"[
        {"type": "joint_orientation", "scale": "limits"},
        {"type": "joint_orientation", "joints": ["hinge"], "scale": "pi"}
    ]"#;
    let t = scene(
        &pendulum(r#", "rest_deg": {"x": 30}"#, MOTOR),
        &task("pendulum", sensors, NO_GRAVITY),
    );
    let ep = Episode::new(&t, 0);
    let v = inputs(&ep);
    assert_eq!(v.len(), 6);
    assert!(close(v[0], 30.0 / 45.0, 1e-5), "{v:?}");
    assert_eq!(
        (v[1], v[2]),
        (0.0, 0.0),
        "locked axes read 0 with limit scaling"
    );
    assert!(close(v[3], 30.0 / 180.0, 1e-5), "{v:?}");
    assert!(v[4].abs() < 1e-5 && v[5].abs() < 1e-5, "{v:?}");
    assert!(close(ep.joint_angles(0)[0], 30f32.to_radians(), 1e-5));
}

#[test]
fn orientation_of_a_ball_joint_at_known_angles() {
    let creature = r#"{
      "name": "nodder",
      "motor": {"stiffness": 50, "damping": 2, "max_torque": 50, "max_speed_deg": 90},
      "parts": [
        {"name": "base", "shape": {"type": "box", "size": [0.6, 0.2, 0.6]}},
        {"name": "head", "shape": {"type": "sphere", "radius": 0.08}}
      ],
      "joints": [
        {"name": "neck", "type": "ball", "parent": "base", "child": "head",
         "parent_anchor": [0, 0.12, 0], "child_anchor": [0, -0.1, 0], "axis": [1, 0, 0],
         "secondary_axis": [0, 1, 0], "rest_deg": {"x": 20, "y": -10, "z": 15},
         "limits_deg": {"x": [-40, 40], "y": [-30, 30], "z": [-45, 45]}}
      ]
    }"#;
    let t = scene(
        creature,
        &task("nodder", r#"[{"type": "joint_orientation"}]"#, NO_GRAVITY),
    );
    let v = inputs(&Episode::new(&t, 0));
    let want = [20.0 / 40.0, -10.0 / 30.0, 15.0 / 45.0];
    for i in 0..3 {
        assert!(close(v[i], want[i], 1e-4), "axis {i}: {v:?}");
    }
}

#[test]
fn contact_turns_on_when_the_part_touches_the_ground() {
    let sensors = r#"[{"type": "contact", "part": "base"}, {"type": "contact", "part": "arm"}]"#;
    let t = scene(&pendulum("", MOTOR), &task("pendulum", sensors, ""));
    let mut ep = Episode::new(&t, 0);
    // Spawned 5 mm above the ground: no contact yet.
    assert_eq!(inputs(&ep), vec![0.0, 0.0]);
    let hold = outputs_for_pose(&t, &[[0.0; 3]]);
    step_with(&mut ep, &hold, 30);
    assert_eq!(
        inputs(&ep),
        vec![1.0, 0.0],
        "base rests on the ground, the arm points up"
    );
    let mut slots = vec![0.0; ep.slot_count()];
    ep.fill_slots(&mut slots);
    assert_eq!(slots[t.slot_index("base.contact").expect("slot")], 1.0);
    assert_eq!(slots[t.slot_index("arm.contact").expect("slot")], 0.0);
}

#[test]
fn height_up_forward_and_clock() {
    let sensors = r#"[
        {"type": "height", "part": "base", "scale": 0.5},
        {"type": "up", "part": "arm"},
        {"type": "clock", "frequency_hz": 1, "phase_deg": 90},
        {"type": "forward", "part": "arm"},
        {"type": "forward", "part": "base"}
    ]"#;
    // Arm turned 40° about +z: its local +y points to (-sin 40°, cos 40°, 0)
    // and its local +x (its heading) to (cos 40°, sin 40°, 0); the base's is +x.
    let t = scene(
        &pendulum(r#", "rest_deg": {"x": 40}"#, MOTOR),
        &task("pendulum", sensors, NO_GRAVITY),
    );
    let mut ep = Episode::new(&t, 0);
    let v = inputs(&ep);
    assert!(close(v[0], (0.1 + 0.005) / 0.5, 1e-5), "height {v:?}");
    let a = 40f32.to_radians();
    assert!(
        close(v[1], -a.sin(), 1e-5) && close(v[2], a.cos(), 1e-5) && v[3].abs() < 1e-5,
        "up {v:?}"
    );
    assert!(close(v[4], 1.0, 1e-6), "clock at t = 0 is sin(90°)");
    assert!(
        close(v[5], a.cos(), 1e-5) && close(v[6], a.sin(), 1e-5) && v[7].abs() < 1e-5,
        "forward {v:?}"
    );
    assert_eq!(v[8..].to_vec(), vec![1.0, 0.0, 0.0], "the base faces +x");
    let hold = outputs_for_pose(&t, &[[a, 0.0, 0.0]]);
    step_with(&mut ep, &hold, 15); // t = 0.25 s → sin(90° + 90°) = 0
    assert!(inputs(&ep)[4].abs() < 1e-5);
}

#[test]
fn hinge_motor_reaches_its_target_angle() {
    let t = scene(&pendulum("", MOTOR), &task("pendulum", "[]", NO_GRAVITY));
    for target_deg in [30.0f32, -20.0] {
        let mut ep = Episode::new(&t, 0);
        // Paper mapping: angle output (target + 45) / 90, velocity output 0.5 (zero).
        let mut out = vec![0.5f32; 6];
        out[0] = (target_deg + 45.0) / 90.0;
        step_with(&mut ep, &out, 120);
        let got = ep.joint_angles(0)[0].to_degrees();
        assert!(
            close(got, target_deg, 1.0),
            "target {target_deg}°, got {got}°"
        );
    }
}

#[test]
fn compact_mapping_and_nan_outputs() {
    let t = scene(
        &pendulum("", MOTOR),
        &task(
            "pendulum",
            "[]",
            &format!("{NO_GRAVITY}, \"motor_mapping\": \"compact\""),
        ),
    );
    assert_eq!(t.output_count(), 2);
    let mut ep = Episode::new(&t, 0);
    step_with(&mut ep, &[1.0, 0.5], 120);
    assert!(close(ep.joint_angles(0)[0].to_degrees(), 45.0, 1.0));
    // NaN outputs read as the middle of the range (0°), never poisoning the physics.
    step_with(&mut ep, &[f32::NAN, f32::NAN], 120);
    assert!(!ep.is_broken());
    assert!(close(ep.joint_angles(0)[0].to_degrees(), 0.0, 1.0));
}

#[test]
fn velocity_outputs_map_onto_plus_minus_max_speed() {
    // A pure velocity servo: no stiffness, strong damping, 90°/s at output 1.
    let motor = r#"{"stiffness": 0, "damping": 20, "max_torque": 50, "max_speed_deg": 90}"#;
    let t = scene(&pendulum("", motor), &task("pendulum", "[]", NO_GRAVITY));
    for (vel_out, sign) in [(1.0f32, 1.0f32), (0.0, -1.0)] {
        let mut ep = Episode::new(&t, 0);
        let mut out = vec![0.5f32; 6];
        out[3] = vel_out;
        step_with(&mut ep, &out, 12); // 0.2 s at 90°/s → 18°
        let got = ep.joint_angles(0)[0].to_degrees();
        assert!(
            close(got, sign * 18.0, 2.5),
            "velocity output {vel_out}: moved {got}°"
        );
    }
}
