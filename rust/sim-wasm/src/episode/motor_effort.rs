//! What the joint motors do each frame: torque per free axis (N·m), power
//! (W), and the creature's effort (J), the `torque_*`, `power_*`, `effort`
//! and `frame_effort` slots (see `model/slots.rs`).
//!
//! The torque is what Rapier's solver applied: the motor impulse it solved
//! in the step's last substep divided by the substep's length (impulse
//! joints, the backend every task uses). Rapier's force-based motor is an
//! implicit spring–damper; evaluating the same PD law explicitly on the
//! state a step starts from overstates the torque 2–7× at our gains (a
//! saturated ±max_torque that the implicit solve never applies), so the
//! explicit law ([`pd_torque`]) is only the fallback for the multibody
//! backend, whose motor impulses Rapier does not write back. The power
//! multiplies the torque by the mean of the joint's angular velocity before
//! and after the step: with the integrator's constant-torque step that is
//! exactly the kinetic energy the torque adds (½ I (ω₁² − ω₀²) = τ · dt ·
//! (ω₀ + ω₁) / 2), so effort and the energy audit use the same bookkeeping.

use super::physics::{JointHandle, ANG_AXES};
use crate::model::{JointPlan, MotorPlan};
use rapier3d::dynamics::RigidBodyHandle;
use rapier3d::math::Vector;
use rapier3d::pipeline::PhysicsWorld;

/// The child's angular velocity relative to the parent about the joint's
/// three axes (the parent's joint frame, the axes Rapier's motors act
/// about), rad/s.
pub(crate) fn joint_spin(
    world: &PhysicsWorld,
    bodies: &[RigidBodyHandle],
    jp: &JointPlan,
) -> [f32; 3] {
    let body = |p: usize| bodies.get(p).and_then(|h| world.bodies.get(*h));
    let (Some(p), Some(c)) = (body(jp.parent), body(jp.child)) else {
        return [0.0; 3];
    };
    let rel = c.angvel() - p.angvel();
    let frame = p.rotation() * jp.frame1.rotation;
    [Vector::X, Vector::Y, Vector::Z].map(|axis| (frame * axis).dot(rel))
}

/// The torque (N·m per free axis, positive driving the joint angle up) the
/// solver applied to an impulse joint's motors in the last step: its motor
/// impulse of the last substep ÷ `substep_s`. `None` for a multibody joint.
pub(crate) fn solved_torque(
    world: &PhysicsWorld,
    handle: JointHandle,
    jp: &JointPlan,
    substep_s: f32,
) -> Option<[f32; 3]> {
    let JointHandle::Impulse(h) = handle else {
        return None;
    };
    let joint = world.impulse_joints.get(h)?;
    let mut out = [0.0f32; 3];
    for (i, axis) in ANG_AXES.iter().enumerate() {
        if jp.free[i] {
            // Rapier adds a positive motor impulse to the parent's spin and
            // takes it from the child's: the torque on the child is its negative.
            let impulse = joint.data.motors[*axis as usize].impulse;
            let t = -impulse / substep_s;
            out[i] = if t.is_finite() { t } else { 0.0 };
        }
    }
    Some(out)
}

/// The torque (N·m) a PD motor commands about one axis: `stiffness · (target
/// angle − angle) + damping · (target velocity − velocity)`, clamped to
/// `±max_torque`. Angles in radians, velocities in rad/s.
pub(crate) fn pd_torque(
    motor: &MotorPlan,
    target_angle: f32,
    angle: f32,
    target_velocity: f32,
    velocity: f32,
) -> f32 {
    let raw =
        motor.stiffness * (target_angle - angle) + motor.damping * (target_velocity - velocity);
    if raw.is_finite() {
        raw.clamp(-motor.max_torque, motor.max_torque)
    } else {
        0.0
    }
}

/// Per-joint motor targets and the last frame's torques, powers and effort.
#[derive(Debug, Clone)]
pub(crate) struct MotorEffort {
    /// Per joint: target angle (rad) and target angular velocity (rad/s) per axis.
    pub targets: Vec<([f32; 3], [f32; 3])>,
    /// Per joint: the torque applied this frame per axis (N·m; 0 on locked axes).
    pub torque: Vec<[f32; 3]>,
    /// Per joint: torque × relative angular velocity (mean over the step), per axis (W).
    pub power: Vec<[f32; 3]>,
    /// Per joint: the relative angular velocity when the step began (rad/s).
    pub spin_before: Vec<[f32; 3]>,
    /// Σ |power| · dt over joints and axes, this frame (J).
    pub frame_effort_j: f64,
    /// `frame_effort_j` summed over the frames so far (J).
    pub effort_j: f64,
    /// Σ max(power, 0) · dt over joints, axes and frames so far: the energy
    /// the motors put in (J), what the energy audit allows for.
    pub positive_work_j: f64,
}

impl MotorEffort {
    /// Motors holding `hold` angles (rad per joint) at zero velocity, nothing done yet.
    pub fn new(hold: &[[f32; 3]]) -> MotorEffort {
        let n = hold.len();
        MotorEffort {
            targets: hold.iter().map(|h| (*h, [0.0; 3])).collect(),
            torque: vec![[0.0; 3]; n],
            power: vec![[0.0; 3]; n],
            spin_before: vec![[0.0; 3]; n],
            frame_effort_j: 0.0,
            effort_j: 0.0,
            positive_work_j: 0.0,
        }
    }

    /// Books one step: `power` already holds torque × velocity per axis.
    pub fn settle(&mut self, dt_s: f32) {
        let dt = f64::from(dt_s);
        let (mut frame, mut positive) = (0.0f64, 0.0f64);
        for p in self.power.iter().flatten() {
            let w = f64::from(*p) * dt;
            frame += w.abs();
            positive += w.max(0.0);
        }
        self.frame_effort_j = frame;
        self.effort_j += frame;
        self.positive_work_j += positive;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn motor() -> MotorPlan {
        MotorPlan {
            stiffness: 100.0,
            damping: 10.0,
            max_torque: 30.0,
            max_speed: 5.0,
        }
    }

    #[test]
    fn pd_law_by_hand() {
        // 100 · (0.2 − 0.1) + 10 · (1 − 0.5) = 10 + 5 = 15 N·m.
        assert!((pd_torque(&motor(), 0.2, 0.1, 1.0, 0.5) - 15.0).abs() < 1e-5);
        // 100 · 1 + 10 · 0 = 100 → clamped to 30; the other way to −30.
        assert_eq!(pd_torque(&motor(), 1.0, 0.0, 0.0, 0.0), 30.0);
        assert_eq!(pd_torque(&motor(), -1.0, 0.0, 0.0, 0.0), -30.0);
        assert_eq!(pd_torque(&motor(), f32::NAN, 0.0, 0.0, 0.0), 0.0);
    }

    #[test]
    fn effort_and_positive_work_by_hand() {
        let mut m = MotorEffort::new(&[[0.0; 3], [0.0; 3]]);
        // Joint 0 drives at 2 N·m × 3 rad/s = 6 W; joint 1 brakes at −4 W.
        m.power = vec![[6.0, 0.0, 0.0], [0.0, -4.0, 0.0]];
        m.settle(0.5);
        assert_eq!(m.frame_effort_j, 5.0); // (6 + 4) · 0.5
        assert_eq!(m.effort_j, 5.0);
        assert_eq!(m.positive_work_j, 3.0); // 6 · 0.5
        m.settle(0.5);
        assert_eq!((m.effort_j, m.positive_work_j), (10.0, 6.0));
    }
}
