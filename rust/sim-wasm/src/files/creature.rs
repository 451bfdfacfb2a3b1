//! The creature file format (`<name>.creature.json`): parts, joints, motors, rest pose.
//!
//! A creature is a tree of rigid parts. The first part is the root; every other
//! part is the `child` of exactly one joint. Poses are derived, not listed: the
//! root sits at the creature origin, and each child is placed by its joint from
//! the anchors, the joint axes, the child's orientation at zero joint angles
//! (`child_rotation_deg`) and the joint's rest angles (`rest_deg`). This keeps a
//! file short (a folded leg is one `rest_deg` number) and makes an inconsistent
//! pose impossible to write. See docs/creatures.md for the full format.

use super::bounds::*;
use super::check;
use super::errors::{parse_json, Issue, LoadError, Source};
use super::model_source::{BoneDef, ModelSourceDef};
use serde::{Deserialize, Serialize};

/// A parsed and validated creature file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CreatureDef {
    /// File-style name (`quadbot`); a task refers to the creature by it.
    pub name: String,
    /// What the creature is, for people.
    #[serde(default)]
    pub description: String,
    /// The model an imported creature came from (`source` in the file).
    #[serde(default, rename = "source", skip_serializing_if = "Option::is_none")]
    pub model_source: Option<ModelSourceDef>,
    /// Which of the creature's own parts collide with each other.
    #[serde(default)]
    pub self_collision: SelfCollision,
    /// The motor every joint gets unless it lists its own.
    pub motor: MotorDef,
    /// Rigid parts; the first is the root.
    pub parts: Vec<PartDef>,
    /// Joints; each attaches a `child` part to a `parent` part.
    pub joints: Vec<JointDef>,
    /// Where the text came from (not part of the format).
    #[serde(skip)]
    pub source: Source,
}

/// Self-collision policy of a creature's parts.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SelfCollision {
    /// Parts collide unless a joint connects them directly (legs can touch each other).
    #[default]
    NonAdjacent,
    /// Parts never collide with each other, only with the world (cheapest).
    None,
}

/// One rigid part.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PartDef {
    /// Identifier (`thigh_fl`); the evaluator reads `thigh_fl.y` etc.
    pub name: String,
    /// Collision and render shape, centred on the part's origin.
    pub shape: ShapeDef,
    /// Density in kg/m³ (water is 1000); mass follows from the shape's volume.
    #[serde(default = "default_density")]
    pub density: f64,
    /// Coulomb friction coefficient against the world.
    #[serde(default = "default_friction")]
    pub friction: f64,
    /// Render colour hint `#rrggbb`.
    #[serde(default)]
    pub colour: Option<String>,
    /// The model bone this part follows (imported creatures).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bone: Option<BoneDef>,
}

fn default_density() -> f64 {
    1000.0
}
fn default_friction() -> f64 {
    0.9
}

/// A part's shape, in the part's own frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum ShapeDef {
    /// A box with full edge lengths `size` (m) along the part's x, y, z.
    Box {
        /// Full edge lengths in metres.
        size: [f64; 3],
    },
    /// A capsule along the part's y axis: `length` is the full end-to-end length (m).
    Capsule {
        /// Radius in metres.
        radius: f64,
        /// End-to-end length in metres, at least `2 × radius`.
        length: f64,
    },
    /// A sphere.
    Sphere {
        /// Radius in metres.
        radius: f64,
    },
}

impl ShapeDef {
    /// Radius of the smallest sphere around the part's origin containing the shape (m).
    pub fn bounding_radius(&self) -> f64 {
        match *self {
            ShapeDef::Box { size } => {
                0.5 * (size[0] * size[0] + size[1] * size[1] + size[2] * size[2]).sqrt()
            }
            ShapeDef::Capsule { length, .. } => 0.5 * length,
            ShapeDef::Sphere { radius } => radius,
        }
    }
}

/// Joint kinds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum JointKind {
    /// One degree of freedom: rotation about the joint x axis (`axis`).
    Hinge,
    /// Three degrees of freedom: rotations about the joint x, y, z axes, each limited.
    Ball,
}

impl JointKind {
    /// Degrees of freedom: which of the joint's x, y, z rotations are free.
    pub fn free_axes(self) -> [bool; 3] {
        match self {
            JointKind::Hinge => [true, false, false],
            JointKind::Ball => [true, true, true],
        }
    }
    /// Number of free rotation axes.
    pub fn dof(self) -> usize {
        self.free_axes().iter().filter(|f| **f).count()
    }
}

/// Per-axis `[lower, upper]` angle limits in degrees; absent axes default to ±45°.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisLimits {
    /// Limits about the joint x axis (the hinge axis).
    #[serde(default)]
    pub x: Option<[f64; 2]>,
    /// Limits about the joint y axis (ball joints only).
    #[serde(default)]
    pub y: Option<[f64; 2]>,
    /// Limits about the joint z axis (ball joints only).
    #[serde(default)]
    pub z: Option<[f64; 2]>,
}

/// Per-axis angles in degrees; absent axes are 0.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisAngles {
    /// Angle about the joint x axis.
    #[serde(default)]
    pub x: Option<f64>,
    /// Angle about the joint y axis (ball joints only).
    #[serde(default)]
    pub y: Option<f64>,
    /// Angle about the joint z axis (ball joints only).
    #[serde(default)]
    pub z: Option<f64>,
}

/// A joint between two parts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointDef {
    /// Identifier (`knee_fl`); the evaluator reads `knee_fl.angle_x` etc.
    pub name: String,
    /// Hinge or ball.
    #[serde(rename = "type")]
    pub kind: JointKind,
    /// The part closer to the root.
    pub parent: String,
    /// The part this joint attaches (and places).
    pub child: String,
    /// Joint centre in the parent's frame (m).
    pub parent_anchor: [f64; 3],
    /// Joint centre in the child's frame (m).
    pub child_anchor: [f64; 3],
    /// Joint x axis in the parent's frame: the hinge axis, or a ball joint's first axis.
    pub axis: [f64; 3],
    /// Joint y axis hint in the parent's frame (made perpendicular to `axis`).
    #[serde(default)]
    pub secondary_axis: Option<[f64; 3]>,
    /// The child's orientation relative to the parent at zero joint angles,
    /// Euler degrees about fixed x, then y, then z.
    #[serde(default)]
    pub child_rotation_deg: [f64; 3],
    /// Angle limits per free axis, degrees; ±45° where absent.
    #[serde(default)]
    pub limits_deg: AxisLimits,
    /// Idle-pose angles per free axis, degrees; 0 where absent; within the limits.
    #[serde(default)]
    pub rest_deg: AxisAngles,
    /// This joint's motor, replacing the creature's `motor`.
    #[serde(default)]
    pub motor: Option<MotorDef>,
}

/// The angular drive of a joint (the paper's UE4 angular drive): a PD servo
/// per free axis toward a target angle and a target angular velocity, with
/// torque `stiffness · angle error + damping · velocity error`, capped at
/// `max_torque` (Rapier's force-based motor model, solved implicitly).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorDef {
    /// Torque per radian of angle error, N·m/rad.
    pub stiffness: f64,
    /// Torque per rad/s of angular velocity error, N·m·s/rad.
    pub damping: f64,
    /// Largest torque the motor applies per axis, N·m.
    pub max_torque: f64,
    /// Target angular velocity at network output 1 (and minus it at 0), degrees/s.
    pub max_speed_deg: f64,
}

/// Default limit per free axis when a file gives none (the paper's 45°).
pub const DEFAULT_LIMIT_DEG: f64 = 45.0;

impl JointDef {
    /// Limits in degrees for axis `i` (0 = x), defaulted; `None` for locked axes.
    pub fn limit_deg(&self, i: usize) -> Option<[f64; 2]> {
        if !self.kind.free_axes()[i] {
            return None;
        }
        let l = [self.limits_deg.x, self.limits_deg.y, self.limits_deg.z][i];
        Some(l.unwrap_or([-DEFAULT_LIMIT_DEG, DEFAULT_LIMIT_DEG]))
    }
    /// Rest angle in degrees for axis `i` (0 for absent or locked axes).
    pub fn rest_deg(&self, i: usize) -> f64 {
        if !self.kind.free_axes()[i] {
            return 0.0;
        }
        [self.rest_deg.x, self.rest_deg.y, self.rest_deg.z][i].unwrap_or(0.0)
    }
}

impl CreatureDef {
    /// Parses and validates a creature file's text; `file_name` is used in errors.
    pub fn from_json(text: &str, file_name: &str) -> Result<CreatureDef, LoadError> {
        let mut def: CreatureDef = parse_json(text, file_name)?;
        def.source = Source {
            file: file_name.to_string(),
            text: text.to_string(),
        };
        def.validate()?;
        Ok(def)
    }

    /// Checks every rule of the format; errors are located in the source text
    /// if known. The geometry of the assembled body (anchors, rest pose,
    /// overlaps) is checked once, when `model` builds its body plan
    /// (`model::BodyPlan::of`).
    pub fn validate(&self) -> Result<(), LoadError> {
        self.check().map_err(|issue| self.source.error(issue))
    }

    /// The joint that owns motor settings for joint `j` (its own or the creature's).
    pub fn motor_of(&self, j: usize) -> &MotorDef {
        self.joints[j].motor.as_ref().unwrap_or(&self.motor)
    }

    /// Index of the part called `name`.
    pub fn part_index(&self, name: &str) -> Option<usize> {
        self.parts.iter().position(|p| p.name == name)
    }

    /// Index of the joint called `name`.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    fn check(&self) -> Result<(), Issue> {
        check::file_name("name", &self.name)?;
        check::text_len("description", &self.description, MAX_DESCRIPTION_LEN)?;
        check_motor("motor", &self.motor)?;
        if self.parts.is_empty() {
            return Err(Issue::new("parts", "a creature needs at least one part"));
        }
        if self.parts.len() > MAX_PARTS {
            return Err(Issue::new(
                "parts",
                format!("{} parts; at most {MAX_PARTS} allowed", self.parts.len()),
            ));
        }
        if self.joints.len() > MAX_JOINTS {
            return Err(Issue::new(
                "joints",
                format!("{} joints; at most {MAX_JOINTS} allowed", self.joints.len()),
            ));
        }
        if let Some(src) = &self.model_source {
            src.check("source")?;
        }
        let mut names: Vec<(&str, String)> = Vec::new();
        let mut bone_nodes = Vec::new();
        for (i, p) in self.parts.iter().enumerate() {
            let at = format!("parts[{i}]");
            check::identifier(&format!("{at}.name"), &p.name)?;
            claim_name(&mut names, &p.name, &format!("{at}.name"))?;
            check_shape(&format!("{at}.shape"), &p.shape)?;
            check::in_range(
                &format!("{at}.density"),
                p.density,
                DENSITY_RANGE_KG_M3.0,
                DENSITY_RANGE_KG_M3.1,
                " kg/m³",
            )?;
            check::in_range(
                &format!("{at}.friction"),
                p.friction,
                FRICTION_RANGE.0,
                FRICTION_RANGE.1,
                "",
            )?;
            if let Some(c) = &p.colour {
                check::colour(&format!("{at}.colour"), c)?;
            }
            if let Some(b) = &p.bone {
                if self.model_source.is_none() {
                    return Err(Issue::new(
                        format!("{at}.bone"),
                        "a part's bone refers to a model: the creature needs a top-level \"source\"",
                    ));
                }
                b.check(&format!("{at}.bone"), &mut bone_nodes)?;
            }
        }
        let mut parent_of: Vec<Option<usize>> = vec![None; self.parts.len()];
        for (j, joint) in self.joints.iter().enumerate() {
            let at = format!("joints[{j}]");
            check::identifier(&format!("{at}.name"), &joint.name)?;
            claim_name(&mut names, &joint.name, &format!("{at}.name"))?;
            let parent = self.part_index(&joint.parent).ok_or_else(|| {
                Issue::new(
                    format!("{at}.parent"),
                    format!("no part is named '{}'", joint.parent),
                )
            })?;
            let child = self.part_index(&joint.child).ok_or_else(|| {
                Issue::new(
                    format!("{at}.child"),
                    format!("no part is named '{}'", joint.child),
                )
            })?;
            if parent == child {
                return Err(Issue::new(
                    format!("{at}.child"),
                    "a joint must connect two different parts",
                ));
            }
            if child == 0 {
                return Err(Issue::new(
                    format!("{at}.child"),
                    format!(
                        "'{}' is the root (first) part and cannot be a joint's child",
                        joint.child
                    ),
                ));
            }
            if let Some(other) = parent_of[child] {
                return Err(Issue::new(
                    format!("{at}.child"),
                    format!(
                        "part '{}' is already the child of joint '{}'; each part hangs from one joint",
                        joint.child, self.joints[other].name
                    ),
                ));
            }
            parent_of[child] = Some(j);
            self.check_joint(j, &at, parent, child)?;
        }
        // Every non-root part must hang from a joint and reach the root (no cycles).
        for (i, p) in self.parts.iter().enumerate().skip(1) {
            if parent_of[i].is_none() {
                return Err(Issue::new(
                    format!("parts[{i}]"),
                    format!(
                        "part '{}' is not attached: no joint has it as its child",
                        p.name
                    ),
                ));
            }
            let mut cur = i;
            let mut steps = 0;
            while cur != 0 {
                let Some(j) = parent_of[cur] else {
                    break;
                };
                cur = self.part_index(&self.joints[j].parent).unwrap_or(0);
                steps += 1;
                if steps > self.parts.len() {
                    return Err(Issue::new(
                        format!("joints[{j}].parent"),
                        format!("joints form a loop through part '{}'", p.name),
                    ));
                }
            }
        }
        Ok(())
    }

    fn check_joint(&self, j: usize, at: &str, parent: usize, child: usize) -> Result<(), Issue> {
        let joint = &self.joints[j];
        for (field, anchor, part) in [
            ("parent_anchor", joint.parent_anchor, parent),
            ("child_anchor", joint.child_anchor, child),
        ] {
            let path = format!("{at}.{field}");
            check::vec3(&path, anchor, MAX_LOCAL_COORD_M, " m")?;
            let dist =
                (anchor[0] * anchor[0] + anchor[1] * anchor[1] + anchor[2] * anchor[2]).sqrt();
            let reach = self.parts[part].shape.bounding_radius();
            if dist > 1.5 * reach + 0.02 {
                return Err(Issue::new(
                    path,
                    format!(
                        "anchor is {dist:.3} m from the centre of part '{}', which reaches only {reach:.3} m; anchors must be on or near their part",
                        self.parts[part].name
                    ),
                ));
            }
        }
        check::direction(&format!("{at}.axis"), joint.axis)?;
        if let Some(s) = joint.secondary_axis {
            check::direction(&format!("{at}.secondary_axis"), s)?;
        }
        check::vec3(
            &format!("{at}.child_rotation_deg"),
            joint.child_rotation_deg,
            360.0,
            "°",
        )?;
        let free = joint.kind.free_axes();
        let axis_names = ["x", "y", "z"];
        let given_limits = [joint.limits_deg.x, joint.limits_deg.y, joint.limits_deg.z];
        let given_rest = [joint.rest_deg.x, joint.rest_deg.y, joint.rest_deg.z];
        for i in 0..3 {
            if !free[i] && (given_limits[i].is_some() || given_rest[i].is_some()) {
                let field = if given_limits[i].is_some() {
                    "limits_deg"
                } else {
                    "rest_deg"
                };
                return Err(Issue::new(
                    format!("{at}.{field}.{}", axis_names[i]),
                    "a hinge turns about its axis (x) only; y and z are locked",
                ));
            }
            let Some([lo, hi]) = joint.limit_deg(i) else {
                continue;
            };
            let path = format!("{at}.limits_deg.{}", axis_names[i]);
            check::in_range(&path, lo, -MAX_ANGLE_DEG, MAX_ANGLE_DEG, "°")?;
            check::in_range(&path, hi, -MAX_ANGLE_DEG, MAX_ANGLE_DEG, "°")?;
            if lo > hi {
                return Err(Issue::new(
                    path,
                    format!("lower limit {lo}° is above upper limit {hi}°"),
                ));
            }
            let rest = joint.rest_deg(i);
            let rpath = format!("{at}.rest_deg.{}", axis_names[i]);
            check::in_range(&rpath, rest, -MAX_ANGLE_DEG, MAX_ANGLE_DEG, "°")?;
            if rest < lo || rest > hi {
                return Err(Issue::new(
                    rpath,
                    format!("rest angle {rest}° is outside the limits [{lo}°, {hi}°]"),
                ));
            }
        }
        let rest_rad = [0, 1, 2].map(|i| crate::math::deg_to_rad(joint.rest_deg(i)));
        if !crate::math::joint_angles_feasible(rest_rad) {
            return Err(Issue::new(
                format!("{at}.rest_deg"),
                "these three rest angles cannot be reached together (sum of sin²(angle/2) exceeds 1)",
            ));
        }
        if let Some(m) = &joint.motor {
            check_motor(&format!("{at}.motor"), m)?;
        }
        Ok(())
    }
}

fn claim_name<'a>(
    names: &mut Vec<(&'a str, String)>,
    name: &'a str,
    path: &str,
) -> Result<(), Issue> {
    if let Some((_, first)) = names.iter().find(|(n, _)| *n == name) {
        return Err(Issue::new(
            path,
            format!(
                "name '{name}' is already used at {first}; part and joint names must be unique"
            ),
        ));
    }
    names.push((name, path.to_string()));
    Ok(())
}

fn check_shape(at: &str, shape: &ShapeDef) -> Result<(), Issue> {
    let size = |path: String, v: f64| positive(&path, v);
    match *shape {
        ShapeDef::Box { size: s } => {
            for (i, v) in s.iter().enumerate() {
                size(format!("{at}.size[{i}]"), 0.5 * *v)?;
            }
        }
        ShapeDef::Capsule { radius, length } => {
            size(format!("{at}.radius"), radius)?;
            size(format!("{at}.length"), 0.5 * length)?;
            if length < 2.0 * radius {
                return Err(Issue::new(
                    format!("{at}.length"),
                    format!(
                        "length {length} m is shorter than the two end caps (2 × radius = {} m)",
                        2.0 * radius
                    ),
                ));
            }
        }
        ShapeDef::Sphere { radius } => size(format!("{at}.radius"), radius)?,
    }
    Ok(())
}

fn positive(path: &str, half: f64) -> Result<(), Issue> {
    if !half.is_finite() {
        return Err(Issue::new(path, "size is not a finite number"));
    }
    if half <= 0.0 {
        return Err(Issue::new(path, "sizes must be positive"));
    }
    if !(MIN_PART_SIZE_M..=MAX_PART_SIZE_M).contains(&half) {
        return Err(Issue::new(
            path,
            format!("size out of range: radii and half-sizes must be {MIN_PART_SIZE_M} m to {MAX_PART_SIZE_M} m"),
        ));
    }
    Ok(())
}

fn check_motor(at: &str, m: &MotorDef) -> Result<(), Issue> {
    check::in_range(
        &format!("{at}.stiffness"),
        m.stiffness,
        0.0,
        MAX_STIFFNESS,
        " N·m/rad",
    )?;
    check::in_range(
        &format!("{at}.damping"),
        m.damping,
        0.0,
        MAX_DAMPING,
        " N·m·s/rad",
    )?;
    check::positive(
        &format!("{at}.max_torque"),
        m.max_torque,
        0.0,
        MAX_TORQUE_NM,
        " N·m",
    )?;
    check::positive(
        &format!("{at}.max_speed_deg"),
        m.max_speed_deg,
        0.0,
        MAX_SPEED_DEG_S,
        "°/s",
    )?;
    if m.stiffness == 0.0 && m.damping == 0.0 {
        return Err(Issue::new(
            at,
            "a motor needs a positive stiffness or damping",
        ));
    }
    Ok(())
}
