//! A small structure-unaware fuzzer for the decoders of untrusted input
//! (share links, genome files, run files, creature and task files,
//! checkpoints): random inputs and mutations of valid seeds, each fed to a
//! decoder under `catch_unwind`, with the time and the memory every input
//! took measured.
//!
//! Mutations are the classic byte-level ones (bit flips, byte and slice
//! replacement with random or boundary values, truncation, insertion,
//! duplication, splicing with another seed), plus text-aware ones for the
//! text formats (digits replaced by huge or non-finite numbers, quotes and
//! brackets dropped or repeated), since a JSON decoder rejects most random
//! bytes at the first character. Everything is driven by one explicit RNG
//! (NEAT's xoshiro), so a run is reproducible from its seed.

use neat::Rng;
use std::time::{Duration, Instant};

/// A decoder as the fuzzer calls it: bytes in, whether they were accepted.
pub type Decode<'a> = Box<dyn Fn(&[u8]) -> bool + 'a>;

/// One decoder under test.
pub struct Target<'a> {
    /// Name printed in the report (`share link`, `genome file`...).
    pub name: &'static str,
    /// Valid inputs to mutate.
    pub seeds: Vec<Vec<u8>>,
    /// Whether inputs are text (adds the text-aware mutations).
    pub text: bool,
    /// Decodes one input; returns whether it was accepted.
    pub decode: Decode<'a>,
}

/// What one target's run found.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TargetReport {
    /// Inputs fed.
    pub inputs: u64,
    /// Inputs the decoder accepted.
    pub accepted: u64,
    /// Inputs that panicked (must be 0).
    pub panics: u64,
    /// The first panicking input, for a regression test.
    pub first_panic: Option<Vec<u8>>,
    /// Longest time one input took.
    pub max_time: Duration,
    /// Largest input fed (bytes).
    pub max_input_bytes: usize,
    /// Most memory one input held at once (bytes above what was allocated
    /// before it), when a [`MemoryProbe`] was given.
    pub max_memory_bytes: usize,
}

/// Reads the process's heap use (a counting global allocator in the binary).
#[derive(Clone, Copy)]
pub struct MemoryProbe {
    /// Starts a measurement: the peak is reset to what is allocated now.
    pub reset: fn() -> usize,
    /// The peak allocated since the last reset.
    pub peak: fn() -> usize,
}

const INTERESTING: [&[u8]; 14] = [
    b"0",
    b"-1",
    b"1e308",
    b"1e999",
    b"-1e999",
    b"NaN",
    b"18446744073709551616",
    b"4294967295",
    b"null",
    b"\"\"",
    b"[]",
    b"{}",
    b"\xff\xff\xff\xff\x0f",
    b"\x80\x80\x80\x80\x80\x80\x80\x80\x80\x01",
];

fn below(rng: &mut Rng, n: usize) -> usize {
    if n == 0 {
        0
    } else {
        (rng.next_u64() % n as u64) as usize
    }
}

/// A mutated copy of `base` (or, one time in sixteen, random bytes).
pub fn mutate(rng: &mut Rng, base: &[u8], other: &[u8], text: bool, max_len: usize) -> Vec<u8> {
    if below(rng, 16) == 0 {
        let n = below(rng, 256);
        return (0..n).map(|_| rng.next_u64() as u8).collect();
    }
    let mut v = base.to_vec();
    let rounds = 1 + below(rng, 4);
    for _ in 0..rounds {
        let len = v.len();
        match below(rng, if text { 10 } else { 8 }) {
            0 if len > 0 => {
                let i = below(rng, len);
                v[i] ^= 1 << below(rng, 8);
            }
            1 if len > 0 => {
                let i = below(rng, len);
                v[i] = rng.next_u64() as u8;
            }
            2 => v.truncate(below(rng, len + 1)),
            3 => {
                let i = below(rng, len + 1);
                let word = INTERESTING[below(rng, INTERESTING.len())];
                v.splice(i..i, word.iter().copied());
            }
            4 if len > 0 => {
                let a = below(rng, len);
                let b = (a + 1 + below(rng, 64)).min(len);
                let copy = v[a..b].to_vec();
                let at = below(rng, len + 1);
                v.splice(at..at, copy);
            }
            5 if len > 0 => {
                let a = below(rng, len);
                let b = (a + 1 + below(rng, 64)).min(len);
                v.drain(a..b);
            }
            6 if !other.is_empty() => {
                let cut = below(rng, len + 1);
                let from = below(rng, other.len());
                v.truncate(cut);
                v.extend_from_slice(&other[from..]);
            }
            7 if len > 0 => {
                // A run of one byte value: zeros, 0xff or 0x80 stress varints and counts.
                let i = below(rng, len);
                let n = 1 + below(rng, 16);
                let b = [0u8, 0xff, 0x80][below(rng, 3)];
                v[i..(i + n).min(len)].fill(b);
            }
            8 => {
                // Text: replace a number with an interesting one.
                if let Some(i) = (0..len)
                    .map(|_| below(rng, len))
                    .find(|&i| v[i].is_ascii_digit())
                {
                    let mut j = i;
                    while j < len && (v[j].is_ascii_digit() || v[j] == b'.') {
                        j += 1;
                    }
                    let word = INTERESTING[below(rng, 9)];
                    v.splice(i..j, word.iter().copied());
                }
            }
            9 if len > 0 => {
                // Text: drop or repeat structure.
                let i = below(rng, len);
                let c = [b'"', b'{', b'}', b'[', b']', b',', b':'][below(rng, 7)];
                if below(rng, 2) == 0 {
                    v[i] = c;
                } else {
                    let n = 1 + below(rng, 200);
                    v.splice(i..i, std::iter::repeat_n(c, n));
                }
            }
            _ => {}
        }
    }
    v.truncate(max_len);
    v
}

/// Feeds `iterations` inputs to `target` (its seeds first, then mutations).
/// Panics are caught and counted; the panic hook should be silenced by the
/// caller so a report is readable.
pub fn run_target(
    target: &Target,
    iterations: u64,
    seed: u64,
    max_len: usize,
    memory: Option<MemoryProbe>,
) -> TargetReport {
    let mut rng = Rng::seed_from_u64(seed);
    let mut report = TargetReport::default();
    let feed = |input: &[u8], report: &mut TargetReport| {
        let base = memory.map_or(0, |m| (m.reset)());
        let t0 = Instant::now();
        let outcome =
            std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| (target.decode)(input)));
        let dt = t0.elapsed();
        if let Some(m) = memory {
            report.max_memory_bytes = report.max_memory_bytes.max((m.peak)().saturating_sub(base));
        }
        report.inputs += 1;
        report.max_time = report.max_time.max(dt);
        report.max_input_bytes = report.max_input_bytes.max(input.len());
        match outcome {
            Ok(true) => report.accepted += 1,
            Ok(false) => {}
            Err(_) => {
                report.panics += 1;
                if report.first_panic.is_none() {
                    report.first_panic = Some(input.to_vec());
                }
            }
        }
    };
    for s in &target.seeds {
        feed(s, &mut report);
    }
    let empty: Vec<u8> = Vec::new();
    while report.inputs < iterations {
        let base = if target.seeds.is_empty() {
            &empty
        } else {
            &target.seeds[below(&mut rng, target.seeds.len())]
        };
        let other = if target.seeds.is_empty() {
            &empty
        } else {
            &target.seeds[below(&mut rng, target.seeds.len())]
        };
        let input = mutate(&mut rng, base, other, target.text, max_len);
        feed(&input, &mut report);
    }
    report
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn catches_and_counts_panics() {
        let t = Target {
            name: "panics on a zero byte",
            seeds: vec![b"abc".to_vec()],
            text: false,
            decode: Box::new(|b: &[u8]| {
                assert!(!b.contains(&0), "zero byte");
                true
            }),
        };
        let hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        let r = run_target(&t, 2000, 1, 1024, None);
        std::panic::set_hook(hook);
        assert_eq!(r.inputs, 2000);
        assert!(r.panics > 0);
        assert!(r.first_panic.is_some_and(|p| p.contains(&0)));
        assert!(r.accepted > 0 && r.accepted < 2000);
    }

    #[test]
    fn is_reproducible_from_its_seed() {
        let mut a = Rng::seed_from_u64(9);
        let mut b = Rng::seed_from_u64(9);
        for _ in 0..100 {
            assert_eq!(
                mutate(&mut a, b"{\"x\": 12}", b"[1]", true, 64),
                mutate(&mut b, b"{\"x\": 12}", b"[1]", true, 64)
            );
        }
    }
}
