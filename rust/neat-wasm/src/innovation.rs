//! The innovation tracker: hands out node ids and innovation numbers.
//!
//! It belongs to a population (never global, so populations are independent).
//! Within one generation the same structural mutation gets the same numbers: the
//! same new link `from -> to` the same innovation, and splitting the same
//! connection the same node id and pair of innovations. That is what lets
//! crossover align genes that arose independently in the same generation
//! (Stanley & Miikkulainen 2002, section 3.2). The per-generation tables are
//! cleared at the start of each reproduction, so only the two counters need
//! saving; loading rebuilds them from the highest ids present when higher.

use crate::genome::Genome;
use std::collections::BTreeMap;

/// The numbers given to a split connection: the new node and its two links.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Split {
    /// Id of the node inserted in the connection.
    pub node: u32,
    /// Innovation of the link into the new node.
    pub into: u32,
    /// Innovation of the link out of the new node.
    pub out_of: u32,
}

/// Node-id and innovation counters plus this generation's mutation tables.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InnovationTracker {
    next_node_id: u32,
    next_innovation: u32,
    links: BTreeMap<(u32, u32), u32>,
    splits: BTreeMap<u32, Split>,
}

impl InnovationTracker {
    /// A tracker whose next ids are the given ones.
    pub fn new(next_node_id: u32, next_innovation: u32) -> Self {
        InnovationTracker {
            next_node_id,
            next_innovation,
            links: BTreeMap::new(),
            splits: BTreeMap::new(),
        }
    }

    /// The next node id that will be handed out.
    pub fn next_node_id(&self) -> u32 {
        self.next_node_id
    }

    /// The next innovation number that will be handed out.
    pub fn next_innovation(&self) -> u32 {
        self.next_innovation
    }

    /// Raises the counters above every id found in `genomes`, so that a loaded
    /// population never reuses a number.
    pub fn raise_above<'a>(&mut self, genomes: impl IntoIterator<Item = &'a Genome>) {
        for g in genomes {
            self.next_node_id = self.next_node_id.max(g.max_node_id().saturating_add(1));
            if let Some(i) = g.max_innovation() {
                self.next_innovation = self.next_innovation.max(i.saturating_add(1));
            }
        }
    }

    /// Forgets the previous generation's mutations.
    pub fn start_generation(&mut self) {
        self.links.clear();
        self.splits.clear();
    }

    fn take_innovation(&mut self) -> Option<u32> {
        let i = self.next_innovation;
        self.next_innovation = i.checked_add(1)?;
        Some(i)
    }

    /// The innovation of a new link `from -> to`; the same pair within a
    /// generation gets the same number. `None` once the counter is exhausted.
    pub fn link(&mut self, from: u32, to: u32) -> Option<u32> {
        if let Some(&i) = self.links.get(&(from, to)) {
            return Some(i);
        }
        let i = self.take_innovation()?;
        self.links.insert((from, to), i);
        Some(i)
    }

    /// The numbers for splitting the connection with innovation `innovation`;
    /// the same split within a generation gets the same numbers.
    pub fn split(&mut self, innovation: u32) -> Option<Split> {
        if let Some(&s) = self.splits.get(&innovation) {
            return Some(s);
        }
        let s = self.fresh_split()?;
        self.splits.insert(innovation, s);
        Some(s)
    }

    /// Brand-new numbers for a split, not recorded (used when a genome already
    /// holds the recorded node).
    pub fn fresh_split(&mut self) -> Option<Split> {
        if self.next_innovation > u32::MAX - 2 {
            return None;
        }
        let node = self.next_node_id;
        self.next_node_id = node.checked_add(1)?;
        let into = self.take_innovation()?;
        let out_of = self.take_innovation()?;
        Some(Split { node, into, out_of })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_mutation_same_number_within_a_generation() {
        let mut t = InnovationTracker::new(10, 100);
        let a = t.link(1, 5).expect("link");
        let b = t.link(2, 5).expect("link");
        assert_eq!(t.link(1, 5), Some(a));
        assert_ne!(a, b);
        let s = t.split(3).expect("split");
        assert_eq!(t.split(3), Some(s));
        assert_eq!(s.node, 10);
        assert_ne!(t.split(4).expect("split").node, s.node);
        t.start_generation();
        assert_ne!(t.link(1, 5), Some(a), "a new generation gets new numbers");
        assert_ne!(t.split(3), Some(s));
    }

    #[test]
    fn exhausted_counters_refuse() {
        let mut t = InnovationTracker::new(u32::MAX, u32::MAX);
        assert_eq!(t.link(0, 1), None);
        assert_eq!(t.fresh_split(), None);
    }
}
