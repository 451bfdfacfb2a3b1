//! Slot names: the per-frame values an evaluator (and a solved criterion) may read.
//!
//! Layout, fixed for a task: `time`, `dt`, `frame`; then per part in creature
//! order `<part>.x .y .z` (centre, m), `.vx .vy .vz` (m/s), `.up_x .up_y .up_z`
//! (the part's local +y in the world), `.fwd_x .fwd_y .fwd_z` (local +x in the
//! world) and `.contact` (1 touching the world, else 0); then per joint
//! `<joint>.angle_x .angle_y .angle_z` (radians, Rapier's convention); then
//! `input_0 …` (the network inputs, as the sensors read them this frame).

/// Slots before the per-part block.
pub const GLOBAL_SLOTS: [&str; 3] = ["time", "dt", "frame"];
/// Fields of each part, in slot order.
pub const PART_FIELDS: [&str; 13] = [
    "x", "y", "z", "vx", "vy", "vz", "up_x", "up_y", "up_z", "fwd_x", "fwd_y", "fwd_z", "contact",
];
/// Fields of each joint, in slot order.
pub const JOINT_FIELDS: [&str; 3] = ["angle_x", "angle_y", "angle_z"];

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
