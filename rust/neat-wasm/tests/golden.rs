//! Golden values that pin the engine's arithmetic across targets and time.
//!
//! The same run is repeated by `tests/wasm-golden.test.ts` against the WASM
//! build through `NeatPopulation`, and both compare with the constants below.
//! So a mismatch means either the native build or the WASM build no longer
//! gives the same bits, or a change altered every stored run (then the
//! constants must be renewed on purpose, in both files, and the change noted).

use neat::experiments::xor;
use neat::{Network, Population};

/// XOR with the experiment's config, seed 7, 30 generations.
const XOR_SEED: u64 = 7;
const XOR_GENERATIONS: usize = 30;
/// FNV-1a 64 of the checkpoint bytes after the run above.
const XOR_CHECKPOINT_FNV1A: u64 = 0xec36_ada7_a8e8_9abf;
/// Bits of the best fitness in the last generation's statistics.
const XOR_LAST_BEST_BITS: u64 = 0x4009_1a24_11ee_d800;

/// FNV-1a, 64 bit: tiny, stable and the same in the TypeScript test.
fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

#[test]
fn xor_run_matches_the_stored_bits() {
    let mut pop = Population::new(xor::config(), 2, 1, XOR_SEED).expect("xor config is valid");
    let mut net = Network::default();
    let mut last_best = f64::NAN;
    for _ in 0..XOR_GENERATIONS {
        let fitness: Vec<f64> = pop
            .genomes()
            .iter()
            .map(|g| {
                net.decode(g).expect("population genomes decode");
                xor::evaluate(&mut net).0
            })
            .collect();
        last_best = pop.advance(&fitness).expect("advance").best_fitness;
    }
    let bytes = pop.to_bytes();
    println!(
        "checkpoint fnv1a = {:#018x}, best bits = {:#018x}",
        fnv1a(&bytes),
        last_best.to_bits()
    );
    assert_eq!(fnv1a(&bytes), XOR_CHECKPOINT_FNV1A);
    assert_eq!(last_best.to_bits(), XOR_LAST_BEST_BITS);
}
