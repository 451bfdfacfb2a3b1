//! The benchmark experiments solve their tasks (short runs; the full figures
//! come from `bench_neat`).

use neat::experiments::{double_pole, xor};
use neat::Network;

#[test]
fn xor_is_solved_by_short_runs() {
    let cfg = xor::config();
    for seed in 0..5 {
        let r = xor::run(&cfg, seed, 150).expect("run");
        assert!(r.solved, "seed {seed} did not solve XOR in 150 generations");
        let g = r.genome.expect("solution");
        let (fitness, solved) = xor::evaluate(&mut Network::from_genome(&g).expect("net"));
        assert!(solved && fitness > 3.0);
        assert!(r.hidden_nodes >= 1, "XOR needs a hidden node");
        g.validate_for(false).expect("valid feed-forward solution");
    }
}

#[test]
fn double_pole_is_solved() {
    let cfg = double_pole::config();
    let r = double_pole::run(&cfg, 0, 100).expect("run");
    assert!(r.solved, "double-pole seed 0 unsolved");
    let g = r.genome.expect("solution");
    let steps = double_pole::evaluate(&mut Network::from_genome(&g).expect("net"), 100_000);
    assert_eq!(steps, 100_000);
}
