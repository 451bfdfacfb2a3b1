//! Small `f64` linear algebra: vectors, 3×3 rotations, affine 4×4 transforms.
//!
//! The importer works in `f64` (file values are `f32`; fitting and Euler
//! decomposition lose nothing that way) and owns these few types so the crate
//! has no maths dependency and every transcendental goes through `libm`
//! (identical bits native and WASM, the project's determinism rule).

use core::ops::{Add, Mul, Neg, Sub};

/// A 3-vector.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct V3 {
    /// x component.
    pub x: f64,
    /// y component.
    pub y: f64,
    /// z component.
    pub z: f64,
}

/// Shorthand constructor.
pub const fn v3(x: f64, y: f64, z: f64) -> V3 {
    V3 { x, y, z }
}

impl V3 {
    /// The zero vector.
    pub const ZERO: V3 = v3(0.0, 0.0, 0.0);
    /// Unit x.
    pub const X: V3 = v3(1.0, 0.0, 0.0);
    /// Unit y.
    pub const Y: V3 = v3(0.0, 1.0, 0.0);
    /// Unit z.
    pub const Z: V3 = v3(0.0, 0.0, 1.0);

    /// Dot product.
    pub fn dot(self, o: V3) -> f64 {
        self.x * o.x + self.y * o.y + self.z * o.z
    }
    /// Cross product.
    pub fn cross(self, o: V3) -> V3 {
        v3(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )
    }
    /// Euclidean length.
    pub fn length(self) -> f64 {
        self.dot(self).sqrt()
    }
    /// Unit vector, or `None` for a (near) zero vector.
    pub fn normalized(self) -> Option<V3> {
        let l = self.length();
        if l.is_finite() && l > 1e-12 {
            Some(self * (1.0 / l))
        } else {
            None
        }
    }
    /// Component `i` (0 = x).
    pub fn get(self, i: usize) -> f64 {
        match i {
            0 => self.x,
            1 => self.y,
            _ => self.z,
        }
    }
    /// Component-wise minimum.
    pub fn min(self, o: V3) -> V3 {
        v3(self.x.min(o.x), self.y.min(o.y), self.z.min(o.z))
    }
    /// Component-wise maximum.
    pub fn max(self, o: V3) -> V3 {
        v3(self.x.max(o.x), self.y.max(o.y), self.z.max(o.z))
    }
    /// Whether every component is finite.
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }
    /// As an array.
    pub fn arr(self) -> [f64; 3] {
        [self.x, self.y, self.z]
    }
    /// A unit vector perpendicular to `self` (which must be unit length),
    /// preferring the part of `hint` perpendicular to it.
    pub fn perpendicular(self, hint: V3) -> V3 {
        let p = hint - self * self.dot(hint);
        if let Some(p) = p.normalized().filter(|_| p.length() > 0.1 * hint.length()) {
            return p;
        }
        let other = if self.x.abs() < 0.8 { V3::X } else { V3::Y };
        (other - self * self.dot(other))
            .normalized()
            .unwrap_or(V3::Z)
    }
}

impl Add for V3 {
    type Output = V3;
    fn add(self, o: V3) -> V3 {
        v3(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}
impl Sub for V3 {
    type Output = V3;
    fn sub(self, o: V3) -> V3 {
        v3(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}
impl Mul<f64> for V3 {
    type Output = V3;
    fn mul(self, s: f64) -> V3 {
        v3(self.x * s, self.y * s, self.z * s)
    }
}
impl Neg for V3 {
    type Output = V3;
    fn neg(self) -> V3 {
        v3(-self.x, -self.y, -self.z)
    }
}

/// A 3×3 matrix stored as columns; as a rotation its columns are the local
/// x, y, z axes expressed in the outer frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct M3 {
    /// Columns.
    pub c: [V3; 3],
}

impl M3 {
    /// The identity.
    pub const IDENTITY: M3 = M3 {
        c: [V3::X, V3::Y, V3::Z],
    };
    /// From three columns.
    pub fn from_cols(x: V3, y: V3, z: V3) -> M3 {
        M3 { c: [x, y, z] }
    }
    /// Element at row `r`, column `c`.
    pub fn at(&self, r: usize, c: usize) -> f64 {
        self.c[c].get(r)
    }
    /// Transpose (the inverse of a rotation).
    pub fn transpose(&self) -> M3 {
        M3::from_cols(
            v3(self.c[0].x, self.c[1].x, self.c[2].x),
            v3(self.c[0].y, self.c[1].y, self.c[2].y),
            v3(self.c[0].z, self.c[1].z, self.c[2].z),
        )
    }
    /// Matrix × vector.
    pub fn mul_v(&self, v: V3) -> V3 {
        self.c[0] * v.x + self.c[1] * v.y + self.c[2] * v.z
    }
    /// Matrix × matrix.
    pub fn mul_m(&self, o: &M3) -> M3 {
        M3::from_cols(self.mul_v(o.c[0]), self.mul_v(o.c[1]), self.mul_v(o.c[2]))
    }
    /// A rotation of `angle` radians about unit `axis`.
    pub fn axis_angle(axis: V3, angle: f64) -> M3 {
        let (s, c) = (libm::sin(angle), libm::cos(angle));
        let t = 1.0 - c;
        let (x, y, z) = (axis.x, axis.y, axis.z);
        M3::from_cols(
            v3(t * x * x + c, t * x * y + s * z, t * x * z - s * y),
            v3(t * x * y - s * z, t * y * y + c, t * y * z + s * x),
            v3(t * x * z + s * y, t * y * z - s * x, t * z * z + c),
        )
    }
    /// Euler angles in degrees of the file convention (`R = Rz·Ry·Rx`, fixed
    /// axes x then y then z), the inverse of the sim's `euler_deg`.
    pub fn to_euler_xyz_deg(&self) -> [f64; 3] {
        let r20 = self.at(2, 0).clamp(-1.0, 1.0);
        let beta = -libm::asin(r20);
        let (alpha, gamma) = if r20.abs() < 0.999_999 {
            (
                libm::atan2(self.at(2, 1), self.at(2, 2)),
                libm::atan2(self.at(1, 0), self.at(0, 0)),
            )
        } else {
            (libm::atan2(-self.at(1, 2), self.at(1, 1)), 0.0)
        };
        let d = 180.0 / core::f64::consts::PI;
        [alpha * d, beta * d, gamma * d]
    }
    /// The rotation as a unit quaternion `[x, y, z, w]` (w ≥ 0).
    pub fn to_quat(&self) -> [f64; 4] {
        let m = |r, c| self.at(r, c);
        let tr = m(0, 0) + m(1, 1) + m(2, 2);
        let q = if tr > 0.0 {
            let s = (tr + 1.0).sqrt() * 2.0;
            [
                (m(2, 1) - m(1, 2)) / s,
                (m(0, 2) - m(2, 0)) / s,
                (m(1, 0) - m(0, 1)) / s,
                0.25 * s,
            ]
        } else if m(0, 0) > m(1, 1) && m(0, 0) > m(2, 2) {
            let s = (1.0 + m(0, 0) - m(1, 1) - m(2, 2)).max(1e-30).sqrt() * 2.0;
            [
                0.25 * s,
                (m(0, 1) + m(1, 0)) / s,
                (m(0, 2) + m(2, 0)) / s,
                (m(2, 1) - m(1, 2)) / s,
            ]
        } else if m(1, 1) > m(2, 2) {
            let s = (1.0 + m(1, 1) - m(0, 0) - m(2, 2)).max(1e-30).sqrt() * 2.0;
            [
                (m(0, 1) + m(1, 0)) / s,
                0.25 * s,
                (m(1, 2) + m(2, 1)) / s,
                (m(0, 2) - m(2, 0)) / s,
            ]
        } else {
            let s = (1.0 + m(2, 2) - m(0, 0) - m(1, 1)).max(1e-30).sqrt() * 2.0;
            [
                (m(0, 2) + m(2, 0)) / s,
                (m(1, 2) + m(2, 1)) / s,
                0.25 * s,
                (m(1, 0) - m(0, 1)) / s,
            ]
        };
        let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
        let sign = if q[3] < 0.0 { -1.0 } else { 1.0 };
        q.map(|v| sign * v / n)
    }
    /// The nearest rotation to `self` (columns re-orthonormalised, right-handed),
    /// or `None` when the columns are degenerate.
    pub fn orthonormalized(&self) -> Option<M3> {
        let x = self.c[0].normalized()?;
        let y = (self.c[1] - x * x.dot(self.c[1])).normalized()?;
        let z = x.cross(y);
        Some(M3::from_cols(x, y, z))
    }
}

/// An affine transform `p ↦ m·p + t` (glTF node transforms: rotation, scale, shear).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Affine {
    /// Linear part (columns).
    pub m: M3,
    /// Translation.
    pub t: V3,
}

impl Affine {
    /// The identity.
    pub const IDENTITY: Affine = Affine {
        m: M3::IDENTITY,
        t: V3::ZERO,
    };
    /// From a column-major 4×4 matrix (glTF `matrix`); the last row is ignored.
    pub fn from_cols16(a: &[f32; 16]) -> Affine {
        let f = |i: usize| a[i] as f64;
        Affine {
            m: M3::from_cols(
                v3(f(0), f(1), f(2)),
                v3(f(4), f(5), f(6)),
                v3(f(8), f(9), f(10)),
            ),
            t: v3(f(12), f(13), f(14)),
        }
    }
    /// From translation, unit quaternion `[x, y, z, w]` and scale.
    pub fn from_trs(t: [f32; 3], q: [f32; 4], s: [f32; 3]) -> Affine {
        let [x, y, z, w] = q.map(|v| v as f64);
        let n = (x * x + y * y + z * z + w * w).sqrt();
        let (x, y, z, w) = if n > 1e-12 {
            (x / n, y / n, z / n, w / n)
        } else {
            (0.0, 0.0, 0.0, 1.0)
        };
        let r = M3::from_cols(
            v3(
                1.0 - 2.0 * (y * y + z * z),
                2.0 * (x * y + z * w),
                2.0 * (x * z - y * w),
            ),
            v3(
                2.0 * (x * y - z * w),
                1.0 - 2.0 * (x * x + z * z),
                2.0 * (y * z + x * w),
            ),
            v3(
                2.0 * (x * z + y * w),
                2.0 * (y * z - x * w),
                1.0 - 2.0 * (x * x + y * y),
            ),
        );
        let m = M3::from_cols(
            r.c[0] * s[0] as f64,
            r.c[1] * s[1] as f64,
            r.c[2] * s[2] as f64,
        );
        Affine {
            m,
            t: v3(t[0] as f64, t[1] as f64, t[2] as f64),
        }
    }
    /// `self ∘ o` (apply `o` first).
    pub fn mul(&self, o: &Affine) -> Affine {
        Affine {
            m: self.m.mul_m(&o.m),
            t: self.m.mul_v(o.t) + self.t,
        }
    }
    /// Transforms a point.
    pub fn point(&self, p: V3) -> V3 {
        self.m.mul_v(p) + self.t
    }
    /// Whether every entry is finite.
    pub fn is_finite(&self) -> bool {
        self.m.c.iter().all(|c| c.is_finite()) && self.t.is_finite()
    }
    /// Determinant of the linear part.
    pub fn det(&self) -> f64 {
        self.m.c[0].dot(self.m.c[1].cross(self.m.c[2]))
    }
}

/// Eigen decomposition of a symmetric 3×3 matrix by cyclic Jacobi rotations:
/// eigenvalues in decreasing order and their unit eigenvectors (a
/// right-handed frame). Deterministic, no allocation.
pub fn symmetric_eigen(a: [[f64; 3]; 3]) -> ([f64; 3], M3) {
    let mut a = a;
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _sweep in 0..32 {
        let off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        let diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
        if off <= 1e-24 * diag.max(1e-300) {
            break;
        }
        for (p, q) in [(0usize, 1usize), (0, 2), (1, 2)] {
            if a[p][q].abs() < 1e-300 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            for row in a.iter_mut() {
                let akp = row[p];
                let akq = row[q];
                row[p] = c * akp - s * akq;
                row[q] = s * akp + c * akq;
            }
            let (rp, rq) = (a[p], a[q]);
            a[p] = core::array::from_fn(|k| c * rp[k] - s * rq[k]);
            a[q] = core::array::from_fn(|k| s * rp[k] + c * rq[k]);
            for row in v.iter_mut() {
                let vp = row[p];
                let vq = row[q];
                row[p] = c * vp - s * vq;
                row[q] = s * vp + c * vq;
            }
        }
    }
    let mut idx = [0usize, 1, 2];
    idx.sort_by(|&i, &j| {
        a[j][j]
            .partial_cmp(&a[i][i])
            .unwrap_or(core::cmp::Ordering::Equal)
    });
    let col = |i: usize| v3(v[0][i], v[1][i], v[2][i]);
    let e0 = col(idx[0]);
    let e1 = col(idx[1]);
    let e2 = e0.cross(e1);
    (
        [a[idx[0]][idx[0]], a[idx[1]][idx[1]], a[idx[2]][idx[2]]],
        M3::from_cols(e0, e1, e2),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euler_round_trip() {
        let r = M3::axis_angle(V3::Z, 0.7)
            .mul_m(&M3::axis_angle(V3::Y, -0.4))
            .mul_m(&M3::axis_angle(V3::X, 1.1));
        let e = r.to_euler_xyz_deg();
        let d = core::f64::consts::PI / 180.0;
        assert!((e[0] * d - 1.1).abs() < 1e-9 && (e[1] * d + 0.4).abs() < 1e-9);
        assert!((e[2] * d - 0.7).abs() < 1e-9, "{e:?}");
    }

    #[test]
    fn eigen_of_diagonal_sorted() {
        let (val, vec) = symmetric_eigen([[1.0, 0.0, 0.0], [0.0, 5.0, 0.0], [0.0, 0.0, 3.0]]);
        assert_eq!(val, [5.0, 3.0, 1.0]);
        assert!((vec.c[0].y.abs() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn trs_matches_axis_angle() {
        let h = libm::sin(0.25);
        let a = Affine::from_trs(
            [0.0; 3],
            [0.0, h as f32, 0.0, libm::cos(0.25) as f32],
            [1.0; 3],
        );
        let b = M3::axis_angle(V3::Y, 0.5);
        for i in 0..3 {
            assert!((a.m.c[i] - b.c[i]).length() < 1e-6);
        }
    }
}

#[cfg(test)]
mod eigen_tests {
    use super::*;

    #[test]
    fn eigen_recovers_rotated_spread() {
        let r = M3::axis_angle(v3(1.0, 2.0, 3.0).normalized().unwrap_or(V3::X), 0.9);
        let d = [9.0, 4.0, 1.0];
        // A = R · diag(d) · Rᵀ
        let mut a = [[0.0; 3]; 3];
        for (i, row) in a.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x = (0..3).map(|k| r.at(i, k) * d[k] * r.at(j, k)).sum();
            }
        }
        let (val, vec) = symmetric_eigen(a);
        for k in 0..3 {
            assert!((val[k] - d[k]).abs() < 1e-9, "{val:?}");
            assert!(vec.c[k].dot(r.c[k]).abs() > 1.0 - 1e-9);
        }
    }
}
