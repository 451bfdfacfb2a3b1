//! A creature's resolved geometry: shapes, joint frames, limits and poses, in `f32`.
//!
//! Built once per task from a validated [`CreatureDef`]; every episode reuses it.
//! Joint frames follow Rapier's convention: `frame1` is the joint frame in the
//! parent's local space, `frame2` in the child's, and a joint at zero angles
//! has both frames coincide in the world. The child's pose for joint angles
//! `a` is `parent · frame1 · R(a) · frame2⁻¹` where `R` is
//! [`rotation_from_joint_angles`](crate::math::rotation_from_joint_angles).

use crate::files::{CreatureDef, JointKind, ShapeDef, StartDef};
use crate::files::{Issue, LoadError};
use crate::math::{axis_angle, basis_from_axes, deg_to_rad, euler_deg, rotation_from_joint_angles};
use rapier3d::math::{Pose, Rotation, Vector};

/// A part's collision shape in its own frame (metres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// Box with half edge lengths.
    Box {
        /// Half edge lengths along x, y, z.
        half: Vector,
    },
    /// Capsule along y: the cylinder's half height and the radius.
    Capsule {
        /// Half the distance between the two end-cap centres.
        half_height: f32,
        /// Radius.
        radius: f32,
    },
    /// Sphere.
    Sphere {
        /// Radius.
        radius: f32,
    },
}

impl Shape {
    /// The shape's volume (m³), the one the physics multiplies by density:
    /// a capsule is its cylinder plus one whole sphere.
    pub fn volume_m3(&self) -> f64 {
        let sphere = |r: f64| 4.0 / 3.0 * core::f64::consts::PI * r * r * r;
        match *self {
            Shape::Box { half } => 8.0 * f64::from(half.x * half.y * half.z),
            Shape::Capsule {
                half_height,
                radius,
            } => {
                let (h, r) = (f64::from(half_height), f64::from(radius));
                core::f64::consts::PI * r * r * 2.0 * h + sphere(r)
            }
            Shape::Sphere { radius } => sphere(f64::from(radius)),
        }
    }

    fn from_def(def: &ShapeDef) -> Shape {
        match *def {
            ShapeDef::Box { size } => Shape::Box {
                half: Vector::new(size[0] as f32, size[1] as f32, size[2] as f32) * 0.5,
            },
            ShapeDef::Capsule { radius, length } => Shape::Capsule {
                half_height: (0.5 * length - radius).max(0.0) as f32,
                radius: radius as f32,
            },
            ShapeDef::Sphere { radius } => Shape::Sphere {
                radius: radius as f32,
            },
        }
    }

    /// The parry shape used for collision and overlap tests.
    pub fn collision_shape(&self) -> Box<dyn rapier3d::parry::shape::Shape> {
        use rapier3d::parry::shape::{Ball, Capsule, Cuboid};
        match *self {
            Shape::Box { half } => Box::new(Cuboid::new(half)),
            Shape::Capsule {
                half_height,
                radius,
            } => Box::new(Capsule::new_y(half_height, radius)),
            Shape::Sphere { radius } => Box::new(Ball::new(radius)),
        }
    }

    /// Lowest world y of this shape placed at `pose`.
    pub fn lowest_y(&self, pose: &Pose) -> f32 {
        let c = pose.translation;
        match *self {
            Shape::Sphere { radius } => c.y - radius,
            Shape::Capsule {
                half_height,
                radius,
            } => {
                let up = pose.rotation * Vector::Y;
                c.y - (up.y * half_height).abs() - radius
            }
            Shape::Box { half } => {
                let r = pose.rotation;
                let ext = (r * Vector::X).y.abs() * half.x
                    + (r * Vector::Y).y.abs() * half.y
                    + (r * Vector::Z).y.abs() * half.z;
                c.y - ext
            }
        }
    }
}

/// A motor's parameters in simulation units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorPlan {
    /// N·m/rad.
    pub stiffness: f32,
    /// N·m·s/rad.
    pub damping: f32,
    /// Torque bound per axis, N·m.
    pub max_torque: f32,
    /// Target speed at output 1, rad/s.
    pub max_speed: f32,
}

/// One part, resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct PartPlan {
    /// Collision shape.
    pub shape: Shape,
    /// kg/m³.
    pub density: f32,
    /// Friction coefficient.
    pub friction: f32,
}

/// One joint, resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct JointPlan {
    /// Parent part index.
    pub parent: usize,
    /// Child part index.
    pub child: usize,
    /// Hinge or ball.
    pub kind: JointKind,
    /// Joint frame in the parent's local space.
    pub frame1: Pose,
    /// Joint frame in the child's local space.
    pub frame2: Pose,
    /// Which of x, y, z rotate.
    pub free: [bool; 3],
    /// `[lower, upper]` per axis, radians (zero for locked axes).
    pub limits: [[f32; 2]; 3],
    /// Idle-pose angles per axis, radians.
    pub rest: [f32; 3],
    /// Motor.
    pub motor: MotorPlan,
}

/// A whole creature, resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyPlan {
    /// Parts in file order.
    pub parts: Vec<PartPlan>,
    /// Joints in file order.
    pub joints: Vec<JointPlan>,
    /// Joint indices ordered so every parent is placed before its children.
    pub order: Vec<usize>,
}

impl BodyPlan {
    /// The body plan of a validated creature, or the first geometric problem
    /// (anchors, rest pose, overlaps) located in the creature file. Built once
    /// per load, by `LoadedTask::new`.
    pub fn of(def: &CreatureDef) -> Result<BodyPlan, LoadError> {
        BodyPlan::build(def).map_err(|i| def.source.error(i))
    }

    /// Resolves a structurally valid definition (names, tree, ranges already checked).
    fn build(def: &CreatureDef) -> Result<BodyPlan, Issue> {
        let parts = def
            .parts
            .iter()
            .map(|p| PartPlan {
                shape: Shape::from_def(&p.shape),
                density: p.density as f32,
                friction: p.friction as f32,
            })
            .collect();
        let mut joints = Vec::with_capacity(def.joints.len());
        for (j, jd) in def.joints.iter().enumerate() {
            let at = format!("joints[{j}]");
            let parent = def.part_index(&jd.parent).ok_or_else(|| {
                Issue::new(
                    format!("{at}.parent"),
                    format!("no part is named '{}'", jd.parent),
                )
            })?;
            let child = def.part_index(&jd.child).ok_or_else(|| {
                Issue::new(
                    format!("{at}.child"),
                    format!("no part is named '{}'", jd.child),
                )
            })?;
            let v = |a: [f64; 3]| Vector::new(a[0] as f32, a[1] as f32, a[2] as f32);
            let basis = basis_from_axes(v(jd.axis), jd.secondary_axis.map(v)).ok_or_else(|| {
                Issue::new(
                    format!("{at}.secondary_axis"),
                    "secondary axis is (nearly) parallel to the axis",
                )
            })?;
            let child_rot = euler_deg(jd.child_rotation_deg);
            let frame1 = Pose::from_parts(v(jd.parent_anchor), basis);
            let frame2 = Pose::from_parts(
                v(jd.child_anchor),
                (child_rot.inverse() * basis).normalize(),
            );
            let free = jd.kind.free_axes();
            let mut limits = [[0.0f32; 2]; 3];
            let mut rest = [0.0f32; 3];
            for i in 0..3 {
                if let Some([lo, hi]) = jd.limit_deg(i) {
                    limits[i] = [deg_to_rad(lo) as f32, deg_to_rad(hi) as f32];
                }
                rest[i] = deg_to_rad(jd.rest_deg(i)) as f32;
            }
            let m = def.motor_of(j);
            joints.push(JointPlan {
                parent,
                child,
                kind: jd.kind,
                frame1,
                frame2,
                free,
                limits,
                rest,
                motor: MotorPlan {
                    stiffness: m.stiffness as f32,
                    damping: m.damping as f32,
                    max_torque: m.max_torque as f32,
                    max_speed: deg_to_rad(m.max_speed_deg) as f32,
                },
            });
        }
        let mut placed = vec![false; def.parts.len()];
        placed[0] = true;
        let mut order = Vec::with_capacity(joints.len());
        while order.len() < joints.len() {
            let before = order.len();
            for (j, jp) in joints.iter().enumerate() {
                if placed[jp.parent] && !placed[jp.child] {
                    placed[jp.child] = true;
                    order.push(j);
                }
            }
            if order.len() == before {
                return Err(Issue::new(
                    "joints",
                    "joints do not form a tree rooted at the first part",
                ));
            }
        }
        let plan = BodyPlan {
            parts,
            joints,
            order,
        };
        if def.self_collision == crate::files::SelfCollision::NonAdjacent {
            plan.check_rest_overlaps(def)?;
        }
        Ok(plan)
    }

    /// With self-collision on, parts that start interpenetrating are pushed
    /// apart violently on the first step; reject such rest poses up front.
    fn check_rest_overlaps(&self, def: &CreatureDef) -> Result<(), Issue> {
        let poses = self.rest_poses();
        let shapes: Vec<_> = self
            .parts
            .iter()
            .map(|p| p.shape.collision_shape())
            .collect();
        for b in 1..self.parts.len() {
            for a in 0..b {
                let adjacent = self
                    .joints
                    .iter()
                    .any(|j| (j.parent == a && j.child == b) || (j.parent == b && j.child == a));
                if adjacent {
                    continue;
                }
                let overlap = rapier3d::parry::query::intersection_test(
                    &poses[a],
                    shapes[a].as_ref(),
                    &poses[b],
                    shapes[b].as_ref(),
                )
                .is_ok_and(|hit| hit.intersecting);
                if overlap {
                    let path = self
                        .joints
                        .iter()
                        .position(|j| j.child == b)
                        .map_or(format!("parts[{b}]"), |j| format!("joints[{j}].rest_deg"));
                    return Err(Issue::new(
                        path,
                        format!(
                            "parts '{}' and '{}' overlap in the rest pose; change anchors or rest angles, or set \"self_collision\": \"none\"",
                            def.parts[a].name, def.parts[b].name
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    /// Part poses in the creature frame (root at the origin, unrotated) for the
    /// given joint angles (radians, one triple per joint in file order).
    pub fn poses_for(&self, angles: &[[f32; 3]], out: &mut Vec<Pose>) {
        out.clear();
        out.resize(self.parts.len(), Pose::IDENTITY);
        for &j in &self.order {
            let jp = &self.joints[j];
            let a = angles.get(j).copied().unwrap_or([0.0; 3]);
            let q: Rotation = rotation_from_joint_angles(a);
            let child = out[jp.parent] * jp.frame1 * Pose::from_rotation(q) * jp.frame2.inverse();
            out[jp.child] = child;
        }
    }

    /// Part poses in the creature frame at the rest angles.
    pub fn rest_poses(&self) -> Vec<Pose> {
        let rest: Vec<[f32; 3]> = self.joints.iter().map(|j| j.rest).collect();
        let mut out = Vec::new();
        self.poses_for(&rest, &mut out);
        out
    }

    /// Lowest point (y) over all parts at the given poses.
    pub fn lowest_y(&self, poses: &[Pose]) -> f32 {
        self.parts
            .iter()
            .zip(poses)
            .map(|(p, pose)| p.shape.lowest_y(pose))
            .fold(f32::INFINITY, f32::min)
    }

    /// Where an episode puts the creature posed as `local` (creature frame):
    /// tilted by the task start's roll (about x) then pitch (about z), turned
    /// by its yaw (about y), its root at the start's x, z and its lowest
    /// point `clearance_m` above the start's y. The lowest point is found
    /// in the tilted pose (the yaw keeps heights); an untilted start keeps
    /// the exact bits it always had.
    pub fn start_placement(&self, local: &[Pose], start: &StartDef, clearance_m: f32) -> Pose {
        let yaw = axis_angle(Vector::Y, deg_to_rad(start.yaw_deg) as f32);
        let tilt = (start.pitch_deg != 0.0 || start.roll_deg != 0.0).then(|| {
            axis_angle(Vector::Z, deg_to_rad(start.pitch_deg) as f32)
                * axis_angle(Vector::X, deg_to_rad(start.roll_deg) as f32)
        });
        let (lowest, orientation) = match tilt {
            None => (self.lowest_y(local), yaw),
            Some(tilt) => {
                let tilted: Vec<Pose> = local
                    .iter()
                    .map(|p| Pose::from_rotation(tilt) * *p)
                    .collect();
                (self.lowest_y(&tilted), yaw * tilt)
            }
        };
        let p = start.position;
        Pose::from_parts(
            Vector::new(p[0] as f32, p[1] as f32 - lowest + clearance_m, p[2] as f32),
            orientation,
        )
    }
}
