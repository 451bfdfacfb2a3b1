//! A tiny explicit RNG for the optional initial pose noise of a task.
//!
//! SplitMix64: fixed algorithm, so a seed gives the same start forever,
//! independent of any dependency. Used only when a task sets
//! `start.pose_noise_deg > 0`.

/// SplitMix64 state.
#[derive(Debug, Clone)]
pub struct SplitMix64(u64);

/// SplitMix64's finaliser: a well-mixed 64-bit hash of `z` (also what
/// derives each generation's episode seed, `evolution::evaluation_seed`).
pub fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl SplitMix64 {
    /// Seeds the generator.
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }

    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        mix(self.0)
    }

    /// Uniform in `[-1, 1)`, exactly representable steps of 2⁻²³.
    pub fn symmetric_f32(&mut self) -> f32 {
        let u = (self.next_u64() >> 40) as f32 / (1u64 << 24) as f32;
        2.0 * u - 1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_first_output() {
        // Reference value of SplitMix64 seeded with 0.
        assert_eq!(SplitMix64::new(0).next_u64(), 0xE220_A839_7B1D_CDAF);
        let mut r = SplitMix64::new(7);
        for _ in 0..1000 {
            let v = r.symmetric_f32();
            assert!((-1.0..1.0).contains(&v));
        }
    }
}
