//! Creatures, worlds, motors and sensors on Rapier, and the evolution loop of Creature Farm.
//!
//! The crate is layered; each folder's `mod.rs` is its front door (its files
//! are private, and it re-exports their public items, one path per item), and
//! a folder uses only the folders above it in this list:
//!
//! - [`math`]: rotations and deterministic noise.
//! - [`files`]: file formats and their validation ([`files::CreatureDef`],
//!   [`files::TaskDef`], errors with line:column, native file access).
//! - [`model`]: a task resolved against its creature ([`model::LoadedTask`]).
//! - [`scoring`]: the [`scoring::Scorer`] seam, the fitness-lang program, the
//!   solved and behaviour trackers.
//! - [`episode`]: one creature in its Rapier world, stepped frame by frame by
//!   a [`episode::Brain`] (a NEAT [`neat::Network`]).
//! - [`evolution`]: evaluating genomes, the generation loop, run files, watch
//!   mode, checkpoints, share links of champions.
//! - [`export`]: a recorded episode as a glTF animation.
//! - [`variety`]: quality-diversity maps (MAP-Elites over NEAT genomes).
//! - `web` (feature `web`): the wasm-bindgen layer, thin; `cli` (feature
//!   `cli`): what the command-line tools share.
#![warn(missing_docs)]

pub mod episode;
pub mod evolution;
pub mod export;
pub mod files;
pub mod math;
pub mod model;
pub mod scoring;
pub mod variety;

#[cfg(all(feature = "cli", not(target_arch = "wasm32")))]
pub mod cli;

#[cfg(feature = "web")]
pub mod web;
