//! Joints: where they go, hinge or ball, limits a body of that kind can reach, and motors.
//!
//! Hinges where the names say knee or elbow (or the bone above is a thigh or
//! an upper arm), or where geometry says so (two elongated parts in one
//! chain, bent at rest: the bend fixes the axis); ball joints elsewhere, with
//! wider limits at branch points (hips, shoulders, an insect's coxae) than in
//! chains. No free axis gets less than [`MIN_RANGE_DEG`] (small limits jitter).
//! Motors are sized from the gravity load the joint must hold at rest.

use crate::fit::{Fitted, ShapeKind};
use crate::math::V3;
use crate::naming::{self, HingeHint};

/// Smallest total range of a free joint axis, degrees (smaller limits jitter).
pub const MIN_RANGE_DEG: f64 = 20.0;
/// Gravity used to size the motors, m/s².
const G: f64 = 9.81;

/// Joint kinds of the format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// One axis.
    Hinge,
    /// Three axes.
    Ball,
}

/// A motor in file units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motor {
    /// N·m/rad.
    pub stiffness: f64,
    /// N·m·s/rad.
    pub damping: f64,
    /// N·m.
    pub max_torque: f64,
}

/// One joint, attaching `Body` `child` to its parent.
#[derive(Debug, Clone)]
pub struct Joint {
    /// Child body index.
    pub child: usize,
    /// Identifier.
    pub name: String,
    /// Hinge or ball.
    pub kind: Kind,
    /// Joint x axis (model frame): the hinge axis or the twist axis.
    pub axis: V3,
    /// Joint y axis hint (model frame).
    pub secondary: V3,
    /// Limits per axis in degrees (x only for hinges).
    pub limits: [[f64; 2]; 3],
    /// Its motor.
    pub motor: Motor,
}

/// One joint per non-root body: kind, axes, limits and motor.
pub fn build_joints(
    fits: &[Fitted],
    anchors: &[V3],
    parent_body: &[Option<usize>],
    mass: &[f64],
    words: &[&[String]],
    names: &[String],
    taken: &mut Vec<String>,
) -> Vec<Joint> {
    let nbody = fits.len();
    let children_of = |k: usize| (0..nbody).filter(move |&c| parent_body[c] == Some(k));
    let mut joints = Vec::with_capacity(nbody.saturating_sub(1));
    for k in 1..nbody {
        let p = parent_body[k].unwrap_or(0);
        let a = anchors[k];
        let d_child = (fits[k].centre - a)
            .normalized()
            .unwrap_or(long_axis(&fits[k]));
        let d_parent = if p == 0 {
            None
        } else {
            (a - anchors[p]).normalized()
        };
        let siblings = children_of(p).count();
        let both_long = is_elongated(&fits[k]) && is_elongated(&fits[p]);
        // A name says knee or elbow only where the parent carries this body
        // alone: a lower leg whose thigh was merged into the hips hangs from
        // a branch point, and a hinge there would be a hip that cannot swing out.
        let hint = (siblings == 1)
            .then(|| naming::hinge_hint(words[k]).or_else(|| naming::below_hint(words[p])))
            .flatten();
        let bend = d_parent.map(|dp| libm::acos(dp.dot(d_child).clamp(-1.0, 1.0)).to_degrees());
        let geometric_hinge = p != 0
            && siblings == 1
            && both_long
            && bend.is_some_and(|b| (15.0..=165.0).contains(&b));
        let (kind, axis, limits) = if hint.is_some() || geometric_hinge {
            hinge(d_parent, d_child, bend.unwrap_or(0.0), hint)
        } else {
            let branch = siblings >= 2 || p == 0;
            let (tw, sw) = if branch { (30.0, 50.0) } else { (20.0, 35.0) };
            (Kind::Ball, d_child, [[-tw, tw], [-sw, sw], [-sw, sw]])
        };
        let secondary = axis.perpendicular(if axis.y.abs() < 0.9 { V3::Y } else { V3::X });
        let motor = motor_for(k, a, fits, mass, parent_body);
        joints.push(Joint {
            child: k,
            name: naming::unique(&format!("{}_joint", names[k]), taken),
            kind,
            axis,
            secondary,
            limits,
            motor,
        });
    }

    joints
}

/// Limits `[lower, upper]` (degrees from rest, `lower ≤ 0 ≤ upper`) scaled
/// by `scale` (the page's joint-limit slider), kept within ±180° and never
/// narrower than [`MIN_RANGE_DEG`] in total.
pub fn scale_limits([lo, hi]: [f64; 2], scale: f64) -> [f64; 2] {
    let (mut lo, mut hi) = ((lo * scale).max(-180.0), (hi * scale).min(180.0));
    let short = MIN_RANGE_DEG - (hi - lo);
    if short > 0.0 {
        lo = (lo - 0.5 * short).max(-180.0);
        hi = (hi + 0.5 * short).min(180.0);
    }
    [lo, hi]
}

fn long_axis(f: &Fitted) -> V3 {
    match f.shape {
        ShapeKind::Capsule { .. } => f.rot.c[1],
        ShapeKind::Box { half } => {
            if half.x >= half.y && half.x >= half.z {
                f.rot.c[0]
            } else if half.y >= half.z {
                f.rot.c[1]
            } else {
                f.rot.c[2]
            }
        }
    }
}

fn is_elongated(f: &Fitted) -> bool {
    match f.shape {
        ShapeKind::Capsule { .. } => true,
        ShapeKind::Box { half } => {
            let mut h = half.arr();
            h.sort_by(|a, b| b.total_cmp(a));
            h[0] >= 2.0 * h[1]
        }
    }
}

/// A hinge: axis from the bend in the rest pose when there is one (positive
/// angles bend further), else from the name (knees swing the lower segment
/// back, elbows forward).
fn hinge(
    d_parent: Option<V3>,
    d_child: V3,
    bend_deg: f64,
    hint: Option<HingeHint>,
) -> (Kind, V3, [[f64; 2]; 3]) {
    let zero = [[0.0, 0.0]; 3];
    if let Some(axis) = d_parent
        .filter(|_| bend_deg >= 8.0)
        .and_then(|dp| dp.cross(d_child).normalized())
    {
        // A named knee or elbow folds fully; a hinge found from geometry alone
        // (an ankle, an insect's leg joint) gets at most 75° each way, so a
        // foot cannot be driven deep into the ground around its joint.
        let reach = if hint.is_some() { 175.0 } else { 75.0 };
        let lower = -(bend_deg + 5.0).min(reach);
        let upper = (150.0 - bend_deg).clamp(MIN_RANGE_DEG, reach);
        let mut l = zero;
        l[0] = [lower, upper];
        return (Kind::Hinge, axis, l);
    }
    // Straight: the axis is sideways to the bone; positive rotation swings it toward +x.
    let side = d_child
        .cross(V3::X)
        .normalized()
        .or_else(|| d_child.cross(V3::Y).normalized())
        .unwrap_or(V3::Z);
    let mut l = zero;
    l[0] = match hint {
        Some(HingeHint::Knee) => [-140.0, 5.0],
        Some(HingeHint::Elbow) => [-5.0, 140.0],
        None => [-90.0, 90.0],
    };
    (Kind::Hinge, side, l)
}

/// A motor strong enough to hold joint `k` within a few degrees against
/// gravity whichever side of it rests on the ground: the load is the larger
/// of the subtree below the joint and the rest of the creature above it
/// (a standing knee carries the whole body), each as mass × g × lever arm.
/// Damping is about half critical for the heavier side's inertia; the torque
/// cap a few times the load.
fn motor_for(
    k: usize,
    anchor: V3,
    fits: &[Fitted],
    mass: &[f64],
    parent: &[Option<usize>],
) -> Motor {
    let n = fits.len();
    let in_subtree = |mut x: usize| {
        let mut steps = 0;
        loop {
            if x == k {
                return true;
            }
            match parent[x] {
                Some(p) => x = p,
                None => return false,
            }
            steps += 1;
            if steps > n {
                return false;
            }
        }
    };
    // [below, above]: mass, mass-weighted lever, inertia about the joint.
    let mut side = [(0.0f64, 0.0f64, 0.0f64); 2];
    for x in 0..n {
        let s = &mut side[usize::from(!in_subtree(x))];
        let r = fits[x].centre - anchor;
        s.0 += mass[x];
        s.1 += mass[x] * r.length();
        let br = fits[x].bounding_radius();
        s.2 += mass[x] * (r.dot(r) + 0.1 * br * br);
    }
    let load = |s: (f64, f64, f64)| G * s.1;
    let (torque, inertia) = if load(side[0]) >= load(side[1]) {
        (load(side[0]), side[0].2)
    } else {
        (load(side[1]), side[1].2)
    };
    let stiffness = (torque / 0.05).clamp(1.0, 5.0e5);
    let damping = (2.0 * (stiffness * inertia.max(1e-6)).sqrt() * 0.5).clamp(0.05, 5.0e4);
    let max_torque = (3.0 * torque).clamp(0.5, 5.0e5);
    Motor {
        stiffness,
        damping,
        max_torque,
    }
}
