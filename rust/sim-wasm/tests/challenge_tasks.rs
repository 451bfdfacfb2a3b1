//! The challenge tasks (`group: challenge`): each file loads with its
//! creature, and its solved criterion says yes to a recorded series a person
//! would call solved and no to one that breaks a single condition.
//!
//! The series are written frame by frame from a description of the motion
//! (a walk at constant speed, a climb, a stand): every slot a condition reads
//! is set, all others are 0.

use sim::files::{builtin_tasks, TaskGroup};
use sim::model::{load_builtin_task, LoadedTask};
use sim::scoring::check_series;

/// The challenge tasks with their (inputs, outputs, solved conditions).
const CHALLENGES: [(&str, usize, usize, usize); 6] = [
    ("humanoid-stand", 25, 60, 2),
    ("quadbot-jump", 33, 16, 8),
    ("quadbot-walk", 27, 16, 12),
    ("spider-steps", 31, 60, 4),
    ("spider-walk-smooth", 33, 56, 6),
    ("spiderbot-walk", 54, 32, 16),
];

/// Slot rows for `task`: row `f` (time `f · dt`) from `value(time, slot name)`,
/// 0 for the slots it leaves out.
fn series(task: &LoadedTask, value: impl Fn(f64, &str) -> Option<f64>) -> Vec<f64> {
    let names = task.slot_names();
    let dt = task.dt() as f64;
    let mut rows = Vec::with_capacity((task.frames() as usize + 1) * names.len());
    for f in 0..=task.frames() {
        let t = f as f64 * dt;
        rows.extend(names.iter().map(|n| value(t, n).unwrap_or(0.0)));
    }
    rows
}

fn solved(task: &LoadedTask, rows: &[f64]) -> Vec<bool> {
    let out = check_series(task.solved_criterion(), rows, true);
    assert_eq!(out.solved, out.met.iter().all(|m| *m));
    out.met
}

fn load(name: &str) -> LoadedTask {
    load_builtin_task(name).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn challenge_files_load_in_their_group() {
    let all = builtin_tasks();
    for (name, inputs, outputs, conditions) in CHALLENGES {
        assert!(all.contains(&name), "{name} is not a built-in task");
        let t = load(name);
        assert_eq!(t.task().group, TaskGroup::Challenge, "{name} group");
        assert_eq!(t.input_count(), inputs, "{name} inputs");
        assert_eq!(t.output_count(), outputs, "{name} outputs");
        assert_eq!(t.solved_criterion().len(), conditions, "{name} conditions");
        assert!(
            t.task().solved.description.len() > 40,
            "{name} says when it is solved"
        );
        sim::evolution::EvolutionTask::new(t).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
    for paper in [
        "humanoid-arm",
        "quadbot-stand",
        "spider-walk",
        "spiderbot-stand",
    ] {
        assert_eq!(load(paper).task().group, TaskGroup::Paper, "{paper} group");
    }
}

/// A bot that is up from 0.5 s on and walks `speed` m/s from 1 s on, at `z`,
/// tilted to `up_y`, its front right shin stepping at 1 Hz (down 0.6 s of each second).
/// A foot stepping once a second, down for `duty` of each second.
fn stepping(t: f64, duty: f64) -> f64 {
    if t > 0.0 && t.fract() < duty {
        1.0
    } else {
        0.0
    }
}

/// A walk: every shin steps once a second (down 60 % of the time).
fn bot_walk(t: f64, slot: &str, speed: f64, z: f64, up_y: f64) -> Option<f64> {
    match slot {
        s if s.starts_with("shin") && s.ends_with(".contact") => Some(stepping(t, 0.6)),
        "body.x" => Some(speed * (t - 1.0).max(0.0)),
        "body.y" => Some(if t < 0.5 { 0.15 } else { 0.28 }),
        "body.z" => Some(z),
        "body.up_y" => Some(up_y),
        _ => None,
    }
}

/// The indices of the conditions that did not hold.
fn failed(met: &[bool]) -> Vec<usize> {
    (0..met.len()).filter(|&k| !met[k]).collect()
}

#[test]
fn bot_walks_pass_only_when_far_straight_upright_and_stepping() {
    // Conditions in file order: 0 gain, 1 gain in the last 5 s, 2 lane, 3 height,
    // 4 level, 5 step frequency, 6 duty factor, 7.. each foot down every 1.5 s.
    for name in ["quadbot-walk", "spiderbot-walk"] {
        let t = load(name);
        let walk = |speed: f64, z: f64, up_y: f64| {
            solved(&t, &series(&t, |time, s| bot_walk(time, s, speed, z, up_y)))
        };
        assert_eq!(
            failed(&walk(0.4, 0.1, 0.97)),
            [0usize; 0],
            "{name}: 3.6 m, straight, level"
        );
        assert_eq!(
            failed(&walk(0.3, 0.1, 0.97)),
            [0],
            "{name}: 2.7 m is too short"
        );
        assert_eq!(
            failed(&walk(0.4, 0.6, 0.97)),
            [2],
            "{name}: outside the lane"
        );
        assert_eq!(failed(&walk(0.4, 0.1, 0.8)), [4], "{name}: tilted 37°");
        // A lunge: 3.2 m in the first 5 s, then standing still.
        let lunge = series(&t, |time, s| match s {
            "body.x" => Some(0.8 * time.min(4.0)),
            _ => bot_walk(time, s, 0.0, 0.0, 1.0),
        });
        assert_eq!(failed(&solved(&t, &lunge)), [1], "{name}: stopped");
        // Crawling on the belly (body centre 0.15 m) the whole way.
        let crawl = series(&t, |time, s| match s {
            "body.y" => Some(0.15),
            _ => bot_walk(time, s, 0.4, 0.0, 1.0),
        });
        assert_eq!(failed(&solved(&t, &crawl)), [3], "{name}: never got up");
        // A back shin chattering on the ground (down every 4th frame: 15 Hz).
        let chatter = series(&t, |time, s| match s {
            "shin_br.contact" => Some(if (time * 60.0).round() as u64 % 4 == 0 {
                1.0
            } else {
                0.0
            }),
            _ => bot_walk(time, s, 0.4, 0.0, 1.0),
        });
        assert_eq!(
            failed(&solved(&t, &chatter)),
            [5],
            "{name}: a 15 Hz foot is a scurry"
        );
        // Sliding: feet that never leave the ground (so they never step either:
        // the quad bot's condition 11, the spider bot's 15).
        let slide = series(&t, |time, s| match s {
            s if s.starts_with("shin") && s.ends_with(".contact") => Some(stepping(time, 1.0)),
            _ => bot_walk(time, s, 0.4, 0.0, 1.0),
        });
        let dragged: &[usize] = if name == "quadbot-walk" {
            &[6, 11]
        } else {
            &[6, 15]
        };
        assert_eq!(
            failed(&solved(&t, &slide)),
            dragged,
            "{name}: feet dragged, not lifted"
        );
        // A leg held up for the last 5 s.
        let held = series(&t, |time, s| match s {
            "shin_fl.since_contact" => Some((time - 5.0).max(0.0)),
            _ => bot_walk(time, s, 0.4, 0.0, 1.0),
        });
        let fl = 7 + t
            .task()
            .solved
            .all
            .iter()
            .skip(7)
            .position(|c| c.summary().starts_with("0 <= shin_fl.since_contact"))
            .expect("a condition on shin_fl");
        assert_eq!(failed(&solved(&t, &held)), [fl], "{name}: a leg held up");
    }
}

#[test]
fn quadbot_walk_needs_every_foot_to_step() {
    // The lopsided walk seed 5 found before this condition (docs/tasks.md,
    // v7): one diagonal pair steps, the other stays planted and slides. Its
    // mean duty factor (1 + 1 + 0.4 + 0.4) / 4 = 0.7 passes the duty bound;
    // only the per-foot step frequency (condition 11, ≥ 0.5 Hz) catches it.
    let t = load("quadbot-walk");
    let lopsided = series(&t, |time, s| match s {
        "shin_fr.contact" | "shin_bl.contact" => Some(stepping(time, 1.0)),
        "shin_br.contact" | "shin_fl.contact" => Some(stepping(time, 0.4)),
        _ => bot_walk(time, s, 0.4, 0.0, 1.0),
    });
    assert_eq!(failed(&solved(&t, &lopsided)), [11]);
    // The planted pair lifting once every 3 s (0.33 Hz) is still too few steps.
    let rare = series(&t, |time, s| match s {
        "shin_fr.contact" | "shin_bl.contact" => Some(stepping(time / 3.0, 0.9)),
        "shin_br.contact" | "shin_fl.contact" => Some(stepping(time, 0.4)),
        _ => bot_walk(time, s, 0.4, 0.0, 1.0),
    });
    assert_eq!(failed(&solved(&t, &rare)), [11]);
    // All four stepping once a second at that duty: solved.
    let even = series(&t, |time, s| match s {
        s if s.starts_with("shin") && s.ends_with(".contact") => Some(stepping(time, 0.4)),
        _ => bot_walk(time, s, 0.4, 0.0, 1.0),
    });
    assert_eq!(failed(&solved(&t, &even)), [0usize; 0]);
}

#[test]
fn smooth_spider_needs_two_metres_on_its_feet() {
    let t = load("spider-walk-smooth");
    let walk = |speed: f64, up_y: f64| {
        series(&t, move |time, s| match s {
            "thorax.x" => Some(speed * time),
            "thorax.y" => Some(0.25),
            "thorax.up_y" => Some(up_y),
            _ => None,
        })
    };
    assert!(solved(&t, &walk(0.25, 0.95)).iter().all(|m| *m));
    assert!(!solved(&t, &walk(0.15, 0.95))[0], "1.5 m is too short");
    assert!(!solved(&t, &walk(0.25, 0.4))[3], "tipped over");
}

#[test]
fn spider_on_the_steps_must_end_on_the_landing() {
    let t = load("spider-steps");
    // Climbs at `speed` m/s, rising with the 0.2 m of steps between x = 0.5 and
    // 1.75 m, and walks on to x = `stop` m.
    let climb_to = |speed: f64, stand_m: f64, stop: f64| {
        series(&t, move |time, s| {
            let x = (speed * time).min(stop);
            let floor = ((x - 0.5) / 0.25).clamp(0.0, 5.0).floor() * 0.04;
            match s {
                "thorax.x" => Some(x),
                "thorax.y" => Some(floor + stand_m),
                "thorax.up_y" => Some(0.95),
                _ => None,
            }
        })
    };
    let climb = |speed: f64, stand_m: f64| climb_to(speed, stand_m, 2.4);
    assert!(solved(&t, &climb(0.25, 0.2)).iter().all(|m| *m));
    assert!(
        !solved(&t, &climb(0.12, 0.2))[0],
        "still on the steps at 10 s"
    );
    // Wedged against the steps: far enough in x, but the thorax low.
    assert!(
        !solved(&t, &climb(0.25, 0.05))[1],
        "not standing on the landing"
    );
    // Walked on to the landing's far end (3.25 m) and over its edge: not on the top.
    assert_eq!(
        failed(&solved(&t, &climb_to(0.4, 0.2, 3.4))),
        [0],
        "past the landing"
    );
}

#[test]
fn humanoid_must_stay_up_the_whole_time() {
    let t = load("humanoid-stand");
    let stand = |fall_at: f64| {
        series(&t, move |time, s| match s {
            "pelvis.y" => Some(if time < fall_at { 0.95 } else { 0.3 }),
            "torso.up_y" => Some(if time < fall_at { 0.99 } else { 0.1 }),
            _ => None,
        })
    };
    assert_eq!(solved(&t, &stand(f64::INFINITY)), [true, true]);
    assert_eq!(
        solved(&t, &stand(9.5)),
        [false, false],
        "fell before the end"
    );
}

#[test]
fn quadbot_jump_needs_the_whole_bot_up_at_once_and_a_landing() {
    let t = load("quadbot-jump");
    // Stands at 0.3 m with its shin centres at 0.15 m; between 1.0 and 1.4 s
    // everything rises by `hop` m, the back shins `shin_lag` s later.
    let jump = |hop: f64, shin_lag: f64, lands: bool| {
        series(&t, move |time, s| {
            let lift = |start: f64| {
                let u = (time - start) / 0.4;
                if (0.0..=1.0).contains(&u) {
                    hop * 4.0 * u * (1.0 - u)
                } else {
                    0.0
                }
            };
            let fallen = !lands && time > 2.0;
            match s {
                "body.y" => Some(if fallen { 0.15 } else { 0.3 + lift(1.0) }),
                "body.up_y" => Some(if fallen { 0.5 } else { 1.0 }),
                "body.contact" => Some(if fallen { 1.0 } else { 0.0 }),
                _ if s.starts_with("shin_") && s.ends_with(".contact") => {
                    let down = !fallen && lift(1.0) == 0.0 && lift(1.0 + shin_lag) == 0.0;
                    Some(if down { 1.0 } else { 0.0 })
                }
                _ if s.starts_with("thigh_") && s.ends_with(".y") => Some(0.3 + lift(1.0)),
                _ if s.starts_with("shin_b") && s.ends_with(".y") => {
                    Some(0.15 + lift(1.0 + shin_lag))
                }
                _ if s.starts_with("shin_f") && s.ends_with(".y") => Some(0.15 + lift(1.0)),
                _ => None,
            }
        })
    };
    assert_eq!(solved(&t, &jump(0.35, 0.0, true)), [true; 8]);
    // 25 cm up: the shins' centres reach 0.40 m, short of 0.44 m.
    assert!(!solved(&t, &jump(0.25, 0.0, true))[0], "too low");
    // The front feet come down before the back feet leave: never all up at once.
    assert!(
        !solved(&t, &jump(0.35, 0.4, true))[0],
        "not all up together"
    );
    assert_eq!(
        solved(&t, &jump(0.35, 0.0, false)),
        [true, false, false, false, false, false, false, false],
        "jumped, then fell"
    );
}
