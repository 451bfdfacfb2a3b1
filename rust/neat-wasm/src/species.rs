//! Species and the compatibility distance.
//!
//! `δ = c1·E/N + c2·D/N + c3·W̄` (Stanley & Miikkulainen 2002, eq. 1): `E` excess
//! and `D` disjoint genes, `W̄` the mean absolute weight difference of matching
//! genes, `N` the gene count of the larger genome (1 for small genomes, below
//! `normalize_min_genes`). Genomes closer than the threshold to a species'
//! representative join it; species protect new structure while its weights are
//! tuned.

use crate::config::NeatConfig;
use crate::genome::Genome;

/// Counts from aligning two genomes' connection genes.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Alignment {
    /// Genes beyond the other genome's highest innovation.
    pub excess: usize,
    /// Unmatched genes inside the other genome's innovation range.
    pub disjoint: usize,
    /// Genes present in both.
    pub matching: usize,
    /// Sum of `|w_a - w_b|` over matching genes.
    pub weight_difference: f64,
}

/// Aligns the connection genes of `a` and `b` in one linear merge.
pub fn align(a: &Genome, b: &Genome) -> Alignment {
    let (ga, gb) = (a.connections(), b.connections());
    let (mut i, mut j) = (0, 0);
    let mut out = Alignment::default();
    let mut wsum = 0.0f32;
    while i < ga.len() && j < gb.len() {
        let (x, y) = (&ga[i], &gb[j]);
        if x.innovation == y.innovation {
            out.matching += 1;
            wsum += (x.weight - y.weight).abs();
            i += 1;
            j += 1;
        } else if x.innovation < y.innovation {
            out.disjoint += 1;
            i += 1;
        } else {
            out.disjoint += 1;
            j += 1;
        }
    }
    out.excess = (ga.len() - i) + (gb.len() - j);
    out.weight_difference = wsum as f64;
    out
}

/// The compatibility distance between two genomes.
pub fn distance(a: &Genome, b: &Genome, cfg: &NeatConfig) -> f64 {
    let al = align(a, b);
    let larger = a.connections().len().max(b.connections().len());
    let n = if larger < cfg.normalize_min_genes {
        1.0
    } else {
        larger as f64
    };
    let w = if al.matching > 0 {
        al.weight_difference / al.matching as f64
    } else {
        0.0
    };
    cfg.excess_coefficient * al.excess as f64 / n
        + cfg.disjoint_coefficient * al.disjoint as f64 / n
        + cfg.weight_coefficient * w
}

/// A species: its representative and this generation's members.
#[derive(Clone, Debug, PartialEq)]
pub struct Species {
    /// Stable id (never reused in a run), so charts can follow a species.
    pub id: u32,
    /// The genome new offspring are compared with (a random member of the
    /// previous generation, as in the NEAT paper).
    pub representative: Genome,
    /// Indices of this generation's members in the population, increasing.
    pub members: Vec<usize>,
    /// Best fitness any member ever had, `None` before the first evaluation.
    pub best_fitness: Option<f64>,
    /// Generation at which `best_fitness` last improved.
    pub last_improved: u64,
    /// Generation at which the species appeared.
    pub created: u64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::activation::Activation;
    use crate::genome::{ConnectionGene, NodeGene, NodeKind};

    fn genome(genes: &[(u32, f32)]) -> Genome {
        let nodes = vec![
            NodeGene {
                id: 0,
                kind: NodeKind::Input,
                activation: Activation::Identity,
            },
            NodeGene {
                id: 1,
                kind: NodeKind::Bias,
                activation: Activation::Identity,
            },
            NodeGene {
                id: 2,
                kind: NodeKind::Output,
                activation: Activation::Sigmoid,
            },
        ]
        .into_iter()
        .chain((0..20).map(|k| NodeGene {
            id: 3 + k,
            kind: NodeKind::Hidden,
            activation: Activation::Sigmoid,
        }))
        .collect();
        // Distinct (from, to) pairs: innovation k is link (hidden k) -> output.
        let conns = genes
            .iter()
            .map(|&(innovation, weight)| ConnectionGene {
                innovation,
                from: 3 + innovation,
                to: 2,
                weight,
                enabled: true,
            })
            .collect();
        Genome::from_parts(1, 1, nodes, conns).expect("valid")
    }

    #[test]
    fn figure4_counts() {
        // Parent 1: genes 1-5 and 8; parent 2: genes 1-7, 9 and 10.
        let a = genome(&[(1, 1.0), (2, 1.0), (3, 1.0), (4, 1.0), (5, 1.0), (8, 1.0)]);
        let b = genome(&[
            (1, 0.0),
            (2, 1.0),
            (3, 1.0),
            (4, 1.0),
            (5, 3.0),
            (6, 1.0),
            (7, 1.0),
            (9, 1.0),
            (10, 1.0),
        ]);
        let al = align(&a, &b);
        assert_eq!((al.excess, al.disjoint, al.matching), (2, 3, 5));
        assert_eq!(al.weight_difference, 3.0);
        let cfg = NeatConfig {
            excess_coefficient: 1.0,
            disjoint_coefficient: 2.0,
            weight_coefficient: 0.5,
            normalize_min_genes: 20,
            ..NeatConfig::default()
        };
        // N = 1 for small genomes: 1*2 + 2*3 + 0.5 * 3/5.
        assert!((distance(&a, &b, &cfg) - (2.0 + 6.0 + 0.3)).abs() < 1e-12);
        let cfg = NeatConfig {
            normalize_min_genes: 0,
            ..cfg
        };
        assert!((distance(&a, &b, &cfg) - (2.0 / 9.0 + 6.0 / 9.0 + 0.3)).abs() < 1e-12);
        assert_eq!(distance(&a, &a, &cfg), 0.0);
        assert_eq!(distance(&a, &b, &cfg), distance(&b, &a, &cfg));
    }
}
