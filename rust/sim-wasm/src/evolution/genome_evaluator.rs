//! Evaluating a genome on a task: network in, fitness, flags and behaviour out.
//!
//! [`evaluate`] is a pure function of (genome, task, seed): it decodes the
//! genome into a fresh network, runs one episode scored by the task's compiled
//! evaluator and returns the same bits natively and in WASM, on any thread.
//! [`Evaluator`] does the same while reusing its network and evaluator state
//! between genomes (one per worker thread).
//!
//! A creature that explodes, goes non-finite or whose network outputs NaN is
//! flagged [`flags::BROKEN`]; its fitness is replaced by the generation's worst
//! when the population advances ([`selection_fitness`]), and the run goes on.

use super::evolution_task::EvolutionTask;
use crate::episode::{run_episode, EpisodeResult};
use crate::scoring::{Gait, ProgramScorer};
use fitness_lang::ProgramState;
use neat::{Genome, Network};

/// Bits of an evaluation's flag byte (what the browser's helper workers pass
/// back next to each fitness).
pub mod flags {
    /// The task's solved criterion held.
    pub const SOLVED: u8 = 1;
    /// The creature exploded, went non-finite or its network output NaN.
    pub const BROKEN: u8 = 2;
    /// The evaluator ended the episode early (`end if`).
    pub const ENDED_EARLY: u8 = 4;
    /// The evaluator caught (and skipped) a non-finite value.
    pub const SCORE_NON_FINITE: u8 = 8;
    /// The energy audit broke the episode (always with [`BROKEN`]): the
    /// creature gained energy its motors did not give it.
    pub const FREE_ENERGY: u8 = 16;
}

/// One genome's evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// The evaluator's total for the episode (before any broken-creature penalty).
    pub fitness: f64,
    /// [`flags`] bits.
    pub flags: u8,
    /// Physics steps run.
    pub frames: u32,
    /// Why the creature broke, when it did.
    pub broken_reason: Option<String>,
    /// Per solved condition, whether it held.
    pub conditions_met: Vec<bool>,
    /// The behaviour descriptor ([`crate::model::BehaviourSpec`]).
    pub behaviour: Vec<f64>,
    /// The gait descriptors (step frequency, duty factor, cost of transport).
    pub gait: Gait,
    /// When recording: 7 floats per part per frame (frame 0 = start).
    pub poses: Vec<f32>,
    /// When recording: the network's node values per frame, in the genome's
    /// node order (`activation_width` per frame, one row per pose frame).
    pub activations: Vec<f32>,
    /// Node values per frame in `activations` (the genome's node count).
    pub activation_width: usize,
}

impl Evaluation {
    /// Whether the solved criterion held.
    pub fn solved(&self) -> bool {
        self.flags & flags::SOLVED != 0
    }

    /// Whether the creature broke.
    pub fn broken(&self) -> bool {
        self.flags & flags::BROKEN != 0
    }

    /// The evaluation view of an episode's result (flags from its verdict).
    pub fn from_episode(r: EpisodeResult) -> Evaluation {
        let mut f = 0u8;
        if r.solved {
            f |= flags::SOLVED;
        }
        if r.broken {
            f |= flags::BROKEN;
        }
        if r.ended_early {
            f |= flags::ENDED_EARLY;
        }
        if r.scorer_non_finite > 0 {
            f |= flags::SCORE_NON_FINITE;
        }
        if r.free_energy {
            f |= flags::FREE_ENERGY;
        }
        Evaluation {
            fitness: r.fitness,
            flags: f,
            frames: r.frames,
            broken_reason: r.broken_reason,
            conditions_met: r.conditions_met,
            behaviour: r.behaviour,
            gait: r.gait,
            poses: r.poses,
            activations: r.activations,
            activation_width: r.activation_width,
        }
    }
}

/// The raw fitness and flags of a list of genomes, what a generation's
/// advance takes (one value per genome, in order).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scores {
    /// Raw fitness per genome (before the broken-creature penalty).
    pub fitness: Vec<f64>,
    /// [`flags`] bits per genome.
    pub flags: Vec<u8>,
    /// Physics steps the episodes took, all genomes together.
    pub creature_steps: u64,
}

/// A genome that does not fit the task.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct EvaluateError {
    /// What is wrong.
    pub message: String,
}

/// Checks that `genome` has the task's input and output counts.
pub fn check_genome(genome: &Genome, task: &EvolutionTask) -> Result<(), EvaluateError> {
    let (i, o) = (task.loaded().input_count(), task.loaded().output_count());
    if genome.num_inputs() != i || genome.num_outputs() != o {
        return Err(EvaluateError {
            message: format!(
                "the genome has {} inputs and {} outputs but task '{}' needs {i} and {o}",
                genome.num_inputs(),
                genome.num_outputs(),
                task.name()
            ),
        });
    }
    Ok(())
}

/// Evaluates genomes one after another, reusing buffers.
#[derive(Debug, Clone)]
pub struct Evaluator {
    task: EvolutionTask,
    net: Network,
    state: Option<ProgramState>,
}

impl Evaluator {
    /// An evaluator for `task`.
    pub fn new(task: &EvolutionTask) -> Evaluator {
        Evaluator {
            task: task.clone(),
            net: Network::default(),
            state: None,
        }
    }

    /// The task evaluated.
    pub fn task(&self) -> &EvolutionTask {
        &self.task
    }

    /// Evaluates with `task` from now on (a new evaluator program, same
    /// creature), keeping the network buffers.
    pub fn set_task(&mut self, task: &EvolutionTask) {
        self.task = task.clone();
        // The evaluator state belongs to the old program.
        self.state = None;
    }

    /// Evaluates `genomes` one after another with episode seed `seed`, no
    /// recording. Errors name the genome by `first_index` + its position.
    pub fn evaluate_list(
        &mut self,
        genomes: &[Genome],
        seed: u64,
        first_index: usize,
    ) -> Result<Scores, EvaluateError> {
        let mut scores = Scores {
            fitness: Vec::with_capacity(genomes.len()),
            flags: Vec::with_capacity(genomes.len()),
            creature_steps: 0,
        };
        for (i, g) in genomes.iter().enumerate() {
            let e = self.evaluate(g, seed, false).map_err(|e| EvaluateError {
                message: format!("genome {}: {e}", first_index + i),
            })?;
            scores.fitness.push(e.fitness);
            scores.flags.push(e.flags);
            scores.creature_steps += u64::from(e.frames);
        }
        Ok(scores)
    }

    /// Evaluates `genome` with episode seed `seed`; with `record`, poses and
    /// node activations of every frame are kept. Same result as [`evaluate`].
    pub fn evaluate(
        &mut self,
        genome: &Genome,
        seed: u64,
        record: bool,
    ) -> Result<Evaluation, EvaluateError> {
        check_genome(genome, &self.task)?;
        self.net.decode(genome).map_err(|e| EvaluateError {
            message: format!("invalid genome: {e}"),
        })?;
        let program = self.task.program_arc();
        let mut scorer = match self.state.take() {
            Some(state) => ProgramScorer::with_state(program, state),
            None => ProgramScorer::new(program),
        };
        let result = run_episode(self.task.loaded(), &mut self.net, &mut scorer, seed, record);
        self.state = Some(scorer.into_state());
        Ok(Evaluation::from_episode(result))
    }
}

/// Evaluates `genome` on `task` with episode seed `seed`: pure and
/// deterministic. With `record`, every frame's part poses and the network's
/// node activations are kept (for replays and export).
pub fn evaluate(
    genome: &Genome,
    task: &EvolutionTask,
    seed: u64,
    record: bool,
) -> Result<Evaluation, EvaluateError> {
    Evaluator::new(task).evaluate(genome, seed, record)
}

/// The fitness NEAT selects on: broken creatures get the generation's worst,
/// `min(0, lowest unbroken fitness)` (0 when every creature broke), so an
/// explosion that flung a creature high never pays and a broken creature
/// never shifts the others' shares.
pub fn selection_fitness(raw: &[f64], flag_bytes: &[u8]) -> Vec<f64> {
    let is_broken = |i: usize| flag_bytes.get(i).is_some_and(|f| f & flags::BROKEN != 0);
    let worst = raw
        .iter()
        .enumerate()
        .filter(|&(i, f)| !is_broken(i) && f.is_finite())
        .map(|(_, &f)| f)
        .fold(0.0f64, f64::min);
    raw.iter()
        .enumerate()
        .map(|(i, &f)| {
            if is_broken(i) || !f.is_finite() {
                worst
            } else {
                f
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn broken_creatures_get_the_worst_fitness() {
        let raw = [5.0, 100.0, 2.0, 7.0];
        let fl = [0, flags::BROKEN, 0, flags::SOLVED];
        assert_eq!(selection_fitness(&raw, &fl), vec![5.0, 0.0, 2.0, 7.0]);
        let raw = [-3.0, 9.0, -1.0];
        let fl = [0, flags::BROKEN | flags::SOLVED, 0];
        assert_eq!(selection_fitness(&raw, &fl), vec![-3.0, -3.0, -1.0]);
        assert_eq!(
            selection_fitness(&[1.0, 2.0], &[flags::BROKEN, flags::BROKEN]),
            vec![0.0, 0.0]
        );
        assert_eq!(selection_fitness(&[f64::NAN, 1.0], &[0, 0]), vec![0.0, 1.0]);
    }
}
