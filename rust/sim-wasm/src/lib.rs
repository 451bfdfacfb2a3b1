//! Creatures, worlds, motors and sensors on Rapier: the simulation core of Creature Farm.
//!
//! Files are data: a creature file describes rigid parts, joints and motors
//! ([`CreatureDef`]); a task file names a creature, its sensors, world,
//! controlled joints, motor mapping and solved criterion ([`TaskDef`]).
//! [`LoadedTask`] resolves one against the other; an [`Episode`] is one
//! creature in its own deterministic Rapier world, stepped frame by frame by a
//! [`Brain`] and scored by a [`Scorer`] ([`run_episode`]). No web dependency
//! here; the wasm-bindgen layer (`src/web.rs`, feature `web`) comes later.

pub mod body_plan;
pub mod bounds;
mod check;
pub mod creature;
pub mod episode;
pub mod error;
pub mod files;
pub mod loaded;
mod locate;
pub mod motors;
pub mod noise;
pub mod paper_scorers;
mod physics;
pub mod rot;
pub mod run;
pub mod scripted;
pub mod settings;
pub mod shapes;
pub mod slots;
pub mod solved;
pub mod task;
pub mod world;

pub use creature::{CreatureDef, JointKind, SelfCollision, ShapeDef};
pub use episode::{Broken, Episode};
pub use error::{LoadError, Source};
pub use loaded::LoadedTask;
pub use run::{run_episode, Brain, EpisodeResult, Scorer};
pub use settings::{JointBackend, PhysicsSettings};
pub use shapes::{PartShape, ShapeInfo};
pub use solved::{SolvedCriterion, SolvedDef, SolvedOutcome};
pub use task::{MotorMapping, SensorDef, TaskDef};
