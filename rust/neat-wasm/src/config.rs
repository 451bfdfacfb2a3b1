//! `NeatConfig`: every tunable number of the engine in one typed struct.
//!
//! Defaults live in code ([`NeatConfig::default`], suited to the creature tasks);
//! JSON text or a partial JSON object of overrides (what task files carry) is
//! applied on top. Reading is strict because configs come from users: an unknown
//! key, a wrong type or an out-of-range value is a [`ConfigError`] that names the
//! key, says why, and for JSON text gives line and column.

use crate::activation::Activation;
use crate::limits::{MAX_CONNECTIONS, MAX_NODES, MAX_POPULATION};
use serde::{Deserialize, Serialize};
use std::fmt;

/// How the connections of an initial genome are laid out.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InitialConnection {
    /// Inputs and bias to every hidden and output node, and hidden to output.
    Full,
    /// Inputs and bias to the hidden nodes, hidden to outputs; no direct
    /// input-to-output links (inputs and bias to outputs when there is no hidden
    /// node). With one hidden node this is the paper creatures' minimal start.
    #[serde(rename = "full_nodirect")]
    FullNoDirect,
    /// Each connection of `full` kept with probability
    /// `initial_connection_fraction`.
    Partial,
    /// No connections at all; structure must be grown.
    #[serde(rename = "none")]
    Empty,
}

/// All parameters of a NEAT run. Probabilities are per offspring unless the
/// field says "per gene"; weights are dimensionless multipliers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct NeatConfig {
    /// Genomes per generation (the paper's creature runs used 77 to 150).
    pub population_size: usize,

    /// Hidden nodes of each initial genome (the paper's creatures start with 1).
    pub initial_hidden: usize,
    /// Layout of the initial connections.
    pub initial_connection: InitialConnection,
    /// Fraction of connections kept when `initial_connection` is `partial`.
    pub initial_connection_fraction: f64,
    /// Whether connections may form cycles (recurrent networks keep state across
    /// activations, that is across physics frames).
    pub allow_recurrent: bool,
    /// Activation function of new hidden nodes.
    pub hidden_activation: Activation,
    /// Activation function of output nodes (sigmoid gives `[0, 1]`, what motors
    /// expect).
    pub output_activation: Activation,
    /// Functions the activation mutation chooses among.
    pub activation_options: Vec<Activation>,

    /// Standard deviation of initial and replacement weights.
    pub weight_init_stdev: f64,
    /// Weights are clamped to `±weight_max`.
    pub weight_max: f64,
    /// Probability that an offspring's weights are mutated.
    pub weight_mutate_prob: f64,
    /// Per gene, once the weights are mutated: probability that this gene changes.
    pub weight_gene_prob: f64,
    /// Per changed gene: probability of a perturbation (else a replacement).
    pub weight_perturb_prob: f64,
    /// Standard deviation of a weight perturbation (a bounded bell-shaped
    /// deviate, see `Rng::bell`).
    pub weight_perturb_power: f64,

    /// Probability of the add-node mutation (split a connection).
    pub add_node_prob: f64,
    /// Probability of the add-connection mutation.
    pub add_connection_prob: f64,
    /// Random node pairs tried by add-connection before it gives up.
    pub add_connection_attempts: usize,
    /// Probability of AccNEAT's delete-node mutation (a hidden node and its links).
    pub delete_node_prob: f64,
    /// Probability of AccNEAT's delete-connection mutation.
    pub delete_connection_prob: f64,
    /// Probability of flipping the enabled flag of one random connection.
    pub toggle_enable_prob: f64,
    /// Probability of re-enabling one random disabled connection.
    pub reenable_prob: f64,
    /// Probability of changing one hidden or output node's activation function.
    pub activation_mutate_prob: f64,
    /// Structural mutations stop adding nodes beyond this many nodes.
    pub max_nodes: usize,
    /// Structural mutations stop adding connections beyond this many.
    pub max_connections: usize,

    /// Fraction of offspring made by mutation alone, without crossover.
    pub mutate_only_prob: f64,
    /// Probability that a crossover offspring is not mutated afterwards.
    pub crossover_only_prob: f64,
    /// Probability that a crossover takes its second parent from another species.
    pub interspecies_mating_prob: f64,
    /// A gene disabled in either parent is disabled in the child with this
    /// probability (0.75 in NEAT).
    pub disabled_gene_inherit_prob: f64,

    /// `c1` of the compatibility distance: weight of excess genes.
    pub excess_coefficient: f64,
    /// `c2`: weight of disjoint genes.
    pub disjoint_coefficient: f64,
    /// `c3`: weight of the mean weight difference of matching genes.
    pub weight_coefficient: f64,
    /// Initial compatibility threshold `δt`.
    pub compatibility_threshold: f64,
    /// Number of species the threshold adapts towards (0 keeps it fixed).
    pub target_species: usize,
    /// Change of the threshold per generation when adapting.
    pub threshold_step: f64,
    /// The threshold never adapts below this.
    pub threshold_min: f64,
    /// Genomes with fewer connection genes than this use `N = 1` in the distance
    /// (NEAT's rule for small genomes).
    pub normalize_min_genes: usize,

    /// Fraction of each species (the fittest) allowed to reproduce.
    pub survival_threshold: f64,
    /// Champions copied unchanged per species.
    pub elitism: usize,
    /// Species smaller than this get no elite copy.
    pub elitism_min_species_size: usize,
    /// Generations without improvement after which a species is removed.
    pub stagnation_limit: u32,
    /// The best species (by best fitness) are never removed for stagnation.
    pub protected_species: usize,
}

impl Default for NeatConfig {
    /// Settings for the creature tasks: one hidden node (as in the paper),
    /// minimal start, recurrence allowed, sigmoid outputs, a few activation
    /// functions to choose from, AccNEAT's subtractive mutations on.
    fn default() -> Self {
        NeatConfig {
            population_size: 150,
            initial_hidden: 1,
            initial_connection: InitialConnection::FullNoDirect,
            initial_connection_fraction: 1.0,
            allow_recurrent: true,
            hidden_activation: Activation::Sigmoid,
            output_activation: Activation::Sigmoid,
            activation_options: vec![
                Activation::Sigmoid,
                Activation::Tanh,
                Activation::Sin,
                Activation::Gauss,
                Activation::Relu,
            ],
            weight_init_stdev: 1.0,
            weight_max: 8.0,
            weight_mutate_prob: 0.8,
            weight_gene_prob: 0.5,
            weight_perturb_prob: 0.9,
            weight_perturb_power: 0.5,
            add_node_prob: 0.03,
            add_connection_prob: 0.1,
            add_connection_attempts: 20,
            // Rare: with one hidden node, deleting it unplugs every output.
            delete_node_prob: 0.001,
            delete_connection_prob: 0.01,
            toggle_enable_prob: 0.01,
            reenable_prob: 0.0,
            activation_mutate_prob: 0.05,
            max_nodes: 1000,
            max_connections: 20_000,
            mutate_only_prob: 0.25,
            crossover_only_prob: 0.2,
            interspecies_mating_prob: 0.001,
            disabled_gene_inherit_prob: 0.75,
            excess_coefficient: 1.0,
            disjoint_coefficient: 1.0,
            weight_coefficient: 0.4,
            compatibility_threshold: 3.0,
            target_species: 10,
            threshold_step: 0.3,
            threshold_min: 0.3,
            normalize_min_genes: 20,
            survival_threshold: 0.2,
            elitism: 1,
            elitism_min_species_size: 5,
            stagnation_limit: 15,
            protected_species: 1,
        }
    }
}

/// Why a config was refused, and where.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ConfigError {
    /// The key (field path) at fault, e.g. `add_node_prob`; empty when the
    /// problem is not tied to one key (JSON syntax).
    pub key: String,
    /// What is wrong, in words.
    pub message: String,
    /// 1-based line in the JSON text, 0 when not from text.
    pub line: usize,
    /// 1-based column in the JSON text, 0 when not from text.
    pub column: usize,
}

impl ConfigError {
    fn new(key: &str, message: impl Into<String>) -> Self {
        ConfigError {
            key: key.to_string(),
            message: message.into(),
            line: 0,
            column: 0,
        }
    }

    /// The same error with `prefix.` in front of its key, for callers that embed
    /// a NEAT config in a larger file (e.g. a task's `neat` object).
    pub fn with_key_prefix(mut self, prefix: &str) -> Self {
        self.key = if self.key.is_empty() {
            prefix.to_string()
        } else {
            format!("{prefix}.{}", self.key)
        };
        self
    }

    fn from_path_error(err: serde_path_to_error::Error<serde_json::Error>) -> Self {
        let path = err.path().to_string();
        let inner = err.into_inner();
        let (line, column) = (inner.line(), inner.column());
        let mut message = inner.to_string();
        // serde_json appends " at line L column C"; we report those separately.
        let suffix = format!(" at line {line} column {column}");
        if let Some(stripped) = message.strip_suffix(&suffix) {
            message = stripped.to_string();
        }
        let key = if path == "." || path == "?" {
            String::new()
        } else {
            path
        };
        ConfigError {
            key,
            message,
            line,
            column,
        }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "NEAT config")?;
        if !self.key.is_empty() {
            write!(f, " key `{}`", self.key)?;
        }
        write!(f, ": {}", self.message)?;
        if self.line > 0 {
            write!(f, " (line {}, column {})", self.line, self.column)?;
        }
        Ok(())
    }
}

impl std::error::Error for ConfigError {}

fn check_prob(key: &str, v: f64) -> Result<(), ConfigError> {
    if v.is_finite() && (0.0..=1.0).contains(&v) {
        Ok(())
    } else {
        Err(ConfigError::new(
            key,
            format!("must be a probability between 0 and 1, got {v}"),
        ))
    }
}

fn check_f64(key: &str, v: f64, lo: f64, hi: f64) -> Result<(), ConfigError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(ConfigError::new(
            key,
            format!("must be between {lo} and {hi}, got {v}"),
        ))
    }
}

fn check_usize(key: &str, v: usize, lo: usize, hi: usize) -> Result<(), ConfigError> {
    if v >= lo && v <= hi {
        Ok(())
    } else {
        Err(ConfigError::new(
            key,
            format!("must be between {lo} and {hi}, got {v}"),
        ))
    }
}

impl NeatConfig {
    /// Reads a config from JSON text: keys not given keep their defaults.
    pub fn from_json(text: &str) -> Result<NeatConfig, ConfigError> {
        let mut de = serde_json::Deserializer::from_str(text);
        let cfg: NeatConfig =
            serde_path_to_error::deserialize(&mut de).map_err(ConfigError::from_path_error)?;
        de.end().map_err(|e| ConfigError {
            key: String::new(),
            message: "trailing characters after the JSON object".to_string(),
            line: e.line(),
            column: e.column(),
        })?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// The config as pretty JSON (every key, so it documents itself).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Applies a partial JSON object of overrides (e.g. a task file's `neat`
    /// object) onto this config. On error `self` is left unchanged.
    pub fn apply_overrides(&mut self, overrides: &serde_json::Value) -> Result<(), ConfigError> {
        let serde_json::Value::Object(over) = overrides else {
            return Err(ConfigError::new(
                "",
                "overrides must be a JSON object of config keys",
            ));
        };
        let serde_json::Value::Object(mut map) =
            serde_json::to_value(&*self).map_err(|e| ConfigError::new("", e.to_string()))?
        else {
            return Err(ConfigError::new(
                "",
                "config did not serialize to an object",
            ));
        };
        for (key, value) in over {
            if !map.contains_key(key) {
                return Err(ConfigError::new(key, "unknown key"));
            }
            map.insert(key.clone(), value.clone());
        }
        let cfg: NeatConfig = serde_path_to_error::deserialize(serde_json::Value::Object(map))
            .map_err(ConfigError::from_path_error)?;
        cfg.validate()?;
        *self = cfg;
        Ok(())
    }

    /// Like [`apply_overrides`](Self::apply_overrides) from JSON text, with line and
    /// column for syntax errors.
    pub fn apply_overrides_json(&mut self, text: &str) -> Result<(), ConfigError> {
        let value: serde_json::Value = serde_json::from_str(text).map_err(|e| ConfigError {
            key: String::new(),
            message: {
                let msg = e.to_string();
                let suffix = format!(" at line {} column {}", e.line(), e.column());
                msg.strip_suffix(&suffix).unwrap_or(&msg).to_string()
            },
            line: e.line(),
            column: e.column(),
        })?;
        self.apply_overrides(&value)
    }

    /// Checks every value's range; the error names the first bad key.
    pub fn validate(&self) -> Result<(), ConfigError> {
        check_usize("population_size", self.population_size, 2, MAX_POPULATION)?;
        check_usize("initial_hidden", self.initial_hidden, 0, 1000)?;
        check_prob(
            "initial_connection_fraction",
            self.initial_connection_fraction,
        )?;
        if self.activation_options.is_empty() {
            return Err(ConfigError::new(
                "activation_options",
                "must list at least one activation function",
            ));
        }
        for (i, a) in self.activation_options.iter().enumerate() {
            if self.activation_options[..i].contains(a) {
                return Err(ConfigError::new(
                    &format!("activation_options[{i}]"),
                    format!("\"{}\" is listed twice", a.name()),
                ));
            }
        }
        check_f64("weight_init_stdev", self.weight_init_stdev, 0.0, 1000.0)?;
        check_f64("weight_max", self.weight_max, 1e-3, 1.0e4)?;
        check_prob("weight_mutate_prob", self.weight_mutate_prob)?;
        check_prob("weight_gene_prob", self.weight_gene_prob)?;
        check_prob("weight_perturb_prob", self.weight_perturb_prob)?;
        check_f64(
            "weight_perturb_power",
            self.weight_perturb_power,
            0.0,
            1000.0,
        )?;
        check_prob("add_node_prob", self.add_node_prob)?;
        check_prob("add_connection_prob", self.add_connection_prob)?;
        check_usize(
            "add_connection_attempts",
            self.add_connection_attempts,
            1,
            10_000,
        )?;
        check_prob("delete_node_prob", self.delete_node_prob)?;
        check_prob("delete_connection_prob", self.delete_connection_prob)?;
        check_prob("toggle_enable_prob", self.toggle_enable_prob)?;
        check_prob("reenable_prob", self.reenable_prob)?;
        check_prob("activation_mutate_prob", self.activation_mutate_prob)?;
        check_usize("max_nodes", self.max_nodes, 2, MAX_NODES)?;
        check_usize("max_connections", self.max_connections, 1, MAX_CONNECTIONS)?;
        check_prob("mutate_only_prob", self.mutate_only_prob)?;
        check_prob("crossover_only_prob", self.crossover_only_prob)?;
        check_prob("interspecies_mating_prob", self.interspecies_mating_prob)?;
        check_prob(
            "disabled_gene_inherit_prob",
            self.disabled_gene_inherit_prob,
        )?;
        check_f64("excess_coefficient", self.excess_coefficient, 0.0, 1.0e4)?;
        check_f64(
            "disjoint_coefficient",
            self.disjoint_coefficient,
            0.0,
            1.0e4,
        )?;
        check_f64("weight_coefficient", self.weight_coefficient, 0.0, 1.0e4)?;
        check_f64(
            "compatibility_threshold",
            self.compatibility_threshold,
            1e-6,
            1.0e6,
        )?;
        check_usize("target_species", self.target_species, 0, MAX_POPULATION)?;
        check_f64("threshold_step", self.threshold_step, 0.0, 1.0e6)?;
        check_f64("threshold_min", self.threshold_min, 1e-6, 1.0e6)?;
        check_usize(
            "normalize_min_genes",
            self.normalize_min_genes,
            0,
            MAX_CONNECTIONS,
        )?;
        if !(self.survival_threshold > 0.0 && self.survival_threshold <= 1.0) {
            return Err(ConfigError::new(
                "survival_threshold",
                format!(
                    "must be above 0 and at most 1, got {}",
                    self.survival_threshold
                ),
            ));
        }
        check_usize("elitism", self.elitism, 0, MAX_POPULATION)?;
        check_usize(
            "elitism_min_species_size",
            self.elitism_min_species_size,
            0,
            MAX_POPULATION,
        )?;
        if self.stagnation_limit == 0 {
            return Err(ConfigError::new(
                "stagnation_limit",
                "must be at least 1 generation, got 0",
            ));
        }
        check_usize(
            "protected_species",
            self.protected_species,
            0,
            MAX_POPULATION,
        )?;
        Ok(())
    }

    /// Checks that genomes with `inputs` inputs and `outputs` outputs fit this
    /// config's and the engine's limits.
    pub fn check_io(&self, inputs: usize, outputs: usize) -> Result<(), ConfigError> {
        check_usize("inputs", inputs, 0, crate::limits::MAX_INPUTS)?;
        check_usize("outputs", outputs, 1, crate::limits::MAX_OUTPUTS)?;
        let initial_nodes = inputs + 1 + outputs + self.initial_hidden;
        if initial_nodes > self.max_nodes {
            return Err(ConfigError::new(
                "max_nodes",
                format!(
                    "is {} but the initial genome already has {initial_nodes} nodes",
                    self.max_nodes
                ),
            ));
        }
        let initial_connections =
            (inputs + 1) * (outputs + self.initial_hidden) + self.initial_hidden * outputs;
        if initial_connections > self.max_connections {
            return Err(ConfigError::new(
                "max_connections",
                format!(
                    "is {} but a fully connected initial genome has {initial_connections} connections",
                    self.max_connections
                ),
            ));
        }
        Ok(())
    }
}
