//! Behaviour descriptors: a small vector that says *how* a creature solved its
//! task, so the variety the paper is after can be measured.
//!
//! Fitness says how well a creature did; two champions with equal fitness may
//! stand up in quite different ways (legs splayed or tucked, body tilted,
//! leaning on a knee). The descriptor summarises one episode from its
//! per-frame slot values, components in this order:
//!
//! | component | meaning | unit / range |
//! |---|---|---|
//! | `root.dx`, `root.dz` | final − initial position of the root part on the ground plane | m |
//! | `root.final_y` | final height of the root part's centre | m |
//! | `root.mean_y` | mean height of the root part's centre over the episode | m |
//! | `root.mean_up_y` | mean of the root's local up axis · world up (1 upright, −1 upside down) | −1…1 |
//! | `root.duty` | fraction of frames the root part touches the world (lying on the belly) | 0…1 |
//! | `limbs.duty` | mean over the other parts of the fraction of frames they touch the world (foot-contact duty factor) | 0…1 |
//! | `<joint>.mean_<axis>` | per free axis of each controlled joint: the mean angle, scaled so the lower limit is −1 and the upper +1 | −1…1 |
//!
//! Every component is of order 1, so the plain Euclidean distance between two
//! descriptors ([`distance`]) is a fair "how different do they look" measure;
//! the metres matter most in walking tasks, the joint means in standing ones.
//! [`BehaviourTracker::observe`] runs every frame without allocating.

use crate::loaded::LoadedTask;
use crate::slots::SlotLayout;

/// Offsets inside a part's slot block (see [`crate::slots::PART_FIELDS`]).
const X: usize = 0;
const Y: usize = 1;
const Z: usize = 2;
const UP_Y: usize = 7;
const CONTACT: usize = 12;

/// Names of the fixed components, before the per-joint ones.
pub const FIXED_COMPONENTS: [&str; 7] = [
    "root.dx",
    "root.dz",
    "root.final_y",
    "root.mean_y",
    "root.mean_up_y",
    "root.duty",
    "limbs.duty",
];

/// One controlled free axis: its slot and the limits that scale it.
#[derive(Debug, Clone, Copy, PartialEq)]
struct AxisSpec {
    slot: usize,
    lower: f64,
    upper: f64,
}

/// What to read for a task's descriptor; built once per task.
#[derive(Debug, Clone, PartialEq)]
pub struct BehaviourSpec {
    layout: SlotLayout,
    axes: Vec<AxisSpec>,
    names: Vec<String>,
}

impl BehaviourSpec {
    /// The descriptor layout of `task`: fixed components, then every free axis
    /// of every controlled joint (in output order).
    pub fn new(task: &LoadedTask) -> BehaviourSpec {
        let layout = task.slot_layout();
        let plan = task.body_plan();
        let mut axes = Vec::new();
        let mut names: Vec<String> = FIXED_COMPONENTS.iter().map(|s| s.to_string()).collect();
        for &j in task.controlled_joints() {
            let jp = &plan.joints[j];
            for (i, axis) in ["x", "y", "z"].iter().enumerate() {
                if !jp.free[i] {
                    continue;
                }
                axes.push(AxisSpec {
                    slot: layout.joint_base(j) + i,
                    lower: jp.limits[i][0] as f64,
                    upper: jp.limits[i][1] as f64,
                });
                names.push(format!("{}.mean_{axis}", task.creature().joints[j].name));
            }
        }
        BehaviourSpec {
            layout,
            axes,
            names,
        }
    }

    /// Number of components.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// Never empty (the fixed components are always there).
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Component names, in descriptor order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// A fresh tracker for one episode.
    pub fn tracker(&self) -> BehaviourTracker {
        BehaviourTracker {
            initial: [0.0; 2],
            last: [0.0; 3],
            sum_y: 0.0,
            sum_up: 0.0,
            root_contact: 0,
            limb_contact: 0,
            axis_sums: vec![0.0; self.axes.len()],
            frames: 0,
        }
    }
}

/// Streaming sums for one episode's descriptor.
#[derive(Debug, Clone, PartialEq)]
pub struct BehaviourTracker {
    initial: [f64; 2],
    last: [f64; 3],
    sum_y: f64,
    sum_up: f64,
    root_contact: u64,
    limb_contact: u64,
    axis_sums: Vec<f64>,
    frames: u64,
}

impl BehaviourTracker {
    /// Feeds one frame's slot values (frame 0, the start, first).
    pub fn observe(&mut self, spec: &BehaviourSpec, slots: &[f64]) {
        let get = |i: usize| slots.get(i).copied().unwrap_or(0.0);
        let root = spec.layout.part_base(0);
        let (x, y, z) = (get(root + X), get(root + Y), get(root + Z));
        if self.frames == 0 {
            self.initial = [x, z];
        }
        self.last = [x, y, z];
        self.sum_y += y;
        self.sum_up += get(root + UP_Y);
        if get(root + CONTACT) > 0.5 {
            self.root_contact += 1;
        }
        for p in 1..spec.layout.parts {
            if get(spec.layout.part_base(p) + CONTACT) > 0.5 {
                self.limb_contact += 1;
            }
        }
        for (sum, a) in self.axis_sums.iter_mut().zip(&spec.axes) {
            let v = get(a.slot);
            *sum += if a.upper > a.lower {
                (2.0 * v - a.lower - a.upper) / (a.upper - a.lower)
            } else {
                0.0
            };
        }
        self.frames += 1;
    }

    /// The descriptor of the frames seen (zeros when none). Non-finite
    /// components (a broken episode) read 0 so distances stay finite.
    pub fn finish(&self, spec: &BehaviourSpec) -> Vec<f64> {
        let mut out = Vec::with_capacity(spec.len());
        if self.frames == 0 {
            out.resize(spec.len(), 0.0);
            return out;
        }
        let n = self.frames as f64;
        let limbs = spec.layout.parts.saturating_sub(1).max(1) as f64;
        out.extend_from_slice(&[
            self.last[0] - self.initial[0],
            self.last[2] - self.initial[1],
            self.last[1],
            self.sum_y / n,
            self.sum_up / n,
            self.root_contact as f64 / n,
            self.limb_contact as f64 / (n * limbs),
        ]);
        out.extend(self.axis_sums.iter().map(|s| s / n));
        for v in &mut out {
            if !v.is_finite() {
                *v = 0.0;
            }
        }
        out
    }
}

/// Euclidean distance between two descriptors (missing components read 0).
pub fn distance(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().max(b.len());
    let mut sum = 0.0;
    for i in 0..n {
        let d = a.get(i).copied().unwrap_or(0.0) - b.get(i).copied().unwrap_or(0.0);
        sum += d * d;
    }
    sum.sqrt()
}

/// Pairwise distances between descriptors, with their mean and minimum over
/// distinct pairs (both 0 with fewer than two descriptors).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Variety {
    /// `matrix[i][j]` = distance between descriptors `i` and `j`.
    pub matrix: Vec<Vec<f64>>,
    /// Mean over pairs `i < j`.
    pub mean: f64,
    /// Minimum over pairs `i < j`.
    pub min: f64,
}

impl Variety {
    /// Measures the variety among `descriptors`.
    pub fn of(descriptors: &[&[f64]]) -> Variety {
        let n = descriptors.len();
        let mut matrix = vec![vec![0.0; n]; n];
        let (mut sum, mut min, mut pairs) = (0.0, f64::INFINITY, 0usize);
        for i in 0..n {
            for j in i + 1..n {
                let d = distance(descriptors[i], descriptors[j]);
                matrix[i][j] = d;
                matrix[j][i] = d;
                sum += d;
                min = min.min(d);
                pairs += 1;
            }
        }
        Variety {
            matrix,
            mean: if pairs > 0 { sum / pairs as f64 } else { 0.0 },
            min: if pairs > 0 { min } else { 0.0 },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances_and_variety() {
        assert_eq!(distance(&[0.0, 3.0], &[4.0, 0.0]), 5.0);
        assert_eq!(distance(&[1.0], &[1.0, 2.0]), 2.0);
        let a = [0.0, 0.0];
        let b = [3.0, 4.0];
        let c = [0.0, 1.0];
        let v = Variety::of(&[&a, &b, &c]);
        assert_eq!(v.matrix[0][1], 5.0);
        assert_eq!(v.matrix[1][0], 5.0);
        assert_eq!(v.min, 1.0);
        assert!((v.mean - (5.0 + 1.0 + 18f64.sqrt()) / 3.0).abs() < 1e-12);
        let one = Variety::of(&[&a]);
        assert_eq!((one.mean, one.min), (0.0, 0.0));
    }
}
