//! Running a whole episode: the seam where NEAT networks and the evaluator language plug in.
//!
//! [`Brain`] maps inputs to outputs (a NEAT network later; scripted brains in
//! tests and benchmarks). [`Scorer`] sees every frame's slot values (the
//! fitness-lang program later; [`crate::paper_scorers`] until then).
//! [`run_episode`] drives the loop and checks the task's solved criterion.

use crate::episode::Episode;
use crate::loaded::LoadedTask;
use serde::Serialize;

/// A controller: network inputs in, network outputs (each in `[0, 1]`) out.
pub trait Brain {
    /// Computes `outputs` from `inputs`; both have the task's counts.
    fn activate(&mut self, inputs: &[f32], outputs: &mut [f32]);
}

/// A per-frame fitness accumulator (what the evaluator language compiles to).
pub trait Scorer {
    /// Sees the slot values after a step (`cur`) and before it (`last`);
    /// returns `true` to end the episode early.
    fn step(&mut self, cur: &[f64], last: &[f64]) -> bool;
    /// The fitness so far.
    fn fitness(&self) -> f64;
}

/// What one episode produced.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EpisodeResult {
    /// The scorer's fitness (for a broken episode: as far as it got; callers
    /// give broken episodes the worst fitness).
    pub fitness: f64,
    /// Physics steps taken.
    pub frames: u32,
    /// The creature exploded or went non-finite.
    pub broken: bool,
    /// Why, when broken.
    pub broken_reason: Option<String>,
    /// The scorer ended the episode before its full length.
    pub ended_early: bool,
    /// The task's solved criterion held (requires a full, unbroken episode).
    pub solved: bool,
    /// Per solved condition, whether it held.
    pub conditions_met: Vec<bool>,
    /// When recording: 7 floats per part per frame (frame 0 = start), else empty.
    pub poses: Vec<f32>,
}

/// Runs one episode of `task` with `brain` scored by `scorer`.
///
/// Frame 0 (the start) is recorded and observed by the solved criterion but
/// not scored; the scorer sees frames 1..=N. With `record`, poses of every
/// frame are returned (reserved up front, so the loop still does not allocate).
pub fn run_episode<B: Brain + ?Sized, S: Scorer + ?Sized>(
    task: &LoadedTask,
    brain: &mut B,
    scorer: &mut S,
    seed: u64,
    record: bool,
) -> EpisodeResult {
    let mut ep = Episode::new(task, seed);
    let crit = task.solved_criterion();
    let mut tracker = crit.tracker();
    let mut inputs = vec![0.0f32; ep.input_count()];
    let mut outputs = vec![0.5f32; ep.output_count()];
    let mut cur = vec![0.0f64; ep.slot_count()];
    let mut last = vec![0.0f64; ep.slot_count()];
    let mut poses = Vec::new();
    if record {
        let parts = task.creature().parts.len();
        poses.reserve_exact((task.frames() as usize + 1) * parts * 7);
        ep.write_poses(&mut poses);
    }
    ep.fill_slots(&mut last);
    tracker.observe(crit, 0, &last);
    let mut ended_early = false;
    while !ep.done() {
        ep.read_sensors(&mut inputs);
        brain.activate(&inputs, &mut outputs);
        ep.apply_outputs(&outputs);
        ep.step();
        if ep.is_broken() {
            break;
        }
        ep.fill_slots(&mut cur);
        tracker.observe(crit, ep.frame(), &cur);
        if record {
            ep.write_poses(&mut poses);
        }
        let stop = scorer.step(&cur, &last);
        core::mem::swap(&mut cur, &mut last);
        if stop && !ep.done() {
            ended_early = true;
            break;
        }
    }
    let completed = ep.done() && !ep.is_broken() && !ended_early;
    let outcome = tracker.finish(crit, completed);
    EpisodeResult {
        fitness: scorer.fitness(),
        frames: ep.frame(),
        broken: ep.is_broken(),
        broken_reason: ep.broken_reason().map(|b| b.to_string()),
        ended_early,
        solved: outcome.solved,
        conditions_met: outcome.met,
        poses,
    }
}
