//! Decoding a genome into a flat network that activates without allocating.
//!
//! Nodes are evaluated in one fixed order: a depth-first search from the inputs
//! (then the bias, outputs and hidden nodes, in id order) classifies every
//! enabled connection; edges that point back to a node on the search stack are
//! the recurrent ones, and the reverse post-order of the search is a topological
//! order of all the others. Evaluating in that order, in place:
//! - a feed-forward genome has no back edge, so one activation propagates the
//!   inputs through the whole network (classic topological activation);
//! - a recurrent genome's back edges (and self-loops) read the value their source
//!   had at the previous activation, so each activation advances the network
//!   one tick, and state carries across physics frames until [`Network::reset`].
//!
//! All arrays are flat (`u32` indices, `f32` weights); `activate` touches no
//! allocator.

use crate::activation::Activation;
use crate::genome::{Genome, GenomeError};

/// One computed node: where its value lives, its incoming links, its function.
#[derive(Clone, Copy, Debug, PartialEq)]
struct EvalNode {
    node: u32,
    start: u32,
    end: u32,
    activation: Activation,
}

/// Buffers used while decoding, kept so that re-decoding into the same
/// network (one per worker, 150 genomes a generation) does not allocate.
#[derive(Clone, Debug, Default, PartialEq)]
struct DecodeScratch {
    edges: Vec<(u32, u32, f32)>,
    out_start: Vec<u32>,
    fill: Vec<u32>,
    out_targets: Vec<u32>,
    state: Vec<u8>,
    post: Vec<u32>,
    stack: Vec<(u32, u32)>,
    in_start: Vec<u32>,
}

/// A decoded, ready-to-run network.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Network {
    inputs: usize,
    outputs: usize,
    values: Vec<f32>,
    order: Vec<EvalNode>,
    sources: Vec<u32>,
    weights: Vec<f32>,
    recurrent: bool,
    scratch: DecodeScratch,
}

/// Turns counts into CSR offsets in place: `v[i + 1] += v[i]`.
fn prefix_sum(v: &mut [u32]) {
    for i in 1..v.len() {
        v[i] += v[i - 1];
    }
}

impl Network {
    /// Decodes `genome`. Fails only for a genome whose connections name nodes
    /// it lacks (never the case for a validated genome).
    pub fn from_genome(genome: &Genome) -> Result<Network, GenomeError> {
        let mut net = Network::default();
        net.decode(genome)?;
        Ok(net)
    }

    /// Decodes `genome` into this network, reusing its buffers (no allocation
    /// once they are large enough). The state is reset. On error the network
    /// is left empty-but-usable (it outputs zeros).
    pub fn decode(&mut self, genome: &Genome) -> Result<(), GenomeError> {
        let n = genome.nodes().len();
        let inputs = genome.num_inputs();
        let outputs = genome.num_outputs();
        let sc = &mut self.scratch;
        self.order.clear();
        self.sources.clear();
        self.weights.clear();
        self.recurrent = false;
        self.inputs = 0;
        self.outputs = 0;
        self.values.clear();

        // Enabled edges as node indices, kept in innovation order.
        sc.edges.clear();
        for (i, c) in genome.connections().iter().enumerate() {
            if !c.enabled {
                continue;
            }
            let from = genome.node_index(c.from).ok_or_else(|| {
                GenomeError::new(
                    format!("connections[{i}].from"),
                    format!("node {} does not exist", c.from),
                )
            })?;
            let to = genome.node_index(c.to).ok_or_else(|| {
                GenomeError::new(
                    format!("connections[{i}].to"),
                    format!("node {} does not exist", c.to),
                )
            })?;
            if to <= inputs {
                return Err(GenomeError::new(
                    format!("connections[{i}].to"),
                    "connections cannot end at an input or the bias",
                ));
            }
            sc.edges.push((from as u32, to as u32, c.weight));
        }
        let m = sc.edges.len();

        // Outgoing adjacency (CSR) for the search.
        sc.out_start.clear();
        sc.out_start.resize(n + 1, 0);
        for &(f, _, _) in &sc.edges {
            sc.out_start[f as usize + 1] += 1;
        }
        prefix_sum(&mut sc.out_start);
        sc.fill.clear();
        sc.fill.extend_from_slice(&sc.out_start);
        sc.out_targets.clear();
        sc.out_targets.resize(m, 0);
        for &(f, t, _) in &sc.edges {
            sc.out_targets[sc.fill[f as usize] as usize] = t;
            sc.fill[f as usize] += 1;
        }

        // Iterative DFS: state 0 unvisited, 1 on the stack, 2 finished.
        sc.state.clear();
        sc.state.resize(n, 0);
        sc.post.clear();
        sc.stack.clear();
        let mut recurrent = false;
        for root in 0..n {
            if sc.state[root] != 0 {
                continue;
            }
            sc.state[root] = 1;
            sc.stack.push((root as u32, sc.out_start[root]));
            while let Some(top) = sc.stack.last_mut() {
                let v = top.0 as usize;
                if top.1 < sc.out_start[v + 1] {
                    let t = sc.out_targets[top.1 as usize] as usize;
                    top.1 += 1;
                    match sc.state[t] {
                        0 => {
                            sc.state[t] = 1;
                            sc.stack.push((t as u32, sc.out_start[t]));
                        }
                        1 => recurrent = true,
                        _ => {}
                    }
                } else {
                    sc.state[v] = 2;
                    sc.post.push(v as u32);
                    sc.stack.pop();
                }
            }
        }

        // Incoming adjacency (CSR) by target, edges in innovation order.
        sc.in_start.clear();
        sc.in_start.resize(n + 1, 0);
        for &(_, t, _) in &sc.edges {
            sc.in_start[t as usize + 1] += 1;
        }
        prefix_sum(&mut sc.in_start);
        sc.fill.clear();
        sc.fill.extend_from_slice(&sc.in_start);
        self.sources.resize(m, 0);
        self.weights.resize(m, 0.0);
        for &(f, t, w) in &sc.edges {
            let k = sc.fill[t as usize] as usize;
            self.sources[k] = f;
            self.weights[k] = w;
            sc.fill[t as usize] += 1;
        }

        let nodes = genome.nodes();
        let in_start = &sc.in_start;
        self.order.extend(
            sc.post
                .iter()
                .rev()
                .filter(|&&v| v as usize > inputs)
                .map(|&v| EvalNode {
                    node: v,
                    start: in_start[v as usize],
                    end: in_start[v as usize + 1],
                    activation: nodes[v as usize].activation,
                }),
        );
        self.inputs = inputs;
        self.outputs = outputs;
        self.recurrent = recurrent;
        self.values.resize(n, 0.0);
        self.reset();
        Ok(())
    }

    /// Runs the network once (one tick for a recurrent one). `inputs` should hold
    /// `num_inputs()` values (missing ones count as 0, extra ones are ignored,
    /// non-finite ones count as 0); `outputs` receives up to `num_outputs()`
    /// values.
    #[inline]
    pub fn activate(&mut self, inputs: &[f32], outputs: &mut [f32]) {
        if self.values.is_empty() {
            outputs.fill(0.0);
            return;
        }
        let values = &mut self.values;
        for (i, slot) in values[..self.inputs].iter_mut().enumerate() {
            let x = inputs.get(i).copied().unwrap_or(0.0);
            *slot = if x.is_finite() { x } else { 0.0 };
        }
        values[self.inputs] = 1.0;
        for e in &self.order {
            let (s, t) = (e.start as usize, e.end as usize);
            let mut sum = 0.0f32;
            for (&src, &w) in self.sources[s..t].iter().zip(&self.weights[s..t]) {
                sum += values[src as usize] * w;
            }
            values[e.node as usize] = e.activation.apply(sum);
        }
        let first_out = self.inputs + 1;
        for (o, v) in outputs
            .iter_mut()
            .zip(&values[first_out..first_out + self.outputs])
        {
            *o = *v;
        }
    }

    /// Clears the state carried by recurrent links (every node value to 0).
    pub fn reset(&mut self) {
        self.values.fill(0.0);
    }

    /// Whether any connection is recurrent (then activations carry state).
    pub fn is_recurrent(&self) -> bool {
        self.recurrent
    }

    /// Number of inputs the network reads.
    pub fn num_inputs(&self) -> usize {
        self.inputs
    }

    /// Number of outputs the network writes.
    pub fn num_outputs(&self) -> usize {
        self.outputs
    }

    /// Number of enabled connections evaluated per activation.
    pub fn connection_count(&self) -> usize {
        self.sources.len()
    }

    /// Every node's value after the last activation (0 after a reset), indexed
    /// like the genome's `nodes()` (inputs, bias, outputs, hidden), so a
    /// viewer can draw live activations next to the network diagram.
    pub fn node_values(&self) -> &[f32] {
        &self.values
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::genome::{ConnectionGene, NodeGene, NodeKind};

    fn node(id: u32, kind: NodeKind, activation: Activation) -> NodeGene {
        NodeGene {
            id,
            kind,
            activation,
        }
    }

    fn link(innovation: u32, from: u32, to: u32, weight: f32) -> ConnectionGene {
        ConnectionGene {
            innovation,
            from,
            to,
            weight,
            enabled: true,
        }
    }

    /// A hand-built XOR: inputs 0, 1, bias 2, output 3, hidden 4 (OR) and 5
    /// (AND) with step functions; listed so that innovation order is not
    /// topological order.
    fn xor_net() -> Genome {
        let id = Activation::Identity;
        Genome::from_parts(
            2,
            1,
            vec![
                node(0, NodeKind::Input, id),
                node(1, NodeKind::Input, id),
                node(2, NodeKind::Bias, id),
                node(3, NodeKind::Output, Activation::Step),
                node(4, NodeKind::Hidden, Activation::Step),
                node(5, NodeKind::Hidden, Activation::Step),
            ],
            vec![
                link(0, 4, 3, 1.0),
                link(1, 5, 3, -2.0),
                link(2, 2, 3, -0.5),
                link(3, 0, 4, 1.0),
                link(4, 1, 4, 1.0),
                link(5, 2, 4, -0.5),
                link(6, 0, 5, 1.0),
                link(7, 1, 5, 1.0),
                link(8, 2, 5, -1.5),
            ],
        )
        .expect("valid")
    }

    #[test]
    fn feed_forward_known_outputs() {
        let mut net = Network::from_genome(&xor_net()).expect("net");
        assert!(!net.is_recurrent());
        let mut out = [0.0f32];
        for (a, b) in [(0.0, 0.0), (0.0, 1.0), (1.0, 0.0), (1.0, 1.0)] {
            net.activate(&[a, b], &mut out);
            let expected = if (a == 1.0) != (b == 1.0) { 1.0 } else { 0.0 };
            assert_eq!(out[0], expected, "{a} xor {b}");
        }
    }

    #[test]
    fn sigmoid_value_and_disabled_links() {
        let id = Activation::Identity;
        let mut g = Genome::from_parts(
            1,
            1,
            vec![
                node(0, NodeKind::Input, id),
                node(1, NodeKind::Bias, id),
                node(2, NodeKind::Output, Activation::Sigmoid),
            ],
            vec![link(0, 0, 2, 0.5), link(1, 1, 2, -0.25)],
        )
        .expect("valid");
        let mut net = Network::from_genome(&g).expect("net");
        let mut out = [0.0];
        net.activate(&[2.0], &mut out);
        let expected = 1.0 / (1.0 + libm::expf(-4.9 * 0.75));
        assert_eq!(out[0], expected);
        g.connections[0].enabled = false;
        let mut net = Network::from_genome(&g).expect("net");
        net.activate(&[2.0], &mut out);
        assert_eq!(out[0], 1.0 / (1.0 + libm::expf(-4.9 * -0.25)));
        assert_eq!(net.connection_count(), 1);
        // Missing and non-finite inputs count as 0 (with the input link back on,
        // input 0 leaves only the bias: the value above).
        g.connections[0].enabled = true;
        let mut net = Network::from_genome(&g).expect("net");
        let input_zero = 1.0 / (1.0 + libm::expf(-4.9 * -0.25));
        net.activate(&[], &mut out);
        assert_eq!(out[0], input_zero);
        net.activate(&[f32::NAN], &mut out);
        assert_eq!(out[0], input_zero);
    }

    #[test]
    fn recurrent_ticks_and_reset() {
        let id = Activation::Identity;
        // Output 2 = identity(input + 0.5 * previous output): a leaky integrator.
        let g = Genome::from_parts(
            1,
            1,
            vec![
                node(0, NodeKind::Input, id),
                node(1, NodeKind::Bias, id),
                node(2, NodeKind::Output, Activation::Identity),
            ],
            vec![link(0, 0, 2, 1.0), link(1, 2, 2, 0.5)],
        )
        .expect("valid");
        let mut net = Network::from_genome(&g).expect("net");
        assert!(net.is_recurrent());
        let mut out = [0.0];
        let mut seen = Vec::new();
        for _ in 0..4 {
            net.activate(&[1.0], &mut out);
            seen.push(out[0]);
        }
        assert_eq!(seen, vec![1.0, 1.5, 1.75, 1.875]);
        assert_eq!(net.node_values(), &[1.0, 1.0, 1.875]);
        net.reset();
        net.activate(&[1.0], &mut out);
        assert_eq!(out[0], 1.0);
    }

    #[test]
    fn decode_reuses_buffers_and_matches_fresh() {
        let xor = xor_net();
        let mut net = Network::default();
        let mut out = [7.0f32];
        net.activate(&[1.0, 0.0], &mut out);
        assert_eq!(out[0], 0.0, "an empty network outputs zeros");
        net.decode(&xor).expect("decode");
        assert_eq!(net, Network::from_genome(&xor).expect("fresh"));
        net.activate(&[1.0, 0.0], &mut out);
        assert_eq!(out[0], 1.0);
        let mut bad = xor.clone();
        bad.connections[0].to = 77;
        assert!(net.decode(&bad).is_err());
        net.activate(&[1.0, 0.0], &mut out);
        assert_eq!(out[0], 0.0);
        net.decode(&xor).expect("decode again");
        net.activate(&[1.0, 1.0], &mut out);
        assert_eq!(out[0], 0.0);
    }

    #[test]
    fn two_node_loop_delays_one_tick() {
        let id = Activation::Identity;
        // input -> h (4) -> out (3), and out -> h back edge with weight 1.
        let g = Genome::from_parts(
            1,
            1,
            vec![
                node(0, NodeKind::Input, id),
                node(1, NodeKind::Bias, id),
                node(2, NodeKind::Output, id),
                node(3, NodeKind::Hidden, id),
            ],
            vec![link(0, 0, 3, 1.0), link(1, 3, 2, 1.0), link(2, 2, 3, 1.0)],
        )
        .expect("valid");
        let mut net = Network::from_genome(&g).expect("net");
        assert!(net.is_recurrent());
        let mut out = [0.0];
        // Tick 1: h = 1 + out_prev(0) = 1, out = 1. Tick 2: h = 1 + 1, out = 2.
        net.activate(&[1.0], &mut out);
        assert_eq!(out[0], 1.0);
        net.activate(&[1.0], &mut out);
        assert_eq!(out[0], 2.0);
        net.activate(&[0.0], &mut out);
        assert_eq!(out[0], 2.0);
    }
}
