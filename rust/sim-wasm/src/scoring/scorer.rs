//! The seam where the evaluator language plugs into an episode: a
//! [`Scorer`] sees every frame's slot values and accumulates the fitness (a
//! compiled fitness-lang program in `ProgramScorer` (`program.rs`); the
//! paper's hand-written scorers in physics tests).

/// A per-frame fitness accumulator (what the evaluator language compiles to).
pub trait Scorer {
    /// Sees the slot values after a step (`cur`) and before it (`last`);
    /// returns `true` to end the episode early.
    fn step(&mut self, cur: &[f64], last: &[f64]) -> bool;
    /// The fitness so far.
    fn fitness(&self) -> f64;
    /// How many non-finite values the scorer caught and skipped (0 for
    /// scorers that cannot produce any).
    fn non_finite_count(&self) -> u32 {
        0
    }
}
