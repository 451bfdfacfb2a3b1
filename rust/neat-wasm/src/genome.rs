//! Genomes: node genes and connection genes, their invariants, and the initial
//! genomes a run starts from.
//!
//! Layout invariant (checked by [`Genome::validate`]): nodes are sorted by id;
//! ids `0..inputs` are the inputs, id `inputs` is the bias, the next `outputs`
//! ids are the outputs, and hidden nodes follow with larger ids. Every genome of
//! a run therefore shares the ids of its fixed nodes, and looking a fixed node up
//! is an index. Connections are sorted by innovation number, which makes
//! crossover and the compatibility distance a linear merge.

use crate::activation::Activation;
use crate::config::{InitialConnection, NeatConfig};
use crate::limits::{MAX_CONNECTIONS, MAX_INPUTS, MAX_NODES, MAX_OUTPUTS};
use crate::rng::Rng;
use serde::{Deserialize, Serialize};
use std::fmt;

/// What role a node plays.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[repr(u8)]
pub enum NodeKind {
    /// Receives one network input.
    Input = 0,
    /// Always outputs 1; its connections act as per-node biases.
    Bias = 1,
    /// Grown by evolution.
    Hidden = 2,
    /// Produces one network output.
    Output = 3,
}

impl NodeKind {
    /// Stable code for the binary format.
    pub fn code(self) -> u8 {
        self as u8
    }

    /// The kind with binary code `code`.
    pub fn from_code(code: u8) -> Option<NodeKind> {
        match code {
            0 => Some(NodeKind::Input),
            1 => Some(NodeKind::Bias),
            2 => Some(NodeKind::Hidden),
            3 => Some(NodeKind::Output),
            _ => None,
        }
    }

    /// Whether connections may end at this node.
    pub fn is_sink(self) -> bool {
        matches!(self, NodeKind::Hidden | NodeKind::Output)
    }
}

/// A node gene.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NodeGene {
    /// Identity shared across genomes (same id = same historical node).
    pub id: u32,
    /// Input, bias, hidden or output.
    pub kind: NodeKind,
    /// The node's activation function (identity for inputs and bias).
    pub activation: Activation,
}

/// A connection gene.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConnectionGene {
    /// Historical marking: genes with the same innovation are aligned in
    /// crossover and distance.
    pub innovation: u32,
    /// Source node id.
    pub from: u32,
    /// Target node id.
    pub to: u32,
    /// Connection weight.
    pub weight: f32,
    /// Disabled genes are inherited but not expressed in the network.
    pub enabled: bool,
}

/// A NEAT genome (see the module docs for its invariants).
#[derive(Clone, Debug, PartialEq)]
pub struct Genome {
    pub(crate) inputs: u32,
    pub(crate) outputs: u32,
    pub(crate) nodes: Vec<NodeGene>,
    pub(crate) connections: Vec<ConnectionGene>,
}

/// Why a genome is invalid: the field path (e.g. `connections[3].to`) and the
/// reason.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GenomeError {
    /// Path of the offending field inside the genome.
    pub field: String,
    /// What is wrong.
    pub message: String,
}

impl GenomeError {
    pub(crate) fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        GenomeError {
            field: field.into(),
            message: message.into(),
        }
    }

    /// The same error with its field prefixed, for genomes inside a larger file.
    pub fn with_prefix(mut self, prefix: &str) -> Self {
        self.field = if self.field.is_empty() {
            prefix.to_string()
        } else {
            format!("{prefix}.{}", self.field)
        };
        self
    }
}

impl fmt::Display for GenomeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.field.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "{}: {}", self.field, self.message)
        }
    }
}

impl std::error::Error for GenomeError {}

/// The `(from, to)` node-id pairs of an initial genome's full enumeration, in
/// innovation order (pair `i` has innovation `i`). `Partial` keeps a random
/// subset of the `Full` list but keeps its numbering, so the same link always has
/// the same innovation across genomes.
pub fn initial_connection_pairs(
    mode: InitialConnection,
    inputs: u32,
    outputs: u32,
    hidden: u32,
) -> Vec<(u32, u32)> {
    let sources = 0..=inputs; // inputs and bias
    let out_ids = inputs + 1..inputs + 1 + outputs;
    let hid_ids = inputs + 1 + outputs..inputs + 1 + outputs + hidden;
    let mut pairs = Vec::new();
    match mode {
        InitialConnection::Full | InitialConnection::Partial => {
            for s in sources {
                for h in hid_ids.clone() {
                    pairs.push((s, h));
                }
                for o in out_ids.clone() {
                    pairs.push((s, o));
                }
            }
            for h in hid_ids {
                for o in out_ids.clone() {
                    pairs.push((h, o));
                }
            }
        }
        InitialConnection::FullNoDirect => {
            if hidden == 0 {
                for s in sources {
                    for o in out_ids.clone() {
                        pairs.push((s, o));
                    }
                }
            } else {
                for s in sources {
                    for h in hid_ids.clone() {
                        pairs.push((s, h));
                    }
                }
                for h in hid_ids {
                    for o in out_ids.clone() {
                        pairs.push((h, o));
                    }
                }
            }
        }
        InitialConnection::Empty => {}
    }
    pairs
}

/// A random weight `N(0, stdev)` clamped to `±max`.
pub(crate) fn random_weight(rng: &mut Rng, stdev: f64, max: f64) -> f32 {
    (rng.normal() * stdev).clamp(-max, max) as f32
}

impl Genome {
    /// A genome of the initial population: inputs, bias, outputs and
    /// `cfg.initial_hidden` hidden nodes, connected per `cfg.initial_connection`,
    /// with random weights.
    pub fn initial(cfg: &NeatConfig, inputs: usize, outputs: usize, rng: &mut Rng) -> Genome {
        let (i, o, h) = (inputs as u32, outputs as u32, cfg.initial_hidden as u32);
        let mut nodes = Vec::with_capacity((i + 1 + o + h) as usize);
        for id in 0..i {
            nodes.push(NodeGene {
                id,
                kind: NodeKind::Input,
                activation: Activation::Identity,
            });
        }
        nodes.push(NodeGene {
            id: i,
            kind: NodeKind::Bias,
            activation: Activation::Identity,
        });
        for id in i + 1..i + 1 + o {
            nodes.push(NodeGene {
                id,
                kind: NodeKind::Output,
                activation: cfg.output_activation,
            });
        }
        for id in i + 1 + o..i + 1 + o + h {
            nodes.push(NodeGene {
                id,
                kind: NodeKind::Hidden,
                activation: cfg.hidden_activation,
            });
        }
        let pairs = initial_connection_pairs(cfg.initial_connection, i, o, h);
        let mut connections = Vec::with_capacity(pairs.len());
        for (innovation, (from, to)) in pairs.into_iter().enumerate() {
            if cfg.initial_connection == InitialConnection::Partial
                && !rng.chance(cfg.initial_connection_fraction)
            {
                continue;
            }
            connections.push(ConnectionGene {
                innovation: innovation as u32,
                from,
                to,
                weight: random_weight(rng, cfg.weight_init_stdev, cfg.weight_max),
                enabled: true,
            });
        }
        Genome {
            inputs: i,
            outputs: o,
            nodes,
            connections,
        }
    }

    /// Builds a genome from its parts, checking every invariant. Nodes and
    /// connections may come in any order; they are sorted here.
    pub fn from_parts(
        inputs: usize,
        outputs: usize,
        mut nodes: Vec<NodeGene>,
        mut connections: Vec<ConnectionGene>,
    ) -> Result<Genome, GenomeError> {
        if inputs > MAX_INPUTS {
            return Err(GenomeError::new(
                "inputs",
                format!("{inputs} is more than the limit of {MAX_INPUTS}"),
            ));
        }
        if outputs == 0 || outputs > MAX_OUTPUTS {
            return Err(GenomeError::new(
                "outputs",
                format!("must be between 1 and {MAX_OUTPUTS}, got {outputs}"),
            ));
        }
        nodes.sort_by_key(|n| n.id);
        connections.sort_by_key(|c| c.innovation);
        let g = Genome {
            inputs: inputs as u32,
            outputs: outputs as u32,
            nodes,
            connections,
        };
        g.validate()?;
        Ok(g)
    }

    /// Number of network inputs.
    pub fn num_inputs(&self) -> usize {
        self.inputs as usize
    }

    /// Number of network outputs.
    pub fn num_outputs(&self) -> usize {
        self.outputs as usize
    }

    /// The node genes, sorted by id.
    pub fn nodes(&self) -> &[NodeGene] {
        &self.nodes
    }

    /// The connection genes, sorted by innovation.
    pub fn connections(&self) -> &[ConnectionGene] {
        &self.connections
    }

    /// Number of fixed nodes (inputs, bias, outputs), which lead the node list.
    #[inline]
    pub fn fixed_nodes(&self) -> usize {
        (self.inputs + 1 + self.outputs) as usize
    }

    /// Number of hidden nodes.
    pub fn hidden_count(&self) -> usize {
        self.nodes.len() - self.fixed_nodes()
    }

    /// Number of enabled connections.
    pub fn enabled_count(&self) -> usize {
        self.connections.iter().filter(|c| c.enabled).count()
    }

    /// Position of node `id` in [`nodes`](Self::nodes), if present.
    #[inline]
    pub fn node_index(&self, id: u32) -> Option<usize> {
        let fixed = self.fixed_nodes();
        if (id as usize) < fixed {
            return Some(id as usize);
        }
        self.nodes[fixed..]
            .binary_search_by_key(&id, |n| n.id)
            .ok()
            .map(|i| i + fixed)
    }

    /// Highest node id present.
    pub fn max_node_id(&self) -> u32 {
        self.nodes.last().map(|n| n.id).unwrap_or(0)
    }

    /// Highest innovation number present, if any connection exists.
    pub fn max_innovation(&self) -> Option<u32> {
        self.connections.last().map(|c| c.innovation)
    }

    /// Whether a connection `from -> to` exists (enabled or not).
    pub fn has_connection(&self, from: u32, to: u32) -> bool {
        self.connections
            .iter()
            .any(|c| c.from == from && c.to == to)
    }

    /// Checks every structural invariant; the error names the first bad field.
    /// Recurrence is not checked here (see [`validate_for`](Self::validate_for)).
    pub fn validate(&self) -> Result<(), GenomeError> {
        let (inputs, outputs) = (self.inputs as usize, self.outputs as usize);
        if inputs > MAX_INPUTS {
            return Err(GenomeError::new("inputs", "too many inputs"));
        }
        if outputs == 0 || outputs > MAX_OUTPUTS {
            return Err(GenomeError::new(
                "outputs",
                format!("must be between 1 and {MAX_OUTPUTS}"),
            ));
        }
        if self.nodes.len() > MAX_NODES {
            return Err(GenomeError::new(
                "nodes",
                format!("{} nodes exceed the limit of {MAX_NODES}", self.nodes.len()),
            ));
        }
        if self.connections.len() > MAX_CONNECTIONS {
            return Err(GenomeError::new(
                "connections",
                format!(
                    "{} connections exceed the limit of {MAX_CONNECTIONS}",
                    self.connections.len()
                ),
            ));
        }
        let fixed = self.fixed_nodes();
        if self.nodes.len() < fixed {
            return Err(GenomeError::new(
                "nodes",
                format!(
                    "has {} nodes but {inputs} inputs, 1 bias and {outputs} outputs are required",
                    self.nodes.len()
                ),
            ));
        }
        for (i, n) in self.nodes.iter().enumerate() {
            let field = format!("nodes[{i}]");
            let expected_kind = if i < inputs {
                NodeKind::Input
            } else if i == inputs {
                NodeKind::Bias
            } else if i < fixed {
                NodeKind::Output
            } else {
                NodeKind::Hidden
            };
            if n.kind != expected_kind {
                return Err(GenomeError::new(
                    format!("{field}.kind"),
                    format!(
                        "node {} should be {:?} (ids 0..{inputs} are inputs, {inputs} the bias, then {outputs} outputs, then hidden nodes)",
                        n.id, expected_kind
                    ),
                ));
            }
            if i < fixed {
                if n.id as usize != i {
                    return Err(GenomeError::new(
                        format!("{field}.id"),
                        format!(
                            "expected id {i} for this {expected_kind:?} node, got {}",
                            n.id
                        ),
                    ));
                }
            } else if n.id <= self.nodes[i - 1].id {
                return Err(GenomeError::new(
                    format!("{field}.id"),
                    format!(
                        "hidden node id {} is duplicated or out of order (ids must increase)",
                        n.id
                    ),
                ));
            }
            if matches!(n.kind, NodeKind::Input | NodeKind::Bias)
                && n.activation != Activation::Identity
            {
                return Err(GenomeError::new(
                    format!("{field}.activation"),
                    "input and bias nodes must use identity",
                ));
            }
        }
        let mut pairs: Vec<(u32, u32, usize)> = Vec::with_capacity(self.connections.len());
        for (i, c) in self.connections.iter().enumerate() {
            let field = format!("connections[{i}]");
            if i > 0 && c.innovation <= self.connections[i - 1].innovation {
                return Err(GenomeError::new(
                    format!("{field}.innovation"),
                    format!(
                        "innovation {} is duplicated or out of order (innovations must increase)",
                        c.innovation
                    ),
                ));
            }
            let Some(_) = self.node_index(c.from) else {
                return Err(GenomeError::new(
                    format!("{field}.from"),
                    format!("node {} does not exist", c.from),
                ));
            };
            let Some(to) = self.node_index(c.to) else {
                return Err(GenomeError::new(
                    format!("{field}.to"),
                    format!("node {} does not exist", c.to),
                ));
            };
            if !self.nodes[to].kind.is_sink() {
                return Err(GenomeError::new(
                    format!("{field}.to"),
                    format!(
                        "node {} is an input or the bias; connections cannot end there",
                        c.to
                    ),
                ));
            }
            if !c.weight.is_finite() {
                return Err(GenomeError::new(
                    format!("{field}.weight"),
                    format!("weight must be a finite number, got {}", c.weight),
                ));
            }
            pairs.push((c.from, c.to, i));
        }
        pairs.sort_unstable();
        for w in pairs.windows(2) {
            if w[0].0 == w[1].0 && w[0].1 == w[1].1 {
                return Err(GenomeError::new(
                    format!("connections[{}]", w[1].2.max(w[0].2)),
                    format!(
                        "duplicate connection {} -> {} (also connections[{}])",
                        w[1].0,
                        w[1].1,
                        w[1].2.min(w[0].2)
                    ),
                ));
            }
        }
        Ok(())
    }

    /// [`validate`](Self::validate), plus: no cycles unless `cfg` allows
    /// recurrence.
    pub fn validate_for(&self, allow_recurrent: bool) -> Result<(), GenomeError> {
        self.validate()?;
        if !allow_recurrent && !self.is_acyclic() {
            return Err(GenomeError::new(
                "connections",
                "the connections form a cycle, but recurrent connections are not allowed",
            ));
        }
        Ok(())
    }

    /// Inserts a node keeping the id order (ids are new, so usually an append).
    pub(crate) fn insert_node(&mut self, node: NodeGene) {
        match self.nodes.last() {
            Some(last) if last.id < node.id => self.nodes.push(node),
            _ => {
                let fixed = self.fixed_nodes();
                let pos = self.nodes[fixed..].partition_point(|n| n.id < node.id) + fixed;
                self.nodes.insert(pos, node);
            }
        }
    }

    /// Inserts a connection keeping the innovation order.
    pub(crate) fn insert_connection(&mut self, conn: ConnectionGene) {
        match self.connections.last() {
            Some(last) if last.innovation >= conn.innovation => {
                let pos = self
                    .connections
                    .partition_point(|c| c.innovation < conn.innovation);
                self.connections.insert(pos, conn);
            }
            _ => self.connections.push(conn),
        }
    }

    /// Copies `other` into `self`, reusing `self`'s buffers.
    pub(crate) fn copy_from(&mut self, other: &Genome) {
        self.inputs = other.inputs;
        self.outputs = other.outputs;
        self.nodes.clear();
        self.nodes.extend_from_slice(&other.nodes);
        self.connections.clear();
        self.connections.extend_from_slice(&other.connections);
    }

    /// An empty genome with no nodes, used as a reusable buffer.
    pub(crate) fn empty() -> Genome {
        Genome {
            inputs: 0,
            outputs: 1,
            nodes: Vec::new(),
            connections: Vec::new(),
        }
    }
}

#[cfg(test)]
#[path = "genome_tests.rs"]
mod tests;
