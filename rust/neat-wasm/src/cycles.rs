//! The feed-forward rule: a connection may not close a cycle. A whole-genome
//! check ([`Genome::is_acyclic`]) and one incremental check, used by mutation (a genome's connections) and crossover (a child's while
//! it is assembled), with reused buffers so it does not allocate per call.

use crate::genome::{ConnectionGene, Genome};

/// Reused buffers of [`creates_cycle_in`], so the check does not allocate
/// once they have grown to a genome's size.
#[derive(Debug, Clone, Default)]
pub struct CycleScratch {
    stack: Vec<u32>,
    /// Node ids already reached, sorted.
    visited: Vec<u32>,
}

/// Is `from` reachable from `to` through `conns` (enabled or not)? Then the
/// connection `from -> to` would close a cycle. One rule for mutation (a
/// genome's connections) and crossover (a child's while it is assembled).
pub fn creates_cycle_in(
    conns: &[ConnectionGene],
    from: u32,
    to: u32,
    scratch: &mut CycleScratch,
) -> bool {
    if from == to {
        return true;
    }
    let CycleScratch { stack, visited } = scratch;
    stack.clear();
    visited.clear();
    stack.push(to);
    visited.push(to);
    while let Some(v) = stack.pop() {
        for c in conns {
            if c.from == v {
                if c.to == from {
                    return true;
                }
                if let Err(pos) = visited.binary_search(&c.to) {
                    visited.insert(pos, c.to);
                    stack.push(c.to);
                }
            }
        }
    }
    false
}

impl Genome {
    /// Whether the connection graph (enabled and disabled genes alike, so that
    /// re-enabling can never close a loop) has no cycle. Kahn's algorithm,
    /// iterative: a hostile genome cannot overflow the stack.
    pub fn is_acyclic(&self) -> bool {
        let n = self.nodes().len();
        let mut indegree = vec![0u32; n];
        let mut start = vec![0u32; n + 1];
        let mut edges: Vec<(usize, usize)> = Vec::with_capacity(self.connections().len());
        for c in self.connections() {
            let (Some(f), Some(t)) = (self.node_index(c.from), self.node_index(c.to)) else {
                continue;
            };
            if f == t {
                return false;
            }
            edges.push((f, t));
            indegree[t] += 1;
            start[f + 1] += 1;
        }
        for i in 0..n {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut targets = vec![0u32; edges.len()];
        for &(f, t) in &edges {
            targets[fill[f] as usize] = t as u32;
            fill[f] += 1;
        }
        let mut stack: Vec<usize> = (0..n).filter(|&i| indegree[i] == 0).collect();
        let mut seen = 0;
        while let Some(v) = stack.pop() {
            seen += 1;
            for &t in &targets[start[v] as usize..start[v + 1] as usize] {
                indegree[t as usize] -= 1;
                if indegree[t as usize] == 0 {
                    stack.push(t as usize);
                }
            }
        }
        seen == n
    }

    /// Whether adding `from -> to` would close a cycle: is `from` reachable from
    /// `to` along existing connections (enabled or not)?
    pub(crate) fn creates_cycle(&self, from: u32, to: u32, scratch: &mut CycleScratch) -> bool {
        creates_cycle_in(self.connections(), from, to, scratch)
    }
}
