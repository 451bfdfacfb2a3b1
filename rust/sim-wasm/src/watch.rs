//! Watch mode: every genome of a generation stepped frame by frame side by
//! side, so the playground can draw the whole farm at real time.
//!
//! Each creature runs the same [`EpisodeRun`] code path as batch evaluation
//! ([`crate::Evaluator`]), so a watched generation ends with the same fitness
//! and flag bits as evaluating it in one go. Poses are written only when the
//! caller asks ([`Watch::write_poses`]); stepping copies nothing.

use crate::evaluate::{check_genome, EvaluateError, Evaluation};
use crate::evaluator::ProgramScorer;
use crate::run::{EpisodeRun, RunOptions, Scorer};
use crate::setup::EvolutionTask;
use neat::{Genome, Network};

/// One creature of a watched generation.
struct Watched {
    /// The episode under way; `None` once it is over.
    run: Option<EpisodeRun>,
    net: Network,
    scorer: ProgramScorer,
    /// The verdict once the episode is over.
    result: Option<Evaluation>,
    /// The final poses once the episode is over (the run is consumed).
    last_poses: Vec<f32>,
}

/// A generation being watched.
pub struct Watch {
    creatures: Vec<Watched>,
    frame: u32,
}

impl Watch {
    /// Starts one episode per genome, all at frame 0, with episode seed `seed`.
    pub fn begin(
        task: &EvolutionTask,
        genomes: &[Genome],
        seed: u64,
    ) -> Result<Watch, EvaluateError> {
        let mut creatures = Vec::with_capacity(genomes.len());
        for g in genomes {
            check_genome(g, task)?;
            let net = Network::from_genome(g).map_err(|e| EvaluateError {
                message: e.to_string(),
            })?;
            creatures.push(Watched {
                run: Some(EpisodeRun::new(task.loaded(), seed, RunOptions::NONE)),
                net,
                scorer: ProgramScorer::new(task.program_arc()),
                result: None,
                last_poses: Vec::new(),
            });
        }
        Ok(Watch {
            creatures,
            frame: 0,
        })
    }

    /// Steps every creature `frames` frames; finished ones stay put.
    pub fn step(&mut self, frames: u32) {
        for c in &mut self.creatures {
            let Some(run) = c.run.as_mut() else {
                continue;
            };
            for _ in 0..frames {
                if !run.step(&mut c.net, &mut c.scorer) {
                    break;
                }
            }
            if run.is_finished() {
                if let Some(run) = c.run.take() {
                    c.last_poses.clear();
                    run.write_poses(&mut c.last_poses);
                    let result = run.finish(&mut c.net, &c.scorer);
                    c.result = Some(Evaluation::from_episode(result));
                }
            }
        }
        self.frame = self.frame.saturating_add(frames);
    }

    /// Appends every creature's current pose to `out`: 7 floats per part
    /// (x, y, z, qx, qy, qz, qw), creature after creature.
    pub fn write_poses(&self, out: &mut Vec<f32>) {
        for c in &self.creatures {
            match &c.run {
                Some(run) => run.write_poses(out),
                None => out.extend_from_slice(&c.last_poses),
            }
        }
    }

    /// Frames stepped since [`Watch::begin`].
    pub fn frame(&self) -> u32 {
        self.frame
    }

    /// Whether every episode is over.
    pub fn done(&self) -> bool {
        self.creatures.iter().all(|c| c.run.is_none())
    }

    /// Raw fitness of every creature: final once its episode is over, the
    /// running total before.
    pub fn fitness(&self) -> Vec<f64> {
        self.creatures
            .iter()
            .map(|c| {
                c.result
                    .as_ref()
                    .map_or_else(|| c.scorer.fitness(), |r| r.fitness)
            })
            .collect()
    }

    /// Flags of every creature (0 while its episode runs).
    pub fn flags(&self) -> Vec<u8> {
        self.creatures
            .iter()
            .map(|c| c.result.as_ref().map_or(0, |r| r.flags))
            .collect()
    }

    /// Physics steps the finished episodes took, all creatures together.
    pub fn creature_steps(&self) -> u64 {
        self.creatures
            .iter()
            .filter_map(|c| c.result.as_ref())
            .map(|r| u64::from(r.frames))
            .sum()
    }
}
