//! Benchmark experiments shared by the tests and `bench_neat`: XOR and
//! double-pole balancing with velocities, the two classic tasks of the NEAT
//! paper (Stanley & Miikkulainen 2002, sections 4 and 5).

pub mod double_pole;
pub mod xor;

use crate::genome::Genome;

/// The outcome of one evolutionary run on an experiment.
#[derive(Clone, Debug, PartialEq)]
pub struct RunResult {
    /// Whether a solution was found within the generation budget.
    pub solved: bool,
    /// Generations evaluated, the solving one included.
    pub generations: u64,
    /// Genomes evaluated: whole generations, the solving one included (the
    /// NEAT paper's count).
    pub evaluations: u64,
    /// Hidden nodes of the solution (of the last champion when unsolved).
    pub hidden_nodes: usize,
    /// Enabled connections of the solution.
    pub connections: usize,
    /// The solution (or the best genome when unsolved).
    pub genome: Option<Genome>,
}
