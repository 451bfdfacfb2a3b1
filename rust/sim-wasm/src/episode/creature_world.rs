//! One creature living through one episode: sensors in, motor targets out, physics steps.
//!
//! The per-frame path (`read_sensors` and `fill_slots`, in `sensing.rs`;
//! `apply_outputs`, `step`, `write_poses` into a reserved buffer) does not
//! allocate. Explosions and NaN are detected after every step
//! ([`Episode::is_broken`]); a broken episode stops stepping and the caller
//! gives it the worst fitness.

use super::broken::{Broken, MAX_DISTANCE_M, MAX_SPEED_M_S, MAX_SPIN_RAD_S};
use super::contact_clock::ContactClock;
use super::energy_audit::{mechanical_energy_j, EnergyAudit, STANDARD_GRAVITY_M_S2};
use super::motor_effort::{joint_spin, pd_torque, solved_torque, MotorEffort};
use super::motors::targets;
use super::physics::{build, JointHandle, ANG_AXES};
use crate::math::SplitMix64;
use crate::math::{deg_to_rad, joint_angles};
use crate::model::{LoadedTask, TaskModel};
use rapier3d::dynamics::RigidBodyHandle;
use rapier3d::geometry::ColliderHandle;
use rapier3d::math::{Pose, Vector};
use rapier3d::pipeline::PhysicsWorld;
use std::sync::Arc;

/// Gap (m) left under the creature's lowest point when it is placed.
pub const SPAWN_CLEARANCE_M: f32 = 0.005;
/// A running episode of one creature in its own physics world.
pub struct Episode {
    pub(super) task: Arc<TaskModel>,
    pub(super) world: PhysicsWorld,
    pub(super) bodies: Vec<RigidBodyHandle>,
    pub(super) colliders: Vec<ColliderHandle>,
    pub(super) joints: Vec<JointHandle>,
    pub(super) angle_offsets: Vec<[f32; 3]>,
    pub(super) frame: u32,
    pub(super) broken: Option<Broken>,
    /// Motor targets, torques, powers and effort (see `motor_effort.rs`).
    pub(super) effort: MotorEffort,
    /// Which parts touch the world after the last step, and since when.
    pub(super) contacts: ContactClock,
    /// The no-free-energy check (see `energy_audit.rs`).
    pub(super) audit: EnergyAudit,
}

impl Episode {
    /// Builds the world and places the creature in its idle pose. `seed` draws
    /// the task's optional pose noise (`start.pose_noise_deg`, default none).
    pub fn new(task: &LoadedTask, seed: u64) -> Episode {
        let m = task.inner.clone();
        let plan = &m.plan;
        let rest: Vec<[f32; 3]> = plan.joints.iter().map(|j| j.rest).collect();
        let mut initial = rest.clone();
        let noise = deg_to_rad(m.task.start.pose_noise_deg) as f32;
        if noise > 0.0 {
            let mut rng = SplitMix64::new(seed);
            for (a, jp) in initial.iter_mut().zip(&plan.joints) {
                for ((angle, free), [lo, hi]) in a.iter_mut().zip(jp.free).zip(jp.limits) {
                    if free {
                        *angle = (*angle + noise * rng.symmetric_f32()).clamp(lo, hi);
                    }
                }
            }
        }
        let mut local = Vec::new();
        plan.poses_for(&initial, &mut local);
        let placement = plan.start_placement(&local, &m.task.start, SPAWN_CLEARANCE_M);
        let built = build(&m, placement, &initial, &rest);
        let parts = built.bodies.len();
        let mut ep = Episode {
            task: m,
            world: built.world,
            bodies: built.bodies,
            colliders: built.colliders,
            joints: built.joints,
            angle_offsets: built.angle_offsets,
            frame: 0,
            broken: None,
            effort: MotorEffort::new(&rest),
            // Before the first step there are no contacts (see `physics::build`).
            contacts: ContactClock::new(parts),
            audit: EnergyAudit::new(0.0, 0.0, 0.0, 0.0),
        };
        // The energy scale is the weight at the task's gravity, but at least
        // at Earth's: without gravity the solver's corrections still exist.
        let g = ep.task.task.world.gravity.max(STANDARD_GRAVITY_M_S2);
        let weight_n = f64::from(ep.total_mass_kg()) * g;
        let dt_s = f64::from(ep.task.dt);
        ep.audit = EnergyAudit::new(ep.mechanical_energy_j(), weight_n, ep.task.size_m, dt_s);
        ep
    }

    /// The largest energy gain beyond the motors' work seen so far (J; see `energy_audit.rs`).
    pub fn worst_energy_excess_j(&self) -> f64 {
        self.audit.worst_excess_j
    }

    /// The energy gain beyond the motors' work that the audit lets pass in the current window (J).
    pub fn energy_tolerance_j(&self) -> f64 {
        self.audit.tolerance_j()
    }

    /// Number of slots [`Self::fill_slots`] writes.
    pub fn slot_count(&self) -> usize {
        self.task.slot_names.len()
    }
    /// Network inputs per frame.
    pub fn input_count(&self) -> usize {
        self.task.input_count
    }
    /// Network outputs per frame.
    pub fn output_count(&self) -> usize {
        self.task.output_count
    }
    /// Steps taken so far.
    pub fn frame(&self) -> u32 {
        self.frame
    }
    /// Simulated seconds so far.
    pub fn time(&self) -> f32 {
        self.frame as f32 * self.task.dt
    }
    /// Whether the episode has run its full length.
    pub fn done(&self) -> bool {
        self.frame >= self.task.frames
    }
    /// Whether the creature exploded or went non-finite (it then no longer steps).
    pub fn is_broken(&self) -> bool {
        self.broken.is_some()
    }
    /// Why the episode broke, if it did.
    pub fn broken_reason(&self) -> Option<&Broken> {
        self.broken.as_ref()
    }

    /// Stops the episode as broken for a reason found outside the physics
    /// (e.g. the controller output NaN); the first reason is kept.
    pub fn mark_broken(&mut self, reason: Broken) {
        if self.broken.is_none() {
            self.broken = Some(reason);
        }
    }

    /// World pose of part `i`.
    pub fn part_pose(&self, i: usize) -> Option<Pose> {
        let h = *self.bodies.get(i)?;
        self.world.bodies.get(h).map(|b| *b.position())
    }

    /// Linear velocity of part `i` (m/s).
    pub fn part_velocity(&self, i: usize) -> Option<Vector> {
        let h = *self.bodies.get(i)?;
        self.world.bodies.get(h).map(|b| b.linvel())
    }

    /// The joint angles (radians, joint x, y, z) of joint `j`, read from the part poses.
    pub fn joint_angles(&self, j: usize) -> [f32; 3] {
        let Some(jp) = self.task.plan.joints.get(j) else {
            return [0.0; 3];
        };
        let (Some(p), Some(c)) = (self.part_pose(jp.parent), self.part_pose(jp.child)) else {
            return [0.0; 3];
        };
        let rel = (p.rotation * jp.frame1.rotation).inverse() * (c.rotation * jp.frame2.rotation);
        joint_angles(rel)
    }

    /// Whether part `i` touches world geometry (ground or objects) now.
    pub fn part_contact(&self, i: usize) -> bool {
        self.contacts.touching(i)
    }

    /// Seconds since part `i` last touched the world (0 while it touches;
    /// before its first touch, since the episode start).
    pub fn since_contact(&self, i: usize) -> f32 {
        self.contacts.frames_since_contact(i, self.frame) as f32 * self.task.dt
    }

    /// Seconds part `i` has touched the world without a break (0 while it
    /// is off it; touching from the start counts from the episode start).
    pub fn contact_seconds(&self, i: usize) -> f32 {
        self.contacts.frames_in_contact(i, self.frame) as f32 * self.task.dt
    }

    /// Effort so far (J): Σ |torque · angular velocity| · dt over joints and frames.
    pub fn effort_j(&self) -> f64 {
        self.effort.effort_j
    }

    /// Effort of the last step (J).
    pub fn frame_effort_j(&self) -> f64 {
        self.effort.frame_effort_j
    }

    /// The positive work the motors did so far (J): Σ max(torque · angular
    /// velocity, 0) · dt, the energy they put into the creature.
    pub fn motor_work_j(&self) -> f64 {
        self.effort.positive_work_j
    }

    /// The torque (N·m) joint `j`'s motor applied per axis in the last step.
    pub fn joint_torque(&self, j: usize) -> [f32; 3] {
        self.effort.torque.get(j).copied().unwrap_or([0.0; 3])
    }

    /// The power (W) joint `j`'s motor delivered per axis in the last step.
    pub fn joint_power(&self, j: usize) -> [f32; 3] {
        self.effort.power.get(j).copied().unwrap_or([0.0; 3])
    }

    /// The creature's mechanical energy (J): kinetic (linear and rotational)
    /// plus gravitational potential (zero at y = 0) over all parts, as Rapier
    /// computes them from its mass properties.
    pub fn mechanical_energy_j(&self) -> f64 {
        mechanical_energy_j(&self.world, &self.bodies, self.task.dt)
    }

    /// The creature's total mass (kg), as the physics computed it from the parts' densities.
    pub fn total_mass_kg(&self) -> f32 {
        self.bodies
            .iter()
            .filter_map(|h| self.world.bodies.get(*h))
            .map(|b| b.mass())
            .sum()
    }

    /// The child's angular velocity relative to the parent about joint `j`'s
    /// three axes (the parent's joint frame), rad/s.
    pub fn joint_spin(&self, j: usize) -> [f32; 3] {
        self.task
            .plan
            .joints
            .get(j)
            .map_or([0.0; 3], |jp| joint_spin(&self.world, &self.bodies, jp))
    }

    /// Reads part `i`'s contacts from the narrow phase.
    fn touches_world(&self, i: usize) -> bool {
        let Some(&ch) = self.colliders.get(i) else {
            return false;
        };
        self.world.narrow_phase.contact_pairs_with(ch).any(|pair| {
            let other = if pair.collider1 == ch {
                pair.collider2
            } else {
                pair.collider1
            };
            pair.has_any_active_contact()
                && self
                    .world
                    .colliders
                    .get(other)
                    .is_some_and(|c| c.parent().is_none())
        })
    }

    /// Sets the controlled joints' motor targets from network outputs
    /// (see `motors.rs`); missing outputs read as 0.5.
    pub fn apply_outputs(&mut self, outputs: &[f32]) {
        let m = self.task.clone();
        for (k, &j) in m.controlled.iter().enumerate() {
            let start = m.output_offsets[k].min(outputs.len());
            let (angle, vel) = targets(
                &m.plan.joints[j],
                m.task.motor_mapping,
                m.driven[k],
                &outputs[start..],
            );
            self.set_motor(j, angle, vel);
        }
    }

    fn set_motor(&mut self, j: usize, angle: [f32; 3], vel: [f32; 3]) {
        let task = &self.task;
        let jp = &task.plan.joints[j];
        let off = self.angle_offsets[j];
        let set = |data: &mut rapier3d::dynamics::GenericJoint| {
            for (i, axis) in ANG_AXES.iter().enumerate() {
                if jp.free[i] {
                    data.set_motor(
                        *axis,
                        angle[i] - off[i],
                        vel[i],
                        jp.motor.stiffness,
                        jp.motor.damping,
                    );
                }
            }
        };
        match self.joints[j] {
            JointHandle::Impulse(h) => {
                if let Some(joint) = self.world.impulse_joints.get_mut(h, false) {
                    set(&mut joint.data);
                }
            }
            JointHandle::Multibody(h) => {
                if let Some((mb, link)) = self.world.multibody_joints.get_mut(h) {
                    if let Some(l) = mb.link_mut(link) {
                        set(&mut l.joint.data);
                    }
                }
            }
        }
        if let Some(t) = self.effort.targets.get_mut(j) {
            *t = (angle, vel);
        }
    }

    /// Before a step: each joint's spin, and for multibody joints (Rapier
    /// does not report their motor impulses) the torque the motor's PD law
    /// commands for the state the step starts from.
    fn command_torques(&mut self) {
        for j in 0..self.task.plan.joints.len() {
            let spin = self.joint_spin(j);
            self.effort.spin_before[j] = spin;
            if matches!(self.joints[j], JointHandle::Impulse(_)) {
                continue;
            }
            let angles = self.joint_angles(j);
            let jp = &self.task.plan.joints[j];
            let (target, target_vel) = self.effort.targets[j];
            let mut torque = [0.0f32; 3];
            for i in (0..3).filter(|&i| jp.free[i]) {
                torque[i] = pd_torque(&jp.motor, target[i], angles[i], target_vel[i], spin[i]);
            }
            self.effort.torque[j] = torque;
        }
    }

    /// After a step: motor torques, powers and effort, contacts and touch-down times.
    fn book_step(&mut self) {
        let substep_s = self.task.dt / self.task.settings.solver_iterations.max(1) as f32;
        for j in 0..self.task.plan.joints.len() {
            let jp = &self.task.plan.joints[j];
            if let Some(t) = solved_torque(&self.world, self.joints[j], jp, substep_s) {
                self.effort.torque[j] = t;
            }
            let (before, after) = (self.effort.spin_before[j], self.joint_spin(j));
            let torque = self.effort.torque[j];
            self.effort.power[j] = [0, 1, 2].map(|i| torque[i] * 0.5 * (before[i] + after[i]));
        }
        self.effort.settle(self.task.dt);
        // Taken out while the narrow phase is read through `self` (an empty clock allocates nothing).
        let mut contacts = std::mem::replace(&mut self.contacts, ContactClock::new(0));
        contacts.record(self.frame, |i| self.touches_world(i));
        self.contacts = contacts;
    }

    /// One frame driven by `brain`: sensors into `inputs`, its outputs onto
    /// the motors, one physics step. `inputs` and `outputs` are the caller's
    /// buffers (the task's input and output counts), reused frame to frame.
    pub fn step_with(
        &mut self,
        brain: &mut dyn super::brain::Brain,
        inputs: &mut [f32],
        outputs: &mut [f32],
    ) {
        self.read_sensors(inputs);
        brain.activate(inputs, outputs);
        self.apply_outputs(outputs);
        self.step();
    }

    /// Advances one physics step (no-op once broken), then checks for explosions.
    pub fn step(&mut self) {
        if self.broken.is_some() {
            return;
        }
        self.command_torques();
        self.world.step();
        self.frame += 1;
        self.book_step();
        self.broken = self.check_broken();
        if self.broken.is_none() {
            let work = self.effort.positive_work_j;
            if let Some(excess_j) = self.audit.check(self.mechanical_energy_j(), work) {
                self.broken = Some(Broken::FreeEnergy {
                    excess_j,
                    motor_work_j: work,
                    at_s: self.time(),
                });
            }
        }
    }

    fn check_broken(&self) -> Option<Broken> {
        let m = &self.task;
        let name = |i: usize| m.creature.parts[i].name.clone();
        if let Some(&h) = self.world.quarantine().bodies().first() {
            let i = self.bodies.iter().position(|b| *b == h).unwrap_or(0);
            return Some(Broken::NonFinite { part: name(i) });
        }
        for (i, &h) in self.bodies.iter().enumerate() {
            let Some(b) = self.world.bodies.get(h) else {
                return Some(Broken::NonFinite { part: name(i) });
            };
            let p = b.translation();
            let (v, w) = (b.linvel(), b.angvel());
            let rot = b.rotation();
            if !(p.is_finite() && v.is_finite() && w.is_finite() && rot.is_finite()) {
                return Some(Broken::NonFinite { part: name(i) });
            }
            if p.length() > MAX_DISTANCE_M {
                return Some(Broken::TooFar { part: name(i) });
            }
            if v.length() > MAX_SPEED_M_S || w.length() > MAX_SPIN_RAD_S {
                return Some(Broken::TooFast { part: name(i) });
            }
        }
        for (j, jp) in m.plan.joints.iter().enumerate() {
            if let (Some(p), Some(c)) = (self.part_pose(jp.parent), self.part_pose(jp.child)) {
                let gap = (p * jp.frame1.translation) - (c * jp.frame2.translation);
                if gap.length() > m.tear_distance[j] {
                    return Some(Broken::TornApart {
                        joint: m.creature.joints[j].name.clone(),
                    });
                }
            }
        }
        None
    }

    /// Appends 7 floats per part (x, y, z, qx, qy, qz, qw), in creature part order.
    pub fn write_poses(&self, out: &mut Vec<f32>) {
        for &h in &self.bodies {
            match self.world.bodies.get(h) {
                Some(b) => {
                    let p = b.translation();
                    let q = b.rotation();
                    out.extend_from_slice(&[p.x, p.y, p.z, q.x, q.y, q.z, q.w]);
                }
                None => out.extend_from_slice(&[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]),
            }
        }
    }

    /// Adds `delta_v` (m/s) to part `i`'s velocity: an interactive poke in the
    /// playground, and how tests provoke explosions. Non-finite values are
    /// accepted and end the episode as broken at the next step.
    pub fn nudge_part(&mut self, i: usize, delta_v: [f32; 3]) {
        if let Some(&h) = self.bodies.get(i) {
            if let Some(b) = self.world.bodies.get_mut(h) {
                let v = b.linvel() + Vector::new(delta_v[0], delta_v[1], delta_v[2]);
                b.set_linvel(v, true);
            }
        }
    }
}
