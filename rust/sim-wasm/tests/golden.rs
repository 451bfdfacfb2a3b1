//! Golden values that pin the physics, sensors, motors, networks and
//! evaluators across targets and time: two generations of each paper task
//! (small populations, so it stays quick), hashed.
//!
//! `tests/sim-golden.test.ts` repeats exactly these runs against the WASM
//! build through `SimEnvironment` and compares with the same constants, so
//! native and WASM are checked to give the same fitness bit for bit. If only
//! one of the two tests fails, that target drifted; if a change alters every
//! stored run on purpose, renew the constants in both files and say why.

use sim::{files, Evolution, EvolutionTask};

/// Run seed of every golden run.
const SEED: u64 = 3;
/// Generations evaluated per task.
const GENERATIONS: usize = 2;
/// NEAT overrides of the golden runs (as the browser passes them).
const OVERRIDES: &str = r#"{"population_size": 6}"#;

/// Per task: FNV-1a 64 over the raw fitness bits (f64, little endian) and
/// the flag bytes of every genome, generation after generation. The second
/// generation's genomes come from NEAT's reproduction, so this pins NEAT too.
const GOLDEN: [(&str, u64); 4] = [
    ("quadbot-stand", 0xff0d_536c_ab80_a304),
    ("spiderbot-stand", 0xf3b6_be12_ae98_e18a),
    ("humanoid-arm", 0xfa0e_8d05_9495_6b47),
    ("spider-walk", 0x0cb9_6dd8_f95b_5bcc),
];

/// FNV-1a, 64 bit, continuing from `h`: tiny, and the same in the TypeScript test.
fn fnv1a(mut h: u64, bytes: &[u8]) -> u64 {
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

/// The hash of one golden run of `name`.
fn golden_run(name: &str) -> u64 {
    let loaded = files::load_builtin_task(name).unwrap_or_else(|e| panic!("{e}"));
    let task = EvolutionTask::new(loaded).unwrap_or_else(|e| panic!("{e}"));
    let mut cfg = task.neat_config().clone();
    cfg.apply_overrides_json(OVERRIDES)
        .unwrap_or_else(|e| panic!("{e}"));
    let mut evo = Evolution::with_config(task, cfg, SEED).unwrap_or_else(|e| panic!("{e}"));
    let mut h = FNV_OFFSET;
    for _ in 0..GENERATIONS {
        let results = evo.evaluate().unwrap_or_else(|e| panic!("{e}"));
        let fitness: Vec<f64> = results.iter().map(|r| r.fitness).collect();
        let flags: Vec<u8> = results.iter().map(|r| r.flags).collect();
        for f in &fitness {
            h = fnv1a(h, &f.to_bits().to_le_bytes());
        }
        h = fnv1a(h, &flags);
        evo.advance(&fitness, &flags, None, 0)
            .unwrap_or_else(|e| panic!("{e}"));
    }
    h
}

#[test]
fn paper_tasks_match_the_stored_bits() {
    let mut wrong = Vec::new();
    for (name, stored) in GOLDEN {
        let h = golden_run(name);
        println!("(\"{name}\", {h:#018x}),");
        if h != stored {
            wrong.push(name);
        }
    }
    assert!(
        wrong.is_empty(),
        "golden runs differ for {wrong:?} (printed above)"
    );
}
