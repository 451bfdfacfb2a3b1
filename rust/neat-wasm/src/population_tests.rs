//! Unit tests of `population.rs` (kept apart so the population code stays shorter).
use super::*;

#[test]
fn apportion_is_exact_and_proportional() {
    let mut out = Vec::new();
    apportion(&[1.0, 1.0, 1.0], 10, &mut out);
    assert_eq!(out, vec![4, 3, 3]);
    apportion(&[3.0, 1.0], 150, &mut out);
    assert_eq!(out, vec![113, 37]);
    apportion(&[0.0, 0.0], 5, &mut out);
    assert_eq!(out.iter().sum::<usize>(), 5);
    apportion(&[1e-300, 1.0, 0.0], 7, &mut out);
    assert_eq!(out, vec![0, 7, 0]);
}

fn small_cfg() -> NeatConfig {
    NeatConfig {
        population_size: 40,
        initial_hidden: 0,
        allow_recurrent: false,
        add_node_prob: 0.2,
        add_connection_prob: 0.3,
        ..NeatConfig::default()
    }
}

#[test]
fn population_size_is_kept_and_genomes_valid() {
    let mut pop = Population::new(small_cfg(), 3, 2, 11).expect("pop");
    let mut rng = Rng::seed_from_u64(99);
    for _ in 0..30 {
        let fit: Vec<f64> = (0..pop.size())
            .map(|_| rng.next_f64() * 10.0 - 3.0)
            .collect();
        let stats = pop.advance(&fit).expect("advance");
        assert_eq!(pop.size(), 40);
        let total: usize = stats.species.iter().map(|s| s.size).sum();
        assert_eq!(total, 40);
        for g in pop.genomes() {
            g.validate_for(false).expect("valid genome");
        }
        let mut seen = [0; 40];
        for sp in pop.species() {
            for &m in &sp.members {
                seen[m] += 1;
            }
        }
        assert!(seen.iter().all(|&c| c == 1), "every genome in one species");
    }
    assert_eq!(pop.generation(), 30);
    assert_eq!(pop.evaluations(), 1200);
}

#[test]
fn champion_survives_unchanged() {
    let mut pop = Population::new(small_cfg(), 2, 1, 5).expect("pop");
    let mut rng = Rng::seed_from_u64(1);
    for _ in 0..10 {
        let fit: Vec<f64> = (0..pop.size()).map(|_| rng.next_f64()).collect();
        let best = fit.iter().cloned().fold(f64::MIN, f64::max);
        let best_i = fit.iter().position(|&f| f == best).expect("best");
        let best_genome = pop.genomes()[best_i].clone();
        pop.advance(&fit).expect("advance");
        assert!(
            pop.genomes().contains(&best_genome),
            "elitism keeps the best"
        );
    }
}

#[test]
fn bad_fitness_is_refused() {
    let mut pop = Population::new(small_cfg(), 2, 1, 5).expect("pop");
    let err = pop.advance(&[1.0; 3]).unwrap_err();
    assert_eq!(
        err.to_string(),
        "expected 40 fitness values (one per genome), got 3"
    );
    let mut fit = vec![1.0; 40];
    fit[7] = f64::NAN;
    let err = pop.advance(&fit).unwrap_err();
    assert!(err.to_string().contains("genome 7"), "{err}");
    assert_eq!(pop.generation(), 0, "a refused advance changes nothing");
}

#[test]
fn stagnant_species_are_removed_but_best_protected() {
    let cfg = NeatConfig {
        stagnation_limit: 3,
        compatibility_threshold: 0.05,
        target_species: 0,
        ..small_cfg()
    };
    let mut pop = Population::new(cfg, 2, 1, 3).expect("pop");
    assert!(
        pop.species().len() > 1,
        "tight threshold gives several species"
    );
    // The first species scores 2, everyone else 1, every generation: after
    // the first generation nobody improves, so every species stagnates and
    // only the protected best (the first) may outlive the limit.
    let best_id = pop.species()[0].id;
    let mut removed = 0;
    for generation in 0..8 {
        let mut fit = vec![1.0; pop.size()];
        let best = pop
            .species()
            .iter()
            .find(|sp| sp.id == best_id)
            .expect("the best species is still there");
        for &m in &best.members {
            fit[m] = 2.0;
        }
        let stats = pop.advance(&fit).expect("advance");
        removed += stats.stagnant_species_removed;
        assert!(
            pop.species().iter().any(|sp| sp.id == best_id),
            "generation {generation}: the best species was removed"
        );
    }
    assert!(removed > 0, "stagnant species were removed");
}

#[test]
fn speciation_separates_distant_topologies() {
    let cfg = NeatConfig {
        target_species: 0,
        compatibility_threshold: 1.0,
        ..small_cfg()
    };
    let mut pop = Population::new(cfg, 2, 1, 3).expect("pop");
    assert_eq!(pop.species().len(), 1, "identical topologies: one species");
    // Grow four extra nodes in the second half: 8 new genes, distance >= 8.
    let mut tracker = pop.tracker.clone();
    let mut rng = Rng::seed_from_u64(1);
    let grown_cfg = pop.config.clone();
    for g in pop.genomes[20..].iter_mut() {
        for _ in 0..4 {
            crate::mutation::add_node(g, &grown_cfg, &mut tracker, &mut rng);
        }
    }
    let hints = vec![0; 40];
    pop.speciate(&hints);
    assert!(pop.species().len() >= 2);
    for sp in pop.species() {
        let grown = sp.members.iter().filter(|&&m| m >= 20).count();
        assert!(
            grown == 0 || grown == sp.members.len(),
            "species mix topologies"
        );
    }
}

#[test]
fn seeded_from_a_genome() {
    let mut pop = Population::new(small_cfg(), 2, 1, 3).expect("pop");
    let mut rng = Rng::seed_from_u64(2);
    for _ in 0..5 {
        let f: Vec<f64> = (0..pop.size()).map(|_| rng.next_f64()).collect();
        pop.advance(&f).expect("advance");
    }
    let g = pop.champion().expect("champion").clone();
    let seeded = Population::from_genome(small_cfg(), &g, 9).expect("seeded");
    assert_eq!(seeded.genomes()[0], g);
    assert!(seeded.tracker().next_node_id() > g.max_node_id());
    assert_eq!(seeded.generation(), 0);
    for s in seeded.genomes() {
        assert_eq!(s.connections().len(), g.connections().len());
    }
    let err = Population::from_genome(
        NeatConfig {
            population_size: 10,
            max_nodes: 3,
            ..small_cfg()
        },
        &g,
        1,
    )
    .unwrap_err();
    assert!(err.to_string().contains("max_nodes"), "{err}");
}

#[test]
fn config_changes_between_generations() {
    let mut pop = Population::new(small_cfg(), 2, 1, 3).expect("pop");
    let changed = NeatConfig {
        add_node_prob: 0.5,
        ..small_cfg()
    };
    pop.set_config(changed.clone()).expect("allowed");
    assert_eq!(pop.config(), &changed);
    let err = pop
        .set_config(NeatConfig {
            population_size: 41,
            ..small_cfg()
        })
        .unwrap_err();
    assert!(err.to_string().contains("population_size"), "{err}");
    pop.set_config(NeatConfig {
        allow_recurrent: true,
        ..small_cfg()
    })
    .expect("switching recurrence on is fine");
    let err = pop.set_config(small_cfg()).unwrap_err();
    assert!(err.to_string().contains("allow_recurrent"), "{err}");
    assert!(pop
        .set_config(NeatConfig {
            add_node_prob: 2.0,
            ..small_cfg()
        })
        .is_err());
    assert!(
        pop.config().allow_recurrent,
        "refused changes leave the config"
    );
}

#[test]
fn threshold_adapts_towards_target() {
    let cfg = NeatConfig {
        target_species: 4,
        compatibility_threshold: 50.0,
        threshold_step: 5.0,
        ..small_cfg()
    };
    let mut pop = Population::new(cfg, 2, 1, 3).expect("pop");
    let t0 = pop.compatibility_threshold();
    let fit = vec![1.0; pop.size()];
    pop.advance(&fit).expect("advance");
    assert!(
        pop.compatibility_threshold() < t0,
        "one species: threshold drops"
    );
}
