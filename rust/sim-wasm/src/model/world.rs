//! A task's static world as boxes: the ground, placed boxes, slopes and steps.
//!
//! Everything static is a box so the renderer needs one primitive and ray
//! casts and contacts behave the same everywhere. The ground is a very large
//! box whose top face is the plane y = 0.

use crate::files::{WorldDef, WorldObjectDef};
use crate::math::{axis_angle, deg_to_rad, euler_deg};
use rapier3d::math::{Pose, Vector};
use serde::Serialize;

/// Half extent of the ground box in x and z (m): creatures cannot walk off it.
pub const GROUND_HALF_EXTENT_M: f32 = 4000.0;
/// Half thickness of the ground box (m).
pub const GROUND_HALF_THICKNESS_M: f32 = 1.0;
/// Thickness of a slope's ramp box (m).
pub const SLOPE_THICKNESS_M: f32 = 0.2;

/// A static box of the world.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticBox {
    /// What the box came from (`ground`, `objects[2]`, `objects[3].steps[1]`).
    pub label: String,
    /// Centre and orientation in the world.
    pub pose: Pose,
    /// Half edge lengths (m).
    pub half: Vector,
    /// Friction coefficient.
    pub friction: f32,
    /// Whether this is the ground plane (the renderer draws it as a plane).
    pub is_ground: bool,
}

/// A static box for the renderer: centre, quaternion and full size.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StaticBoxShape {
    /// Where the box came from.
    pub label: String,
    /// Centre x, y, z (m).
    pub position: [f32; 3],
    /// Orientation quaternion x, y, z, w.
    pub rotation: [f32; 4],
    /// Full edge lengths (m).
    pub size: [f32; 3],
    /// Whether this is the ground plane.
    pub ground: bool,
}

impl StaticBox {
    /// The renderer's description of this box.
    pub fn shape(&self) -> StaticBoxShape {
        let t = self.pose.translation;
        let r = self.pose.rotation;
        StaticBoxShape {
            label: self.label.clone(),
            position: [t.x, t.y, t.z],
            rotation: [r.x, r.y, r.z, r.w],
            size: [self.half.x * 2.0, self.half.y * 2.0, self.half.z * 2.0],
            ground: self.is_ground,
        }
    }
}

fn v3(a: [f64; 3]) -> Vector {
    Vector::new(a[0] as f32, a[1] as f32, a[2] as f32)
}

/// Expands a world definition into boxes (validated sizes and counts).
pub fn static_boxes(def: &WorldDef) -> Vec<StaticBox> {
    let mut out = Vec::new();
    if let Some(g) = &def.ground {
        out.push(StaticBox {
            label: "ground".to_string(),
            pose: Pose::from_translation(Vector::new(0.0, -GROUND_HALF_THICKNESS_M, 0.0)),
            half: Vector::new(
                GROUND_HALF_EXTENT_M,
                GROUND_HALF_THICKNESS_M,
                GROUND_HALF_EXTENT_M,
            ),
            friction: g.friction as f32,
            is_ground: true,
        });
    }
    for (i, o) in def.objects.iter().enumerate() {
        match o {
            WorldObjectDef::Box {
                position,
                size,
                rotation_deg,
                friction,
            } => out.push(StaticBox {
                label: format!("objects[{i}]"),
                pose: Pose::from_parts(v3(*position), euler_deg(*rotation_deg)),
                half: v3(*size) * 0.5,
                friction: *friction as f32,
                is_ground: false,
            }),
            WorldObjectDef::Slope {
                position,
                angle_deg,
                length,
                width,
                yaw_deg,
                friction,
            } => {
                let yaw = axis_angle(Vector::Y, deg_to_rad(*yaw_deg) as f32);
                let tilt = axis_angle(Vector::Z, deg_to_rad(*angle_deg) as f32);
                let rot = (yaw * tilt).normalize();
                let l = *length as f32;
                // Top face passes through `position` at its lower edge, rising along local +x.
                let local_centre = Vector::new(0.5 * l, -0.5 * SLOPE_THICKNESS_M, 0.0);
                out.push(StaticBox {
                    label: format!("objects[{i}]"),
                    pose: Pose::from_parts(v3(*position) + rot * local_centre, rot),
                    half: Vector::new(0.5 * l, 0.5 * SLOPE_THICKNESS_M, 0.5 * *width as f32),
                    friction: *friction as f32,
                    is_ground: false,
                });
            }
            WorldObjectDef::Steps {
                position,
                count,
                rise,
                run,
                width,
                yaw_deg,
                friction,
            } => {
                let yaw = axis_angle(Vector::Y, deg_to_rad(*yaw_deg) as f32);
                let (rise, run) = (*rise as f32, *run as f32);
                for k in 0..*count {
                    let h = rise * (k + 1) as f32;
                    let local_centre = Vector::new(run * (k as f32 + 0.5), 0.5 * h, 0.0);
                    out.push(StaticBox {
                        label: format!("objects[{i}].steps[{k}]"),
                        pose: Pose::from_parts(v3(*position) + yaw * local_centre, yaw),
                        half: Vector::new(0.5 * run, 0.5 * h, 0.5 * *width as f32),
                        friction: *friction as f32,
                        is_ground: false,
                    });
                }
            }
        }
    }
    out
}
