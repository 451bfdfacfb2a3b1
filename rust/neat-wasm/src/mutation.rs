//! Mutation operators: weights (perturb and replace), add connection, add node
//! (split a connection), AccNEAT's delete connection and delete node, enable and
//! re-enable, and change of activation function.
//!
//! [`mutate`] applies them in the order of Stanley's and AccNEAT's code: at most
//! one structural mutation per offspring (add node, else add connection, else
//! delete connection, else delete node), and only when none happened the weight,
//! enable and activation mutations. Every operator keeps the genome valid
//! ([`Genome::validate`]); in feed-forward mode no operator can close a cycle.

use crate::config::NeatConfig;
use crate::cycles::CycleScratch;
use crate::genome::{random_weight, ConnectionGene, Genome, NodeGene, NodeKind};
use crate::innovation::InnovationTracker;
use crate::rng::Rng;

/// Which mutation [`mutate`] applied, for tests and statistics.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MutationKind {
    /// A connection was split by a new node.
    AddNode,
    /// A new connection was added.
    AddConnection,
    /// A connection was removed.
    DeleteConnection,
    /// A hidden node and its connections were removed.
    DeleteNode,
    /// Only non-structural changes (weights, enable flags, activations).
    NonStructural,
}

/// Applies one round of mutation to an offspring (see the module docs).
pub fn mutate(
    g: &mut Genome,
    cfg: &NeatConfig,
    tracker: &mut InnovationTracker,
    rng: &mut Rng,
) -> MutationKind {
    if rng.chance(cfg.add_node_prob) && add_node(g, cfg, tracker, rng) {
        return MutationKind::AddNode;
    }
    if rng.chance(cfg.add_connection_prob) && add_connection(g, cfg, tracker, rng) {
        return MutationKind::AddConnection;
    }
    if rng.chance(cfg.delete_connection_prob) && delete_connection(g, rng) {
        return MutationKind::DeleteConnection;
    }
    if rng.chance(cfg.delete_node_prob) && delete_node(g, rng) {
        return MutationKind::DeleteNode;
    }
    if rng.chance(cfg.weight_mutate_prob) {
        mutate_weights(g, cfg, rng);
    }
    if rng.chance(cfg.toggle_enable_prob) {
        toggle_enable(g, rng);
    }
    if rng.chance(cfg.reenable_prob) {
        reenable(g, rng);
    }
    if rng.chance(cfg.activation_mutate_prob) {
        mutate_activation(g, cfg, rng);
    }
    MutationKind::NonStructural
}

/// Perturbs (adds a bell-shaped deviate of standard deviation
/// `weight_perturb_power`, see [`Rng::bell`]) or replaces (draws
/// `N(0, weight_init_stdev)`) each weight with probability `weight_gene_prob`.
pub fn mutate_weights(g: &mut Genome, cfg: &NeatConfig, rng: &mut Rng) {
    let max = cfg.weight_max as f32;
    let power = cfg.weight_perturb_power;
    let every_gene = cfg.weight_gene_prob >= 1.0;
    for c in &mut g.connections {
        if !every_gene && !rng.chance(cfg.weight_gene_prob) {
            continue;
        }
        if rng.chance(cfg.weight_perturb_prob) {
            c.weight = (c.weight + (rng.bell() * power) as f32).clamp(-max, max);
        } else {
            c.weight = random_weight(rng, cfg.weight_init_stdev, cfg.weight_max);
        }
    }
}

/// Splits a random enabled connection `a -> b` into `a -> new -> b`: the old
/// gene is disabled, the link in gets weight 1 and the link out the old weight,
/// so the network's behaviour barely changes (NEAT's add-node). Returns whether
/// a node was added.
pub fn add_node(
    g: &mut Genome,
    cfg: &NeatConfig,
    tracker: &mut InnovationTracker,
    rng: &mut Rng,
) -> bool {
    if g.nodes.len() >= cfg.max_nodes || g.connections.len() + 2 > cfg.max_connections {
        return false;
    }
    let enabled = g.enabled_count();
    if enabled == 0 {
        return false;
    }
    let pick = rng.below(enabled);
    let Some(index) = g
        .connections
        .iter()
        .enumerate()
        .filter(|(_, c)| c.enabled)
        .nth(pick)
        .map(|(i, _)| i)
    else {
        return false;
    };
    let old = g.connections[index];
    let split = match tracker.split(old.innovation) {
        Some(s) if g.node_index(s.node).is_none() => Some(s),
        Some(_) => tracker.fresh_split(),
        None => None,
    };
    let Some(split) = split else {
        return false;
    };
    g.connections[index].enabled = false;
    g.insert_node(NodeGene {
        id: split.node,
        kind: NodeKind::Hidden,
        activation: cfg.hidden_activation,
    });
    g.insert_connection(ConnectionGene {
        innovation: split.into,
        from: old.from,
        to: split.node,
        weight: 1.0,
        enabled: true,
    });
    g.insert_connection(ConnectionGene {
        innovation: split.out_of,
        from: split.node,
        to: old.to,
        weight: old.weight,
        enabled: true,
    });
    true
}

/// Adds a new connection between two unconnected nodes (any source; a hidden
/// or output target), trying `add_connection_attempts` random pairs. In
/// feed-forward mode pairs that would close a cycle are skipped. Returns whether
/// a connection was added.
pub fn add_connection(
    g: &mut Genome,
    cfg: &NeatConfig,
    tracker: &mut InnovationTracker,
    rng: &mut Rng,
) -> bool {
    if g.connections.len() >= cfg.max_connections {
        return false;
    }
    let first_sink = g.inputs as usize + 1;
    let sinks = g.nodes.len() - first_sink;
    let mut scratch = CycleScratch::default();
    for _ in 0..cfg.add_connection_attempts {
        let from = g.nodes[rng.below(g.nodes.len())].id;
        let to = g.nodes[first_sink + rng.below(sinks)].id;
        if g.has_connection(from, to) {
            continue;
        }
        if !cfg.allow_recurrent && g.creates_cycle(from, to, &mut scratch) {
            continue;
        }
        let Some(innovation) = tracker.link(from, to) else {
            return false;
        };
        if g.connections.iter().any(|c| c.innovation == innovation) {
            // Cannot happen for a fresh number; refuse rather than duplicate.
            continue;
        }
        g.insert_connection(ConnectionGene {
            innovation,
            from,
            to,
            weight: random_weight(rng, cfg.weight_init_stdev, cfg.weight_max),
            enabled: true,
        });
        return true;
    }
    false
}

/// AccNEAT's delete-link: removes one random connection, and with it any hidden
/// node left without connections. Returns whether a connection was removed.
pub fn delete_connection(g: &mut Genome, rng: &mut Rng) -> bool {
    if g.connections.is_empty() {
        return false;
    }
    let removed = g.connections.remove(rng.below(g.connections.len()));
    for id in [removed.from, removed.to] {
        remove_if_orphan(g, id);
    }
    true
}

fn remove_if_orphan(g: &mut Genome, id: u32) {
    let Some(index) = g.node_index(id) else {
        return;
    };
    if g.nodes[index].kind != NodeKind::Hidden {
        return;
    }
    if g.connections.iter().any(|c| c.from == id || c.to == id) {
        return;
    }
    g.nodes.remove(index);
}

/// AccNEAT's delete-node: removes one random hidden node and every connection
/// to or from it. Returns whether a node was removed.
pub fn delete_node(g: &mut Genome, rng: &mut Rng) -> bool {
    let hidden = g.hidden_count();
    if hidden == 0 {
        return false;
    }
    let index = g.fixed_nodes() + rng.below(hidden);
    let id = g.nodes.remove(index).id;
    g.connections.retain(|c| c.from != id && c.to != id);
    true
}

/// Flips the enabled flag of one random connection.
pub fn toggle_enable(g: &mut Genome, rng: &mut Rng) -> bool {
    if g.connections.is_empty() {
        return false;
    }
    let i = rng.below(g.connections.len());
    g.connections[i].enabled = !g.connections[i].enabled;
    true
}

/// Enables one random disabled connection.
pub fn reenable(g: &mut Genome, rng: &mut Rng) -> bool {
    let disabled = g.connections.len() - g.enabled_count();
    if disabled == 0 {
        return false;
    }
    let pick = rng.below(disabled);
    if let Some(c) = g.connections.iter_mut().filter(|c| !c.enabled).nth(pick) {
        c.enabled = true;
        return true;
    }
    false
}

/// Gives one random hidden node a random function from `activation_options`.
/// Output nodes keep `output_activation`, the range the motors expect.
pub fn mutate_activation(g: &mut Genome, cfg: &NeatConfig, rng: &mut Rng) -> bool {
    let hidden = g.hidden_count();
    if hidden == 0 || cfg.activation_options.is_empty() {
        return false;
    }
    let index = g.fixed_nodes() + rng.below(hidden);
    let options = &cfg.activation_options;
    g.nodes[index].activation = options[rng.below(options.len())];
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::InitialConnection;

    fn setup(recurrent: bool) -> (NeatConfig, Genome, InnovationTracker, Rng) {
        let cfg = NeatConfig {
            allow_recurrent: recurrent,
            initial_hidden: 0,
            initial_connection: InitialConnection::Full,
            ..NeatConfig::default()
        };
        let mut rng = Rng::seed_from_u64(5);
        let g = Genome::initial(&cfg, 3, 2, &mut rng);
        let t = InnovationTracker::new(g.max_node_id() + 1, g.max_innovation().unwrap_or(0) + 1);
        (cfg, g, t, rng)
    }

    #[test]
    fn add_node_splits_and_preserves_weight() {
        let (cfg, mut g, mut t, mut rng) = setup(false);
        let before = g.connections().len();
        assert!(add_node(&mut g, &cfg, &mut t, &mut rng));
        assert_eq!(g.connections().len(), before + 2);
        assert_eq!(g.hidden_count(), 1);
        let disabled: Vec<_> = g.connections().iter().filter(|c| !c.enabled).collect();
        assert_eq!(disabled.len(), 1);
        let old = *disabled[0];
        let new_id = g.nodes().last().expect("node").id;
        let into = g.connections().iter().find(|c| c.to == new_id).expect("in");
        let out = g
            .connections()
            .iter()
            .find(|c| c.from == new_id)
            .expect("out");
        assert_eq!((into.from, into.weight), (old.from, 1.0));
        assert_eq!((out.to, out.weight), (old.to, old.weight));
        g.validate_for(false).expect("valid");
    }

    #[test]
    fn same_split_in_a_generation_shares_numbers() {
        let (cfg, g, mut t, mut rng) = setup(false);
        // Split the same connection in two copies with the same stream position.
        let mut a = g.clone();
        let mut b = g.clone();
        let mut rng_b = rng.clone();
        add_node(&mut a, &cfg, &mut t, &mut rng);
        add_node(&mut b, &cfg, &mut t, &mut rng_b);
        assert_eq!(a, b);
        t.start_generation();
        let mut c = g.clone();
        let mut rng_c = Rng::seed_from_u64(5);
        Genome::initial(&cfg, 3, 2, &mut rng_c);
        add_node(&mut c, &cfg, &mut t, &mut rng_c);
        assert_ne!(a.nodes().last(), c.nodes().last());
    }

    #[test]
    fn delete_operators() {
        let (cfg, mut g, mut t, mut rng) = setup(false);
        assert!(!delete_node(&mut g, &mut rng), "no hidden node to delete");
        add_node(&mut g, &cfg, &mut t, &mut rng);
        let n = g.connections().len();
        assert!(delete_node(&mut g, &mut rng));
        assert_eq!(g.hidden_count(), 0);
        assert_eq!(g.connections().len(), n - 2);
        g.validate().expect("valid");
        let n = g.connections().len();
        assert!(delete_connection(&mut g, &mut rng));
        assert_eq!(g.connections().len(), n - 1);
        g.validate().expect("valid");
    }

    #[test]
    fn delete_connection_removes_orphans() {
        let (cfg, mut g, mut t, mut rng) = setup(false);
        add_node(&mut g, &cfg, &mut t, &mut rng);
        while g.connections().iter().any(|c| c.from > 5 || c.to > 5) {
            delete_connection(&mut g, &mut rng);
        }
        assert_eq!(g.hidden_count(), 0, "hidden node without links was removed");
        g.validate().expect("valid");
    }

    #[test]
    fn add_connection_respects_feed_forward() {
        let (mut cfg, mut g, mut t, mut rng) = setup(false);
        cfg.max_connections = 1000;
        for _ in 0..10 {
            add_node(&mut g, &cfg, &mut t, &mut rng);
        }
        for _ in 0..300 {
            add_connection(&mut g, &cfg, &mut t, &mut rng);
            g.validate_for(false).expect("valid and acyclic");
        }
        // Feed-forward saturates well short of a complete digraph.
        let n = g.nodes().len();
        assert!(g.connections().len() < n * n);
    }

    #[test]
    fn weight_mutation_perturbs_within_bounds() {
        let (mut cfg, mut g, _, mut rng) = setup(false);
        cfg.weight_max = 2.0;
        cfg.weight_gene_prob = 1.0;
        let before: Vec<f32> = g.connections().iter().map(|c| c.weight).collect();
        for _ in 0..50 {
            mutate_weights(&mut g, &cfg, &mut rng);
        }
        let after: Vec<f32> = g.connections().iter().map(|c| c.weight).collect();
        assert!(
            before.iter().zip(&after).all(|(a, b)| a != b),
            "every gene changed"
        );
        assert!(after.iter().all(|w| w.abs() <= 2.0), "{after:?}");
        cfg.weight_gene_prob = 0.0;
        let frozen = g.clone();
        mutate_weights(&mut g, &cfg, &mut rng);
        assert_eq!(g, frozen, "gene probability 0 changes nothing");
    }

    #[test]
    fn enable_flags_and_activation() {
        let (cfg, mut g, mut t, mut rng) = setup(false);
        assert!(!reenable(&mut g, &mut rng), "nothing disabled yet");
        assert!(toggle_enable(&mut g, &mut rng));
        assert_eq!(g.enabled_count(), g.connections().len() - 1);
        assert!(reenable(&mut g, &mut rng));
        assert_eq!(g.enabled_count(), g.connections().len());
        assert!(!mutate_activation(&mut g, &cfg, &mut rng), "no hidden node");
        add_node(&mut g, &cfg, &mut t, &mut rng);
        let cfg = NeatConfig {
            activation_options: vec![crate::Activation::Gauss],
            ..cfg
        };
        assert!(mutate_activation(&mut g, &cfg, &mut rng));
        let hidden = &g.nodes()[g.fixed_nodes()];
        assert_eq!(hidden.activation, crate::Activation::Gauss);
        assert!(g.nodes()[..g.fixed_nodes()]
            .iter()
            .all(|n| n.activation != crate::Activation::Gauss));
    }

    #[test]
    fn growth_stops_at_the_limits() {
        let (mut cfg, mut g, mut t, mut rng) = setup(true);
        cfg.max_nodes = g.nodes().len() + 2;
        cfg.max_connections = 1000;
        for _ in 0..10 {
            add_node(&mut g, &cfg, &mut t, &mut rng);
        }
        assert_eq!(g.nodes().len(), cfg.max_nodes);
        cfg.max_connections = g.connections().len() + 3;
        for _ in 0..50 {
            add_connection(&mut g, &cfg, &mut t, &mut rng);
        }
        assert_eq!(g.connections().len(), cfg.max_connections);
    }

    #[test]
    fn ten_thousand_random_mutations_stay_valid() {
        for recurrent in [false, true] {
            let (mut cfg, g0, mut t, mut rng) = setup(recurrent);
            cfg.add_node_prob = 0.2;
            cfg.add_connection_prob = 0.3;
            cfg.delete_connection_prob = 0.2;
            cfg.delete_node_prob = 0.1;
            cfg.toggle_enable_prob = 0.2;
            cfg.reenable_prob = 0.2;
            cfg.activation_mutate_prob = 0.3;
            cfg.max_nodes = 60;
            cfg.max_connections = 300;
            let mut g = g0.clone();
            let mut kinds = [0usize; 5];
            for i in 0..10_000 {
                if i % 500 == 0 {
                    t.start_generation();
                }
                let k = mutate(&mut g, &cfg, &mut t, &mut rng);
                kinds[k as usize] += 1;
                if let Err(e) = g.validate_for(recurrent) {
                    panic!("mutation {i} ({k:?}) broke the genome: {e}");
                }
                assert!(g.nodes().len() <= cfg.max_nodes);
                assert!(g.connections().len() <= cfg.max_connections);
            }
            assert!(
                kinds.iter().all(|&k| k > 100),
                "every operator ran: {kinds:?}"
            );
        }
    }
}
