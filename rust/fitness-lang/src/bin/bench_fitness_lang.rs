//! Benchmark: nanoseconds per frame evaluation of compiled evaluators.
//!
//! Runs the three evaluators of the NEATAnim paper (eqs. 2-4) and a longer,
//! realistic one over a fixed pseudo-random sequence of frames with a slot
//! layout like the simulation's (13 values per part, 3 per joint), and prints
//! the best of several timed runs, and the mean compile time of each.
//!
//! `cargo run --release -p fitness-lang --bin bench_fitness_lang [frames_per_run]`

use std::hint::black_box;
use std::time::Instant;

use fitness_lang::{compile, render_all, Program};

const PARTS: [&str; 8] = [
    "torso",
    "body",
    "right_hand",
    "left_hand",
    "thigh_l",
    "thigh_r",
    "foot_l",
    "foot_r",
];
const PART_FIELDS: [&str; 13] = [
    "x", "y", "z", "vx", "vy", "vz", "up_x", "up_y", "up_z", "fwd_x", "fwd_y", "fwd_z", "contact",
];
const JOINTS: [&str; 4] = ["knee_l", "knee_r", "hip_l", "hip_r"];
const JOINT_FIELDS: [&str; 3] = ["angle_x", "angle_y", "angle_z"];

/// Frames in the replayed sequence (a power of two for cheap wrapping; few
/// enough to stay in cache, as the simulation's freshly written slots are).
const FRAMES: usize = 64;
/// Frame evaluations per timed run, unless given on the command line.
const STEPS_PER_RUN: usize = 2_000_000;
/// Timed runs per evaluator; the best is reported.
const RUNS: usize = 5;
/// Compilations per evaluator for the mean compile time.
const COMPILES: usize = 2_000;

const EVALUATORS: [(&str, &str); 4] = [
    (
        "paper eq. 2 (spider walk)",
        "fitness += (torso.x - last.torso.x) * time",
    ),
    ("paper eq. 3 (raise hand)", "fitness += right_hand.y * time"),
    ("paper eq. 4 (bots stand)", "fitness += body.y * time"),
    (
        "longer (9 statements)",
        "# walk forward, stay upright, don't flail
let speed = (torso.x - last.torso.x) / dt
let upright = clamp(torso.up_y, 0, 1)
let feet = foot_l.contact + foot_r.contact
fitness += speed * upright * dt
fitness -= 0.01 * (abs(knee_l.angle_x - last.knee_l.angle_x) + abs(knee_r.angle_x - last.knee_r.angle_x))
fitness += if(feet > 0 and feet < 2, 0.1, 0) * dt
fitness -= 0.5 * max(0, torso.y - 1.5) ^ 2 * dt
fitness += 0.05 * cos(atan2(torso.fwd_z, torso.fwd_x)) * dt
end if torso.up_y < -2 or torso.y < -100",
    ),
];

fn slot_names() -> Vec<String> {
    let mut names: Vec<String> = ["time", "dt", "frame"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    for p in PARTS {
        names.extend(PART_FIELDS.iter().map(|f| format!("{p}.{f}")));
    }
    for j in JOINTS {
        names.extend(JOINT_FIELDS.iter().map(|f| format!("{j}.{f}")));
    }
    names
}

/// Deterministic frames: time advancing by dt, everything else a small
/// pseudo-random walk (SplitMix64), contacts 0 or 1.
fn frames(names: &[String]) -> Vec<Vec<f64>> {
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = move || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    let dt = 1.0 / 60.0;
    let mut cur = vec![0.5; names.len()];
    (0..FRAMES)
        .map(|f| {
            for (i, name) in names.iter().enumerate() {
                cur[i] = match name.as_str() {
                    "time" => f as f64 * dt,
                    "dt" => dt,
                    "frame" => f as f64,
                    n if n.ends_with(".contact") => (next() < 0.5) as u8 as f64,
                    _ => cur[i] + (next() - 0.5) * 0.1,
                };
            }
            cur.clone()
        })
        .collect()
}

/// Nanoseconds per frame of the best of [`RUNS`] runs, and the final fitness
/// (printed so the work cannot be optimised away).
fn time_program(program: &Program, frames: &[Vec<f64>], steps: usize) -> (f64, f64) {
    let mut best = f64::INFINITY;
    let mut fitness = 0.0;
    for _ in 0..RUNS {
        let mut state = program.new_state();
        let start = Instant::now();
        for step in 0..steps {
            let f = step & (FRAMES - 1);
            let cur = &frames[f];
            let last = &frames[f.wrapping_sub(1) & (FRAMES - 1)];
            let out = program.step(black_box(cur), black_box(last), &mut state);
            black_box(out);
        }
        let ns = start.elapsed().as_secs_f64() * 1e9 / steps as f64;
        best = best.min(ns);
        fitness = state.fitness();
    }
    (best, fitness)
}

fn main() {
    let steps = match std::env::args().nth(1).map(|a| a.parse::<usize>()) {
        None => STEPS_PER_RUN,
        Some(Ok(n)) if n > 0 => n,
        Some(_) => {
            eprintln!("usage: bench_fitness_lang [frames_per_run > 0]");
            std::process::exit(2);
        }
    };
    let names = slot_names();
    let name_refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    let frames = frames(&names);
    println!(
        "fitness-lang: {} slots, {steps} frames per run, best of {RUNS}",
        names.len()
    );
    for (label, source) in EVALUATORS {
        let start = Instant::now();
        for _ in 0..COMPILES {
            black_box(compile(black_box(source), &name_refs).is_ok());
        }
        let compile_us = start.elapsed().as_secs_f64() * 1e6 / COMPILES as f64;
        let program = match compile(source, &name_refs) {
            Ok(p) => p,
            Err(diags) => {
                eprintln!("{label} does not compile:\n{}", render_all(&diags, source));
                std::process::exit(1);
            }
        };
        let (ns, fitness) = time_program(&program, &frames, steps);
        println!(
            "{label:<28} {:>3} instructions  {ns:>6.2} ns/frame  (compile {compile_us:.1} us, fitness {fitness:.3e})",
            program.instruction_count()
        );
    }
}
