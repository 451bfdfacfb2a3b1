//! Gait descriptors of one episode ([`Gait`]): step frequency and duty
//! factor per foot-like part, the creature's mean speed, effort and cost of
//! transport, computed from the per-frame slot values by [`GaitTracker`]
//! without allocating per frame (so recorded slot series give the same
//! numbers as a live episode).
//!
//! Definitions (documented in docs/tasks.md):
//! - a *foot* is a part other than the root that touches the world on at
//!   least one frame;
//! - a *touch-down* is a frame where the part touches and did not on the
//!   frame before (frame 0, the start, never touches);
//! - a foot's *step frequency* (Hz) is its touch-downs after the first one
//!   divided by the seconds from that first touch-down to the last frame: the
//!   first landing after the spawn is not a step, and a foot that stops
//!   stepping lowers its own rate;
//! - a foot's *duty factor* is the fraction of frames after the start it
//!   touches the world;
//! - the creature's `step_frequency_hz` is the **largest** over its feet
//!   (one scurrying leg is enough to make it a scurry), `duty_factor` the
//!   mean over its feet (0 without feet);
//! - `distance_m` is the root's horizontal displacement start → end,
//!   `mean_speed_m_s` that over the seconds simulated;
//! - `cost_of_transport` is `effort / (mass · g · distance)` (dimensionless),
//!   absent (`None`, JSON `null`) when the root moved less than
//!   [`MIN_TRANSPORT_DISTANCE_M`] or there is no gravity: a creature that
//!   stays put has no cost *of transport*.

use crate::files::{FootMeasure, GaitMeasure};
use crate::model::{GaitSpec, EFFORT_SLOT};
use serde::{Deserialize, Serialize};

/// Below this horizontal displacement of the root (m) the cost of transport is undefined.
pub const MIN_TRANSPORT_DISTANCE_M: f64 = 0.01;

/// Offsets inside a part's slot block (see [`crate::model::PART_FIELDS`]).
const X: usize = 0;
const Z: usize = 2;
const CONTACT: usize = 12;

/// One foot's gait.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FootGait {
    /// Part name.
    pub part: String,
    /// Touch-downs per second after the first (Hz).
    pub step_frequency_hz: f64,
    /// Fraction of frames in contact (0…1).
    pub duty_factor: f64,
}

/// The gait descriptors of one episode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Gait {
    /// Per foot-like part, in creature order.
    pub feet: Vec<FootGait>,
    /// Largest step frequency over the feet (Hz; 0 without feet).
    pub step_frequency_hz: f64,
    /// Mean duty factor over the feet (0 without feet).
    pub duty_factor: f64,
    /// Horizontal displacement of the root, start to end (m).
    pub distance_m: f64,
    /// `distance_m` over the seconds simulated (m/s).
    pub mean_speed_m_s: f64,
    /// Σ |motor torque · joint angular velocity| · dt (J).
    pub effort_j: f64,
    /// `effort / (mass · g · distance)`, dimensionless; `None` when the root
    /// barely moved (see [`MIN_TRANSPORT_DISTANCE_M`]).
    pub cost_of_transport: Option<f64>,
}

/// The value of `measure` in `gait` (NaN when undefined, so every
/// comparison with it fails: a creature that did not move has no cost of
/// transport to be low).
pub fn gait_value(measure: GaitMeasure, gait: &Gait) -> f64 {
    match measure {
        GaitMeasure::StepFrequencyHz => gait.step_frequency_hz,
        GaitMeasure::DutyFactor => gait.duty_factor,
        GaitMeasure::MeanSpeedMS => gait.mean_speed_m_s,
        GaitMeasure::CostOfTransport => gait.cost_of_transport.unwrap_or(f64::NAN),
        GaitMeasure::EffortJ => gait.effort_j,
    }
}

/// Per-part counters of one episode.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct FootCounts {
    touching: bool,
    touch_downs: u32,
    first_touch_down: Option<u32>,
    contact_frames: u32,
}

/// Streaming gait state for one episode.
#[derive(Debug, Clone, PartialEq)]
pub struct GaitTracker {
    feet: Vec<FootCounts>,
    start: [f64; 2],
    end: [f64; 2],
    effort_j: f64,
    frames: u32,
}

impl GaitTracker {
    /// A fresh tracker for a creature laid out as `spec` says.
    pub fn new(spec: &GaitSpec) -> GaitTracker {
        GaitTracker {
            feet: vec![FootCounts::default(); spec.layout.parts],
            start: [0.0; 2],
            end: [0.0; 2],
            effort_j: 0.0,
            frames: 0,
        }
    }

    /// Feeds one frame's slot values (frame 0, the start, first). Allocation-free.
    pub fn observe(&mut self, spec: &GaitSpec, slots: &[f64]) {
        let get = |i: usize| slots.get(i).copied().unwrap_or(0.0);
        let frame = self.frames;
        let root = spec.layout.part_base(0);
        let xz = [get(root + X), get(root + Z)];
        if frame == 0 {
            self.start = xz;
        }
        self.end = xz;
        self.effort_j = get(EFFORT_SLOT);
        for (p, foot) in self.feet.iter_mut().enumerate() {
            let touching = frame > 0 && get(spec.layout.part_base(p) + CONTACT) > 0.5;
            if touching {
                foot.contact_frames += 1;
                if !foot.touching {
                    foot.touch_downs += 1;
                    foot.first_touch_down.get_or_insert(frame);
                }
            }
            foot.touching = touching;
        }
        self.frames += 1;
    }

    /// Step frequency (Hz) and duty factor of `foot` over the frames seen;
    /// `None` when it never touched down.
    fn rates(&self, spec: &GaitSpec, foot: &FootCounts) -> Option<(f64, f64)> {
        let last = self.frames.saturating_sub(1);
        let first = foot.first_touch_down?;
        let span_s = f64::from(last - first) * spec.dt_s;
        let step_frequency_hz = if span_s > 0.0 {
            f64::from(foot.touch_downs - 1) / span_s
        } else {
            0.0
        };
        let duty_factor = if last > 0 {
            f64::from(foot.contact_frames) / f64::from(last)
        } else {
            0.0
        };
        Some((step_frequency_hz, duty_factor))
    }

    /// Part `part`'s own `measure` over the frames seen (0 for a part that
    /// never touched the ground or does not exist). Allocation-free.
    pub fn foot_value(&self, spec: &GaitSpec, part: usize, measure: FootMeasure) -> f64 {
        let Some((hz, duty)) = self.feet.get(part).and_then(|f| self.rates(spec, f)) else {
            return 0.0;
        };
        match measure {
            FootMeasure::StepFrequencyHz => hz,
            FootMeasure::DutyFactor => duty,
        }
    }

    /// The gait of the frames seen; `part_names` in creature order.
    pub fn finish(&self, spec: &GaitSpec, part_names: &[&str]) -> Gait {
        let last = self.frames.saturating_sub(1);
        let seconds = f64::from(last) * spec.dt_s;
        let mut feet = Vec::new();
        for (p, foot) in self.feet.iter().enumerate().skip(1) {
            let Some((step_frequency_hz, duty_factor)) = self.rates(spec, foot) else {
                continue;
            };
            feet.push(FootGait {
                part: part_names
                    .get(p)
                    .map_or_else(|| format!("part {p}"), |n| n.to_string()),
                step_frequency_hz,
                duty_factor,
            });
        }
        let (dx, dz) = (self.end[0] - self.start[0], self.end[1] - self.start[1]);
        let distance_m = (dx * dx + dz * dz).sqrt();
        let weight_n = spec.mass_kg * spec.gravity_m_s2;
        let finite = |v: f64| if v.is_finite() { v } else { 0.0 };
        let distance_m = finite(distance_m);
        let cost_of_transport = (distance_m >= MIN_TRANSPORT_DISTANCE_M && weight_n > 0.0)
            .then(|| self.effort_j / (weight_n * distance_m))
            .filter(|c| c.is_finite());
        Gait {
            step_frequency_hz: feet.iter().map(|f| f.step_frequency_hz).fold(0.0, f64::max),
            duty_factor: if feet.is_empty() {
                0.0
            } else {
                feet.iter().map(|f| f.duty_factor).sum::<f64>() / feet.len() as f64
            },
            feet,
            distance_m,
            mean_speed_m_s: if seconds > 0.0 {
                distance_m / seconds
            } else {
                0.0
            },
            effort_j: finite(self.effort_j),
            cost_of_transport,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{SlotLayout, GLOBAL_SLOTS, PART_FIELDS};

    /// Two parts (root, foot), 0.1 s frames, 2 kg, g = 10.
    fn spec() -> GaitSpec {
        GaitSpec {
            layout: SlotLayout {
                parts: 2,
                joints: 0,
                inputs: 0,
            },
            dt_s: 0.1,
            gravity_m_s2: 10.0,
            mass_kg: 2.0,
        }
    }

    #[test]
    fn a_known_step_pattern_by_hand() {
        let s = spec();
        let mut t = GaitTracker::new(&s);
        let n = GLOBAL_SLOTS.len() + 2 * PART_FIELDS.len();
        // Frames 0..=20 (2 s): the foot touches on frames 1-2, 6-7, 11-12,
        // 16-17: touch-downs at 1, 6, 11, 16. The root walks 0.05 m/frame in x.
        for f in 0..=20u32 {
            let mut row = vec![0.0; n];
            row[EFFORT_SLOT] = f64::from(f) * 0.5; // 0.5 J per frame → 10 J
            row[s.layout.part_base(0) + X] = f64::from(f) * 0.05;
            let touching = f > 0 && (f - 1) % 5 < 2;
            row[s.layout.part_base(1) + CONTACT] = if touching { 1.0 } else { 0.0 };
            t.observe(&s, &row);
        }
        let g = t.finish(&s, &["root", "foot"]);
        assert_eq!(g.feet.len(), 1);
        // 3 touch-downs after the first, over frames 1..=20 = 1.9 s.
        assert!((g.feet[0].step_frequency_hz - 3.0 / 1.9).abs() < 1e-12);
        // 8 contact frames of 20.
        assert!((g.feet[0].duty_factor - 0.4).abs() < 1e-12);
        assert_eq!(g.step_frequency_hz, g.feet[0].step_frequency_hz);
        assert!((g.distance_m - 1.0).abs() < 1e-12);
        assert!((g.mean_speed_m_s - 0.5).abs() < 1e-12);
        assert_eq!(g.effort_j, 10.0);
        // 10 J / (2 kg · 10 m/s² · 1 m) = 0.5.
        assert!((g.cost_of_transport.expect("moved") - 0.5).abs() < 1e-12);
        assert_eq!(
            gait_value(GaitMeasure::CostOfTransport, &g),
            g.cost_of_transport.unwrap_or(0.0)
        );
    }

    #[test]
    fn standing_still_has_no_cost_of_transport_and_no_feet() {
        let s = spec();
        let mut t = GaitTracker::new(&s);
        let n = GLOBAL_SLOTS.len() + 2 * PART_FIELDS.len();
        for _ in 0..10 {
            t.observe(&s, &vec![0.0; n]);
        }
        let g = t.finish(&s, &["root", "foot"]);
        assert!(g.feet.is_empty());
        assert_eq!((g.step_frequency_hz, g.duty_factor), (0.0, 0.0));
        assert_eq!(g.cost_of_transport, None);
        assert!(gait_value(GaitMeasure::CostOfTransport, &g).is_nan());
    }
}
