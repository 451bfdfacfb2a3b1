//! Running an episode: the seam where NEAT networks and the evaluator language plug in.
//!
//! [`Brain`] maps inputs to outputs (a NEAT [`neat::Network`], see
//! `brain.rs`; scripted brains in tests and benchmarks).
//! [`Scorer`] sees every frame's slot values (a compiled fitness-lang program,
//! [`crate::scoring::ProgramScorer`]; the paper scorers in physics tests).
//! [`EpisodeRun`] advances one frame at a time (the playground's watch mode
//! steps a whole generation side by side); [`run_episode_with`] drives it to
//! the end. Both paths are the same code, so a watched creature scores exactly
//! what it scores in a batch evaluation.

use super::brain::Brain;
use super::broken::Broken;
use super::creature_world::Episode;
use crate::model::LoadedTask;
use crate::scoring::BehaviourTracker;
use crate::scoring::Scorer;
use crate::scoring::{Gait, SolvedTracker};
use serde::Serialize;

/// What to keep of an episode besides its verdict.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RunOptions {
    /// Keep every frame's part poses (7 floats per part, frame 0 = start).
    pub record_poses: bool,
    /// Keep every frame's brain node values ([`Brain::node_values`]).
    pub record_activations: bool,
}

impl RunOptions {
    /// Record nothing: the fast path of a batch evaluation.
    pub const NONE: RunOptions = RunOptions {
        record_poses: false,
        record_activations: false,
    };
    /// Record poses and activations: a replay.
    pub const ALL: RunOptions = RunOptions {
        record_poses: true,
        record_activations: true,
    };
}

/// What one episode produced.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EpisodeResult {
    /// The scorer's fitness (for a broken episode: as far as it got; callers
    /// give broken episodes the worst fitness).
    pub fitness: f64,
    /// Physics steps taken.
    pub frames: u32,
    /// The creature exploded, went non-finite, or its brain output NaN.
    pub broken: bool,
    /// Why, when broken.
    pub broken_reason: Option<String>,
    /// Broken by the energy audit: the creature gained energy its motors
    /// did not give it (a physics glitch; see `energy_audit.rs`).
    pub free_energy: bool,
    /// The scorer ended the episode before its full length.
    pub ended_early: bool,
    /// The task's solved criterion held (requires a full, unbroken episode).
    pub solved: bool,
    /// Per solved condition, whether it held.
    pub conditions_met: Vec<bool>,
    /// Non-finite values the scorer caught (see fitness-lang's NaN rules).
    pub scorer_non_finite: u32,
    /// The behaviour descriptor ([`crate::model::BehaviourSpec`]).
    pub behaviour: Vec<f64>,
    /// The gait descriptors ([`crate::scoring::Gait`]): step frequency and
    /// duty factor per foot, speed, effort, cost of transport.
    pub gait: Gait,
    /// When recording poses: 7 floats per part per recorded frame (frame 0 =
    /// start), else empty.
    pub poses: Vec<f32>,
    /// When recording activations: `activation_width` values per recorded
    /// frame, the brain's node values that frame (its response to that
    /// frame's sensors), else empty.
    pub activations: Vec<f32>,
    /// Node values per frame in `activations`.
    pub activation_width: usize,
}

/// One episode in progress: the creature, the buffers, the trackers.
///
/// Frame 0 (the start) is recorded and observed by the solved criterion and
/// the behaviour descriptor but not scored; the scorer sees frames 1..=N.
/// The per-frame path does not allocate (recording buffers are reserved up
/// front).
pub struct EpisodeRun {
    ep: Episode,
    task: LoadedTask,
    opts: RunOptions,
    tracker: SolvedTracker,
    behaviour: BehaviourTracker,
    inputs: Vec<f32>,
    outputs: Vec<f32>,
    cur: Vec<f64>,
    last: Vec<f64>,
    poses: Vec<f32>,
    activations: Vec<f32>,
    activation_width: usize,
    activation_frames: usize,
    pose_frames: usize,
    ended_early: bool,
    finished: bool,
}

impl EpisodeRun {
    /// Places the creature (`seed` draws the task's start noise, if any) and
    /// observes frame 0.
    pub fn new(task: &LoadedTask, seed: u64, opts: RunOptions) -> EpisodeRun {
        let ep = Episode::new(task, seed);
        let mut run = EpisodeRun {
            tracker: SolvedTracker::new(task.solved_criterion()),
            behaviour: BehaviourTracker::new(task.behaviour_spec()),
            inputs: vec![0.0f32; ep.input_count()],
            outputs: vec![0.5f32; ep.output_count()],
            cur: vec![0.0f64; ep.slot_count()],
            last: vec![0.0f64; ep.slot_count()],
            poses: Vec::new(),
            activations: Vec::new(),
            activation_width: 0,
            activation_frames: 0,
            pose_frames: 0,
            ended_early: false,
            finished: false,
            ep,
            task: task.clone(),
            opts,
        };
        if opts.record_poses {
            let parts = task.creature().parts.len();
            run.poses
                .reserve_exact((task.frames() as usize + 1) * parts * 7);
            run.ep.write_poses(&mut run.poses);
        }
        run.pose_frames = 1;
        run.ep.fill_slots(&mut run.last);
        run.tracker.observe(task.solved_criterion(), 0, &run.last);
        run.behaviour.observe(task.behaviour_spec(), &run.last);
        run
    }

    /// Whether the episode is over (full length, broken or ended early).
    pub fn is_finished(&self) -> bool {
        self.finished
    }

    /// Appends the current part poses (7 floats per part) to `out`.
    pub fn write_poses(&self, out: &mut Vec<f32>) {
        self.ep.write_poses(out);
    }

    fn record_activation<B: Brain + ?Sized>(&mut self, brain: &B) {
        if !self.opts.record_activations {
            return;
        }
        let values = brain.node_values();
        if self.activation_frames == 0 {
            self.activation_width = values.len();
            self.activations
                .reserve_exact((self.task.frames() as usize + 1) * values.len());
        }
        // A brain's node count never changes within an episode; guard anyway
        // so the buffer stays rectangular.
        if values.len() == self.activation_width {
            self.activations.extend_from_slice(values);
        } else {
            self.activations
                .resize(self.activations.len() + self.activation_width, 0.0);
        }
        self.activation_frames += 1;
    }

    /// Advances one frame: sensors → brain → motors → physics → scorer.
    /// Returns `false` once the episode is over (then it does nothing).
    pub fn step<B: Brain + ?Sized, S: Scorer + ?Sized>(
        &mut self,
        brain: &mut B,
        scorer: &mut S,
    ) -> bool {
        if self.finished {
            return false;
        }
        if self.ep.done() || self.ep.is_broken() {
            self.finished = true;
            return false;
        }
        // `last` holds this state's slots (filled at the end of the previous
        // frame, or in `new`), sensors included.
        self.ep.sensors_from_slots(&self.last, &mut self.inputs);
        brain.activate(&self.inputs, &mut self.outputs);
        self.record_activation(brain);
        if let Some(output) = self.outputs.iter().position(|o| o.is_nan()) {
            self.ep.mark_broken(Broken::NonFiniteOutput { output });
            self.finished = true;
            return false;
        }
        self.ep.apply_outputs(&self.outputs);
        self.ep.step();
        if self.ep.is_broken() {
            self.finished = true;
            return false;
        }
        self.ep.fill_slots(&mut self.cur);
        self.tracker
            .observe(self.task.solved_criterion(), self.ep.frame(), &self.cur);
        self.behaviour
            .observe(self.task.behaviour_spec(), &self.cur);
        if self.opts.record_poses {
            self.ep.write_poses(&mut self.poses);
        }
        self.pose_frames += 1;
        let stop = scorer.step(&self.cur, &self.last);
        core::mem::swap(&mut self.cur, &mut self.last);
        if stop && !self.ep.done() {
            self.ended_early = true;
            self.finished = true;
            return false;
        }
        if self.ep.done() {
            self.finished = true;
            return false;
        }
        true
    }

    /// The verdict. When recording activations, the brain answers the final
    /// frame's sensors once more so every recorded pose frame has its
    /// activations (this cannot change the fitness: the physics is over).
    pub fn finish<B: Brain + ?Sized, S: Scorer + ?Sized>(
        mut self,
        brain: &mut B,
        scorer: &S,
    ) -> EpisodeResult {
        if self.opts.record_activations {
            while self.activation_frames < self.pose_frames {
                self.ep.sensors_from_slots(&self.last, &mut self.inputs);
                brain.activate(&self.inputs, &mut self.outputs);
                self.record_activation(brain);
            }
            // Exactly one row per recorded pose frame.
            let keep = self.pose_frames * self.activation_width;
            self.activations.truncate(keep);
        }
        let completed = self.ep.done() && !self.ep.is_broken() && !self.ended_early;
        let outcome = self.tracker.finish(self.task.solved_criterion(), completed);
        let names: Vec<&str> = self
            .task
            .creature()
            .parts
            .iter()
            .map(|p| p.name.as_str())
            .collect();
        let gait = self.tracker.gait(self.task.solved_criterion(), &names);
        EpisodeResult {
            fitness: scorer.fitness(),
            frames: self.ep.frame(),
            broken: self.ep.is_broken(),
            broken_reason: self.ep.broken_reason().map(|b| b.to_string()),
            free_energy: matches!(self.ep.broken_reason(), Some(Broken::FreeEnergy { .. })),
            ended_early: self.ended_early,
            solved: outcome.solved,
            conditions_met: outcome.met,
            scorer_non_finite: scorer.non_finite_count(),
            behaviour: self.behaviour.finish(self.task.behaviour_spec()),
            gait,
            poses: self.poses,
            activations: self.activations,
            activation_width: self.activation_width,
        }
    }
}

/// Runs one episode of `task` with `brain` scored by `scorer`, keeping what
/// `opts` asks for.
pub fn run_episode_with<B: Brain + ?Sized, S: Scorer + ?Sized>(
    task: &LoadedTask,
    brain: &mut B,
    scorer: &mut S,
    seed: u64,
    opts: RunOptions,
) -> EpisodeResult {
    let mut run = EpisodeRun::new(task, seed, opts);
    while run.step(brain, scorer) {}
    run.finish(brain, scorer)
}

/// Runs one episode; with `record`, poses and activations of every frame are
/// returned (see [`run_episode_with`]).
pub fn run_episode<B: Brain + ?Sized, S: Scorer + ?Sized>(
    task: &LoadedTask,
    brain: &mut B,
    scorer: &mut S,
    seed: u64,
    record: bool,
) -> EpisodeResult {
    let opts = if record {
        RunOptions::ALL
    } else {
        RunOptions::NONE
    };
    run_episode_with(task, brain, scorer, seed, opts)
}
