//! Rotation helpers with explicit, portable trigonometry.
//!
//! Every transcendental call here goes through `libm` so native and WASM builds
//! produce the same bits (see the determinism rule in docs/architecture.md).
//! The joint-angle convention matches Rapier's angular motors and limits: an
//! angle about joint axis `i` is `2·asin(q_i)` of the joint's relative rotation
//! quaternion `q` (taken with `w ≥ 0`). For a rotation about one axis this is
//! the ordinary angle; [`rotation_from_joint_angles`] is its exact inverse.

use rapier3d::math::{Rotation, Vector};

/// Degrees to radians, as `f64` so file values keep their precision until the
/// single conversion to the simulation's `f32`.
pub fn deg_to_rad(deg: f64) -> f64 {
    deg * (core::f64::consts::PI / 180.0)
}

/// A rotation of `angle_rad` about the unit vector `axis`.
pub fn axis_angle(axis: Vector, angle_rad: f32) -> Rotation {
    let half = 0.5 * angle_rad;
    let s = libm::sinf(half);
    let c = libm::cosf(half);
    Rotation::from_xyzw(axis.x * s, axis.y * s, axis.z * s, c)
}

/// The rotation of Euler angles in degrees applied about the fixed x, then y,
/// then z axes (`R = Rz · Ry · Rx`): the convention of every `*_rotation_deg`
/// field in the file formats.
pub fn euler_deg(xyz_deg: [f64; 3]) -> Rotation {
    let rx = axis_angle(Vector::X, deg_to_rad(xyz_deg[0]) as f32);
    let ry = axis_angle(Vector::Y, deg_to_rad(xyz_deg[1]) as f32);
    let rz = axis_angle(Vector::Z, deg_to_rad(xyz_deg[2]) as f32);
    (rz * ry * rx).normalize()
}

/// The three joint angles (radians) of a relative rotation, in Rapier's motor
/// and limit convention (`2·asin(q_i)` with `w ≥ 0`), each in `[-π, π]`.
pub fn joint_angles(relative: Rotation) -> [f32; 3] {
    let q = if relative.w < 0.0 {
        -relative
    } else {
        relative
    };
    let angle = |v: f32| 2.0 * libm::asinf(v.clamp(-1.0, 1.0));
    [angle(q.x), angle(q.y), angle(q.z)]
}

/// Whether three joint angles (radians) are reachable together by one
/// rotation in the [`joint_angles`] convention: `Σ sin²(aᵢ/2) ≤ 1`.
pub fn joint_angles_feasible(angles_rad: [f64; 3]) -> bool {
    let s: f64 = angles_rad
        .iter()
        .map(|a| {
            let h = libm::sin(0.5 * a);
            h * h
        })
        .sum();
    s <= 1.0
}

/// The rotation whose [`joint_angles`] are `angles_rad`. Requires
/// [`joint_angles_feasible`]; an infeasible triple is scaled onto the unit
/// sphere instead of producing NaN.
pub fn rotation_from_joint_angles(angles_rad: [f32; 3]) -> Rotation {
    let s = angles_rad.map(|a| libm::sinf(0.5 * a));
    let sum = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
    if sum > 1.0 {
        let k = 1.0 / sum.sqrt();
        return Rotation::from_xyzw(s[0] * k, s[1] * k, s[2] * k, 0.0);
    }
    Rotation::from_xyzw(s[0], s[1], s[2], (1.0 - sum).sqrt())
}

/// An orthonormal joint basis from a primary axis and an optional secondary
/// hint, as a rotation whose x column is `axis` and y column the part of
/// `secondary` perpendicular to it. Without a hint the y column is the
/// deterministic choice of the part of +Y (or +Z when `axis` is nearly
/// vertical) perpendicular to `axis`. Returns `None` for a zero axis or a
/// secondary (nearly) parallel to it.
pub fn basis_from_axes(axis: Vector, secondary: Option<Vector>) -> Option<Rotation> {
    let x = axis.try_normalize()?;
    let hint = match secondary {
        Some(s) => s,
        None if x.y.abs() < 0.9 => Vector::Y,
        None => Vector::Z,
    };
    let y = hint - x * x.dot(hint);
    let hint_len = hint.length();
    if hint_len <= 0.0 || y.length() < 0.05 * hint_len {
        return None;
    }
    let y = y.normalize();
    let z = x.cross(y);
    let m = rapier3d::math::Matrix::from_cols(x, y, z);
    Some(Rotation::from_mat3(&m).normalize())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn joint_angles_invert_rotation_from_joint_angles() {
        let a = [0.3_f32, -0.7, 1.1];
        let back = joint_angles(rotation_from_joint_angles(a));
        for i in 0..3 {
            assert!((back[i] - a[i]).abs() < 1e-5, "{back:?} vs {a:?}");
        }
    }

    #[test]
    fn single_axis_angle_is_the_ordinary_angle() {
        let r = axis_angle(Vector::Y, 0.8);
        let a = joint_angles(r);
        assert!((a[1] - 0.8).abs() < 1e-6 && a[0].abs() < 1e-7 && a[2].abs() < 1e-7);
        // Same rotation with the opposite quaternion sign reads the same.
        let b = joint_angles(-r);
        assert_eq!(a, b);
    }

    #[test]
    fn basis_has_axis_as_x_column() {
        let r = basis_from_axes(Vector::new(0.0, 0.0, 2.0), Some(Vector::new(1.0, 1.0, 0.0)))
            .expect("valid axes");
        let x = r * Vector::X;
        let y = r * Vector::Y;
        assert!((x - Vector::Z).length() < 1e-6);
        assert!((y - Vector::new(1.0, 1.0, 0.0).normalize()).length() < 1e-6);
        assert!(basis_from_axes(Vector::ZERO, None).is_none());
        assert!(basis_from_axes(Vector::X, Some(Vector::X * 3.0)).is_none());
    }

    #[test]
    fn euler_applies_x_then_y_then_z() {
        // 90° about x then 90° about z: local +y goes to +z (x step), then stays +z.
        let r = euler_deg([90.0, 0.0, 90.0]);
        let v = r * Vector::Y;
        assert!((v - Vector::Z).length() < 1e-6, "{v:?}");
        // local +x stays +x under the x step, then goes to +y.
        let w = r * Vector::X;
        assert!((w - Vector::Y).length() < 1e-6, "{w:?}");
    }
}
