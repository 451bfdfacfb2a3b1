//! Creatures, worlds, motors and sensors on Rapier, and the evolution loop of Creature Farm.
//!
//! Files are data: a creature file describes rigid parts, joints and motors
//! ([`CreatureDef`]); a task file names a creature, its sensors, world,
//! controlled joints, motor mapping, evaluator, NEAT overrides and solved
//! criterion ([`TaskDef`]). [`LoadedTask`] resolves one against the other;
//! [`EvolutionTask`] adds the compiled evaluator and the NEAT config. An
//! [`Episode`] is one creature in its own deterministic Rapier world, stepped
//! frame by frame by a [`Brain`] (a NEAT [`neat::Network`]) and scored by a
//! [`Scorer`] (a compiled fitness-lang program). [`evaluate`] runs one genome;
//! [`Evolution`] runs generations (in parallel natively). No web dependency
//! here; the wasm-bindgen layer is `src/web.rs` (feature `web`).

pub mod behaviour;
pub mod body_plan;
pub mod bounds;
mod check;
pub mod checkpoint;
pub mod cli;
pub mod creature;
pub mod episode;
pub mod error;
pub mod evaluate;
pub mod evaluator;
pub mod evolution;
pub mod files;
pub mod genome_list;
pub mod gltf_animation;
pub mod loaded;
mod locate;
pub mod motors;
mod network_brain;
pub mod noise;
pub mod paper_scorers;
mod physics;
pub mod rot;
pub mod run;
pub mod run_file;
pub mod scripted;
pub mod settings;
pub mod share_link;
pub mod shared;
pub mod setup;
pub mod shapes;
pub mod slots;
pub mod solved;
pub mod task;
pub mod watch;
pub mod world;

#[cfg(feature = "web")]
pub mod web;

pub use behaviour::{BehaviourSpec, Variety};
pub use creature::{CreatureDef, JointKind, SelfCollision, ShapeDef};
pub use episode::{Broken, Episode};
pub use error::{LoadError, Source};
pub use evaluate::{evaluate, flags, selection_fitness, Evaluation, Evaluator};
pub use evaluator::{compile_evaluator, EvaluatorError, ProgramScorer};
pub use evolution::{Evolution, GenerationReport, SpeciesChampion};
pub use loaded::LoadedTask;
pub use run::{
    run_episode, run_episode_with, Brain, EpisodeResult, EpisodeRun, RunOptions, Scorer,
};
pub use run_file::RunFile;
pub use settings::{JointBackend, PhysicsSettings};
pub use setup::{EvolutionTask, TaskError};
pub use shapes::{PartShape, ShapeInfo};
pub use solved::{SolvedCriterion, SolvedDef, SolvedOutcome};
pub use task::{MotorMapping, SensorDef, TaskDef};
