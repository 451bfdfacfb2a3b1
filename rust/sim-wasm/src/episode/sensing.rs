//! What a creature reads each frame: the network's sensor inputs and the
//! evaluator's slot values (positions, velocities, contacts, joint angles,
//! torques, effort), both written into caller-owned buffers so the frame
//! path does not allocate. Kept apart from `creature_world.rs`, which owns
//! the world and steps it.

use super::creature_world::Episode;
use crate::files::AngleScale;
use crate::model::Sensor;
use crate::model::{JOINT_FIELDS, JOINT_POWER, JOINT_TORQUE, PART_FIELDS};
use rapier3d::geometry::Ray;
use rapier3d::math::Vector;
use rapier3d::parry::query::RayCast;
use rapier3d::parry::shape::Cuboid;
use rapier3d::pipeline::QueryFilter;

impl Episode {
    /// Writes the network inputs for the current state, in the task's sensor order.
    /// `inputs` should hold [`Self::input_count`] values; extra room is left untouched.
    pub fn read_sensors(&self, inputs: &mut [f32]) {
        let mut k = 0usize;
        let mut put = |v: f32| {
            if let Some(x) = inputs.get_mut(k) {
                *x = v;
            }
            k += 1;
        };
        for s in &self.task.sensors {
            match s {
                Sensor::Walk => put(1.0),
                Sensor::JointOrientation { joints, scale } => {
                    for &j in joints {
                        let a = self.joint_angles(j);
                        let jp = &self.task.plan.joints[j];
                        for ((angle, free), [lo, hi]) in a.iter().zip(jp.free).zip(jp.limits) {
                            put(match scale {
                                AngleScale::Pi => angle / core::f32::consts::PI,
                                AngleScale::Limits if !free || hi <= lo => 0.0,
                                AngleScale::Limits => {
                                    ((2.0 * angle - lo - hi) / (hi - lo)).clamp(-1.5, 1.5)
                                }
                            });
                        }
                    }
                }
                Sensor::Eye {
                    part,
                    origin,
                    direction,
                    range,
                } => put(self.eye(*part, *origin, *direction, *range)),
                Sensor::Contact { part } => put(if self.part_contact(*part) { 1.0 } else { 0.0 }),
                Sensor::Height { part, inv_scale } => put(self
                    .part_pose(*part)
                    .map_or(0.0, |p| p.translation.y * inv_scale)),
                Sensor::Axis { part, local } => {
                    let axis = self
                        .part_pose(*part)
                        .map_or(*local, |p| p.rotation * *local);
                    put(axis.x);
                    put(axis.y);
                    put(axis.z);
                }
                Sensor::Clock {
                    omega_rad_s,
                    phase_rad,
                } => put(libm::sinf(omega_rad_s * self.time() + phase_rad)),
            }
        }
    }

    /// Distance along the eye ray to the first world object, divided by range; 1 when nothing is hit.
    fn eye(&self, part: usize, origin: Vector, direction: Vector, range: f32) -> f32 {
        let Some(pose) = self.part_pose(part) else {
            return 1.0;
        };
        let ray = Ray::new(pose * origin, pose.rotation * direction);
        let toi = if self.frame == 0 {
            // The broad phase is filled by the first step; until then test the boxes directly.
            self.task
                .statics
                .iter()
                .filter_map(|b| Cuboid::new(b.half).cast_ray(&b.pose, &ray, range, true))
                .fold(None, |best: Option<f32>, t| {
                    Some(best.map_or(t, |b| b.min(t)))
                })
        } else {
            self.world
                .cast_ray(&ray, range, true, QueryFilter::only_fixed())
                .map(|(_, t)| t)
        };
        toi.map_or(1.0, |t| (t / range).clamp(0.0, 1.0))
    }

    /// The sensor values [`Self::fill_slots`] stored in `slots` (the `in.*`
    /// slots), as network inputs: the same values [`Self::read_sensors`] would
    /// compute for the same state (f32 → f64 → f32 is exact), without casting
    /// the eye rays or scanning the contacts a second time in the frame.
    pub fn sensors_from_slots(&self, slots: &[f64], inputs: &mut [f32]) {
        let base = self.task.layout.input_base();
        for (x, v) in inputs.iter_mut().zip(slots.iter().skip(base)) {
            *x = *v as f32;
        }
    }

    /// Writes every slot value (see [`crate::model::SlotLayout`]) for the current state.
    /// `slots` should hold [`Self::slot_count`] values; extra room is left untouched.
    pub fn fill_slots(&self, slots: &mut [f64]) {
        let m = &self.task;
        let layout = m.layout;
        let mut put = |i: usize, v: f64| {
            if let Some(x) = slots.get_mut(i) {
                *x = v;
            }
        };
        put(0, self.time() as f64);
        put(1, m.dt as f64);
        put(2, self.frame as f64);
        for i in 0..layout.parts {
            let base = layout.part_base(i);
            let Some(b) = self.world.bodies.get(self.bodies[i]) else {
                continue;
            };
            let p = b.translation();
            let v = b.linvel();
            let up = b.rotation() * Vector::Y;
            let fwd = b.rotation() * Vector::X;
            let contact = if self.part_contact(i) { 1.0 } else { 0.0 };
            let vals = [
                p.x,
                p.y,
                p.z,
                v.x,
                v.y,
                v.z,
                up.x,
                up.y,
                up.z,
                fwd.x,
                fwd.y,
                fwd.z,
                contact,
                self.since_contact(i),
                self.contact_seconds(i),
            ];
            debug_assert_eq!(vals.len(), PART_FIELDS.len());
            for (k, val) in vals.iter().enumerate() {
                put(base + k, *val as f64);
            }
        }
        put(crate::model::EFFORT_SLOT, self.effort.effort_j);
        put(crate::model::FRAME_EFFORT_SLOT, self.effort.frame_effort_j);
        for j in 0..layout.joints {
            let a = self.joint_angles(j);
            let base = layout.joint_base(j);
            for (k, val) in a.iter().enumerate() {
                put(base + k, *val as f64);
            }
            let (torque, power) = (self.joint_torque(j), self.joint_power(j));
            for k in 0..3 {
                put(base + JOINT_TORQUE + k, torque[k] as f64);
                put(base + JOINT_POWER + k, power[k] as f64);
            }
            debug_assert_eq!(JOINT_POWER + 3, JOINT_FIELDS.len());
        }
        // Sensor values are written through a small stack buffer in chunks so
        // this stays allocation-free for any input count.
        let base = layout.input_base();
        let n = layout.inputs;
        if n > 0 {
            let mut buf = [0.0f32; crate::files::bounds::MAX_INPUTS];
            self.read_sensors(&mut buf[..n]);
            for (k, v) in buf[..n].iter().enumerate() {
                put(base + k, *v as f64);
            }
        }
    }
}
