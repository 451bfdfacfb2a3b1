//! What part of an episode a clip holds, and where its travel goes: a
//! *loop* cut from the steady part of a periodic gait so that its last
//! frame flows into its first, and *in place* (the root's horizontal travel
//! left out, the Unity/Unreal convention for root motion an engine drives).
//! Both work on the recording (frames × parts × 7 floats, world space, y
//! up) before either writer samples it, so the shapes clip and the clip on
//! the original rig cut the same frames.
//!
//! The loop: every start `i` from the end of the episode's first quarter
//! (a champion settles there; a stand starts lying down) and every period
//! `P` from [`MIN_PERIOD_S`] to [`MAX_PERIOD_S`] are scored by their
//! *closure*, how far frame `i + P` is from frame `i` relative to the root
//! part: every other part's position and rotation in the root's frame, and
//! the root's height and tilt (its turn less any turn about the vertical:
//! its heading and horizontal travel are what a loop may carry on). The cut with the smallest closure (in units of the
//! targets, 1° and 1 cm) wins, among cuts whose pose leaves its start by
//! more than [`MIN_SWING`] such units on the way (a still pose matches
//! itself at any period; it is chosen only when nothing moves). Frames
//! `i..=i + P` are written, so a player looping the clip goes from the last
//! key to the first.
//!
//! A physics gait is never exactly periodic, so the cut's closure is then
//! *blended out* ([`close_loop`]): frame `k` of `P` moves by `k / P` of the
//! way from the last pose to the first (every part relative to the root,
//! and the root's height and tilt), so the last frame is the first pose and
//! the loop is seamless; relative to the root no part moves by more than
//! the closure (which the export note states), and the root tilts by at
//! most the closure's angle.

use super::keyframes::{dot4, slerp, ExportError, POSE_FLOATS};
use super::rig_pose::{quat_conj, quat_mul, quat_rotate};
use crate::files::CreatureDef;
use gltf_import::math::{v3, V3};

/// Shortest period a loop may have (s): a footfall cycle is longer.
pub const MIN_PERIOD_S: f64 = 0.3;
/// Longest period searched (s).
pub const MAX_PERIOD_S: f64 = 4.0;
/// Closure targets: 1° and 1 cm relative to the root.
pub const CLOSURE_DEG: f64 = 1.0;
/// See [`CLOSURE_DEG`].
pub const CLOSURE_M: f64 = 0.01;
/// How far (in closure units) a cycle's pose must leave its start to count as motion.
const MIN_SWING: f64 = 3.0;

/// A loop found in a recording.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopCut {
    /// First frame of the loop.
    pub start: usize,
    /// Frames per cycle: the clip holds `start..=start + period`.
    pub period: usize,
    /// Largest rotation closure of a part relative to the root (degrees; the root's tilt included).
    pub closure_deg: f64,
    /// Largest position closure of a part relative to the root (m; the root's height included).
    pub closure_m: f64,
}

impl LoopCut {
    /// Whether the loop closes within the targets ([`CLOSURE_DEG`], [`CLOSURE_M`]).
    pub fn closes(&self) -> bool {
        self.closure_deg <= CLOSURE_DEG && self.closure_m <= CLOSURE_M
    }
}

struct Pose {
    p: V3,
    q: [f64; 4],
}

fn pose(poses: &[f32], parts: usize, frame: usize, part: usize) -> Pose {
    let o = (frame * parts + part) * POSE_FLOATS;
    let f = |k: usize| f64::from(poses[o + k]);
    let q = [f(3), f(4), f(5), f(6)];
    let n = dot4(&q, &q).sqrt().max(1e-12);
    Pose {
        p: v3(f(0), f(1), f(2)),
        q: q.map(|c| c / n),
    }
}

fn angle(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    2.0 * libm::acos(dot4(a, b).abs().min(1.0))
}

/// Closure between frames `a` and `b`: (degrees, metres), relative to `root`.
pub fn closure(poses: &[f32], parts: usize, root: usize, a: usize, b: usize) -> (f64, f64) {
    let (ra, rb) = (pose(poses, parts, a, root), pose(poses, parts, b, root));
    // The root's tilt: its turn from a to b less any turn about the vertical.
    let up = v3(0.0, 1.0, 0.0);
    let turned = quat_rotate(&quat_mul(&rb.q, &quat_conj(&ra.q)), up);
    let mut deg = libm::acos(turned.dot(up).clamp(-1.0, 1.0)).to_degrees();
    let mut m = (ra.p.y - rb.p.y).abs();
    let (ia, ib) = (quat_conj(&ra.q), quat_conj(&rb.q));
    for part in (0..parts).filter(|&k| k != root) {
        let (pa, pb) = (pose(poses, parts, a, part), pose(poses, parts, b, part));
        let la = quat_rotate(&ia, pa.p - ra.p);
        let lb = quat_rotate(&ib, pb.p - rb.p);
        m = m.max((la - lb).length());
        let qa = quat_mul(&ia, &pa.q);
        let qb = quat_mul(&ib, &pb.q);
        deg = deg.max(angle(&qa, &qb).to_degrees());
    }
    (deg, m)
}

fn cost((deg, m): (f64, f64)) -> f64 {
    (deg / CLOSURE_DEG).max(m / CLOSURE_M)
}

/// The best loop of a recording of `frames` frames `dt` s apart, or an
/// error saying why there is none (too short for a cycle).
pub fn find_loop(
    poses: &[f32],
    parts: usize,
    root: usize,
    dt: f64,
) -> Result<LoopCut, ExportError> {
    let frames = poses.len() / (parts * POSE_FLOATS);
    let min_p = ((MIN_PERIOD_S / dt).round() as usize).max(2);
    let max_p = ((MAX_PERIOD_S / dt).round() as usize).max(min_p);
    let first = frames / 4;
    if first + min_p >= frames {
        return Err(ExportError {
            message: format!(
                "a loop needs at least {:.2} s after the episode's first quarter; this recording has {frames} frames of {dt:.4} s",
                MIN_PERIOD_S
            ),
        });
    }
    // (cost, start, period, closure), moving cycles and any cycle.
    let mut moving: Option<(f64, usize, usize, (f64, f64))> = None;
    let mut any: Option<(f64, usize, usize, (f64, f64))> = None;
    for i in first..frames {
        let mut swing: f64 = 0.0;
        for j in i + 1..frames.min(i + max_p + 1) {
            let c = closure(poses, parts, root, i, j);
            let k = cost(c);
            swing = swing.max(k);
            if j - i < min_p {
                continue;
            }
            let candidate = (k, i, j - i, c);
            if any.is_none_or(|a| k < a.0) {
                any = Some(candidate);
            }
            if swing > MIN_SWING && moving.is_none_or(|a| k < a.0) {
                moving = Some(candidate);
            }
        }
    }
    let (_, start, period, (closure_deg, closure_m)) =
        moving.or(any).ok_or_else(|| ExportError {
            message: "no loop found".into(),
        })?;
    Ok(LoopCut {
        start,
        period,
        closure_deg,
        closure_m,
    })
}

/// The frames `cut` holds (`start..=start + period`).
pub fn cut_frames(poses: &[f32], parts: usize, cut: &LoopCut) -> Vec<f32> {
    let per = parts * POSE_FLOATS;
    poses[cut.start * per..(cut.start + cut.period + 1) * per].to_vec()
}

/// Rotation taking unit vector `a` onto unit vector `b` (shortest arc).
fn arc(a: V3, b: V3) -> [f64; 4] {
    let c = a.cross(b);
    let q = [c.x, c.y, c.z, 1.0 + a.dot(b)];
    let n = dot4(&q, &q).sqrt();
    if n < 1e-12 {
        return [0.0, 0.0, 0.0, 1.0];
    }
    q.map(|v| v / n)
}

/// Blends a loop's closure out of `frames` (a cut, frames × parts × 7):
/// frame `k` of `P` moves `k / P` of the way from the last pose to the
/// first: the root's height and tilt (its heading and horizontal travel
/// carry on), every other part's position and rotation relative to the
/// root. The last frame then closes on the first (up to float32).
pub fn close_loop(frames: &mut [f32], parts: usize, root: usize) {
    let per = parts * POSE_FLOATS;
    let n = frames.len() / per;
    if n < 2 {
        return;
    }
    let last = n - 1;
    let original = frames.to_vec();
    let src = &original[..];
    let up = v3(0.0, 1.0, 0.0);
    let (r0, rl) = (pose(src, parts, 0, root), pose(src, parts, last, root));
    // Untilts the last frame: its turn from the first then is about the vertical only.
    let tilt = arc(quat_rotate(&quat_mul(&rl.q, &quat_conj(&r0.q)), up), up);
    let rise = r0.p.y - rl.p.y;
    let rel = |f: usize, part: usize| {
        let (r, p) = (pose(src, parts, f, root), pose(src, parts, f, part));
        let inv = quat_conj(&r.q);
        (quat_rotate(&inv, p.p - r.p), quat_mul(&inv, &p.q))
    };
    // Per part: the relative residual (position, rotation) from last to first.
    let residual: Vec<(V3, [f64; 4])> = (0..parts)
        .map(|part| {
            let ((p0, q0), (pl, ql)) = (rel(0, part), rel(last, part));
            (p0 - pl, quat_mul(&q0, &quat_conj(&ql)))
        })
        .collect();
    let id = [0.0, 0.0, 0.0, 1.0];
    for f in 0..n {
        let s = f as f64 / last as f64;
        let r = pose(src, parts, f, root);
        let rq = quat_mul(&slerp(&id, &tilt, s), &r.q);
        let rp = v3(r.p.x, r.p.y + s * rise, r.p.z);
        for (part, &(dp, dq)) in residual.iter().enumerate() {
            let (p, q) = if part == root {
                (rp, rq)
            } else {
                let (p, q) = rel(f, part);
                let q = quat_mul(&slerp(&id, &dq, s), &q);
                (rp + quat_rotate(&rq, p + dp * s), quat_mul(&rq, &q))
            };
            let o = (f * parts + part) * POSE_FLOATS;
            let v = [p.x, p.y, p.z, q[0], q[1], q[2], q[3]];
            for (k, x) in v.iter().enumerate() {
                frames[o + k] = *x as f32;
            }
        }
    }
}

/// The recording a clip holds: a loop cut (`cut_loop`, its closure blended
/// out), then in place (`leave_travel`); and the loop cut. `root` is the
/// creature's root part.
pub(super) fn shape_recording(
    poses: &[f32],
    parts: usize,
    root: usize,
    dt: f64,
    (cut_loop, leave_travel): (bool, bool),
) -> Result<(Vec<f32>, Option<LoopCut>), ExportError> {
    let (cut, mut out) = if cut_loop {
        let cut = find_loop(poses, parts, root, dt)?;
        let mut frames = cut_frames(poses, parts, &cut);
        close_loop(&mut frames, parts, root);
        (Some(cut), frames)
    } else {
        (None, poses.to_vec())
    };
    if leave_travel {
        out = in_place(&out, parts, root);
    }
    Ok((out, cut))
}

/// The creature's root part: the first part no joint attaches.
pub(super) fn root_part(creature: &CreatureDef) -> usize {
    creature
        .parts
        .iter()
        .position(|p| !creature.joints.iter().any(|j| j.child == p.name))
        .unwrap_or(0)
}

/// The recording with the root's horizontal travel (x and z from its first
/// frame) taken off every part, so the root stays above its start; heights
/// and rotations unchanged.
pub fn in_place(poses: &[f32], parts: usize, root: usize) -> Vec<f32> {
    let per = parts * POSE_FLOATS;
    let frames = poses.len() / per;
    let mut out = poses.to_vec();
    if frames == 0 {
        return out;
    }
    let at = |f: usize, k: usize| f64::from(poses[f * per + root * POSE_FLOATS + k]);
    let (x0, z0) = (at(0, 0), at(0, 2));
    for f in 0..frames {
        let (dx, dz) = (at(f, 0) - x0, at(f, 2) - z0);
        for part in 0..parts {
            let o = f * per + part * POSE_FLOATS;
            out[o] = (f64::from(poses[o]) - dx) as f32;
            out[o + 2] = (f64::from(poses[o + 2]) - dz) as f32;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A walker of three parts at 60 Hz: the root travels 0.5 m/s along x
    /// and bobs, two legs swing with period `period_frames` (opposite phase).
    fn walker(frames: usize, period_frames: usize) -> Vec<f32> {
        let mut out = Vec::new();
        for f in 0..frames {
            let phase = std::f64::consts::TAU * f as f64 / period_frames as f64;
            let t = f as f64 / 60.0;
            let root = [0.5 * t, 0.4 + 0.01 * (2.0 * phase).sin(), 0.1 * t];
            out.extend([root[0], root[1], root[2], 0.0, 0.0, 0.0, 1.0].map(|v| v as f32));
            for side in [1.0, -1.0] {
                let a = 0.4 * side * phase.sin();
                let (s, c) = ((a / 2.0).sin(), (a / 2.0).cos());
                let leg = [
                    root[0] + 0.2 * a.sin(),
                    root[1] - 0.2 * a.cos(),
                    root[2] + 0.1 * side,
                ];
                out.extend([leg[0], leg[1], leg[2], 0.0, 0.0, s, c].map(|v| v as f32));
            }
        }
        out
    }

    #[test]
    fn a_periodic_gait_gives_a_loop_of_its_period_that_closes() {
        let poses = walker(600, 48);
        let cut = find_loop(&poses, 3, 0, 1.0 / 60.0).expect("loop");
        assert_eq!(cut.period % 48, 0, "{cut:?}");
        assert!(cut.start >= 150);
        assert!(cut.closure_deg < 1e-3 && cut.closure_m < 1e-5, "{cut:?}");
        assert!(cut.closes());
        let frames = cut_frames(&poses, 3, &cut);
        assert_eq!(frames.len(), (cut.period + 1) * 3 * POSE_FLOATS);
        let (deg, m) = closure(&frames, 3, 0, 0, cut.period);
        assert!(deg < 1e-3 && m < 1e-5);
        // Half a cycle does not close: the legs have swapped.
        let (deg, _) = closure(&poses, 3, 0, 200, 224);
        assert!(deg > 10.0, "{deg}");
    }

    #[test]
    fn a_loop_that_drifts_is_blended_closed_by_at_most_its_closure() {
        // The walker with its legs' swing growing: no period closes exactly.
        let mut poses = walker(600, 48);
        for f in 0..600 {
            for leg in 1..3 {
                let o = (f * 3 + leg) * POSE_FLOATS;
                poses[o + 1] -= 0.00005 * f as f32;
            }
        }
        let cut = find_loop(&poses, 3, 0, 1.0 / 60.0).expect("loop");
        assert!(cut.closure_m > 1e-3, "{cut:?}");
        let raw = cut_frames(&poses, 3, &cut);
        let mut closed = raw.clone();
        close_loop(&mut closed, 3, 0);
        let (deg, m) = closure(&closed, 3, 0, 0, cut.period);
        assert!(deg < 1e-3 && m < 1e-5, "{deg} {m}");
        // The first frame is untouched; relative to the root none moves by more than the closure.
        assert_eq!(&closed[..3 * POSE_FLOATS], &raw[..3 * POSE_FLOATS]);
        for f in 0..=cut.period {
            let (d, m) = closure(
                &[&raw[f * 21..f * 21 + 21], &closed[f * 21..f * 21 + 21]].concat(),
                3,
                0,
                0,
                1,
            );
            assert!(
                d <= cut.closure_deg + 1e-3 && m <= cut.closure_m + 1e-5,
                "frame {f}: {d} {m}"
            );
        }
    }

    #[test]
    fn a_still_pose_loops_only_when_nothing_moves() {
        let still: Vec<f32> = (0..200)
            .flat_map(|_| [0.0, 0.4, 0.0, 0.0, 0.0, 0.0, 1.0f32])
            .collect();
        let cut = find_loop(&still, 1, 0, 1.0 / 60.0).expect("loop");
        assert_eq!(cut.closure_deg, 0.0);
        assert!(find_loop(&still[..7 * 20], 1, 0, 1.0 / 60.0).is_err());
    }

    #[test]
    fn in_place_removes_exactly_the_roots_horizontal_travel() {
        let poses = walker(120, 48);
        let placed = in_place(&poses, 3, 0);
        for f in 0..120 {
            let o = f * 3 * POSE_FLOATS;
            assert!((placed[o] - poses[0]).abs() < 1e-6 && (placed[o + 2] - poses[2]).abs() < 1e-6);
            assert_eq!(placed[o + 1], poses[o + 1], "height kept");
            for part in 0..3 {
                let k = o + part * POSE_FLOATS;
                // Every part moved by the root's travel, and only horizontally.
                let dx = f64::from(poses[o] - poses[0]);
                assert!((f64::from(poses[k] - placed[k]) - dx).abs() < 1e-5);
                assert_eq!(placed[k + 1], poses[k + 1]);
                assert_eq!(&placed[k + 3..k + 7], &poses[k + 3..k + 7]);
                let dz = f64::from(poses[o + 2] - poses[2]);
                assert!((f64::from(poses[k + 2] - placed[k + 2]) - dz).abs() < 1e-5);
            }
        }
        // Closure is relative to the root: in place leaves it as it was (float32 rounding aside).
        let (a, b) = (
            closure(&poses, 3, 0, 10, 70),
            closure(&placed, 3, 0, 10, 70),
        );
        assert!(
            (a.0 - b.0).abs() < 1e-6 && (a.1 - b.1).abs() < 1e-6,
            "{a:?} {b:?}"
        );
    }
}
