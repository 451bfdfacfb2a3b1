//! Conservative overlap tests between fitted shapes, and the rest-pose shrink loop.
//!
//! The creature loader refuses a rest pose in which two non-adjacent parts
//! touch (they would be blasted apart on the first step), and users of other
//! ragdoll generators report exactly that explosion. The tests here may
//! report an overlap that is not there (a capsule against a box is tested
//! as a segment against the box grown by the radius on every face) but never
//! miss one, and a margin covers the `f32` rounding of the simulation, so a
//! pose this module accepts always loads.

use crate::fit::{Fitted, ShapeKind};
use crate::math::V3;

/// Extra clearance (m) demanded between non-adjacent parts.
pub const MARGIN_M: f64 = 0.002;

enum Solid {
    Capsule {
        a: V3,
        b: V3,
        r: f64,
    },
    Box {
        c: V3,
        axes: [V3; 3],
        half: [f64; 3],
    },
}

fn solid(f: &Fitted) -> Solid {
    match f.shape {
        ShapeKind::Capsule { radius, length } => {
            let h = (0.5 * length - radius).max(0.0);
            let y = f.rot.c[1];
            Solid::Capsule {
                a: f.centre - y * h,
                b: f.centre + y * h,
                r: radius,
            }
        }
        ShapeKind::Box { half } => Solid::Box {
            c: f.centre,
            axes: f.rot.c,
            half: half.arr(),
        },
    }
}

/// Squared distance between segments `p1q1` and `p2q2` (closest points by clamping).
fn seg_seg_dist2(p1: V3, q1: V3, p2: V3, q2: V3) -> f64 {
    let d1 = q1 - p1;
    let d2 = q2 - p2;
    let r = p1 - p2;
    let a = d1.dot(d1);
    let e = d2.dot(d2);
    let f = d2.dot(r);
    let eps = 1e-18;
    let (s, t);
    if a <= eps && e <= eps {
        return r.dot(r);
    }
    if a <= eps {
        s = 0.0;
        t = (f / e).clamp(0.0, 1.0);
    } else {
        let c = d1.dot(r);
        if e <= eps {
            t = 0.0;
            s = (-c / a).clamp(0.0, 1.0);
        } else {
            let b = d1.dot(d2);
            let denom = a * e - b * b;
            let mut s0 = if denom > eps {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let mut t0 = (b * s0 + f) / e;
            if t0 < 0.0 {
                t0 = 0.0;
                s0 = (-c / a).clamp(0.0, 1.0);
            } else if t0 > 1.0 {
                t0 = 1.0;
                s0 = ((b - c) / a).clamp(0.0, 1.0);
            }
            s = s0;
            t = t0;
        }
    }
    let c1 = p1 + d1 * s;
    let c2 = p2 + d2 * t;
    let d = c1 - c2;
    d.dot(d)
}

/// Whether the segment `a b` meets the box grown by `r` (tested on the
/// box's face normals and the cross products with the segment direction).
fn seg_box(a: V3, b: V3, r: f64, c: V3, axes: &[V3; 3], half: &[f64; 3]) -> bool {
    let m = (a + b) * 0.5;
    let d = (b - a) * 0.5;
    let t = m - c;
    let mut tests: Vec<V3> = axes.to_vec();
    for ax in axes {
        if let Some(n) = d.cross(*ax).normalized() {
            tests.push(n);
        }
    }
    for l in tests {
        let box_r: f64 = (0..3).map(|i| half[i] * axes[i].dot(l).abs()).sum::<f64>() + r;
        let seg_r = d.dot(l).abs();
        if t.dot(l).abs() > box_r + seg_r {
            return false;
        }
    }
    true
}

fn box_box(
    c1: V3,
    a1: &[V3; 3],
    h1: &[f64; 3],
    c2: V3,
    a2: &[V3; 3],
    h2: &[f64; 3],
    margin: f64,
) -> bool {
    let t = c2 - c1;
    let mut tests: Vec<V3> = Vec::with_capacity(15);
    tests.extend_from_slice(a1);
    tests.extend_from_slice(a2);
    for x in a1 {
        for y in a2 {
            if let Some(n) = x.cross(*y).normalized() {
                tests.push(n);
            }
        }
    }
    for l in tests {
        let r1: f64 = (0..3).map(|i| h1[i] * a1[i].dot(l).abs()).sum();
        let r2: f64 = (0..3).map(|i| h2[i] * a2[i].dot(l).abs()).sum();
        if t.dot(l).abs() > r1 + r2 + margin {
            return false;
        }
    }
    true
}

/// Whether two fitted shapes may overlap (within [`MARGIN_M`]).
pub fn may_overlap(x: &Fitted, y: &Fitted) -> bool {
    // Cheap bounding-sphere rejection first.
    let d = (x.centre - y.centre).length();
    if d > x.bounding_radius() + y.bounding_radius() + MARGIN_M {
        return false;
    }
    match (solid(x), solid(y)) {
        (
            Solid::Capsule { a, b, r },
            Solid::Capsule {
                a: a2,
                b: b2,
                r: r2,
            },
        ) => {
            let s = r + r2 + MARGIN_M;
            seg_seg_dist2(a, b, a2, b2) < s * s
        }
        (Solid::Capsule { a, b, r }, Solid::Box { c, axes, half })
        | (Solid::Box { c, axes, half }, Solid::Capsule { a, b, r }) => {
            seg_box(a, b, r + MARGIN_M, c, &axes, &half)
        }
        (
            Solid::Box { c, axes, half },
            Solid::Box {
                c: c2,
                axes: a2,
                half: h2,
            },
        ) => box_box(c, &axes, &half, c2, &a2, &h2, MARGIN_M),
    }
}

/// Non-adjacent pairs `(a, b)` (a < b) that may overlap; `adjacent(a, b)`
/// says whether a joint connects them.
pub fn overlapping_pairs(
    shapes: &[Fitted],
    adjacent: &dyn Fn(usize, usize) -> bool,
) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for b in 1..shapes.len() {
        for a in 0..b {
            if !adjacent(a, b) && may_overlap(&shapes[a], &shapes[b]) {
                out.push((a, b));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{v3, M3};

    fn cap(c: V3, r: f64, l: f64) -> Fitted {
        Fitted {
            centre: c,
            rot: M3::IDENTITY,
            shape: ShapeKind::Capsule {
                radius: r,
                length: l,
            },
        }
    }
    fn bx(c: V3, h: f64) -> Fitted {
        Fitted {
            centre: c,
            rot: M3::IDENTITY,
            shape: ShapeKind::Box { half: v3(h, h, h) },
        }
    }

    #[test]
    fn capsules_and_boxes() {
        assert!(may_overlap(
            &cap(V3::ZERO, 0.1, 1.0),
            &cap(v3(0.15, 0.0, 0.0), 0.1, 1.0)
        ));
        assert!(!may_overlap(
            &cap(V3::ZERO, 0.1, 1.0),
            &cap(v3(0.25, 0.0, 0.0), 0.1, 1.0)
        ));
        assert!(may_overlap(&bx(V3::ZERO, 0.5), &bx(v3(0.9, 0.9, 0.0), 0.5)));
        assert!(!may_overlap(
            &bx(V3::ZERO, 0.5),
            &bx(v3(1.1, 0.0, 0.0), 0.5)
        ));
        assert!(may_overlap(
            &bx(V3::ZERO, 0.5),
            &cap(v3(0.55, 0.0, 0.0), 0.1, 0.5)
        ));
        assert!(!may_overlap(
            &bx(V3::ZERO, 0.5),
            &cap(v3(0.7, 0.0, 0.0), 0.1, 0.5)
        ));
    }
}
