//! Slot names: the per-frame values an evaluator (and a solved criterion) may read.
//!
//! Layout, fixed for a task: `time` (s), `dt` (s), `frame`, `effort` (J) and
//! `frame_effort` (J); then per part in creature order `<part>.x .y .z`
//! (centre, m), `.vx .vy .vz` (m/s), `.up_x .up_y .up_z` (the part's local +y
//! in the world), `.fwd_x .fwd_y .fwd_z` (local +x in the world), `.contact`
//! (1 touching the world, else 0), `.since_contact` (s) and
//! `.contact_seconds` (s); then per joint
//! `<joint>.angle_x .angle_y .angle_z` (radians, Rapier's convention),
//! `.torque_x .torque_y .torque_z` (N·m) and `.power_x .power_y .power_z` (W);
//! then `input_0 …` (the network inputs, as the sensors read them this frame).
//!
//! The effort slots (computed in `episode/motor_effort.rs`):
//! - `<joint>.torque_<axis>`: the torque the joint's motor applies about that
//!   free axis this frame, N·m: the motor's PD law `stiffness · (target angle −
//!   angle) + damping · (target velocity − angular velocity)` on the state the
//!   step starts from, clamped to `±max_torque`. It is the law Rapier's
//!   force-based motor solves (implicitly, per substep); the solver's own
//!   motor impulse is not used because Rapier writes it back only for impulse
//!   joints and only for the last substep, so it would neither cover the
//!   multibody backend nor the whole step. 0 on locked axes.
//! - `<joint>.power_<axis>`: torque × the child's angular velocity relative
//!   to the parent about that axis after the step, W (positive: the motor
//!   drives the motion, negative: it brakes it).
//! - `effort`: Σ over frames, joints and free axes of |power| · dt so far, J;
//!   `frame_effort` the same for this frame only. Both 0 at frame 0.
//! - `<part>.since_contact`: seconds since the part last touched the world
//!   (0 while it touches). Before its first touch the clock runs from the
//!   episode start, as if it had touched at t = 0, so the value is always a
//!   plain, growing duration (the `contact` slot says whether it ever did).
//! - `<part>.contact_seconds`: the other half of that clock: seconds the part
//!   has touched the world without a break (0 while it is off it; a part
//!   touching from the start counts from t = 0). A foot planted for long
//!   while the others step shows here: what a walk's evaluator or criterion
//!   needs to rule out dragging a leg.

/// Slots before the per-part block.
pub const GLOBAL_SLOTS: [&str; 5] = ["time", "dt", "frame", "effort", "frame_effort"];
/// Index of the `effort` slot (J so far).
pub const EFFORT_SLOT: usize = 3;
/// Index of the `frame_effort` slot (J this frame).
pub const FRAME_EFFORT_SLOT: usize = 4;
/// Fields of each part, in slot order.
pub const PART_FIELDS: [&str; 15] = [
    "x",
    "y",
    "z",
    "vx",
    "vy",
    "vz",
    "up_x",
    "up_y",
    "up_z",
    "fwd_x",
    "fwd_y",
    "fwd_z",
    "contact",
    "since_contact",
    "contact_seconds",
];
/// Fields of each joint, in slot order: angles (rad), motor torques (N·m),
/// motor powers (W), each per joint axis x, y, z.
pub const JOINT_FIELDS: [&str; 9] = [
    "angle_x", "angle_y", "angle_z", "torque_x", "torque_y", "torque_z", "power_x", "power_y",
    "power_z",
];
/// Offset of `torque_x` inside a joint's block.
pub const JOINT_TORQUE: usize = 3;
/// Offset of `power_x` inside a joint's block.
pub const JOINT_POWER: usize = 6;

/// Where each block of slots starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SlotLayout {
    /// Number of parts.
    pub parts: usize,
    /// Number of joints.
    pub joints: usize,
    /// Number of network inputs.
    pub inputs: usize,
}

impl SlotLayout {
    /// Index of the first part slot.
    pub fn part_base(&self, part: usize) -> usize {
        GLOBAL_SLOTS.len() + part * PART_FIELDS.len()
    }
    /// Index of the first joint slot.
    pub fn joint_base(&self, joint: usize) -> usize {
        GLOBAL_SLOTS.len() + self.parts * PART_FIELDS.len() + joint * JOINT_FIELDS.len()
    }
    /// Index of the first input slot.
    pub fn input_base(&self) -> usize {
        self.joint_base(self.joints)
    }
    /// Total number of slots.
    pub fn len(&self) -> usize {
        self.input_base() + self.inputs
    }
    /// Never empty (the globals are always there).
    pub fn is_empty(&self) -> bool {
        false
    }

    /// All slot names in layout order.
    pub fn names(&self, part_names: &[&str], joint_names: &[&str]) -> Vec<String> {
        let mut out: Vec<String> = GLOBAL_SLOTS.iter().map(|s| s.to_string()).collect();
        for p in part_names {
            out.extend(PART_FIELDS.iter().map(|f| format!("{p}.{f}")));
        }
        for j in joint_names {
            out.extend(JOINT_FIELDS.iter().map(|f| format!("{j}.{f}")));
        }
        out.extend((0..self.inputs).map(|i| format!("input_{i}")));
        out
    }
}
