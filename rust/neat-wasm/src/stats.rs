//! Generation statistics: what [`Population::advance`](crate::Population::advance)
//! reports after each generation, for charts and logs (serde JSON).

use serde::{Deserialize, Serialize};

/// One species in one generation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeciesStats {
    /// Stable species id (never reused in a run), so charts can stack species
    /// over time.
    pub id: u32,
    /// Members in the evaluated generation.
    pub size: usize,
    /// Best fitness among those members.
    pub best_fitness: f64,
    /// Generations since the species' best fitness last improved.
    pub stagnation: u64,
}

/// Statistics of one evaluated generation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GenerationStats {
    /// The generation that was evaluated (0 for the initial population).
    pub generation: u64,
    /// Best fitness of the generation.
    pub best_fitness: f64,
    /// Mean fitness of the generation.
    pub mean_fitness: f64,
    /// Best fitness of the run so far.
    pub best_ever_fitness: f64,
    /// Number of species in the evaluated generation.
    pub species_count: usize,
    /// The species of the evaluated generation, by id.
    pub species: Vec<SpeciesStats>,
    /// Index of the generation's best genome in the evaluated generation.
    pub champion_index: usize,
    /// Nodes of the generation's best genome (all kinds).
    pub champion_nodes: usize,
    /// Hidden nodes of the generation's best genome.
    pub champion_hidden_nodes: usize,
    /// Enabled connections of the generation's best genome.
    pub champion_connections: usize,
    /// Genomes evaluated in the run so far, this generation included.
    pub evaluations: u64,
    /// Compatibility threshold after this generation's adaptation (the one the
    /// next generation was speciated with).
    pub compatibility_threshold: f64,
    /// Species removed for stagnation in this generation.
    pub stagnant_species_removed: usize,
}
