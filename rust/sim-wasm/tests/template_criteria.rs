//! The task templates' fitness and solved criterion agree: on recorded
//! series written from a description of the motion (a stand, a sit-up, a
//! fall, a walk, a scurry, a quarter turn, half a turn), the criterion says
//! yes exactly to the motion a person would keep, and the template's own
//! evaluator pays that motion more than each rejected one. Also: the feet
//! found on every example model (hand-checked against its part list,
//! `npm run import -- MODEL --out X --parts`), and the generated numbers
//! following the body's size. Cheap: no evolution, no physics.

mod import_util;

use sim::model::{
    body_figures, import_creature, task_template, BodyFigures, ImportOptions, ImportedCreature,
    LoadedTask, TemplateKind,
};
use sim::scoring::{check_series, compile_evaluator, ProgramScorer, Scorer};
use std::sync::Arc;

fn imported(file: &str, scale: f64) -> ImportedCreature {
    import_creature(
        &import_util::model(file),
        &ImportOptions {
            name: "model".to_string(),
            file_name: file.to_string(),
            scale,
            ..ImportOptions::default()
        },
    )
    .unwrap_or_else(|e| panic!("{file}: {e}"))
}

fn template(c: &ImportedCreature, kind: TemplateKind) -> (LoadedTask, serde_json::Value) {
    let t = task_template(kind, &c.creature, &c.plan, None).expect("template");
    let def = sim::files::TaskDef::from_json(&t.json, "t.task.json").expect("task");
    let v = serde_json::from_str(&t.json).expect("json");
    (LoadedTask::new(def, c.creature.clone()).expect("loads"), v)
}

/// The body's state at one time: the root's slots and which feet touch.
struct Frame {
    x: f64,
    y: f64,
    z: f64,
    up_y: f64,
    /// Heading about +y, radians (0 faces +x).
    yaw: f64,
    feet_down: Vec<bool>,
}

/// Slot rows of `task` from `motion(t)`; the feet's `since_contact` and
/// `contact_seconds` follow their contacts as the episode computes them.
fn series(task: &LoadedTask, feet: &[String], motion: impl Fn(f64) -> Frame) -> Vec<f64> {
    let names = task.slot_names();
    let root = &task.creature().parts[0].name;
    let slot = |s: String| task.slot_index(&s).expect("slot");
    let dt = f64::from(task.dt());
    let mut since = vec![0.0; feet.len()];
    let mut planted = vec![0.0; feet.len()];
    let mut rows = Vec::new();
    for f in 0..=task.frames() {
        let t = f64::from(f) * dt;
        let m = motion(t);
        let mut row = vec![0.0; names.len()];
        row[slot("time".into())] = t;
        row[slot("dt".into())] = dt;
        row[slot(format!("{root}.x"))] = m.x;
        row[slot(format!("{root}.y"))] = m.y;
        row[slot(format!("{root}.z"))] = m.z;
        row[slot(format!("{root}.up_y"))] = m.up_y;
        row[slot(format!("{root}.fwd_x"))] = m.yaw.cos();
        row[slot(format!("{root}.fwd_z"))] = -m.yaw.sin();
        for (k, foot) in feet.iter().enumerate() {
            let down = f > 0 && m.feet_down[k];
            if f > 0 {
                if down {
                    since[k] = 0.0;
                    planted[k] += dt;
                } else {
                    since[k] += dt;
                    planted[k] = 0.0;
                }
            }
            row[slot(format!("{foot}.contact"))] = f64::from(u8::from(down));
            row[slot(format!("{foot}.since_contact"))] = since[k];
            row[slot(format!("{foot}.contact_seconds"))] = planted[k];
        }
        rows.extend(row);
    }
    rows
}

/// Scores `rows` with the task's own evaluator, as an episode would (an
/// `end if` stops it early), and checks the criterion on what was run.
fn score(task: &LoadedTask, rows: &[f64]) -> (f64, bool) {
    let program = compile_evaluator(task, &task.task().evaluator).expect("compiles");
    let mut scorer = ProgramScorer::new(Arc::new(program));
    let n = task.slot_names().len();
    let frames = rows.len() / n;
    let mut last_frame = frames - 1;
    for f in 1..frames {
        if scorer.step(&rows[f * n..(f + 1) * n], &rows[(f - 1) * n..f * n]) {
            last_frame = f;
            break;
        }
    }
    let completed = last_frame == frames - 1;
    let out = check_series(
        task.solved_criterion(),
        &rows[..(last_frame + 1) * n],
        completed,
    );
    (scorer.fitness(), out.solved)
}

fn feet_of(c: &ImportedCreature, f: &BodyFigures) -> Vec<String> {
    f.feet
        .iter()
        .map(|&i| c.creature.parts[i].name.clone())
        .collect()
}

/// Stepping at `hz`, down for `duty` of each period, shifted by `phase` periods.
fn stepping(t: f64, hz: f64, duty: f64, phase: f64) -> bool {
    (t * hz + phase).fract() < duty
}

#[test]
fn feet_on_every_example_model() {
    let cases: [(&str, &[&str]); 7] = [
        (
            "dog.glb",
            &[
                "back_leg_foot_1_l",
                "back_leg_foot_1_r",
                "front_leg_tip_l",
                "front_leg_tip_r",
            ],
        ),
        (
            "spider-animations.glb",
            &[
                "leg_a_2_l",
                "leg_a_2_r",
                "leg_b_3_l",
                "leg_c_3_l",
                "leg_d_3_l",
                "leg_b_3_r",
                "leg_c_3_r",
                "leg_d_3_r",
            ],
        ),
        ("RiggedFigure.glb", &["leg_joint_l_3", "leg_joint_r_3"]),
        ("bird-animations.glb", &["foot_l", "foot_r"]),
        (
            "dragon-animations.glb",
            &[
                "back_foot_l",
                "back_foot_r",
                "front_ankle_l",
                "front_ankle_r",
            ],
        ),
        // No legs: every low part is on the midline.
        ("snake-animations.glb", &[]),
        ("RiggedSimple.glb", &[]),
    ];
    for (file, want) in cases {
        let c = imported(file, 1.0);
        let f = body_figures(&c.creature, &c.plan, None).expect("figures");
        assert_eq!(feet_of(&c, &f), want, "{file}");
    }
}

#[test]
fn the_users_feet_replace_the_detected_ones() {
    let c = imported("RiggedFigure.glb", 1.0);
    let mine = vec!["leg_joint_l_3".to_string()];
    let f = body_figures(&c.creature, &c.plan, Some(&mine)).expect("figures");
    assert_eq!(feet_of(&c, &f), mine);
    let e = body_figures(&c.creature, &c.plan, Some(&["wing".to_string()])).unwrap_err();
    assert!(e.contains("'wing' is not a part"), "{e}");
}

/// Twice the model: the walk asks √2 times the distance at a clock √2
/// slower, in a lane twice as wide; the stand's heights double.
#[test]
fn generated_numbers_follow_the_size() {
    let numbers = |scale: f64| {
        let c = imported("dog.glb", scale);
        let (_, walk) = template(&c, TemplateKind::Walk);
        let (_, stand) = template(&c, TemplateKind::Stand);
        let clock = walk["sensors"][2]["frequency_hz"].as_f64().expect("clock");
        let goal = walk["solved"]["all"][0]["at_least"].as_f64().expect("goal");
        let lane = walk["solved"]["all"][2]["max"].as_f64().expect("lane");
        let height = stand["solved"]["all"][0]["value"].as_f64().expect("height");
        (clock, goal, lane, height)
    };
    let (small, big) = (numbers(0.25), numbers(0.5));
    let near = |a: f64, b: f64| (a - b).abs() <= 0.01 * b.abs();
    assert!(
        near(small.0 / big.0, 2f64.sqrt()),
        "clock {small:?} {big:?}"
    );
    assert!(near(big.1 / small.1, 2f64.sqrt()), "goal {small:?} {big:?}");
    assert!(near(big.2 / small.2, 2.0), "lane {small:?} {big:?}");
    assert!(near(big.3 / small.3, 2.0), "height {small:?} {big:?}");
}

/// Standing pays most and is the only one solved; sitting up on the
/// haunches (root high, tilted) and falling at the end are neither.
#[test]
fn stand_criterion_agrees_with_its_fitness() {
    for file in ["dog.glb", "RiggedFigure.glb", "snake-animations.glb"] {
        let c = imported(file, 1.0);
        let f = body_figures(&c.creature, &c.plan, None).expect("figures");
        let feet = feet_of(&c, &f);
        let (task, _) = template(&c, TemplateKind::Stand);
        let end = f64::from(task.frames()) * f64::from(task.dt());
        let run = |y: &dyn Fn(f64) -> f64, up: f64| {
            let rows = series(&task, &feet, |t| Frame {
                x: 0.0,
                y: y(t),
                z: 0.0,
                up_y: up,
                yaw: 0.0,
                feet_down: vec![true; feet.len()],
            });
            score(&task, &rows)
        };
        let h = f.root_height_m;
        let (stand, stand_ok) = run(&|_| h, f.root_up_y);
        let (sit, sit_ok) = run(&|_| 1.1 * h, 0.6 * f.root_up_y);
        let (fall, fall_ok) = run(&|t| if t > end - 1.0 { 0.4 * h } else { h }, f.root_up_y);
        assert!(
            stand_ok && !sit_ok && !fall_ok,
            "{file}: {stand_ok} {sit_ok} {fall_ok}"
        );
        assert!(stand > sit && stand > fall, "{file}: {stand} {sit} {fall}");
    }
}

/// A walk at the template's clock is solved; the same speed in a scurry
/// (feet at twice the cap) is not and pays less; so does a walk that
/// drags one foot planted, and a bound (every foot up, the body in the air).
#[test]
fn walk_criterion_agrees_with_its_fitness() {
    for file in ["dog.glb", "RiggedFigure.glb"] {
        let c = imported(file, 1.0);
        let f = body_figures(&c.creature, &c.plan, None).expect("figures");
        let feet = feet_of(&c, &f);
        let (task, v) = template(&c, TemplateKind::Walk);
        let clock = v["sensors"][2]["frequency_hz"].as_f64().expect("clock");
        let goal = v["solved"]["all"][0]["at_least"].as_f64().expect("goal");
        let cap = v["solved"]["all"][5]["value"].as_f64().expect("cap");
        let speed = 1.3 * goal / 10.0;
        let run = |hz: f64, duty: f64, dragged: bool, bound: bool| {
            let rows = series(&task, &feet, |t| {
                // A bound: every foot up and the body above rest by
                // 0.6 of a leg for the first 20 % of each period (a flight shorter
                // than the hop time: only the leap height refuses it).
                let flying = bound && (t * hz).fract() < 0.2;
                Frame {
                    x: speed * t,
                    y: f.root_height_m + if flying { 0.6 * f.leg_m } else { 0.0 },
                    z: 0.0,
                    up_y: f.root_up_y,
                    yaw: 0.0,
                    // Diagonal pairs in step (trot) or the two feet in turn.
                    feet_down: (0..feet.len())
                        .map(|k| {
                            !flying
                                && ((dragged && k == 0)
                                    || stepping(t, hz, duty, if k % 3 == 0 { 0.0 } else { 0.5 }))
                        })
                        .collect(),
                }
            });
            score(&task, &rows)
        };
        let (walk, walk_ok) = run(clock, 0.6, false, false);
        let (scurry, scurry_ok) = run(2.0 * cap, 0.6, false, false);
        let (drag, drag_ok) = run(clock, 0.6, true, false);
        let (bound, bound_ok) = run(clock, 0.6, false, true);
        assert!(
            walk_ok && !scurry_ok && !drag_ok && !bound_ok,
            "{file}: {walk_ok} {scurry_ok} {drag_ok} {bound_ok}"
        );
        assert!(
            walk > scurry && walk > drag && walk > bound,
            "{file}: {walk} {scurry} {drag} {bound}"
        );
    }
}

/// A quarter turn in 3 s, stepping, then held, is solved; half of it, the
/// turn made while walking away, or the turn on planted feet (skated round)
/// is not, and pays less.
#[test]
fn turn_criterion_agrees_with_its_fitness() {
    for file in ["dog.glb", "RiggedFigure.glb"] {
        let c = imported(file, 1.0);
        let f = body_figures(&c.creature, &c.plan, None).expect("figures");
        let feet = feet_of(&c, &f);
        let (task, v) = template(&c, TemplateKind::Turn);
        let clock = v["sensors"][4]["frequency_hz"].as_f64().expect("clock");
        // Two groups of feet half a stance apart (0.6 of a period down):
        // the second starts in the air for as long as a step lasts, and the
        // stepping stops mid-period, when both are down.
        let stop = ((3.0 * clock).floor() + 0.5) / clock;
        let run = |angle_deg: f64, drift_m_s: f64, steps: bool| {
            let rows = series(&task, &feet, |t| Frame {
                x: drift_m_s * t,
                y: f.root_height_m,
                z: 0.0,
                up_y: f.root_up_y,
                yaw: angle_deg.to_radians() * (t / 3.0).min(1.0),
                // Stepping at the clock while it turns (the feet in two groups), then standing.
                feet_down: (0..feet.len())
                    .map(|k| {
                        !(steps && t < stop)
                            || stepping(t, clock, 0.6, if k % 3 == 0 { 0.0 } else { 0.6 })
                    })
                    .collect(),
            });
            score(&task, &rows)
        };
        let (turn, turn_ok) = run(90.0, 0.0, true);
        let (half, half_ok) = run(45.0, 0.0, true);
        let (away, away_ok) = run(90.0, 0.5 * f.size_m.max(f.leg_m), true);
        let (skate, skate_ok) = run(90.0, 0.0, false);
        assert!(
            turn_ok && !half_ok && !away_ok && !skate_ok,
            "{file}: {turn_ok} {half_ok} {away_ok} {skate_ok}"
        );
        assert!(
            turn > half && turn > away && turn > skate,
            "{file}: {turn} {half} {away} {skate}"
        );
    }
}
