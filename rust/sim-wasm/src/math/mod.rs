//! The bottom layer: rotations (joint angles, Euler angles, axis bases) and
//! the deterministic noise every random start draws from. Pure functions on
//! numbers; transcendental functions go through `libm` so native and WASM
//! give the same bits.

mod noise;
mod rotations;

pub use noise::{mix, SplitMix64};
pub use rotations::{
    axis_angle, basis_from_axes, deg_to_rad, euler_deg, joint_angles, joint_angles_feasible,
    rotation_from_joint_angles,
};
