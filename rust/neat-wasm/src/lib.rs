//! The NEAT engine of Creature Farm.
//!
//! NeuroEvolution of Augmenting Topologies (Stanley & Miikkulainen 2002) with
//! AccNEAT's subtractive mutations (delete connection, delete node), written
//! for determinism: there is no global state, every random choice draws from a
//! [`Rng`] owned by the [`Population`], and transcendental math goes through
//! `libm`, so a config and a seed replay the same run natively and in WASM, and
//! a checkpoint resumes it bit for bit.
//!
//! ```
//! use neat::{NeatConfig, Network, Population};
//! let cfg = neat::experiments::xor::config();
//! let mut pop = Population::new(cfg, 2, 1, 7).unwrap();
//! for _ in 0..3 {
//!     let fitness: Vec<f64> = pop
//!         .genomes()
//!         .iter()
//!         .map(|g| neat::experiments::xor::evaluate(&mut Network::from_genome(g).unwrap()).0)
//!         .collect();
//!     let stats = pop.advance(&fitness).unwrap();
//!     assert!(stats.best_fitness > 0.0);
//! }
//! ```

#![warn(missing_docs)]

pub mod activation;
pub mod binary;
pub mod config;
pub mod crossover;
mod cycles;
pub mod error;
pub mod experiments;
pub mod format;
pub mod genome;
pub mod innovation;
pub mod limits;
pub mod mutation;
pub mod network;
pub mod population;
pub mod rng;
pub mod species;
pub mod stats;

#[cfg(feature = "web")]
pub mod web;

pub use activation::Activation;
pub use config::{ConfigError, InitialConnection, NeatConfig};
pub use error::{FormatError, NeatError};
pub use genome::{ConnectionGene, Genome, GenomeError, NodeGene, NodeKind};
pub use innovation::InnovationTracker;
pub use network::Network;
pub use population::{Champion, Population};
pub use rng::Rng;
pub use species::Species;
pub use stats::{GenerationStats, SpeciesStats};
