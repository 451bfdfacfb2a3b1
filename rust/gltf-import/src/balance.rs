//! Standing balance of the rest pose: the body's centre of mass over its feet.
//!
//! Densities are uniform at first, so a part's mass follows the volume of
//! the box or capsule fitted to its vertices. On stylised models (a cartoon
//! dog's head owns its neck and chest; a dragon's wings) that puts the
//! centre of mass beyond the feet, and the creature tips over at rest before
//! any network acts: no template can be learned on it (docs/tasks.md, "Why
//! the walk does not come on the dog"). Game ragdolls are tuned the same way
//! (Unity's wizard gives the head 1.0 against the pelvis's 2.5): the masses
//! are not what an animator sees; the balance is. So the parts off the legs
//! on the heavy side are made lighter, all by one factor, until the centre of
//! mass lies over the middle of the feet. The legs themselves and the root
//! keep their density: they carry the body.

use crate::math::V3;

/// The centre of mass is kept this share of the feet's forward span away
/// from either end of it (0.25: within the middle half).
pub const BALANCE_MARGIN: f64 = 0.25;
/// The span the centre of mass is kept in is at least this share of the
/// model's size on either side of the feet's middle: two feet side by side
/// span nothing forward, and a figure standing upright a few centimetres off
/// it is balanced.
pub const MIN_BALANCE_HALF_WIDTH: f64 = 0.05;
/// The lowest factor a part's density is multiplied by for balance.
pub const MIN_BALANCE_FACTOR: f64 = 0.2;

/// What [`balance_over_feet`] changed.
#[derive(Debug, Clone, PartialEq)]
pub struct Balance {
    /// The parts made lighter.
    pub lightened: Vec<usize>,
    /// The factor their density was multiplied by.
    pub factor: f64,
    /// Forward position (m, model frame) of the centre of mass before and after.
    pub com_x: [f64; 2],
    /// The forward span (m) the centre of mass was brought into.
    pub target: [f64; 2],
}

fn com_x(centres: &[V3], vol: &[f64], density: &[f64]) -> f64 {
    let (mut m, mut mx) = (0.0, 0.0);
    for ((c, v), d) in centres.iter().zip(vol).zip(density) {
        m += v * d;
        mx += v * d * c.x;
    }
    if m > 0.0 {
        mx / m
    } else {
        0.0
    }
}

/// Brings the centre of mass over the feet by lightening parts off the legs.
///
/// `centres` and `vol` are the parts' centres (model frame: x forward, y up)
/// and volumes; `density` is changed in place. `on_legs[k]` marks parts that
/// keep their density (the root, the parts touching the ground and every
/// part between them and the root). `feet_x` is the forward span of the
/// feet (the centres of the parts on the ground); `size_m` the model's size.
/// Returns `None` when nothing changed:
/// the centre of mass already lies over the middle of the feet, or no part
/// on the heavy side is off the legs.
pub fn balance_over_feet(
    centres: &[V3],
    vol: &[f64],
    density: &mut [f64],
    on_legs: &[bool],
    feet_x: [f64; 2],
    size_m: f64,
) -> Option<Balance> {
    let [a, b] = feet_x;
    if !(a.is_finite() && b.is_finite() && size_m.is_finite()) || b < a {
        return None;
    }
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    let half = (half * (1.0 - 2.0 * BALANCE_MARGIN)).max(MIN_BALANCE_HALF_WIDTH * size_m);
    let target = [mid - half, mid + half];
    let before = com_x(centres, vol, density);
    let (goal, ahead) = if before > target[1] {
        (target[1], true)
    } else if before < target[0] {
        (target[0], false)
    } else {
        return None;
    };
    // The parts off the legs beyond the centre of mass on the heavy side:
    // lighter, they move it back towards the feet.
    let lightened: Vec<usize> = (0..centres.len())
        .filter(|&k| !on_legs[k] && (centres[k].x > before) == ahead)
        .collect();
    if lightened.is_empty() {
        return None;
    }
    let base: Vec<f64> = density.to_vec();
    let apply = |density: &mut [f64], f: f64| {
        for &k in &lightened {
            density[k] = base[k] * f;
        }
    };
    // The centre of mass moves monotonically with the factor: bisect for the
    // largest factor that reaches the goal (or the floor, if none does).
    let reaches = |density: &[f64]| {
        (com_x(centres, vol, density) - goal) * if ahead { 1.0 } else { -1.0 } <= 0.0
    };
    let (mut lo, mut hi) = (MIN_BALANCE_FACTOR, 1.0);
    apply(density, lo);
    if reaches(density) {
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            apply(density, mid);
            if reaches(density) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        apply(density, lo);
    }
    Some(Balance {
        lightened,
        factor: lo,
        com_x: [before, com_x(centres, vol, density)],
        target,
    })
}

#[cfg(test)]
#[allow(clippy::expect_used)]
mod tests {
    use super::*;
    use crate::math::v3;

    // A body on two feet (x -0.1 and 0.1) with a heavy head ahead at x 0.4.
    fn dog() -> (Vec<V3>, Vec<f64>, Vec<f64>, Vec<bool>) {
        let centres = vec![
            v3(0.0, 0.3, 0.0),
            v3(-0.1, 0.05, 0.0),
            v3(0.1, 0.05, 0.0),
            v3(0.4, 0.4, 0.0),
        ];
        let vol = vec![0.01, 0.001, 0.001, 0.005];
        let density = vec![1000.0; 4];
        let on_legs = vec![true, true, true, false];
        (centres, vol, density, on_legs)
    }

    #[test]
    fn a_heavy_head_is_made_lighter_until_the_centre_of_mass_is_over_the_feet() {
        let (c, v, mut d, legs) = dog();
        let b = balance_over_feet(&c, &v, &mut d, &legs, [-0.12, 0.12], 0.5).expect("changed");
        assert_eq!(b.lightened, vec![3]);
        assert!(b.com_x[0] > 0.1, "{b:?}");
        assert!((b.com_x[1] - b.target[1]).abs() < 1e-6, "{b:?}");
        assert!(b.factor > MIN_BALANCE_FACTOR && b.factor < 1.0);
        assert_eq!(
            &d[..3],
            &[1000.0; 3],
            "the legs and root keep their density"
        );
        assert!((d[3] - 1000.0 * b.factor).abs() < 1e-9);
    }

    #[test]
    fn a_balanced_body_is_left_alone() {
        let (c, v, mut d, legs) = dog();
        d[3] = 10.0;
        assert_eq!(
            balance_over_feet(&c, &v, &mut d, &legs, [-0.12, 0.12], 0.5),
            None
        );
        assert_eq!(d[3], 10.0);
    }

    #[test]
    fn feet_side_by_side_balance_within_a_share_of_the_size() {
        let (mut c, v, mut d, legs) = dog();
        c[1].x = 0.0;
        c[2].x = 0.0;
        c[3].x = 0.1;
        let near = balance_over_feet(&c, &v, &mut d, &legs, [0.0, 0.0], 1.0);
        assert_eq!(near, None, "within 5 % of a 1 m body over the feet");
        let b = balance_over_feet(&c, &v, &mut d, &legs, [0.0, 0.0], 0.2).expect("changed");
        assert!((b.com_x[1] - 0.01).abs() < 1e-6, "{b:?}");
    }

    #[test]
    fn the_factor_stops_at_its_floor() {
        let (c, mut v, mut d, legs) = dog();
        v[3] = 10.0; // a head no factor above the floor can balance
        let b = balance_over_feet(&c, &v, &mut d, &legs, [-0.12, 0.12], 0.5).expect("changed");
        assert_eq!(b.factor, MIN_BALANCE_FACTOR);
        assert!(b.com_x[1] > b.target[1] && b.com_x[1] < b.com_x[0]);
    }

    #[test]
    fn nothing_off_the_legs_on_the_heavy_side_means_no_change() {
        let (c, v, mut d, _) = dog();
        assert_eq!(
            balance_over_feet(&c, &v, &mut d, &[true; 4], [-0.12, 0.12], 0.5),
            None
        );
        assert_eq!(
            balance_over_feet(&c, &v, &mut d, &[false; 4], [f64::NAN, 0.1], 0.5),
            None
        );
    }
}
