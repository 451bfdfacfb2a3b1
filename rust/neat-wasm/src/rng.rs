//! The one random number generator of the engine: xoshiro256++ seeded through
//! SplitMix64.
//!
//! It is written here rather than taken from a crate so that its stream can never
//! change with a dependency upgrade: a seed written in a task file or a share link
//! must replay the same evolution forever, natively and in WASM. Its whole state is
//! four `u64`s, plain data that checkpoints save and restore. There is no global
//! generator anywhere: every function that needs randomness takes `&mut Rng`.

use serde::{Deserialize, Serialize};

/// A xoshiro256++ generator (Blackman & Vigna). Not cryptographic; fast and with
/// a period of 2^256 - 1, which is plenty for evolution.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Rng {
    s: [u64; 4],
}

/// One step of SplitMix64: turns a counter into well-mixed 64-bit words. Used to
/// expand a single seed into the four state words (the seeding recommended by the
/// xoshiro authors).
fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl Rng {
    /// A generator whose stream is fully determined by `seed`.
    pub fn seed_from_u64(seed: u64) -> Self {
        let mut sm = seed;
        let mut s = [0u64; 4];
        for word in &mut s {
            *word = splitmix64(&mut sm);
        }
        // SplitMix64 is a bijection of its counter, so four consecutive outputs are
        // never all zero in practice; guard anyway because all-zero is a fixed point.
        if s == [0; 4] {
            s[0] = 1;
        }
        Rng { s }
    }

    /// Rebuilds a generator from a saved state. The all-zero state is the one
    /// invalid state of xoshiro (it would only ever produce zeros), so it is refused.
    pub fn from_state(state: [u64; 4]) -> Option<Self> {
        if state == [0; 4] {
            None
        } else {
            Some(Rng { s: state })
        }
    }

    /// The current state, for checkpoints.
    pub fn state(&self) -> [u64; 4] {
        self.s
    }

    /// The next 64 random bits.
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = s[0].wrapping_add(s[3]).rotate_left(23).wrapping_add(s[0]);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// The next 32 random bits (the high half, the better-mixed one).
    #[inline]
    pub fn next_u32(&mut self) -> u32 {
        (self.next_u64() >> 32) as u32
    }

    /// Uniform in `[0, 1)` with 53 random bits.
    #[inline]
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in `[0, 1)` with 24 random bits.
    #[inline]
    pub fn next_f32(&mut self) -> f32 {
        (self.next_u64() >> 40) as f32 * (1.0 / (1u32 << 24) as f32)
    }

    /// `true` with probability `p` (`p <= 0` never, `p >= 1` always).
    #[inline]
    pub fn chance(&mut self, p: f64) -> bool {
        self.next_f64() < p
    }

    /// Uniform integer in `0..n` without modulo bias (Lemire's multiply-shift with
    /// rejection). Returns 0 when `n` is 0 so callers never divide by zero.
    #[inline]
    pub fn below(&mut self, n: usize) -> usize {
        if n <= 1 {
            return 0;
        }
        let n = n as u64;
        loop {
            let x = self.next_u64();
            let m = (x as u128) * (n as u128);
            let low = m as u64;
            if low >= n || low >= n.wrapping_neg() % n {
                return (m >> 64) as usize;
            }
        }
    }

    /// A standard normal deviate (Marsaglia's polar method). `libm::log` keeps the
    /// bits identical on every platform; the second deviate of each pair is dropped
    /// so that the state stays four plain words.
    pub fn normal(&mut self) -> f64 {
        loop {
            let u = self.next_f64() * 2.0 - 1.0;
            let v = self.next_f64() * 2.0 - 1.0;
            let s = u * u + v * v;
            if s > 0.0 && s < 1.0 {
                return u * (-2.0 * libm::log(s) / s).sqrt();
            }
        }
    }

    /// A cheap bell-shaped deviate with mean 0 and variance 1: the sum of four
    /// 16-bit uniforms from one 64-bit draw (Irwin–Hall), centred and scaled.
    /// Bounded at ±√12 ≈ 3.46 and without transcendental functions, it costs a
    /// fraction of [`normal`](Self::normal); used for weight perturbations,
    /// the hottest random draw of reproduction (NEAT's original code perturbs
    /// with a uniform deviate).
    #[inline]
    pub fn bell(&mut self) -> f64 {
        let x = self.next_u64();
        let sum = (x & 0xffff) + ((x >> 16) & 0xffff) + ((x >> 32) & 0xffff) + (x >> 48);
        // Each part is uniform on [0, 65535]: mean 4 * 32767.5, variance
        // 4 * (65536^2 - 1) / 12.
        const MEAN: f64 = 4.0 * 32_767.5;
        const INV_SD: f64 = 1.0 / 37_837.227_237_206_48; // sqrt(4 * (65536^2 - 1) / 12)
        (sum as f64 - MEAN) * INV_SD
    }

    /// Shuffles `items` in place (Fisher–Yates).
    pub fn shuffle<T>(&mut self, items: &mut [T]) {
        for i in (1..items.len()).rev() {
            let j = self.below(i + 1);
            items.swap(i, j);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_stream() {
        let mut a = Rng::seed_from_u64(42);
        let mut b = Rng::seed_from_u64(42);
        for _ in 0..1000 {
            assert_eq!(a.next_u64(), b.next_u64());
        }
        let mut c = Rng::seed_from_u64(43);
        assert_ne!(a.next_u64(), c.next_u64());
    }

    #[test]
    fn known_splitmix_values() {
        // Reference values of SplitMix64 starting from 0 (from the published
        // reference implementation): the first output is 0xE220A8397B1DCDAF.
        let mut s = 0u64;
        assert_eq!(splitmix64(&mut s), 0xE220_A839_7B1D_CDAF);
        assert_eq!(splitmix64(&mut s), 0x6E78_9E6A_A1B9_65F4);
    }

    #[test]
    fn state_round_trip_continues_stream() {
        let mut a = Rng::seed_from_u64(7);
        for _ in 0..10 {
            a.next_u64();
        }
        let mut b = Rng::from_state(a.state()).expect("non-zero state");
        for _ in 0..100 {
            assert_eq!(a.next_u64(), b.next_u64());
        }
        assert!(Rng::from_state([0; 4]).is_none());
    }

    #[test]
    fn ranges_and_moments() {
        let mut r = Rng::seed_from_u64(1);
        let mut counts = [0usize; 7];
        let (mut sum, mut sum2) = (0.0, 0.0);
        let n = 100_000;
        for _ in 0..n {
            let f = r.next_f64();
            assert!((0.0..1.0).contains(&f));
            let g = r.next_f32();
            assert!((0.0..1.0).contains(&g));
            counts[r.below(7)] += 1;
            let z = r.normal();
            sum += z;
            sum2 += z * z;
        }
        for c in counts {
            assert!(
                (c as f64 - n as f64 / 7.0).abs() < n as f64 * 0.01,
                "{counts:?}"
            );
        }
        let mean = sum / n as f64;
        let var = sum2 / n as f64 - mean * mean;
        assert!(mean.abs() < 0.02, "mean {mean}");
        assert!((var - 1.0).abs() < 0.03, "var {var}");
        let (mut sum, mut sum2) = (0.0, 0.0);
        for _ in 0..n {
            let b = r.bell();
            assert!(b.abs() <= 12f64.sqrt());
            sum += b;
            sum2 += b * b;
        }
        let mean = sum / n as f64;
        let var = sum2 / n as f64 - mean * mean;
        assert!(mean.abs() < 0.02, "bell mean {mean}");
        assert!((var - 1.0).abs() < 0.03, "bell var {var}");
        assert_eq!(r.below(0), 0);
        assert_eq!(r.below(1), 0);
    }

    #[test]
    fn shuffle_is_a_permutation() {
        let mut r = Rng::seed_from_u64(3);
        let mut v: Vec<u32> = (0..50).collect();
        r.shuffle(&mut v);
        let mut sorted = v.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, (0..50).collect::<Vec<_>>());
        assert_ne!(v, sorted);
    }
}
