//! Fitting a body's shape to the vertices its bone (and the bones merged into it) moves.
//!
//! A principal-component frame of the vertices gives the long axis (snapped
//! to the bone's own direction when the two agree, so a forearm capsule runs
//! along the forearm); the vertex extents in that frame give a box, and an
//! elongated part with a roundish cross-section becomes a capsule instead
//! (its radius the mean of the two cross extents, as Unreal's generator
//! does). The root body must be axis-aligned (a creature's root sits
//! unrotated at its origin), so it gets an axis-aligned box, or a vertical
//! capsule when it is a tall roundish part.

use crate::math::{symmetric_eigen, v3, M3, V3};

/// Smallest radius or half-size of a fitted shape (m); the format allows 2 mm.
pub const MIN_HALF_M: f64 = 0.004;
/// Largest radius or half-size (m); the format allows 10 m.
pub const MAX_HALF_M: f64 = 9.5;

/// A fitted shape in the model frame (metres, y up, facing +x).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fitted {
    /// Shape centre = the part's origin.
    pub centre: V3,
    /// Part orientation (columns: the part's local x, y, z axes).
    pub rot: M3,
    /// The shape, in the part's frame.
    pub shape: ShapeKind,
}

/// Shape kinds of the creature format.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShapeKind {
    /// Box with half extents along local x, y, z.
    Box {
        /// Half edge lengths.
        half: V3,
    },
    /// Capsule along local y.
    Capsule {
        /// Radius.
        radius: f64,
        /// End-to-end length (≥ 2 · radius).
        length: f64,
    },
}

impl Fitted {
    /// Volume in m³.
    pub fn volume(&self) -> f64 {
        match self.shape {
            ShapeKind::Box { half } => 8.0 * half.x * half.y * half.z,
            ShapeKind::Capsule { radius, length } => {
                let cyl = (length - 2.0 * radius).max(0.0);
                core::f64::consts::PI * radius * radius * (cyl + 4.0 / 3.0 * radius)
            }
        }
    }
    /// Radius of the smallest sphere about the centre holding the shape (the
    /// format's anchor rule is stated in it).
    pub fn bounding_radius(&self) -> f64 {
        match self.shape {
            ShapeKind::Box { half } => half.length(),
            ShapeKind::Capsule { length, .. } => 0.5 * length,
        }
    }
    /// Scales the shape about its centre: `cross` on the radius / the two
    /// short box sides, `along` on the capsule length / the long box side.
    pub fn shrink(&mut self, cross: f64, along: f64) {
        match &mut self.shape {
            ShapeKind::Box { half } => {
                let long = if half.x >= half.y && half.x >= half.z {
                    0
                } else if half.y >= half.z {
                    1
                } else {
                    2
                };
                let f =
                    |i: usize, v: f64| (v * if i == long { along } else { cross }).max(MIN_HALF_M);
                *half = v3(f(0, half.x), f(1, half.y), f(2, half.z));
            }
            ShapeKind::Capsule { radius, length } => {
                *radius = (*radius * cross).max(MIN_HALF_M);
                *length = (*length * along).max(2.0 * *radius);
            }
        }
    }
}

fn clamp_half(v: f64) -> f64 {
    v.clamp(MIN_HALF_M, MAX_HALF_M)
}

/// Ranges of `pts` projected on the columns of `frame`: (min, max) per axis.
fn ranges(pts: &[V3], frame: &M3) -> [(f64, f64); 3] {
    let mut r = [(f64::INFINITY, f64::NEG_INFINITY); 3];
    for p in pts {
        for (i, ri) in r.iter_mut().enumerate() {
            let d = frame.c[i].dot(*p);
            ri.0 = ri.0.min(d);
            ri.1 = ri.1.max(d);
        }
    }
    r
}

/// Principal axes of a point set (decreasing spread), and its centroid.
pub fn principal_axes(pts: &[V3]) -> (V3, [f64; 3], M3) {
    let n = pts.len().max(1) as f64;
    let mean = pts.iter().fold(V3::ZERO, |a, p| a + *p) * (1.0 / n);
    let mut c = [[0.0f64; 3]; 3];
    for p in pts {
        let d = *p - mean;
        let a = d.arr();
        for (i, row) in c.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x += a[i] * a[j] / n;
            }
        }
    }
    let (val, vec) = symmetric_eigen(c);
    (mean, val, vec)
}

/// The extent of a point set along its principal axis (m): the "size" of a bone.
pub fn principal_extent(pts: &[V3]) -> f64 {
    if pts.len() < 2 {
        return 0.0;
    }
    let (_, _, axes) = principal_axes(pts);
    let r = ranges(pts, &axes);
    r[0].1 - r[0].0
}

/// How much larger a level box may be than the tilted one that fits a
/// grounded part best and still be preferred: a tilted box stands on an
/// edge or corner, which reaches below every vertex (the dog's ankle box
/// at merge threshold 0.04 stood 3.8 cm below its paw and lifted the front
/// feet off the ground), while a level one stands on its sole, exactly at
/// the lowest vertex.
const LEVEL_VOLUME_TOLERANCE: f64 = 1.5;

/// Box volume of `pts` in `frame`, m³.
fn box_volume(pts: &[V3], frame: &M3) -> f64 {
    ranges(pts, frame)
        .iter()
        .map(|(lo, hi)| (hi - lo).max(1e-6))
        .product()
}

/// A frame with local y straight up and local x the horizontal heading of
/// `frame`'s long axis, when its box is at most [`LEVEL_VOLUME_TOLERANCE`]
/// times `frame`'s; otherwise `frame`.
fn level_if_close(pts: &[V3], frame: M3) -> M3 {
    // The horizontal part of an axis, when it is not nearly vertical.
    let flat = |a: V3| {
        let h = v3(a.x, 0.0, a.z);
        (h.length() > 0.3).then(|| h.normalized()).flatten()
    };
    let heading = flat(frame.c[0])
        .or_else(|| flat(frame.c[1]))
        .unwrap_or(V3::X);
    let level = M3::from_cols(heading, V3::Y, heading.cross(V3::Y));
    if box_volume(pts, &level) <= LEVEL_VOLUME_TOLERANCE * box_volume(pts, &frame) {
        level
    } else {
        frame
    }
}

/// Fits a non-root part to its vertices plus its joint points (its own head
/// and its body children's heads, so the shape reaches every joint it carries).
/// Two frames compete: the principal axes of the points and a frame along the
/// bone (`bone_dir`); the one with the smaller enclosing box wins, the bone
/// frame on near ties, so a limb follows its bone even when its dominated
/// vertices alone (a ring at a weight boundary) would tilt the fit.
/// `on_ground` marks a part that rests on the ground at rest (a foot): it
/// stays a box when it lies flat, since a capsule would roll under the model.
/// A grounded part that ends its chain (`ends_chain`: a foot, not a belly)
/// gets a level box when that is not much larger ([`LEVEL_VOLUME_TOLERANCE`]),
/// so it stands on its sole.
pub fn fit_part(
    pts: &[V3],
    joints: &[V3],
    bone_dir: Option<V3>,
    on_ground: bool,
    ends_chain: bool,
) -> Fitted {
    let mut all: Vec<V3> = Vec::with_capacity(pts.len() + joints.len());
    all.extend_from_slice(pts);
    all.extend_from_slice(joints);
    let (_, _, axes) = principal_axes(&all);
    let pca = {
        let u = axes.c[0];
        let v = u.perpendicular(axes.c[1]);
        M3::from_cols(u, v, u.cross(v))
    };
    let frame = match bone_dir {
        Some(u) => {
            let hint = if u.dot(axes.c[0]).abs() < 0.9 {
                axes.c[0]
            } else {
                axes.c[1]
            };
            let v = u.perpendicular(hint);
            let bone = M3::from_cols(u, v, u.cross(v));
            if box_volume(&all, &bone) <= 1.05 * box_volume(&all, &pca) {
                bone
            } else {
                pca
            }
        }
        None => pca,
    };
    let frame = if on_ground && ends_chain {
        level_if_close(&all, frame)
    } else {
        frame
    };
    let (u, v) = (frame.c[0], frame.c[1]);
    let r = ranges(&all, &frame);
    let ext = r.map(|(lo, hi)| (hi - lo).max(0.0));
    let mid = r.map(|(lo, hi)| 0.5 * (lo + hi));
    let centre = frame.mul_v(v3(mid[0], mid[1], mid[2]));
    let cross_max = ext[1].max(ext[2]);
    let cross_min = ext[1].min(ext[2]);
    let elongated = ext[0] >= 1.6 * cross_max;
    let round = cross_min >= 0.45 * cross_max;
    let flat_on_ground = on_ground && u.y.abs() < 0.7;
    if elongated && round && !flat_on_ground {
        let radius = clamp_half(0.25 * (ext[1] + ext[2]));
        let length = (ext[0]).clamp(2.0 * radius, 2.0 * MAX_HALF_M);
        // Local y along the long axis: columns (v, u, v × u).
        Fitted {
            centre,
            rot: M3::from_cols(v, u, v.cross(u)),
            shape: ShapeKind::Capsule { radius, length },
        }
    } else {
        Fitted {
            centre,
            rot: frame,
            shape: ShapeKind::Box {
                half: v3(
                    clamp_half(0.5 * ext[0]),
                    clamp_half(0.5 * ext[1]),
                    clamp_half(0.5 * ext[2]),
                ),
            },
        }
    }
}

/// Fits the root part: axis-aligned in the model frame, reaching its
/// children's joints.
pub fn fit_root(pts: &[V3], joints: &[V3]) -> Fitted {
    let mut all: Vec<V3> = Vec::with_capacity(pts.len() + joints.len());
    all.extend_from_slice(pts);
    all.extend_from_slice(joints);
    let r = ranges(&all, &M3::IDENTITY);
    let ext = r.map(|(lo, hi)| (hi - lo).max(0.0));
    let centre = v3(
        0.5 * (r[0].0 + r[0].1),
        0.5 * (r[1].0 + r[1].1),
        0.5 * (r[2].0 + r[2].1),
    );
    let cross_max = ext[0].max(ext[2]);
    let cross_min = ext[0].min(ext[2]);
    if ext[1] >= 1.6 * cross_max && cross_min >= 0.6 * cross_max {
        let radius = clamp_half(0.25 * (ext[0] + ext[2]));
        return Fitted {
            centre,
            rot: M3::IDENTITY,
            shape: ShapeKind::Capsule {
                radius,
                length: ext[1].clamp(2.0 * radius, 2.0 * MAX_HALF_M),
            },
        };
    }
    Fitted {
        centre,
        rot: M3::IDENTITY,
        shape: ShapeKind::Box {
            half: v3(
                clamp_half(0.5 * ext[0]),
                clamp_half(0.5 * ext[1]),
                clamp_half(0.5 * ext[2]),
            ),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Lowest point of a fitted box, m.
    fn lowest(f: &Fitted) -> f64 {
        match f.shape {
            ShapeKind::Box { half } => {
                let h = half.arr();
                f.centre.y - (0..3).map(|i| f.rot.c[i].y.abs() * h[i]).sum::<f64>()
            }
            ShapeKind::Capsule { .. } => f64::NAN,
        }
    }

    /// A paw: a slab 16 × 6 × 8 cm tilted 30° nose-down, its lowest vertex at y = 0.
    fn paw() -> (Vec<V3>, V3) {
        let (s, c) = (30f64.to_radians().sin(), 30f64.to_radians().cos());
        let mut pts = Vec::new();
        for &x in &[-0.08, 0.08] {
            for &y in &[-0.03, 0.03] {
                for &z in &[-0.04, 0.04] {
                    pts.push(v3(c * x + s * y, -s * x + c * y, z));
                }
            }
        }
        let low = pts.iter().map(|p| p.y).fold(f64::INFINITY, f64::min);
        let pts: Vec<V3> = pts.iter().map(|p| v3(p.x, p.y - low, p.z)).collect();
        (pts, v3(c, -s, 0.0))
    }

    #[test]
    fn a_slab_keeps_its_tight_tilted_box() {
        // A flat slab tilted 30°: its own box fits it closely, and a level
        // one would be far larger, so it stays.
        let (pts, along) = paw();
        let head = pts[0];
        let tilted = fit_part(&pts, &[head], Some(along), true, false);
        let foot = fit_part(&pts, &[head], Some(along), true, true);
        assert_eq!(foot, tilted, "{foot:?}\n{tilted:?}");
        assert!(
            box_volume(&pts, &foot.rot) * LEVEL_VOLUME_TOLERANCE < {
                let level = M3::from_cols(V3::X, V3::Y, V3::X.cross(V3::Y));
                box_volume(&pts, &level)
            }
        );
    }

    #[test]
    fn a_rounded_paw_no_longer_stands_on_a_corner() {
        // A paw whose vertices are a rounded blob: its bone-aligned box
        // pokes its corner below every vertex, the level one does not.
        let (_, along) = paw();
        let mut pts = Vec::new();
        for i in 0..24 {
            let a = f64::from(i) * std::f64::consts::TAU / 24.0;
            for &z in &[-0.03, 0.0, 0.03] {
                // An ellipse 10 × 4 cm in the bone's plane, tilted with it.
                let (x, y) = (0.1 * a.cos(), 0.04 * a.sin());
                pts.push(v3(along.x * x - along.y * y, along.y * x + along.x * y, z));
            }
        }
        let low = pts.iter().map(|p| p.y).fold(f64::INFINITY, f64::min);
        let head = pts[0];
        let tilted = fit_part(&pts, &[head], Some(along), true, false);
        let level = fit_part(&pts, &[head], Some(along), true, true);
        assert!(
            lowest(&tilted) < low - 0.005,
            "{} vs {low}",
            lowest(&tilted)
        );
        assert!(
            (lowest(&level) - low).abs() < 1e-9,
            "{} vs {low}",
            lowest(&level)
        );
        assert!(
            (level.rot.c[1].y - 1.0).abs() < 1e-12,
            "local y straight up"
        );
        assert!(level.volume() <= LEVEL_VOLUME_TOLERANCE * tilted.volume());
    }
}
