//! Whole-creature physics: stability, determinism, explosions, and the built-in
//! tasks' solved criteria against scripted brains.

mod support;

use sim::episode::{run_episode, Brain, Broken, Episode};
use sim::episode::{ConstantBrain, SineBrain};
use sim::files::TaskDef;
use sim::files::{builtin_creature, builtin_text};
use sim::model::load_builtin_task;
use sim::model::LoadedTask;
use sim::scoring::{DeltaTimesTime, ValueTimesTime};

const BUILTIN: [&str; 4] = [
    "quadbot-stand",
    "spiderbot-stand",
    "spider-walk",
    "humanoid-arm",
];

fn task(name: &str) -> LoadedTask {
    load_builtin_task(name).unwrap_or_else(|e| panic!("{e}"))
}

fn root_slot(t: &LoadedTask, field: &str) -> usize {
    t.slot_index(&format!("{}.{field}", t.creature().parts[0].name))
        .expect("slot")
}

#[test]
fn every_creature_holds_its_rest_pose_for_ten_seconds() {
    for name in BUILTIN {
        let t = task(name);
        let plan = t.body_plan();
        let mut brain = ConstantBrain::hold_rest(&t);
        let mut ep = Episode::new(&t, 0);
        let start = ep.part_pose(0).expect("root").translation;
        let (mut inputs, mut outputs) = (vec![0.0; t.input_count()], vec![0.5; t.output_count()]);
        let mut worst = 0.0f32;
        for frame in 0..600 {
            ep.read_sensors(&mut inputs);
            brain.activate(&inputs, &mut outputs);
            ep.apply_outputs(&outputs);
            ep.step();
            assert!(
                !ep.is_broken(),
                "{name} broke at frame {frame}: {:?}",
                ep.broken_reason()
            );
            if frame >= 300 {
                for (j, jp) in plan.joints.iter().enumerate() {
                    let a = ep.joint_angles(j);
                    for i in (0..3).filter(|&i| jp.free[i]) {
                        worst = worst.max((a[i] - jp.rest[i]).abs());
                    }
                }
            }
        }
        let end = ep.part_pose(0).expect("root").translation;
        let drift = ((end.x - start.x).powi(2) + (end.z - start.z).powi(2)).sqrt();
        assert!(drift < 0.1, "{name} drifted {drift} m while holding still");
        assert!(
            (end.y - start.y).abs() < 0.05,
            "{name} root height changed {} → {}",
            start.y,
            end.y
        );
        assert!(
            worst.to_degrees() < 5.0,
            "{name} joints strayed {}° from rest",
            worst.to_degrees()
        );
    }
}

#[test]
fn same_seed_and_brain_give_identical_poses_bit_for_bit() {
    for name in ["spider-walk", "quadbot-stand"] {
        let t = task(name);
        let run = |seed| {
            let mut brain = SineBrain::new(&t, 0.5, 1.3);
            let mut scorer = DeltaTimesTime::new(root_slot(&t, "x"));
            run_episode(&t, &mut brain, &mut scorer, seed, true)
        };
        let (a, b) = (run(7), run(7));
        assert_eq!(
            a.poses.len(),
            (t.frames() as usize + 1) * t.creature().parts.len() * 7
        );
        let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(
            bits(&a.poses),
            bits(&b.poses),
            "{name}: poses differ between identical runs"
        );
        assert_eq!(a.fitness.to_bits(), b.fitness.to_bits());
        // Without pose noise the seed does not matter either.
        assert_eq!(bits(&run(8).poses), bits(&a.poses));
    }
}

#[test]
fn pose_noise_follows_the_seed() {
    let text = builtin_text("quadbot-stand.task.json").expect("built-in");
    let text = text.replacen(
        "\"motor_mapping\"",
        "\"start\": {\"pose_noise_deg\": 5},\n  \"motor_mapping\"",
        1,
    );
    let def = TaskDef::from_json(&text, "noisy.task.json").unwrap_or_else(|e| panic!("{e}"));
    let t = LoadedTask::new(def, builtin_creature("quadbot").expect("creature")).expect("loads");
    let first_pose = |seed| {
        let mut p = Vec::new();
        Episode::new(&t, seed).write_poses(&mut p);
        p
    };
    assert_eq!(first_pose(3), first_pose(3));
    assert_ne!(first_pose(3), first_pose(4));
    let plan = t.body_plan();
    let ep = Episode::new(&t, 3);
    for (j, jp) in plan.joints.iter().enumerate() {
        let off = (ep.joint_angles(j)[0] - jp.rest[0]).abs().to_degrees();
        assert!(off <= 5.0 + 1e-3, "noise within ±5°: {off}");
    }
}

#[test]
fn explosions_and_nan_are_flagged_not_panicking() {
    let t = task("quadbot-stand");
    let mut ep = Episode::new(&t, 0);
    ep.nudge_part(3, [5000.0, 0.0, 0.0]);
    ep.step();
    assert!(
        matches!(ep.broken_reason(), Some(Broken::TooFast { .. })),
        "{:?}",
        ep.broken_reason()
    );
    let frame = ep.frame();
    ep.step(); // a broken episode no longer steps
    assert_eq!(ep.frame(), frame);

    let mut ep = Episode::new(&t, 0);
    ep.nudge_part(0, [f32::NAN, 0.0, 0.0]);
    ep.step();
    assert!(ep.is_broken(), "NaN velocity must be detected");
    let mut slots = vec![0.0; ep.slot_count()];
    ep.fill_slots(&mut slots); // still safe to read
    let mut poses = Vec::new();
    ep.write_poses(&mut poses);

    // run_episode stops at the break and reports it.
    struct Kicker;
    impl Brain for Kicker {
        fn activate(&mut self, _: &[f32], o: &mut [f32]) {
            o.iter_mut().for_each(|v| *v = f32::NAN);
        }
    }
    let mut scorer = ValueTimesTime::new(root_slot(&t, "y"));
    let r = run_episode(&t, &mut Kicker, &mut scorer, 0, false);
    // A NaN output never reaches the motors (they would read it as 0.5); the
    // creature is flagged broken so it gets the worst fitness.
    assert!(r.broken, "a NaN network output flags the creature");
    assert_eq!(r.frames, 0);
    assert!(
        r.broken_reason
            .as_deref()
            .is_some_and(|m| m.contains("NaN")),
        "{:?}",
        r.broken_reason
    );
}

#[test]
fn a_torn_joint_is_flagged() {
    let t = task("spider-walk");
    let mut ep = Episode::new(&t, 0);
    // Yank one leg sideways hard enough to pull its hip apart but below the speed bound.
    let leg = t.creature().part_index("leg_r1").expect("leg");
    for _ in 0..5 {
        ep.nudge_part(leg, [0.0, 0.0, 90.0]);
        ep.step();
        if ep.is_broken() {
            break;
        }
    }
    assert!(
        matches!(ep.broken_reason(), Some(Broken::TornApart { joint }) if joint == "hip_r1"),
        "{:?}",
        ep.broken_reason()
    );
}

#[test]
fn slots_agree_with_poses_and_time() {
    let t = task("quadbot-stand");
    let mut ep = Episode::new(&t, 0);
    support::step_with(&mut ep, &vec![0.5; t.output_count()], 10);
    let mut slots = vec![0.0; ep.slot_count()];
    ep.fill_slots(&mut slots);
    let p = ep.part_pose(0).expect("root");
    assert_eq!(slots[root_slot(&t, "y")], p.translation.y as f64);
    assert_eq!(slots[0], (10.0 * t.dt()) as f64);
    assert_eq!(slots[2], 10.0);
    let up = p.rotation * rapier3d::math::Vector::Y;
    assert_eq!(slots[root_slot(&t, "up_y")], up.y as f64);
    let j = t.slot_index("knee_fr.angle_x").expect("slot");
    assert_eq!(slots[j], ep.joint_angles(1)[0] as f64);
    assert_eq!(
        *slots.last().expect("input"),
        1.0,
        "input_0 is the walk input"
    );
    let mut poses = Vec::new();
    ep.write_poses(&mut poses);
    assert_eq!(poses.len(), 9 * 7);
    let q = &poses[3..7];
    assert!(((q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) - 1.0).abs() < 1e-4);
}

fn solved_with(t: &LoadedTask, brain: &mut dyn Brain, scorer_slot: &str) -> (bool, f64) {
    let mut scorer = ValueTimesTime::new(t.slot_index(scorer_slot).expect("slot"));
    let r = run_episode(t, brain, &mut scorer, 0, false);
    assert!(!r.broken, "{:?}", r.broken_reason);
    (r.solved, r.fitness)
}

#[test]
fn standing_bots_are_solved_and_lying_bots_are_not() {
    for name in ["quadbot-stand", "spiderbot-stand"] {
        let t = task(name);
        let zero = vec![[0.0f32; 3]; t.body_plan().joints.len()];
        let (stand, stand_fit) = solved_with(&t, &mut ConstantBrain::pose(&t, &zero), "body.y");
        let (lie, lie_fit) = solved_with(&t, &mut ConstantBrain::hold_rest(&t), "body.y");
        assert!(
            stand,
            "{name}: a bot commanded to stand should count as solved"
        );
        assert!(!lie, "{name}: a bot lying still must not count as solved");
        assert!(stand_fit > lie_fit, "standing should also score higher");
    }
}

#[test]
fn raised_hand_is_solved_and_hanging_arm_is_not() {
    let t = task("humanoid-arm");
    let mut up: Vec<[f32; 3]> = t.body_plan().joints.iter().map(|j| j.rest).collect();
    let shoulder = t.creature().joint_index("shoulder_r").expect("joint");
    up[shoulder] = [-150f32.to_radians(), 0.0, 0.0];
    let (raised, raised_fit) = solved_with(&t, &mut ConstantBrain::pose(&t, &up), "hand_r.y");
    let (idle, idle_fit) = solved_with(&t, &mut ConstantBrain::hold_rest(&t), "hand_r.y");
    assert!(raised, "hand held above the head should count as solved");
    assert!(!idle && raised_fit > idle_fit);
}

#[test]
fn an_idle_spider_has_not_walked() {
    let t = task("spider-walk");
    let mut scorer = DeltaTimesTime::new(root_slot(&t, "x"));
    let r = run_episode(&t, &mut ConstantBrain::hold_rest(&t), &mut scorer, 0, false);
    assert!(!r.solved);
    assert_eq!(
        r.conditions_met,
        vec![false, false, true, true],
        "did not walk (overall or lately), stayed in its lane, never tipped"
    );
    assert!(r.fitness.abs() < 1.0, "idle fitness {}", r.fitness);
}

#[test]
fn episodes_and_tasks_can_move_between_threads() {
    fn send<T: Send>() {}
    fn sync<T: Sync>() {}
    send::<Episode>();
    send::<LoadedTask>();
    sync::<LoadedTask>();
}
