//! The paper's evaluators written directly in Rust.
//!
//! Until the evaluator language is wired in, these score the built-in tasks
//! exactly as section 5 of the paper does, for benchmarks and tests:
//! eq. (2) `fitness += (x − last x) · time` ([`DeltaTimesTime`]) and
//! eqs. (3)/(4) `fitness += height · time` ([`ValueTimesTime`]).

use super::scorer::Scorer;

/// Index of the `time` slot (first of [`crate::model::GLOBAL_SLOTS`]).
const TIME_SLOT: usize = 0;

/// `fitness += (cur[slot] − last[slot]) · time` — the paper's walking spiders (eq. 2).
#[derive(Debug, Clone)]
pub struct DeltaTimesTime {
    slot: usize,
    fitness: f64,
}

impl DeltaTimesTime {
    /// Scores progress of slot index `slot` (e.g. `thorax.x`).
    pub fn new(slot: usize) -> Self {
        DeltaTimesTime { slot, fitness: 0.0 }
    }
}

impl Scorer for DeltaTimesTime {
    fn step(&mut self, cur: &[f64], last: &[f64]) -> bool {
        let (Some(c), Some(l), Some(t)) =
            (cur.get(self.slot), last.get(self.slot), cur.get(TIME_SLOT))
        else {
            return true;
        };
        self.fitness += (c - l) * t;
        false
    }
    fn fitness(&self) -> f64 {
        self.fitness
    }
}

/// `fitness += cur[slot] · time` — the paper's raised hand and standing bots (eqs. 3, 4).
#[derive(Debug, Clone)]
pub struct ValueTimesTime {
    slot: usize,
    fitness: f64,
}

impl ValueTimesTime {
    /// Scores the value of slot index `slot` (e.g. `body.y`).
    pub fn new(slot: usize) -> Self {
        ValueTimesTime { slot, fitness: 0.0 }
    }
}

impl Scorer for ValueTimesTime {
    fn step(&mut self, cur: &[f64], _last: &[f64]) -> bool {
        let (Some(v), Some(t)) = (cur.get(self.slot), cur.get(TIME_SLOT)) else {
            return true;
        };
        self.fitness += v * t;
        false
    }
    fn fitness(&self) -> f64 {
        self.fitness
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_slot_is_time() {
        assert_eq!(crate::model::GLOBAL_SLOTS[TIME_SLOT], "time");
    }

    #[test]
    fn formulas() {
        let mut d = DeltaTimesTime::new(1);
        assert!(!d.step(&[2.0, 5.0], &[1.0, 4.0]));
        assert_eq!(d.fitness(), 2.0);
        let mut v = ValueTimesTime::new(1);
        v.step(&[0.5, 3.0], &[0.0, 0.0]);
        v.step(&[1.0, 3.0], &[0.5, 3.0]);
        assert_eq!(v.fitness(), 4.5);
        // A slot index outside the rows ends the episode instead of panicking.
        assert!(ValueTimesTime::new(9).step(&[0.0], &[0.0]));
    }
}
