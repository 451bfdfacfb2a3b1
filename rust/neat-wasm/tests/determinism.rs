//! Determinism: one config and seed give one run; a checkpoint (JSON or binary)
//! resumes bit for bit; populations in one process are independent.

use neat::experiments::xor;
use neat::{NeatConfig, Network, Population};

/// A fitness that depends on the networks' behaviour (so structure matters)
/// for a creature-like shape: 5 inputs, 4 outputs, recurrent allowed.
fn behaviour_fitness(pop: &Population) -> Vec<f64> {
    pop.genomes()
        .iter()
        .map(|g| {
            let mut net = Network::from_genome(g).expect("valid");
            let mut out = [0.0f32; 4];
            let mut total = 0.0f64;
            for t in 0..20 {
                let x = (t as f32 * 0.3).sin();
                net.activate(&[x, -x, 0.5, x * x, 1.0], &mut out);
                total += f64::from(out[0] - out[1] + out[2] * out[3]);
            }
            total
        })
        .collect()
}

fn creature_cfg() -> NeatConfig {
    NeatConfig {
        population_size: 60,
        add_node_prob: 0.1,
        add_connection_prob: 0.2,
        ..NeatConfig::default()
    }
}

fn run(cfg: &NeatConfig, seed: u64, generations: usize) -> (Population, Vec<String>) {
    let mut pop = Population::new(cfg.clone(), 5, 4, seed).expect("pop");
    let mut stats = Vec::new();
    for _ in 0..generations {
        let f = behaviour_fitness(&pop);
        stats.push(serde_json::to_string(&pop.advance(&f).expect("advance")).expect("json"));
    }
    (pop, stats)
}

#[test]
fn same_seed_same_run() {
    let cfg = creature_cfg();
    let (a, sa) = run(&cfg, 42, 25);
    let (b, sb) = run(&cfg, 42, 25);
    assert_eq!(sa, sb);
    assert_eq!(a, b);
    assert_eq!(a.to_bytes(), b.to_bytes());
    let (c, _) = run(&cfg, 43, 25);
    assert_ne!(a.genomes(), c.genomes(), "another seed, another run");
}

#[test]
fn checkpoint_resumes_bit_identically() {
    let cfg = creature_cfg();
    let (full, full_stats) = run(&cfg, 7, 30);

    let (half, half_stats) = run(&cfg, 7, 15);
    assert_eq!(half_stats[..], full_stats[..15]);
    for (label, mut resumed) in [
        (
            "json",
            Population::from_json(&half.to_json()).expect("json restore"),
        ),
        (
            "binary",
            Population::from_bytes(&half.to_bytes()).expect("binary restore"),
        ),
    ] {
        assert_eq!(resumed, half, "{label}: restored state equals saved state");
        let mut stats = half_stats.clone();
        for _ in 15..30 {
            let f = behaviour_fitness(&resumed);
            stats
                .push(serde_json::to_string(&resumed.advance(&f).expect("advance")).expect("json"));
        }
        assert_eq!(stats, full_stats, "{label}: same statistics");
        assert_eq!(resumed, full, "{label}: same final state");
        assert_eq!(resumed.to_bytes(), full.to_bytes(), "{label}: same bytes");
    }
}

#[test]
fn populations_in_one_process_are_independent() {
    let cfg = xor::config();
    let solo = |seed| {
        let mut p = Population::new(cfg.clone(), 2, 1, seed).expect("pop");
        for _ in 0..15 {
            let f: Vec<f64> = p
                .genomes()
                .iter()
                .map(|g| xor::evaluate(&mut Network::from_genome(g).expect("net")).0)
                .collect();
            p.advance(&f).expect("advance");
        }
        p
    };
    let (a_alone, b_alone) = (solo(1), solo(2));
    let mut a = Population::new(cfg.clone(), 2, 1, 1).expect("pop");
    let mut b = Population::new(cfg.clone(), 2, 1, 2).expect("pop");
    for _ in 0..15 {
        for p in [&mut a, &mut b] {
            let f: Vec<f64> = p
                .genomes()
                .iter()
                .map(|g| xor::evaluate(&mut Network::from_genome(g).expect("net")).0)
                .collect();
            p.advance(&f).expect("advance");
        }
    }
    assert_eq!(a, a_alone);
    assert_eq!(b, b_alone);
}

#[test]
fn xor_runs_are_reproducible() {
    let cfg = xor::config();
    let r1 = xor::run(&cfg, 3, 100).expect("run");
    let r2 = xor::run(&cfg, 3, 100).expect("run");
    assert_eq!(r1, r2);
}
