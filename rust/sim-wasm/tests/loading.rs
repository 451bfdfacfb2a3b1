//! Loading the built-in files and the rules that need both a task and its creature.

mod support;

use sim::files::{builtin_creature, builtin_tasks, builtin_text};
use sim::files::{CreatureDef, MotorMapping, TaskDef, TaskGroup};
use sim::model::load_builtin_task;
use sim::model::LoadedTask;

#[test]
fn builtin_tasks_have_the_papers_counts() {
    let expected = [
        // (task, joints, inputs, outputs, population, solved conditions)
        ("humanoid-arm", 14, 10, 18, 100, 5),
        ("quadbot-stand", 8, 1, 48, 77, 2),
        ("spider-walk", 10, 31, 60, 84, 4),
        ("spiderbot-stand", 16, 1, 96, 77, 2),
    ];
    // The paper's four; the challenge tasks are checked in tests/challenge_tasks.rs.
    let paper: Vec<&str> = builtin_tasks()
        .into_iter()
        .filter(|n| load_builtin_task(n).is_ok_and(|t| t.task().group == TaskGroup::Paper))
        .collect();
    assert_eq!(paper, expected.iter().map(|e| e.0).collect::<Vec<_>>());
    for (name, joints, inputs, outputs, population, conditions) in expected {
        let t = load_builtin_task(name).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(t.creature().joints.len(), joints, "{name} joints");
        assert_eq!(t.input_count(), inputs, "{name} inputs");
        assert_eq!(t.output_count(), outputs, "{name} outputs");
        assert_eq!(t.task().population, population, "{name} population");
        assert_eq!(t.task().initial_hidden_nodes, 1, "{name} hidden nodes");
        assert_eq!(t.task().motor_mapping, MotorMapping::Paper);
        assert!(!t.task().evaluator.is_empty() && !t.task().description.is_empty());
        // Validation already refuses an empty criterion: check it kept every condition.
        assert!(!t.solved_criterion().is_empty());
        assert_eq!(
            t.solved_criterion().len(),
            conditions,
            "{name} solved conditions"
        );
    }
    let arm = load_builtin_task("humanoid-arm").expect("loads");
    let names: Vec<&str> = arm
        .controlled_joints()
        .iter()
        .map(|&j| arm.creature().joints[j].name.as_str())
        .collect();
    assert_eq!(names, ["shoulder_r", "elbow_r", "wrist_r"]);
}

#[test]
fn slot_names_cover_parts_joints_contacts_and_inputs() {
    let t = load_builtin_task("quadbot-stand").expect("loads");
    let names = t.slot_names();
    assert_eq!(
        &names[..5],
        ["time", "dt", "frame", "effort", "frame_effort"]
    );
    for n in [
        "body.x",
        "body.y",
        "body.vz",
        "body.up_y",
        "body.fwd_x",
        "shin_fr.contact",
        "shin_fr.since_contact",
        "shin_fr.contact_seconds",
        "knee_bl.angle_x",
        "knee_bl.torque_x",
        "knee_bl.power_z",
        "input_0",
    ] {
        assert!(t.slot_index(n).is_some(), "missing slot {n}");
    }
    assert_eq!(names.len(), 5 + 9 * 15 + 8 * 9 + 1);
    assert!(t.slot_index("input_1").is_none());
}

#[test]
fn compact_mapping_counts_two_outputs_per_degree_of_freedom() {
    let text = builtin_text("spider-walk.task.json").expect("built-in");
    let text = text.replace(
        "\"motor_mapping\": \"paper\"",
        "\"motor_mapping\": \"compact\"",
    );
    let task = TaskDef::from_json(&text, "spider-walk.task.json").expect("valid");
    let t = LoadedTask::new(task, builtin_creature("spider").expect("creature")).expect("loads");
    // 8 ball hips (3 DOF) + ball waist (3) + hinge neck (1) = 28 DOF → 56 outputs.
    assert_eq!(t.output_count(), 56);
}

#[test]
fn driven_axes_leave_a_joints_other_axes_to_hold_rest() {
    let text = builtin_text("spider-walk.task.json").expect("built-in");
    let text = text.replace(
        "\"motor_mapping\": \"paper\"",
        "\"motor_mapping\": \"compact\", \"driven_axes\": {\"hip_r1\": \"yz\", \"waist\": \"x\"}",
    );
    let task = TaskDef::from_json(&text, "spider-walk.task.json").expect("valid");
    let t = LoadedTask::new(task, builtin_creature("spider").expect("creature")).expect("loads");
    // 56 outputs less the hip's twist (2) and the waist's y and z (4).
    assert_eq!(t.output_count(), 50);
    let order: Vec<&str> = t
        .controlled_joints()
        .iter()
        .map(|&j| t.creature().joints[j].name.as_str())
        .collect();
    let k = |name: &str| order.iter().position(|&n| n == name).expect("controlled");
    assert_eq!(t.driven_axes(k("hip_r1")), [false, true, true]);
    assert_eq!(t.driven_axes(k("waist")), [true, false, false]);
    assert_eq!(t.driven_axes(k("neck")), [true, false, false]);
    assert_eq!(t.driven_axes(k("hip_l4")), [true; 3]);
    // The offsets follow: the neck (after the waist's 2) starts at 2.
    assert_eq!(t.output_offset(k("neck")), Some(2));
    // A task file with the field round-trips.
    let back = serde_json::to_string(t.task()).expect("serialises");
    assert!(
        back.contains("\"driven_axes\":{\"hip_r1\":\"yz\",\"waist\":\"x\"}"),
        "{back}"
    );
}

#[test]
fn creature_files_round_trip_through_serde() {
    for name in ["quadbot", "spiderbot", "spider", "humanoid"] {
        let c = builtin_creature(name).unwrap_or_else(|e| panic!("{e}"));
        let text = serde_json::to_string_pretty(&c).expect("serialises");
        let back = CreatureDef::from_json(&text, "again.creature.json").expect("reloads");
        assert_eq!(back.parts, c.parts);
        assert_eq!(back.joints, c.joints);
        assert_eq!(back.motor, c.motor);
    }
}

#[test]
fn a_task_given_the_wrong_creature_is_an_error_at_its_creature_field() {
    let text = builtin_text("quadbot-stand.task.json").expect("built-in");
    let task = TaskDef::from_json(text, "quadbot-stand.task.json").expect("valid");
    let e = LoadedTask::new(task, builtin_creature("spider").expect("creature")).unwrap_err();
    assert_eq!(e.path, "creature");
    assert_eq!(e.file, "quadbot-stand.task.json");
    assert!(e.line > 0 && e.column > 0);
    assert!(
        e.reason.contains("'quadbot'") && e.reason.contains("'spider'"),
        "{e}"
    );
}

#[test]
fn range_errors_carry_file_path_and_line_column() {
    let text = support::pendulum(r#", "limits_deg": {"x": [50, 10]}"#, support::MOTOR);
    let e = CreatureDef::from_json(&text, "p.creature.json").unwrap_err();
    assert_eq!(e.path, "joints[0].limits_deg.x");
    let line = text
        .lines()
        .position(|l| l.contains("[50, 10]"))
        .expect("line")
        + 1;
    assert_eq!(e.line, line);
    assert_eq!(
        e.to_string(),
        format!("p.creature.json:{line}:{}: joints[0].limits_deg.x: lower limit 50° is above upper limit 10°", e.column)
    );
}

#[test]
fn shapes_for_the_renderer_follow_part_order() {
    let t = load_builtin_task("humanoid-arm").expect("loads");
    let shapes = t.part_shapes();
    assert_eq!(shapes.len(), t.creature().parts.len());
    assert_eq!(shapes[0].name, "pelvis");
    let json = t.part_shapes_json();
    assert!(
        json.starts_with("[{\"name\":\"pelvis\",\"type\":\"box\",\"size\":[0.2,0.12,0.3]"),
        "{json}"
    );
    let world = t.world_shapes();
    assert_eq!(world.len(), 1);
    assert!(world[0].ground && (world[0].position[1] + world[0].size[1] * 0.5).abs() < 1e-6);
}

#[test]
fn world_objects_expand_into_boxes() {
    let creature = support::pendulum("", support::MOTOR);
    let task = support::task(
        "pendulum",
        r#"[{"type": "walk"}]"#,
        r#", "world": {"objects": [
            {"type": "box", "position": [3, 0.5, 0], "size": [1, 1, 1]},
            {"type": "slope", "position": [5, 0, 0], "angle_deg": 30, "length": 2, "width": 1},
            {"type": "steps", "position": [8, 0, 0], "count": 3, "rise": 0.1, "run": 0.3, "width": 1}
        ]}"#,
    );
    let t = support::scene(&creature, &task);
    let w = t.world_shapes();
    assert_eq!(w.len(), 1 + 1 + 1 + 3);
    // The third step is 0.3 m tall, centred 2.5 runs from the foot of the stairs.
    let top = &w[5];
    assert!(
        (top.size[1] - 0.3).abs() < 1e-6 && (top.position[0] - (8.0 + 0.75)).abs() < 1e-5,
        "{top:?}"
    );
}
