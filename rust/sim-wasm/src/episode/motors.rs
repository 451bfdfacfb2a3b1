//! Network outputs → joint motor targets.
//!
//! Outputs are sigmoid-range values in `[0, 1]` (anything else is clamped; NaN
//! reads as 0.5, the middle, so a broken network cannot poison the physics).
//! A target angle maps `0 → lower limit`, `1 → upper limit`; a target angular
//! velocity maps `0 → −max_speed`, `0.5 → 0`, `1 → +max_speed`.

use crate::files::MotorMapping;
use crate::model::JointPlan;

/// Clamps an output into `[0, 1]`, NaN to 0.5.
pub fn unit(o: f32) -> f32 {
    if o.is_nan() {
        0.5
    } else {
        o.clamp(0.0, 1.0)
    }
}

/// Target angles and angular velocities (radians, rad/s per joint axis) for one joint.
///
/// `outputs` is this joint's slice of the network outputs: 6 values for the
/// paper mapping (angles x, y, z then velocities x, y, z), 2 per free axis for
/// the compact mapping (angle, velocity for each free axis in x, y, z order).
/// Missing values read as 0.5. Locked axes get zero targets.
pub fn targets(jp: &JointPlan, mapping: MotorMapping, outputs: &[f32]) -> ([f32; 3], [f32; 3]) {
    let get = |i: usize| unit(outputs.get(i).copied().unwrap_or(0.5));
    let mut angle = [0.0f32; 3];
    let mut vel = [0.0f32; 3];
    let mut k = 0;
    for i in 0..3 {
        if !jp.free[i] {
            continue;
        }
        let (a, v) = match mapping {
            MotorMapping::Paper => (get(i), get(3 + i)),
            MotorMapping::Compact => {
                let pair = (get(2 * k), get(2 * k + 1));
                k += 1;
                pair
            }
        };
        let [lo, hi] = jp.limits[i];
        angle[i] = lo + a * (hi - lo);
        vel[i] = (2.0 * v - 1.0) * jp.motor.max_speed;
    }
    (angle, vel)
}
