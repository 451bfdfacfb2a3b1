//! One creature in its own deterministic Rapier world: the physics build,
//! the per-frame step with sensors and motors ([`Episode`]), the [`Brain`]
//! seam (a NEAT network, or scripted brains for tests and benchmarks), and
//! [`EpisodeRun`], which drives an episode frame by frame with its scorer and
//! trackers, so watch mode and batch evaluation are the same code.

mod brain;
mod broken;
mod contact_clock;
mod creature_world;
mod energy_audit;
mod episode_run;
mod motor_effort;
mod motors;
mod physics;
mod rest_detail;
mod rest_hold;
mod scripted;
mod sensing;

pub use brain::Brain;
pub use broken::{Broken, MAX_DISTANCE_M, MAX_SPEED_M_S, MAX_SPIN_RAD_S};
pub use creature_world::{Episode, SPAWN_CLEARANCE_M};
pub use energy_audit::{AUDIT_WINDOW_S, TOLERANCE_BODY_LIFTS, TOLERANCE_WORK_FRACTION};
pub use episode_run::{run_episode, run_episode_with, EpisodeResult, EpisodeRun, RunOptions};
pub use rest_detail::{
    import_holding_rest, import_with_detail, DetailChoice, DetailedImport, DETAIL_LADDER,
};
pub use rest_hold::{
    hold_rest, imported_rest_warning, largest_joint_error, rest_sag, rest_sag_warning, RestHold,
    RestSag, SAG_JOINT_DEG, SAG_TILT_DEG,
};
pub use scripted::{outputs_for_pose, ConstantBrain, SineBrain, SquareBrain};
