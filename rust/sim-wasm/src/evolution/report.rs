//! What one generation did: [`GenerationReport`] (the run-file format, snake
//! case, NEAT's statistics nested under `neat`) and [`ReportView`], the same
//! facts in the shape the playground reads (camelCase, flattened).

use neat::GenerationStats;
use serde::{Deserialize, Serialize};

/// What one generation did, for logs, charts and run files.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GenerationReport {
    /// NEAT's statistics of the evaluated generation (fitness after the
    /// broken-creature penalty).
    pub neat: GenerationStats,
    /// Genomes that met the solved criterion.
    pub solved_count: usize,
    /// Genomes whose creature broke (exploded, NaN, free energy).
    pub broken_count: usize,
    /// Of those, the ones the energy audit flagged (absent in older run files).
    #[serde(default)]
    pub energy_flagged_count: usize,
    /// Whether the generation's champion met the solved criterion.
    pub champion_solved: bool,
    /// The first generation whose champion met it, so far in the run.
    pub first_solved_generation: Option<u64>,
    /// The episode seed every genome of this generation was evaluated with.
    pub evaluation_seed: u64,
    /// Physics steps simulated in this generation (all creatures).
    pub creature_steps: u64,
    /// Wall-clock seconds for evaluation and reproduction (0 where unmeasured).
    pub wall_seconds: f64,
}

/// A [`GenerationReport`] in the shape the playground reads (camelCase
/// names, NEAT's statistics flattened), so the page parses what Rust writes
/// and nothing else. Run files keep [`GenerationReport`]'s own format.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ReportView {
    /// The evaluated generation (0 for the initial population).
    pub generation: u64,
    /// Best fitness of the generation (after the broken-creature penalty).
    pub best: f64,
    /// Mean fitness of the generation.
    pub mean: f64,
    /// Best fitness of the run so far.
    pub best_ever: f64,
    /// The generation's species, by id.
    pub species: Vec<SpeciesView>,
    /// Index of the generation's champion among its genomes.
    pub champion_index: usize,
    /// The champion's nodes (all kinds).
    pub champion_nodes: usize,
    /// The champion's hidden nodes.
    pub champion_hidden: usize,
    /// The champion's enabled connections.
    pub champion_connections: usize,
    /// Genomes evaluated in the run so far.
    pub evaluations: u64,
    /// Genomes that met the solved criterion.
    pub solved_count: usize,
    /// Genomes whose creature broke.
    pub broken_count: usize,
    /// Of those, the ones the energy audit flagged (free energy).
    pub energy_flagged_count: usize,
    /// Whether the champion met the solved criterion.
    pub champion_solved: bool,
    /// The first generation whose champion met it, so far (`null`: not yet).
    pub first_solved_generation: Option<u64>,
    /// The episode seed of the generation.
    pub evaluation_seed: u64,
    /// Physics steps simulated for the generation (all creatures).
    pub creature_steps: u64,
}

/// One species in a [`ReportView`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpeciesView {
    /// Stable species id (charts stack by it).
    pub id: u32,
    /// Members in the generation.
    pub size: usize,
    /// Best fitness among them.
    pub best: f64,
    /// Generations since the species last improved.
    pub stagnation: u64,
}

impl From<&GenerationReport> for ReportView {
    fn from(r: &GenerationReport) -> ReportView {
        let n = &r.neat;
        ReportView {
            generation: n.generation,
            best: n.best_fitness,
            mean: n.mean_fitness,
            best_ever: n.best_ever_fitness,
            species: n
                .species
                .iter()
                .map(|s| SpeciesView {
                    id: s.id,
                    size: s.size,
                    best: s.best_fitness,
                    stagnation: s.stagnation,
                })
                .collect(),
            champion_index: n.champion_index,
            champion_nodes: n.champion_nodes,
            champion_hidden: n.champion_hidden_nodes,
            champion_connections: n.champion_connections,
            evaluations: n.evaluations,
            solved_count: r.solved_count,
            broken_count: r.broken_count,
            energy_flagged_count: r.energy_flagged_count,
            champion_solved: r.champion_solved,
            first_solved_generation: r.first_solved_generation,
            evaluation_seed: r.evaluation_seed,
            creature_steps: r.creature_steps,
        }
    }
}
