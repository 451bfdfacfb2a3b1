//! Computing behaviour descriptors: [`BehaviourTracker`] sums one episode's
//! slot values frame by frame without allocating (the layout comes from the
//! task's [`BehaviourSpec`]); [`distance`] and [`Variety`] compare descriptors.

use crate::model::BehaviourSpec;

/// Offsets inside a part's slot block (see [`crate::model::PART_FIELDS`]).
const X: usize = 0;
const Y: usize = 1;
const Z: usize = 2;
const UP_Y: usize = 7;
const CONTACT: usize = 12;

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
    /// A fresh tracker for one episode of a task with descriptor `spec`.
    pub fn new(spec: &BehaviourSpec) -> BehaviourTracker {
        BehaviourTracker {
            initial: [0.0; 2],
            last: [0.0; 3],
            sum_y: 0.0,
            sum_up: 0.0,
            root_contact: 0,
            limb_contact: 0,
            axis_sums: vec![0.0; spec.axes.len()],
            frames: 0,
        }
    }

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
