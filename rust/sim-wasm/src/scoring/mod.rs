//! Scoring an episode frame by frame: the [`Scorer`] seam, the compiled
//! fitness-lang program behind it ([`ProgramScorer`]), the paper's
//! hand-written scorers (physics tests), and the two trackers every episode
//! also runs: the solved criterion ([`SolvedTracker`], which also follows the
//! gait: [`GaitTracker`], [`Gait`]) and the behaviour descriptor
//! ([`BehaviourTracker`]). None of them allocates per frame.

mod behaviour_tracker;
mod gait_tracker;
mod paper_scorers;
mod program;
mod scorer;
mod solved_tracker;

pub use behaviour_tracker::{distance, BehaviourTracker, Variety};
pub use gait_tracker::{gait_value, FootGait, Gait, GaitTracker, MIN_TRANSPORT_DISTANCE_M};
pub use paper_scorers::{DeltaTimesTime, ValueTimesTime};
pub use program::{compile_evaluator, EvaluatorError, ProgramScorer};
pub use scorer::Scorer;
pub use solved_tracker::{check_series, SolvedOutcome, SolvedTracker};
