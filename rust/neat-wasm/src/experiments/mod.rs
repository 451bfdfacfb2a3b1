//! Benchmark experiments shared by the tests and `bench_neat`: XOR and
//! double-pole balancing with velocities, the two classic tasks of the NEAT
//! paper (Stanley & Miikkulainen 2002, sections 4 and 5).

pub mod double_pole;
pub mod xor;

use crate::config::NeatConfig;
use crate::error::NeatError;
use crate::genome::Genome;
use crate::network::Network;
use crate::population::Population;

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

/// The run loop both experiments share: evolves a population of `inputs` →
/// `outputs` networks from `seed` for at most `max_generations`, scoring each
/// genome with `score` (fitness, solved), and stops at the first generation
/// holding a solver (the first one in genome order is the solution).
fn run_until_solved(
    cfg: &NeatConfig,
    (inputs, outputs): (usize, usize),
    seed: u64,
    max_generations: u64,
    mut score: impl FnMut(&mut Network) -> (f64, bool),
) -> Result<RunResult, NeatError> {
    let mut pop = Population::new(cfg.clone(), inputs, outputs, seed)?;
    let mut fitness = vec![0.0; pop.size()];
    let mut net = Network::default();
    for _ in 0..max_generations {
        let mut solver = None;
        for (i, g) in pop.genomes().iter().enumerate() {
            net.decode(g)?;
            let (f, solved) = score(&mut net);
            fitness[i] = f;
            if solved {
                // The run ends with this generation: the rest need no score.
                solver = Some(i);
                break;
            }
        }
        if let Some(i) = solver {
            let g = &pop.genomes()[i];
            return Ok(RunResult {
                solved: true,
                generations: pop.generation() + 1,
                evaluations: pop.evaluations() + pop.size() as u64,
                hidden_nodes: g.hidden_count(),
                connections: g.enabled_count(),
                genome: Some(g.clone()),
            });
        }
        pop.advance(&fitness)?;
    }
    let champion = pop.champion().cloned();
    Ok(RunResult {
        solved: false,
        generations: pop.generation(),
        evaluations: pop.evaluations(),
        hidden_nodes: champion.as_ref().map_or(0, |g| g.hidden_count()),
        connections: champion.as_ref().map_or(0, |g| g.enabled_count()),
        genome: champion,
    })
}
