//! Why an episode stops as broken ([`Broken`]) and the limits past which a
//! creature counts as exploded; `creature_world.rs` checks them after every step.

/// A part farther than this from the origin has flown off (m).
pub const MAX_DISTANCE_M: f32 = 10_000.0;
/// A part faster than this has exploded (m/s).
pub const MAX_SPEED_M_S: f32 = 100.0;
/// A part spinning faster than this has exploded (rad/s).
pub const MAX_SPIN_RAD_S: f32 = 1000.0;

/// Why an episode was stopped as broken.
#[derive(Debug, Clone, PartialEq)]
pub enum Broken {
    /// A part's pose or velocity became NaN/infinite (or Rapier quarantined it).
    NonFinite {
        /// Part name.
        part: String,
    },
    /// A part moved faster than [`MAX_SPEED_M_S`] or spun faster than [`MAX_SPIN_RAD_S`].
    TooFast {
        /// Part name.
        part: String,
    },
    /// A part flew farther than [`MAX_DISTANCE_M`].
    TooFar {
        /// Part name.
        part: String,
    },
    /// A joint's two anchors drifted apart (the constraint gave way).
    TornApart {
        /// Joint name.
        joint: String,
    },
    /// The creature's mechanical energy exceeded its starting energy plus
    /// the motors' positive work by more than the tolerance
    /// (`energy_audit.rs`): free energy from a hole in the physics.
    FreeEnergy {
        /// Energy beyond start + motor work, J.
        excess_j: f64,
        /// The positive motor work so far, J.
        motor_work_j: f64,
        /// Seconds into the episode.
        at_s: f32,
    },
    /// The controller produced a NaN output (motors would read it as the
    /// middle of the range, hiding a broken network).
    NonFiniteOutput {
        /// Index of the first NaN output.
        output: usize,
    },
}

impl core::fmt::Display for Broken {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Broken::NonFinite { part } => write!(f, "part '{part}' reached a non-finite state"),
            Broken::TooFast { part } => write!(f, "part '{part}' moved or spun impossibly fast"),
            Broken::TooFar { part } => write!(f, "part '{part}' flew off the world"),
            Broken::TornApart { joint } => write!(f, "joint '{joint}' was torn apart"),
            Broken::FreeEnergy {
                excess_j,
                motor_work_j,
                at_s,
            } => write!(
                f,
                "free energy at {at_s:.2} s: the creature gained {excess_j:.1} J more than its motors put in ({motor_work_j:.1} J), a physics glitch"
            ),
            Broken::NonFiniteOutput { output } => {
                write!(f, "the network's output {output} was NaN")
            }
        }
    }
}
