//! Building one Rapier world per creature: ground, static objects, parts, joints, motors.
//!
//! Creatures never interact, so each episode owns a whole [`PhysicsWorld`]
//! (a few kilobytes for our sizes): no cross-talk, trivially parallel later,
//! and bit-for-bit reproducible with `enhanced-determinism`. CCD is off (parts
//! are never thin or fast enough to tunnel through the ground at 60 Hz),
//! sleeping is off (motors change targets every frame), and parts joined
//! by a joint never collide with each other.

use crate::files::SelfCollision;
use crate::model::JointBackend;
use crate::model::TaskModel;
use crate::model::{JointPlan, Shape};
use rapier3d::dynamics::{
    GenericJoint, GenericJointBuilder, ImpulseJointHandle, JointAxesMask, JointAxis, MotorModel,
    MultibodyJointHandle, RigidBodyBuilder, RigidBodyHandle,
};
use rapier3d::geometry::{
    ColliderBuilder, ColliderHandle, Group, InteractionGroups, InteractionTestMode,
};
use rapier3d::math::{Pose, Vector};
use rapier3d::pipeline::PhysicsWorld;

/// Collision group of static world geometry.
pub(crate) const WORLD_GROUP: Group = Group::GROUP_1;
/// Collision group of creature parts.
pub(crate) const CREATURE_GROUP: Group = Group::GROUP_2;

/// The three angular axes in joint-frame order x, y, z.
pub(crate) const ANG_AXES: [JointAxis; 3] = [JointAxis::AngX, JointAxis::AngY, JointAxis::AngZ];

/// A joint in either Rapier formulation.
#[derive(Debug, Clone, Copy)]
pub(crate) enum JointHandle {
    Impulse(ImpulseJointHandle),
    Multibody(MultibodyJointHandle),
}

/// A freshly built world and the handles of the creature in it.
pub(crate) struct Built {
    pub world: PhysicsWorld,
    /// One body per part, in creature file order.
    pub bodies: Vec<RigidBodyHandle>,
    /// The collider of each part.
    pub colliders: Vec<ColliderHandle>,
    /// One handle per joint, in creature file order.
    pub joints: Vec<JointHandle>,
    /// Per joint: the angle (radians per axis) Rapier's zero is offset by.
    /// Zero for impulse joints; the initial angles for multibody joints, whose
    /// reduced coordinates start at zero.
    pub angle_offsets: Vec<[f32; 3]>,
}

/// Builds the world for a task with the creature placed at `placement` in
/// `initial` joint angles (radians), its motors holding `hold` angles.
pub(crate) fn build(
    model: &TaskModel,
    placement: Pose,
    initial: &[[f32; 3]],
    hold: &[[f32; 3]],
) -> Built {
    let plan = &model.plan;
    let settings = &model.settings;
    let statics = &model.statics;
    let mut world = PhysicsWorld::new();
    let gravity_m_s2 = model.task.world.gravity as f32;
    let dt_s = model.dt;
    let self_collision = model.creature.self_collision;
    world.gravity = Vector::new(0.0, -gravity_m_s2, 0.0);
    world.integration_parameters.dt = dt_s;
    world.integration_parameters.num_solver_iterations = settings.solver_iterations.max(1);
    world.integration_parameters.num_internal_pgs_iterations = settings.pgs_iterations.max(1);

    let world_groups = InteractionGroups::new(WORLD_GROUP, Group::ALL, InteractionTestMode::And);
    for b in statics {
        let collider = ColliderBuilder::cuboid(b.half.x, b.half.y, b.half.z)
            .position(b.pose)
            .friction(b.friction)
            .restitution(0.0)
            .collision_groups(world_groups);
        world.insert_collider(collider, None);
    }

    let filter = match self_collision {
        SelfCollision::NonAdjacent => WORLD_GROUP | CREATURE_GROUP,
        SelfCollision::None => WORLD_GROUP,
    };
    let part_groups = InteractionGroups::new(CREATURE_GROUP, filter, InteractionTestMode::And);
    let mut local = Vec::new();
    plan.poses_for(initial, &mut local);
    let mut bodies = Vec::with_capacity(plan.parts.len());
    let mut colliders = Vec::with_capacity(plan.parts.len());
    for (part, pose) in plan.parts.iter().zip(&local) {
        let body = RigidBodyBuilder::dynamic()
            .pose(placement * *pose)
            .can_sleep(false)
            .ccd_enabled(false);
        let shape = match part.shape {
            Shape::Box { half } => ColliderBuilder::cuboid(half.x, half.y, half.z),
            Shape::Capsule {
                half_height,
                radius,
            } => ColliderBuilder::capsule_y(half_height, radius),
            Shape::Sphere { radius } => ColliderBuilder::ball(radius),
        };
        let collider = shape
            .density(part.density)
            .friction(part.friction)
            .restitution(0.0)
            .collision_groups(part_groups);
        let (bh, ch) = world.insert(body, collider);
        bodies.push(bh);
        colliders.push(ch);
    }

    let mut joints = vec![JointHandle::Impulse(ImpulseJointHandle::invalid()); plan.joints.len()];
    let mut angle_offsets = vec![[0.0f32; 3]; plan.joints.len()];
    for &j in &plan.order {
        let jp = &plan.joints[j];
        let hold_j = hold.get(j).copied().unwrap_or(jp.rest);
        let (b1, b2) = (bodies[jp.parent], bodies[jp.child]);
        joints[j] = match settings.joints {
            JointBackend::Impulse => JointHandle::Impulse(world.insert_impulse_joint(
                b1,
                b2,
                make_joint(jp, [0.0; 3], hold_j),
            )),
            JointBackend::Multibody => {
                let offset = initial.get(j).copied().unwrap_or([0.0; 3]);
                match world.insert_multibody_joint(b1, b2, make_joint(jp, offset, hold_j)) {
                    Some(h) => {
                        angle_offsets[j] = offset;
                        JointHandle::Multibody(h)
                    }
                    // Inserting parents before children never forms a loop, so this
                    // does not happen for a validated creature; degrade, never panic.
                    None => JointHandle::Impulse(world.insert_impulse_joint(
                        b1,
                        b2,
                        make_joint(jp, [0.0; 3], hold_j),
                    )),
                }
            }
        };
    }
    // No `detect_collisions` here: in Rapier 0.36 it leaves freshly inserted
    // bodies out of the active set (they then never move). Before the first
    // step the episode answers ray casts from the static boxes directly, and
    // contacts are truly absent (the creature spawns above the ground).
    Built {
        world,
        bodies,
        colliders,
        joints,
        angle_offsets,
    }
}

/// The Rapier joint for `jp`, with Rapier's zero angle shifted to `offset`
/// (radians per axis) and motors holding `hold` angles.
fn make_joint(jp: &JointPlan, offset: [f32; 3], hold: [f32; 3]) -> GenericJoint {
    let locked = if jp.free == [true, false, false] {
        JointAxesMask::LOCKED_REVOLUTE_AXES
    } else {
        JointAxesMask::LOCKED_SPHERICAL_AXES
    };
    let frame1 = jp.frame1 * Pose::from_rotation(crate::math::rotation_from_joint_angles(offset));
    let mut joint: GenericJoint = GenericJointBuilder::new(locked)
        .local_frame1(frame1)
        .local_frame2(jp.frame2)
        .contacts_enabled(false)
        .build();
    for (i, axis) in ANG_AXES.iter().enumerate() {
        if !jp.free[i] {
            continue;
        }
        let [lo, hi] = jp.limits[i];
        joint.set_limits(*axis, [lo - offset[i], hi - offset[i]]);
        joint.set_motor_model(*axis, MotorModel::ForceBased);
        joint.set_motor(
            *axis,
            hold[i] - offset[i],
            0.0,
            jp.motor.stiffness,
            jp.motor.damping,
        );
        joint.set_motor_max_force(*axis, jp.motor.max_torque);
    }
    joint
}
