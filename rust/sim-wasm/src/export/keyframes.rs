//! Sampling a recording at the clip's key times and dropping keys: linear
//! interpolation for positions, spherical (the short way) for rotations, as
//! glTF players interpolate, with consecutive quaternions kept in one
//! hemisphere. Reduction is greedy per channel: from each kept key the next
//! one is pushed as far as every key in between stays within the tolerance.

use crate::model::PartShape;
use std::fmt;

/// Floats per part per frame in a recording: x, y, z, qx, qy, qz, qw.
pub const POSE_FLOATS: usize = 7;

/// Why an export was refused.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExportError {
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ExportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "animation export: {}", self.message)
    }
}

impl std::error::Error for ExportError {}

pub(super) fn refuse(message: impl Into<String>) -> ExportError {
    ExportError {
        message: message.into(),
    }
}

/// One part's samples at the clip's key times (f64 for the reduction).
pub(super) struct Track {
    pub(super) positions: Vec<[f64; 3]>,
    pub(super) rotations: Vec<[f64; 4]>,
}

pub(super) fn dot4(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}

fn normalise(q: [f64; 4]) -> [f64; 4] {
    let n = dot4(&q, &q).sqrt();
    [q[0] / n, q[1] / n, q[2] / n, q[3] / n]
}

pub(super) fn lerp3(a: &[f64; 3], b: &[f64; 3], t: f64) -> [f64; 3] {
    [
        a[0] + (b[0] - a[0]) * t,
        a[1] + (b[1] - a[1]) * t,
        a[2] + (b[2] - a[2]) * t,
    ]
}

/// Spherical interpolation the short way round (what glTF's LINEAR means
/// for rotations), falling back to a normalised lerp for nearly equal keys.
pub(super) fn slerp(a: &[f64; 4], b: &[f64; 4], t: f64) -> [f64; 4] {
    let mut d = dot4(a, b);
    let mut b = *b;
    if d < 0.0 {
        d = -d;
        b = [-b[0], -b[1], -b[2], -b[3]];
    }
    if d > 0.9995 {
        return normalise([
            a[0] + (b[0] - a[0]) * t,
            a[1] + (b[1] - a[1]) * t,
            a[2] + (b[2] - a[2]) * t,
            a[3] + (b[3] - a[3]) * t,
        ]);
    }
    let theta = libm::acos(d);
    let s = libm::sin(theta);
    let wa = libm::sin((1.0 - t) * theta) / s;
    let wb = libm::sin(t * theta) / s;
    normalise([
        wa * a[0] + wb * b[0],
        wa * a[1] + wb * b[1],
        wa * a[2] + wb * b[2],
        wa * a[3] + wb * b[3],
    ])
}

/// Angle between two rotations (radians).
pub(super) fn angle_between(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    2.0 * libm::acos(dot4(a, b).abs().min(1.0))
}

pub(super) fn distance3(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    let d = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
}

/// The recorded pose of `part` at `frame`, checked finite.
fn recorded(
    poses: &[f32],
    parts: usize,
    frame: usize,
    part: usize,
    name: &str,
) -> Result<([f64; 3], [f64; 4]), ExportError> {
    let at = (frame * parts + part) * POSE_FLOATS;
    let v = &poses[at..at + POSE_FLOATS];
    if v.iter().any(|x| !x.is_finite()) {
        return Err(refuse(format!(
            "frame {frame}, part '{name}': the recorded pose is not finite"
        )));
    }
    let p = [f64::from(v[0]), f64::from(v[1]), f64::from(v[2])];
    let q = [
        f64::from(v[3]),
        f64::from(v[4]),
        f64::from(v[5]),
        f64::from(v[6]),
    ];
    let n = dot4(&q, &q).sqrt();
    if !(0.5..=1.5).contains(&n) {
        return Err(refuse(format!(
            "frame {frame}, part '{name}': the recorded rotation is not a unit quaternion (length {n:.3})"
        )));
    }
    Ok((p, normalise(q)))
}

/// Samples every part at the clip's key times; consecutive rotations are put
/// in the same hemisphere.
pub(super) fn sample_tracks(
    parts: &[PartShape],
    poses: &[f32],
    frames: usize,
    frame_s: f64,
    key_times: &[f64],
) -> Result<Vec<Track>, ExportError> {
    let n = parts.len();
    let mut tracks = Vec::with_capacity(n);
    for (pi, part) in parts.iter().enumerate() {
        let mut positions = Vec::with_capacity(key_times.len());
        let mut rotations: Vec<[f64; 4]> = Vec::with_capacity(key_times.len());
        for &t in key_times {
            let f = t / frame_s;
            let i = (f.floor() as usize).min(frames - 1);
            let frac = (f - i as f64).clamp(0.0, 1.0);
            let (p0, q0) = recorded(poses, n, i, pi, &part.name)?;
            let (p, mut q) = if frac > 1e-9 && i + 1 < frames {
                let (p1, q1) = recorded(poses, n, i + 1, pi, &part.name)?;
                (lerp3(&p0, &p1, frac), slerp(&q0, &q1, frac))
            } else {
                (p0, q0)
            };
            if let Some(prev) = rotations.last() {
                if dot4(prev, &q) < 0.0 {
                    q = [-q[0], -q[1], -q[2], -q[3]];
                }
            }
            positions.push(p);
            rotations.push(q);
        }
        tracks.push(Track {
            positions,
            rotations,
        });
    }
    Ok(tracks)
}

/// Greedy keyframe reduction: the indices of the keys to keep (always the
/// first and the last) such that interpolating between kept keys reproduces
/// every dropped key within `tolerance` by `error(interpolated, actual)`.
/// A tolerance of 0 keeps every key.
pub(super) fn reduce<T>(
    times: &[f64],
    values: &[T],
    tolerance: f64,
    interpolate: impl Fn(&T, &T, f64) -> T,
    error: impl Fn(&T, &T) -> f64,
) -> Vec<usize> {
    let n = values.len();
    if n <= 2 || tolerance <= 0.0 {
        return (0..n).collect();
    }
    let mut keep = vec![0];
    let mut start = 0;
    while start < n - 1 {
        let mut end = start + 1;
        while end + 1 < n {
            let candidate = end + 1;
            let (t0, t1) = (times[start], times[candidate]);
            let fits = (start + 1..candidate).all(|k| {
                let t = (times[k] - t0) / (t1 - t0);
                error(
                    &interpolate(&values[start], &values[candidate], t),
                    &values[k],
                ) <= tolerance
            });
            if !fits {
                break;
            }
            end = candidate;
        }
        keep.push(end);
        start = end;
    }
    keep
}

/// Key times (s) of the clip: every recorded frame at the physics rate, or
/// `k / fps` up to the recording's end, and the end itself when `to_end`
/// (a loop's last key must be its last frame, which flows into the first).
pub(super) fn key_times(frames: usize, frame_s: f64, fps: Option<f64>, to_end: bool) -> Vec<f64> {
    let duration = (frames - 1) as f64 * frame_s;
    match fps {
        None => (0..frames).map(|i| i as f64 * frame_s).collect(),
        Some(fps) => {
            let n = (duration * fps + 1e-9).floor() as usize;
            let mut times: Vec<f64> = (0..=n).map(|k| k as f64 / fps).collect();
            let last = times.last().copied().unwrap_or(0.0);
            // Float32 key times must still increase strictly.
            if to_end && (duration as f32) > (last as f32) && duration - last > 1e-6 {
                times.push(duration);
            }
            times
        }
    }
}
