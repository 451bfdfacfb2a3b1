//! No free energy: after every step, the creature's mechanical energy
//! (kinetic, rotational and gravitational potential over all parts) may not
//! have grown over the last [`AUDIT_WINDOW_S`] by more than the positive work
//! its motors did in that time plus a tolerance. A creature that gains more
//! has found a hole in the physics (a launch off an interpenetration, a
//! joint limit or a contact pushing parts out of overlap): the episode is
//! stopped as broken ([`super::Broken::FreeEnergy`]), like an explosion, and
//! never scores.
//!
//! Why a sliding window and not "energy ≤ start + all motor work so far":
//! contacts and friction dissipate most of what motors put in, so the
//! cumulative budget grows by thousands of joules in an episode of flailing
//! (measured: 3000 J for the quad bot's 8 Hz sine brain) and would let a
//! late launch of a few hundred joules through. Over a quarter of a second
//! the budget is what the motors can really do in that time, and a launch
//! (a glitch happens within a few frames) stands out.
//!
//! The tolerance is [`TOLERANCE_BODY_LIFTS`] × the creature's weight (at
//! the task's gravity, at least [`STANDARD_GRAVITY_M_S2`]) × its size (the energy of lifting the whole creature by that many body sizes)
//! plus [`TOLERANCE_WORK_FRACTION`] of the window's motor work. Why not
//! zero: the motor torque is read from the step's last substep only, so the
//! work booked differs from the work done (most at the first step, where
//! targets jump from the idle pose), and the solver's penetration and drift
//! corrections move bodies without any motor. Measured on random and
//! third-generation networks of every built-in task plus sine brains (the
//! `energy_audit` test and docs/tasks.md): at most about 1.1 weight × 0.3 m
//! in one window; the reproduction in issue 12 gains about 17.

use rapier3d::dynamics::RigidBodyHandle;
use rapier3d::pipeline::PhysicsWorld;

/// Earth's gravity (m/s²): the weight in the tolerance uses at least this,
/// so a world without gravity still has a tolerance for the solver's work.
pub const STANDARD_GRAVITY_M_S2: f64 = 9.81;
/// Length of the sliding window the energy gain is measured over (s).
pub const AUDIT_WINDOW_S: f64 = 0.25;
/// Allowed free energy, in units of the creature's weight × size (J per N·m).
pub const TOLERANCE_BODY_LIFTS: f64 = 2.0;
/// Allowed free energy as a fraction of the motors' positive work in the window.
pub const TOLERANCE_WORK_FRACTION: f64 = 0.1;

/// Kinetic (linear and rotational) plus gravitational potential energy
/// (zero at y = 0) of `bodies` (J), from Rapier's mass properties.
pub(crate) fn mechanical_energy_j(
    world: &PhysicsWorld,
    bodies: &[RigidBodyHandle],
    dt_s: f32,
) -> f64 {
    let g = world.gravity;
    bodies
        .iter()
        .filter_map(|h| world.bodies.get(*h))
        .map(|b| {
            f64::from(b.kinetic_energy()) + f64::from(b.gravitational_potential_energy(dt_s, g))
        })
        .sum()
}

/// The audit's state for one episode.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct EnergyAudit {
    /// Per frame in the window: (mechanical energy J, motor work so far J),
    /// a ring of `window_frames + 1` entries.
    history: Vec<(f64, f64)>,
    /// Frames booked so far (frame 0, the start, is booked by `new`).
    frames: usize,
    /// The fixed part of the tolerance (J).
    pub allowance_j: f64,
    /// The largest `energy gain − motor work` over a window seen so far (J).
    pub worst_excess_j: f64,
    /// The motor work in the current window (J).
    pub window_work_j: f64,
}

impl EnergyAudit {
    /// An audit starting from `start_j` for a creature of `weight_n`
    /// (mass × g, N) and size `size_m` (m), with steps of `dt_s`.
    pub fn new(start_j: f64, weight_n: f64, size_m: f64, dt_s: f64) -> EnergyAudit {
        let window_frames = if dt_s > 0.0 {
            ((AUDIT_WINDOW_S / dt_s).round() as usize).clamp(1, 10_000)
        } else {
            1
        };
        let mut history = vec![(0.0, 0.0); window_frames + 1];
        history[0] = (start_j, 0.0);
        EnergyAudit {
            history,
            frames: 1,
            allowance_j: TOLERANCE_BODY_LIFTS * weight_n * size_m,
            worst_excess_j: 0.0,
            window_work_j: 0.0,
        }
    }

    /// Books one frame: `energy_j` now, `motor_work_j` the positive motor
    /// work since the start. Returns the excess (J) when it breaks the tolerance.
    pub fn check(&mut self, energy_j: f64, motor_work_j: f64) -> Option<f64> {
        let ring = self.history.len();
        let k = self.frames;
        let (old_energy, old_work) = self.history[k.saturating_sub(ring - 1) % ring];
        self.history[k % ring] = (energy_j, motor_work_j);
        self.frames += 1;
        self.window_work_j = motor_work_j - old_work;
        let excess = (energy_j - old_energy) - self.window_work_j;
        if excess > self.worst_excess_j {
            self.worst_excess_j = excess;
        }
        (excess > self.tolerance_j() || !excess.is_finite()).then_some(excess)
    }

    /// The excess allowed in the current window (J).
    pub fn tolerance_j(&self) -> f64 {
        self.allowance_j + TOLERANCE_WORK_FRACTION * self.window_work_j
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tolerance_and_window_by_hand() {
        // 10 kg × 10 m/s² × 0.4 m = 40 J per body lift → 80 J allowed, plus
        // 10 % of the window's work; dt 0.125 s → a window of 2 frames.
        let mut a = EnergyAudit::new(100.0, 100.0, 0.4, 0.125);
        assert_eq!(a.history.len(), 3);
        // +50 J of work, +50 J + 84.9 J of energy: 84.9 ≤ 80 + 5.
        assert_eq!(a.check(100.0 + 50.0 + 84.9, 50.0), None);
        // The window now spans frames 0..=2: +70 J of work, +70 + 88 J: 88 > 80 + 7.
        let e = a.check(100.0 + 70.0 + 88.0, 70.0).expect("flagged");
        assert!((e - 88.0).abs() < 1e-9);
        // Frame 3 is measured from frame 1 (234.9 J, 50 J of work): the
        // early gain has left the window.
        assert_eq!(a.check(234.9 + 1.0, 50.0 + 1.0), None);
        assert!((a.worst_excess_j - 88.0).abs() < 1e-9);
        assert!(a.check(f64::NAN, 0.0).is_some());
    }
}
