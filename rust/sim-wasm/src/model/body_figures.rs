//! What the task templates know about a body, measured from its rest pose:
//! its size (length, width, height, leg length, mass) and its **feet**.
//!
//! Feet (docs/creatures.md, *Task templates*): a part other than the root
//! whose lowest point rests within [`FOOT_GROUND_SHARE`] of the creature's
//! height (at least 1 cm) above the ground, with no such part further down
//! its own chain (a toe rather than the shin above it), **off the midline**
//! (its centre to one side of the root by at least [`MIDLINE_SHARE`] of the
//! widest such candidate's offset, and 5 mm) and **paired**: some other
//! candidate lies on the other side, about level with it (forward offsets
//! apart by at most [`PAIR_SLANT`] times the two side offsets together).
//! Legs come in left-right pairs; a part resting on the ground on the
//! midline, or alone on one side, or a head and a tail at the two ends of
//! the body, is not a foot. A snake has no feet. Wings and a long tail do
//! not change the numbers: they are neither low nor paired on the ground.
//!
//! Leg length: per foot, the height of its *hip* (the first part up its
//! chain that branches, or the root) above the foot's lowest point; the
//! mean over the feet, or the root's height without feet.

use super::body_plan::BodyPlan;
use crate::files::CreatureDef;
use rapier3d::math::Vector;

/// A foot rests at most this share of the creature's height above the ground.
pub const FOOT_GROUND_SHARE: f64 = 0.1;
/// A foot's centre is to the side of the root by at least this share of the
/// widest candidate's side offset.
pub const MIDLINE_SHARE: f64 = 0.15;
/// A foot's partner on the other side is at most this many times the two
/// side offsets together ahead of or behind it.
pub const PAIR_SLANT: f64 = 0.5;
/// The smallest side offset of a foot, m.
const MIN_SIDE_M: f64 = 0.005;
/// Shortest leg length the templates scale from, m.
pub const MIN_LEG_M: f64 = 0.05;

/// The rest-pose figures of a creature.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyFigures {
    /// Root centre above the ground at rest, m.
    pub root_height_m: f64,
    /// The root's up axis' vertical component at rest.
    pub root_up_y: f64,
    /// Extent along x (forward), m.
    pub length_m: f64,
    /// Extent along z (sideways), m.
    pub width_m: f64,
    /// The larger of the two, at least 5 cm.
    pub size_m: f64,
    /// The highest part top above the ground, m.
    pub height_m: f64,
    /// Mean leg length (hip height above the foot's sole), m.
    pub leg_m: f64,
    /// Total mass, kg.
    pub mass_kg: f64,
    /// Foot part indices, in creature order.
    pub feet: Vec<usize>,
    /// Each part's centre above the ground at rest, m.
    pub part_heights_m: Vec<f64>,
    /// Each part's lowest point above the ground at rest, m.
    pub part_soles_m: Vec<f64>,
    /// Each part's centre forward of the root (x), m.
    pub part_forward_m: Vec<f64>,
    /// Each part's centre to the side of the root (z; left is −), m.
    pub part_side_m: Vec<f64>,
}

impl BodyFigures {
    /// How many legs the creature stands on (one per foot).
    pub fn legs(&self) -> usize {
        self.feet.len()
    }
}

/// The parent part of `part` (`None` for the root).
fn parent(plan: &BodyPlan, part: usize) -> Option<usize> {
    plan.joints
        .iter()
        .find(|j| j.child == part)
        .map(|j| j.parent)
}

/// Whether `ancestor` is on the chain from `part` to the root (not `part` itself).
fn is_ancestor(plan: &BodyPlan, ancestor: usize, mut part: usize) -> bool {
    while let Some(p) = parent(plan, part) {
        if p == ancestor {
            return true;
        }
        part = p;
    }
    false
}

/// Measures `creature` at rest; `feet`: the user's choice of feet (part
/// names), or `None` to detect them. An unknown name is an error.
pub fn body_figures(
    creature: &CreatureDef,
    plan: &BodyPlan,
    feet: Option<&[String]>,
) -> Result<BodyFigures, String> {
    let poses = plan.rest_poses();
    let ground = f64::from(plan.lowest_y(&poses));
    let part_heights_m: Vec<f64> = poses
        .iter()
        .map(|p| f64::from(p.translation.y) - ground)
        .collect();
    let soles: Vec<f64> = plan
        .parts
        .iter()
        .zip(&poses)
        .map(|(p, pose)| f64::from(p.shape.lowest_y(pose)) - ground)
        .collect();
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    let mut top = 0.0f64;
    let mut mass_kg = 0.0;
    for ((p, def), part) in poses.iter().zip(&creature.parts).zip(&plan.parts) {
        let r = def.shape.bounding_radius();
        top = top.max(f64::from(p.translation.y) - ground + r);
        mass_kg += part.shape.volume_m3() * f64::from(part.density);
        for (k, c) in [f64::from(p.translation.x), f64::from(p.translation.z)]
            .into_iter()
            .enumerate()
        {
            lo[k] = lo[k].min(c - r);
            hi[k] = hi[k].max(c + r);
        }
    }
    let (length_m, width_m) = (hi[0] - lo[0], hi[1] - lo[1]);
    let size_m = length_m.max(width_m).max(0.05);
    let root_z = poses.first().map_or(0.0, |p| f64::from(p.translation.z));
    let side = |i: usize| f64::from(poses[i].translation.z) - root_z;
    let root_x = poses.first().map_or(0.0, |p| f64::from(p.translation.x));
    let fore = |i: usize| f64::from(poses[i].translation.x) - root_x;
    let feet: Vec<usize> = match feet {
        Some(names) => names
            .iter()
            .map(|n| {
                creature.part_index(n).filter(|&i| i > 0).ok_or_else(|| {
                    format!(
                        "feet: '{n}' is not a part of '{}' other than its root",
                        creature.name
                    )
                })
            })
            .collect::<Result<_, _>>()?,
        None => {
            let tol = (FOOT_GROUND_SHARE * top).max(0.01);
            let low: Vec<usize> = (1..poses.len()).filter(|&i| soles[i] <= tol).collect();
            let distal: Vec<usize> = low
                .iter()
                .copied()
                .filter(|&i| !low.iter().any(|&j| is_ancestor(plan, i, j)))
                .collect();
            let widest = distal.iter().map(|&i| side(i).abs()).fold(0.0, f64::max);
            let midline = (MIDLINE_SHARE * widest).max(MIN_SIDE_M);
            let off: Vec<usize> = distal
                .into_iter()
                .filter(|&i| side(i).abs() >= midline)
                .collect();
            let paired = |i: usize, j: usize| {
                side(j) * side(i) < 0.0
                    && (fore(i) - fore(j)).abs() <= PAIR_SLANT * (side(i).abs() + side(j).abs())
            };
            off.iter()
                .copied()
                .filter(|&i| off.iter().any(|&j| paired(i, j)))
                .collect()
        }
    };
    let children = |p: usize| plan.joints.iter().filter(|j| j.parent == p).count();
    let hip = |mut part: usize| {
        while let Some(p) = parent(plan, part) {
            if p == 0 || children(p) > 1 {
                return p;
            }
            part = p;
        }
        part
    };
    let legs: Vec<f64> = feet
        .iter()
        .map(|&f| part_heights_m[hip(f)] - soles[f])
        .collect();
    let root_height_m = part_heights_m.first().copied().unwrap_or(0.0);
    let leg_m = if legs.is_empty() {
        root_height_m
    } else {
        legs.iter().sum::<f64>() / legs.len() as f64
    }
    .max(MIN_LEG_M);
    Ok(BodyFigures {
        root_height_m,
        root_up_y: poses
            .first()
            .map_or(1.0, |p| f64::from((p.rotation * Vector::Y).y)),
        length_m,
        width_m,
        size_m,
        height_m: top,
        leg_m,
        mass_kg,
        feet,
        part_heights_m,
        part_soles_m: soles,
        part_forward_m: (0..poses.len()).map(fore).collect(),
        part_side_m: (0..poses.len()).map(side).collect(),
    })
}
