//! Crossover: genes aligned by innovation number (Stanley & Miikkulainen 2002,
//! section 3.2 and figure 4).
//!
//! Matching genes are inherited at random from either parent; disjoint and excess
//! genes come from the fitter parent, or from both when the fitnesses are equal.
//! A matching gene disabled in either parent is disabled in the child with
//! probability `disabled_gene_inherit_prob` (0.75). Both parents are sorted by
//! innovation, so alignment is one linear merge.
//!
//! With equal fitness the genes of the second parent that the first lacks are
//! added last and only when they keep the child valid: a link already present
//! under another innovation is skipped, and in feed-forward mode so is a link
//! that would close a cycle.

use crate::config::NeatConfig;
use crate::cycles::{creates_cycle_in, CycleScratch};
use crate::genome::{ConnectionGene, Genome, NodeGene};
use crate::rng::Rng;

/// Hands out random bits one at a time from a 64-bit word, so that the coin
/// flips of long matching runs cost one generator call per 64 genes.
struct CoinFlips {
    bits: u64,
    left: u32,
}

impl CoinFlips {
    fn new() -> Self {
        CoinFlips { bits: 0, left: 0 }
    }

    #[inline]
    fn flip(&mut self, rng: &mut Rng) -> bool {
        if self.left == 0 {
            self.bits = rng.next_u64();
            self.left = 64;
        }
        let b = self.bits & 1 == 1;
        self.bits >>= 1;
        self.left -= 1;
        b
    }
}

/// Which parent's disjoint and excess genes the child receives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Fitter {
    First,
    Second,
    Equal,
}

/// Writes the offspring of `p1` (fitness `f1`) and `p2` (fitness `f2`) into
/// `child`, reusing its buffers. Both parents must have the same inputs and
/// outputs (they come from one population).
pub fn crossover(
    p1: &Genome,
    f1: f64,
    p2: &Genome,
    f2: f64,
    cfg: &NeatConfig,
    rng: &mut Rng,
    child: &mut Genome,
) {
    let fitter = if f1 > f2 {
        Fitter::First
    } else if f2 > f1 {
        Fitter::Second
    } else {
        Fitter::Equal
    };
    // Make the first parent the fitter one (or p1 when equal).
    let (a, b) = if fitter == Fitter::Second {
        (p2, p1)
    } else {
        (p1, p2)
    };
    let equal = fitter == Fitter::Equal;
    child.inputs = a.inputs;
    child.outputs = a.outputs;
    child.connections.clear();
    child.nodes.clear();

    let mut coins = CoinFlips::new();
    let mut pending: Vec<ConnectionGene> = Vec::new();
    let (ga, gb) = (&a.connections, &b.connections);
    let (mut i, mut j) = (0, 0);
    while i < ga.len() && j < gb.len() {
        let (x, y) = (&ga[i], &gb[j]);
        if x.innovation == y.innovation {
            let mut gene = if coins.flip(rng) { *x } else { *y };
            gene.enabled = if x.enabled && y.enabled {
                true
            } else {
                !rng.chance(cfg.disabled_gene_inherit_prob)
            };
            // Hostile files aside, one innovation is always one link; if the
            // parents disagree, keep the fitter parent's endpoints.
            gene.from = x.from;
            gene.to = x.to;
            child.connections.push(gene);
            i += 1;
            j += 1;
        } else if x.innovation < y.innovation {
            child.connections.push(*x);
            i += 1;
        } else {
            if equal {
                pending.push(*y);
            }
            j += 1;
        }
    }
    child.connections.extend_from_slice(&ga[i..]);
    if equal {
        pending.extend_from_slice(&gb[j..]);
    }

    // Nodes: all of the fitter parent's, matching ids take a random parent's
    // activation; with equal fitness the second parent's other nodes join when
    // an accepted gene needs them.
    let mut accepted_extra_nodes: Vec<u32> = Vec::new();
    if !pending.is_empty() {
        add_pending(
            child,
            &pending,
            cfg.allow_recurrent,
            &mut accepted_extra_nodes,
        );
    }
    merge_nodes(child, a, b, &accepted_extra_nodes, &mut coins, rng);
}

/// Adds the second parent's extra genes that keep the child valid, then restores
/// innovation order.
fn add_pending(
    child: &mut Genome,
    pending: &[ConnectionGene],
    allow_recurrent: bool,
    extra_nodes: &mut Vec<u32>,
) {
    let mut pairs: Vec<(u32, u32)> = child.connections.iter().map(|c| (c.from, c.to)).collect();
    pairs.sort_unstable();
    let mut scratch = CycleScratch::default();
    for gene in pending {
        let key = (gene.from, gene.to);
        let Err(pos) = pairs.binary_search(&key) else {
            continue;
        };
        if !allow_recurrent
            && creates_cycle_in(&child.connections, gene.from, gene.to, &mut scratch)
        {
            continue;
        }
        pairs.insert(pos, key);
        child.connections.push(*gene);
        extra_nodes.push(gene.from);
        extra_nodes.push(gene.to);
    }
    child.connections.sort_by_key(|c| c.innovation);
    extra_nodes.sort_unstable();
    extra_nodes.dedup();
}

fn merge_nodes(
    child: &mut Genome,
    a: &Genome,
    b: &Genome,
    extra: &[u32],
    coins: &mut CoinFlips,
    rng: &mut Rng,
) {
    let (na, nb) = (&a.nodes, &b.nodes);
    let (mut i, mut j) = (0, 0);
    while i < na.len() || j < nb.len() {
        let take_b_only = |n: &NodeGene| extra.binary_search(&n.id).is_ok();
        if j >= nb.len() || (i < na.len() && na[i].id < nb[j].id) {
            child.nodes.push(na[i]);
            i += 1;
        } else if i >= na.len() || nb[j].id < na[i].id {
            if take_b_only(&nb[j]) {
                child.nodes.push(nb[j]);
            }
            j += 1;
        } else {
            let mut node = na[i];
            if na[i].activation != nb[j].activation && coins.flip(rng) {
                node.activation = nb[j].activation;
            }
            child.nodes.push(node);
            i += 1;
            j += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::activation::Activation;
    use crate::genome::NodeKind;

    /// Figure 4 of the NEAT paper. The paper's inputs 1, 2, 3 are our ids 0, 1, 2
    /// (id 3 is our bias), its output 4 is our id 4, hidden 5 and 6 stay.
    fn figure4() -> (Genome, Genome) {
        fn node(id: u32, kind: NodeKind) -> NodeGene {
            let activation = if matches!(kind, NodeKind::Input | NodeKind::Bias) {
                Activation::Identity
            } else {
                Activation::Sigmoid
            };
            NodeGene {
                id,
                kind,
                activation,
            }
        }
        fn conn(innovation: u32, from: u32, to: u32, enabled: bool) -> ConnectionGene {
            ConnectionGene {
                innovation,
                from,
                to,
                weight: innovation as f32,
                enabled,
            }
        }
        let fixed = vec![
            node(0, NodeKind::Input),
            node(1, NodeKind::Input),
            node(2, NodeKind::Input),
            node(3, NodeKind::Bias),
            node(4, NodeKind::Output),
        ];
        let mut n1 = fixed.clone();
        n1.push(node(5, NodeKind::Hidden));
        let mut n2 = fixed;
        n2.push(node(5, NodeKind::Hidden));
        n2.push(node(6, NodeKind::Hidden));
        let p1 = Genome::from_parts(
            3,
            1,
            n1,
            vec![
                conn(1, 0, 4, true),
                conn(2, 1, 4, false),
                conn(3, 2, 4, true),
                conn(4, 1, 5, true),
                conn(5, 5, 4, true),
                conn(8, 0, 5, true),
            ],
        )
        .expect("parent 1");
        let p2 = Genome::from_parts(
            3,
            1,
            n2,
            vec![
                conn(1, 0, 4, true),
                conn(2, 1, 4, false),
                conn(3, 2, 4, true),
                conn(4, 1, 5, true),
                conn(5, 5, 4, false),
                conn(6, 5, 6, true),
                conn(7, 6, 4, true),
                conn(9, 2, 5, true),
                conn(10, 0, 6, true),
            ],
        )
        .expect("parent 2");
        (p1, p2)
    }

    fn innovations(g: &Genome) -> Vec<u32> {
        g.connections().iter().map(|c| c.innovation).collect()
    }

    #[test]
    fn figure4_alignment() {
        let (p1, p2) = figure4();
        let cfg = NeatConfig {
            allow_recurrent: false,
            ..NeatConfig::default()
        };
        let mut rng = Rng::seed_from_u64(9);
        let mut child = Genome::empty();
        crossover(&p1, 1.0, &p2, 1.0, &cfg, &mut rng, &mut child);
        assert_eq!(innovations(&child), (1..=10).collect::<Vec<_>>());
        assert_eq!(child.hidden_count(), 2);
        child.validate_for(false).expect("valid");

        crossover(&p1, 2.0, &p2, 1.0, &cfg, &mut rng, &mut child);
        assert_eq!(innovations(&child), vec![1, 2, 3, 4, 5, 8]);
        assert_eq!(child.hidden_count(), 1);
        child.validate_for(false).expect("valid");

        crossover(&p1, 1.0, &p2, 2.0, &cfg, &mut rng, &mut child);
        assert_eq!(innovations(&child), vec![1, 2, 3, 4, 5, 6, 7, 9, 10]);
        child.validate_for(false).expect("valid");
    }

    #[test]
    fn matching_genes_random_and_disabled_rule() {
        let (p1, p2) = figure4();
        let cfg = NeatConfig::default();
        let mut rng = Rng::seed_from_u64(10);
        let mut child = Genome::empty();
        let trials = 4000;
        let (mut from_p1, mut gene2_disabled, mut gene5_disabled) = (0, 0, 0);
        let mut w1_from_p2_weight = 0;
        let mut p2b = p2.clone();
        // Give p2's matching gene 1 a different weight so the source is visible.
        p2b.connections[0].weight = -1.0;
        for _ in 0..trials {
            crossover(&p1, 2.0, &p2b, 1.0, &cfg, &mut rng, &mut child);
            let c = child.connections();
            if c[0].weight == 1.0 {
                from_p1 += 1;
            } else if c[0].weight == -1.0 {
                w1_from_p2_weight += 1;
            }
            gene2_disabled += usize::from(!c[1].enabled);
            gene5_disabled += usize::from(!c[4].enabled);
        }
        let frac = |n: usize| n as f64 / trials as f64;
        assert!((frac(from_p1) - 0.5).abs() < 0.04, "{}", frac(from_p1));
        // The matching gene's weight is one parent's, never a blend or another value.
        assert_eq!(from_p1 + w1_from_p2_weight, trials);
        assert!((frac(gene2_disabled) - 0.75).abs() < 0.04);
        assert!((frac(gene5_disabled) - 0.75).abs() < 0.04);
    }

    #[test]
    fn equal_fitness_skips_duplicates_and_cycles() {
        let (p1, mut p2) = figure4();
        // p2 gets 5 -> 0? no: inputs cannot be targets. Make a cycle 5 -> 6 in
        // p2 and 6 -> 5 in p1, and a duplicate link 0 -> 5 under another number.
        p2.connections.retain(|c| c.innovation != 10);
        let mut p1 = p1;
        p1.nodes.push(NodeGene {
            id: 6,
            kind: NodeKind::Hidden,
            activation: Activation::Sigmoid,
        });
        p1.connections.push(ConnectionGene {
            innovation: 11,
            from: 6,
            to: 5,
            weight: 1.0,
            enabled: true,
        });
        p2.connections.push(ConnectionGene {
            innovation: 12,
            from: 0,
            to: 5,
            weight: 1.0,
            enabled: true,
        });
        p1.validate_for(false).expect("p1 valid");
        p2.validate_for(false).expect("p2 valid");
        let cfg = NeatConfig {
            allow_recurrent: false,
            ..NeatConfig::default()
        };
        let mut rng = Rng::seed_from_u64(1);
        let mut child = Genome::empty();
        crossover(&p1, 1.0, &p2, 1.0, &cfg, &mut rng, &mut child);
        child.validate_for(false).expect("child valid and acyclic");
        let inn = innovations(&child);
        assert!(inn.contains(&11) && !inn.contains(&6), "{inn:?}");
        assert!(!inn.contains(&12), "0 -> 5 already present as innovation 8");
        let cfg = NeatConfig {
            allow_recurrent: true,
            ..cfg
        };
        crossover(&p1, 1.0, &p2, 1.0, &cfg, &mut rng, &mut child);
        child.validate_for(true).expect("valid");
        assert!(
            innovations(&child).contains(&6),
            "recurrent mode keeps the loop"
        );
    }
}
