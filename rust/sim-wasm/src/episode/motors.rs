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
/// Missing values read as 0.5. Locked axes get zero targets; a free axis
/// the task does not drive (`driven` false) holds its rest angle and takes
/// no outputs.
pub fn targets(
    jp: &JointPlan,
    mapping: MotorMapping,
    driven: [bool; 3],
    outputs: &[f32],
) -> ([f32; 3], [f32; 3]) {
    let get = |i: usize| unit(outputs.get(i).copied().unwrap_or(0.5));
    let mut angle = [0.0f32; 3];
    let mut vel = [0.0f32; 3];
    let mut k = 0;
    for i in 0..3 {
        if !jp.free[i] {
            continue;
        }
        if !driven[i] && mapping == MotorMapping::Compact {
            angle[i] = jp.rest[i];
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::files::{builtin_creature, builtin_text, TaskDef};
    use crate::model::LoadedTask;

    /// The spider's first hip (a ball joint) with only y and z driven.
    fn hip() -> JointPlan {
        let text = builtin_text("spider-walk.task.json").expect("built-in");
        let task = TaskDef::from_json(text, "spider-walk.task.json").expect("valid");
        let t =
            LoadedTask::new(task, builtin_creature("spider").expect("creature")).expect("loads");
        t.body_plan().joints[2].clone()
    }

    #[test]
    fn an_undriven_free_axis_holds_rest_and_takes_no_outputs() {
        let jp = hip();
        assert_eq!(jp.free, [true; 3]);
        // Two pairs: y → (1, 1), z → (0, 0.5); a third pair would be ignored.
        let (angle, vel) = targets(
            &jp,
            MotorMapping::Compact,
            [false, true, true],
            &[1.0, 1.0, 0.0, 0.5, 0.0, 0.0],
        );
        assert_eq!(angle[0], jp.rest[0]);
        assert_eq!(vel[0], 0.0);
        assert_eq!(angle[1], jp.limits[1][1]);
        assert_eq!(vel[1], jp.motor.max_speed);
        assert_eq!(angle[2], jp.limits[2][0]);
        assert_eq!(vel[2], 0.0);
        // Every axis driven reads the first pair for x instead.
        let (all, _) = targets(&jp, MotorMapping::Compact, [true; 3], &[1.0, 1.0, 0.0, 0.5]);
        assert_eq!(all[0], jp.limits[0][1]);
        assert_eq!(all[1], jp.limits[1][0]);
    }
}
