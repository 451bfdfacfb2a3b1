//! File formats of genomes and populations: readable, versioned JSON and a
//! compact binary form (for share links and checkpoints).
//!
//! JSON: `{"format":"creature-farm/genome","version":1,...}` and
//! `{"format":"creature-farm/population","version":1,...}`. Binary: a 4-byte
//! magic (`CFGN` genome, `CFPN` population), a varint version, then LEB128
//! varints and little-endian floats (see [`crate::binary`]).
//!
//! Loading treats every file as hostile: sizes are bounded by [`crate::limits`],
//! counts are checked against the bytes left before anything is allocated, and
//! the decoded genomes and population are validated (dangling node references,
//! duplicate ids, cycles where the config forbids them, NaN weights, species
//! that do not partition the population...). Errors name the field and the line
//! and column (JSON) or byte offset (binary).

use crate::activation::Activation;
use crate::binary::{ByteReader, ByteWriter};
use crate::config::NeatConfig;
use crate::error::{FormatError, NeatError};
use crate::genome::{ConnectionGene, Genome, GenomeError, NodeGene, NodeKind};
use crate::innovation::InnovationTracker;
use crate::limits::{
    MAX_CONNECTIONS, MAX_FILE_BYTES, MAX_INPUTS, MAX_NODES, MAX_OUTPUTS, MAX_POPULATION,
    MAX_SPECIES,
};
use crate::population::{Champion, Population};
use crate::rng::Rng;
use crate::species::Species;
use crate::stats::GenerationStats;
use serde::{Deserialize, Serialize};

/// `format` value of genome files.
pub const GENOME_FORMAT: &str = "creature-farm/genome";
/// `format` value of population files.
pub const POPULATION_FORMAT: &str = "creature-farm/population";
/// Current version of both formats.
pub const FORMAT_VERSION: u32 = 1;
/// Magic header of binary genomes.
pub const GENOME_MAGIC: &[u8; 4] = b"CFGN";
/// Magic header of binary populations.
pub const POPULATION_MAGIC: &[u8; 4] = b"CFPN";
/// Longest embedded JSON text (config, statistics) in a binary population.
const MAX_EMBEDDED_JSON: usize = 1 << 20;

const GENOME_JSON: &str = "genome file";
const GENOME_BIN: &str = "genome file (binary)";
const POPULATION_JSON: &str = "population file";
const POPULATION_BIN: &str = "population file (binary)";

// ---------------------------------------------------------------- JSON shapes

#[derive(Serialize)]
struct GenomeRef<'a> {
    inputs: u32,
    outputs: u32,
    nodes: &'a [NodeGene],
    connections: &'a [ConnectionGene],
}

impl Serialize for Genome {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        GenomeRef {
            inputs: self.inputs,
            outputs: self.outputs,
            nodes: &self.nodes,
            connections: &self.connections,
        }
        .serialize(s)
    }
}

/// A genome as read, before validation.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct GenomeRaw {
    inputs: u32,
    outputs: u32,
    nodes: Vec<NodeGene>,
    connections: Vec<ConnectionGene>,
}

impl GenomeRaw {
    fn into_genome(self) -> Result<Genome, GenomeError> {
        let g = Genome {
            inputs: self.inputs,
            outputs: self.outputs,
            nodes: self.nodes,
            connections: self.connections,
        };
        g.validate()?;
        Ok(g)
    }
}

#[derive(Serialize)]
struct GenomeFileOut<'a> {
    format: &'static str,
    version: u32,
    #[serde(flatten)]
    genome: &'a Genome,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct GenomeFileIn {
    format: String,
    version: u32,
    inputs: u32,
    outputs: u32,
    nodes: Vec<NodeGene>,
    connections: Vec<ConnectionGene>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SpeciesFile<G> {
    id: u32,
    representative: G,
    members: Vec<usize>,
    best_fitness: Option<f64>,
    last_improved: u64,
    created: u64,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ChampionFile<G> {
    fitness: f64,
    generation: u64,
    genome: G,
}

#[derive(Serialize)]
struct PopulationOut<'a> {
    format: &'static str,
    version: u32,
    config: &'a NeatConfig,
    inputs: usize,
    outputs: usize,
    generation: u64,
    evaluations: u64,
    rng: [String; 4],
    next_node_id: u32,
    next_innovation: u32,
    next_species_id: u32,
    compatibility_threshold: f64,
    genomes: &'a [Genome],
    species: Vec<SpeciesFile<&'a Genome>>,
    champion: Option<ChampionFile<&'a Genome>>,
    last_stats: Option<&'a GenerationStats>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PopulationIn {
    format: String,
    version: u32,
    config: NeatConfig,
    inputs: usize,
    outputs: usize,
    generation: u64,
    evaluations: u64,
    rng: [String; 4],
    next_node_id: u32,
    next_innovation: u32,
    next_species_id: u32,
    compatibility_threshold: f64,
    genomes: Vec<GenomeRaw>,
    species: Vec<SpeciesFile<GenomeRaw>>,
    champion: Option<ChampionFile<GenomeRaw>>,
    last_stats: Option<GenerationStats>,
}

fn json_error(what: &str, err: serde_path_to_error::Error<serde_json::Error>) -> FormatError {
    let path = err.path().to_string();
    let inner = err.into_inner();
    let (line, column) = (inner.line(), inner.column());
    let mut message = inner.to_string();
    let suffix = format!(" at line {line} column {column}");
    if let Some(m) = message.strip_suffix(&suffix) {
        message = m.to_string();
    }
    let location = if path == "." || path == "?" || path.is_empty() {
        format!("line {line}, column {column}")
    } else {
        format!("`{path}` at line {line}, column {column}")
    };
    FormatError::new(what, location, message)
}

fn parse_json<T: for<'de> Deserialize<'de>>(text: &str, what: &str) -> Result<T, FormatError> {
    if text.len() > MAX_FILE_BYTES {
        return Err(FormatError::new(
            what,
            "",
            format!(
                "file of {} bytes exceeds the limit of {MAX_FILE_BYTES}",
                text.len()
            ),
        ));
    }
    let mut de = serde_json::Deserializer::from_str(text);
    let value: T = serde_path_to_error::deserialize(&mut de).map_err(|e| json_error(what, e))?;
    de.end().map_err(|e| {
        FormatError::new(
            what,
            format!("line {}, column {}", e.line(), e.column()),
            "trailing characters after the JSON object",
        )
    })?;
    Ok(value)
}

fn check_header(what: &str, format: &str, expected: &str, version: u32) -> Result<(), FormatError> {
    if format != expected {
        return Err(FormatError::new(
            what,
            "format",
            format!("expected \"{expected}\", got \"{format}\""),
        ));
    }
    if version != FORMAT_VERSION {
        return Err(FormatError::new(
            what,
            "version",
            format!("unsupported version {version} (this build reads version {FORMAT_VERSION})"),
        ));
    }
    Ok(())
}

fn genome_error(what: &str, prefix: &str, e: GenomeError) -> FormatError {
    let e = if prefix.is_empty() {
        e
    } else {
        e.with_prefix(prefix)
    };
    FormatError::new(what, e.field, e.message)
}

// ------------------------------------------------------------ genome files

impl Genome {
    /// The genome as versioned, readable JSON (nodes and connections, enough
    /// to draw the network).
    pub fn to_json(&self) -> String {
        serde_json::to_string(&GenomeFileOut {
            format: GENOME_FORMAT,
            version: FORMAT_VERSION,
            genome: self,
        })
        .unwrap_or_default()
    }

    /// Reads and validates a genome file.
    pub fn from_json(text: &str) -> Result<Genome, NeatError> {
        let f: GenomeFileIn = parse_json(text, GENOME_JSON)?;
        check_header(GENOME_JSON, &f.format, GENOME_FORMAT, f.version)?;
        let raw = GenomeRaw {
            inputs: f.inputs,
            outputs: f.outputs,
            nodes: f.nodes,
            connections: f.connections,
        };
        Ok(raw
            .into_genome()
            .map_err(|e| genome_error(GENOME_JSON, "", e))?)
    }

    /// The genome in the compact binary form.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = ByteWriter::new();
        w.bytes(GENOME_MAGIC);
        w.varint(u64::from(FORMAT_VERSION));
        write_genome(&mut w, self);
        w.into_bytes()
    }

    /// Reads and validates a binary genome.
    pub fn from_bytes(bytes: &[u8]) -> Result<Genome, NeatError> {
        if bytes.len() > MAX_FILE_BYTES {
            return Err(FormatError::new(GENOME_BIN, "", "file exceeds the size limit").into());
        }
        let mut r = ByteReader::new(bytes, GENOME_BIN);
        r.expect_bytes(GENOME_MAGIC, "magic")?;
        read_version(&mut r)?;
        let g = read_genome(&mut r, "genome")?;
        r.finish()?;
        Ok(g)
    }
}

fn read_version(r: &mut ByteReader) -> Result<(), FormatError> {
    let v = r.varint("version")?;
    if v != u64::from(FORMAT_VERSION) {
        return Err(r.error(
            "version",
            format!("unsupported version {v} (this build reads version {FORMAT_VERSION})"),
        ));
    }
    Ok(())
}

fn write_genome(w: &mut ByteWriter, g: &Genome) {
    w.varint(u64::from(g.inputs));
    w.varint(u64::from(g.outputs));
    w.varint(g.nodes.len() as u64);
    let mut prev = 0u32;
    for (i, n) in g.nodes.iter().enumerate() {
        w.varint(u64::from(if i == 0 {
            n.id
        } else {
            n.id.wrapping_sub(prev)
        }));
        w.u8(n.kind.code() << 4 | n.activation.code());
        prev = n.id;
    }
    w.varint(g.connections.len() as u64);
    let mut prev = 0u32;
    for (i, c) in g.connections.iter().enumerate() {
        let delta = if i == 0 {
            c.innovation
        } else {
            c.innovation.wrapping_sub(prev)
        };
        w.varint(u64::from(delta));
        w.varint(u64::from(c.from));
        w.varint(u64::from(c.to));
        w.f32(c.weight);
        w.u8(u8::from(c.enabled));
        prev = c.innovation;
    }
}

fn read_genome(r: &mut ByteReader, field: &str) -> Result<Genome, FormatError> {
    let inputs = r.varint(&format!("{field}.inputs"))?;
    if inputs > MAX_INPUTS as u64 {
        return Err(r.error(
            &format!("{field}.inputs"),
            format!("{inputs} exceeds {MAX_INPUTS}"),
        ));
    }
    let outputs = r.varint(&format!("{field}.outputs"))?;
    if outputs == 0 || outputs > MAX_OUTPUTS as u64 {
        return Err(r.error(
            &format!("{field}.outputs"),
            format!("must be between 1 and {MAX_OUTPUTS}, got {outputs}"),
        ));
    }
    let n_nodes = r.count(&format!("{field}.nodes"), MAX_NODES, 2)?;
    let mut nodes = Vec::with_capacity(n_nodes);
    let mut prev = 0u32;
    for i in 0..n_nodes {
        let f = format!("{field}.nodes[{i}]");
        let delta = r.varint_u32(&format!("{f}.id"))?;
        let id = if i == 0 {
            delta
        } else {
            prev.checked_add(delta)
                .ok_or_else(|| r.error(&format!("{f}.id"), "id overflows 32 bits"))?
        };
        let code = r.u8(&format!("{f}.kind"))?;
        let kind = NodeKind::from_code(code >> 4).ok_or_else(|| {
            r.error(
                &format!("{f}.kind"),
                format!("unknown node kind {}", code >> 4),
            )
        })?;
        let activation = Activation::from_code(code & 0x0f).ok_or_else(|| {
            r.error(
                &format!("{f}.activation"),
                format!("unknown activation code {}", code & 0x0f),
            )
        })?;
        nodes.push(NodeGene {
            id,
            kind,
            activation,
        });
        prev = id;
    }
    let n_conns = r.count(&format!("{field}.connections"), MAX_CONNECTIONS, 8)?;
    let mut connections = Vec::with_capacity(n_conns);
    let mut prev = 0u32;
    for i in 0..n_conns {
        let f = format!("{field}.connections[{i}]");
        let delta = r.varint_u32(&format!("{f}.innovation"))?;
        let innovation = if i == 0 {
            delta
        } else {
            prev.checked_add(delta).ok_or_else(|| {
                r.error(&format!("{f}.innovation"), "innovation overflows 32 bits")
            })?
        };
        let from = r.varint_u32(&format!("{f}.from"))?;
        let to = r.varint_u32(&format!("{f}.to"))?;
        let weight = r.f32(&format!("{f}.weight"))?;
        let enabled = r.bool(&format!("{f}.enabled"))?;
        connections.push(ConnectionGene {
            innovation,
            from,
            to,
            weight,
            enabled,
        });
        prev = innovation;
    }
    let g = Genome {
        inputs: inputs as u32,
        outputs: outputs as u32,
        nodes,
        connections,
    };
    g.validate().map_err(|e| {
        let e = e.with_prefix(field);
        r.error(&e.field, e.message)
    })?;
    Ok(g)
}

// -------------------------------------------------------- population files

fn rng_to_hex(rng: &Rng) -> [String; 4] {
    rng.state().map(|w| format!("{w:016x}"))
}

fn rng_from_hex(words: &[String; 4], what: &str) -> Result<Rng, FormatError> {
    let mut state = [0u64; 4];
    for (i, w) in words.iter().enumerate() {
        if w.len() != 16 {
            return Err(FormatError::new(
                what,
                format!("rng[{i}]"),
                "expected 16 hexadecimal digits",
            ));
        }
        state[i] = u64::from_str_radix(w, 16).map_err(|_| {
            FormatError::new(what, format!("rng[{i}]"), "expected 16 hexadecimal digits")
        })?;
    }
    Rng::from_state(state)
        .ok_or_else(|| FormatError::new(what, "rng", "the all-zero generator state is invalid"))
}

/// Everything a population file holds, before the cross-checks.
struct LoadedParts {
    config: NeatConfig,
    inputs: usize,
    outputs: usize,
    generation: u64,
    evaluations: u64,
    rng: Rng,
    next_node_id: u32,
    next_innovation: u32,
    next_species_id: u32,
    threshold: f64,
    genomes: Vec<Genome>,
    species: Vec<Species>,
    champion: Option<Champion>,
    last_stats: Option<GenerationStats>,
}

/// Cross-checks loaded parts and builds the population. The innovation counters
/// are the saved ones, raised above every id present if a file claims less.
fn assemble(p: LoadedParts, what: &str) -> Result<Population, NeatError> {
    let err = |loc: String, msg: String| NeatError::Format(FormatError::new(what, loc, msg));
    p.config
        .validate()
        .map_err(|e| NeatError::Config(e.with_key_prefix("config")))?;
    p.config
        .check_io(p.inputs, p.outputs)
        .map_err(|e| NeatError::Config(e.with_key_prefix("config")))?;
    if p.genomes.len() != p.config.population_size {
        return Err(err(
            "genomes".into(),
            format!(
                "has {} genomes but config.population_size is {}",
                p.genomes.len(),
                p.config.population_size
            ),
        ));
    }
    let check_genome = |g: &Genome, loc: String| -> Result<(), NeatError> {
        if g.num_inputs() != p.inputs || g.num_outputs() != p.outputs {
            return Err(err(
                loc,
                format!(
                    "has {} inputs and {} outputs; the population has {} and {}",
                    g.num_inputs(),
                    g.num_outputs(),
                    p.inputs,
                    p.outputs
                ),
            ));
        }
        g.validate_for(p.config.allow_recurrent)
            .map_err(|e| NeatError::Format(genome_error(what, &loc, e)))
    };
    for (i, g) in p.genomes.iter().enumerate() {
        check_genome(g, format!("genomes[{i}]"))?;
    }
    if p.species.is_empty() || p.species.len() > MAX_SPECIES {
        return Err(err(
            "species".into(),
            format!(
                "must hold between 1 and {MAX_SPECIES} species, got {}",
                p.species.len()
            ),
        ));
    }
    let mut owner = vec![usize::MAX; p.genomes.len()];
    let mut ids: Vec<u32> = Vec::with_capacity(p.species.len());
    for (si, sp) in p.species.iter().enumerate() {
        let loc = format!("species[{si}]");
        check_genome(&sp.representative, format!("{loc}.representative"))?;
        if sp.members.is_empty() {
            return Err(err(
                format!("{loc}.members"),
                "a species cannot be empty".into(),
            ));
        }
        for (k, &m) in sp.members.iter().enumerate() {
            if m >= p.genomes.len() {
                return Err(err(
                    format!("{loc}.members[{k}]"),
                    format!(
                        "genome index {m} is out of range (population of {})",
                        p.genomes.len()
                    ),
                ));
            }
            if k > 0 && m <= sp.members[k - 1] {
                return Err(err(
                    format!("{loc}.members[{k}]"),
                    "member indices must increase".into(),
                ));
            }
            if owner[m] != usize::MAX {
                return Err(err(
                    format!("{loc}.members[{k}]"),
                    format!("genome {m} is also in species[{}]", owner[m]),
                ));
            }
            owner[m] = si;
        }
        if sp.best_fitness.is_some_and(|f| !f.is_finite()) {
            return Err(err(format!("{loc}.best_fitness"), "must be finite".into()));
        }
        if sp.last_improved > p.generation || sp.created > p.generation {
            return Err(err(
                loc.clone(),
                "last_improved and created cannot be later than the generation".into(),
            ));
        }
        ids.push(sp.id);
    }
    if let Some(m) = owner.iter().position(|&o| o == usize::MAX) {
        return Err(err(
            "species".into(),
            format!("genome {m} belongs to no species"),
        ));
    }
    let mut sorted = ids.clone();
    sorted.sort_unstable();
    if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
        return Err(err(
            "species".into(),
            format!("species id {} appears twice", w[0]),
        ));
    }
    if !(p.threshold.is_finite() && p.threshold > 0.0) {
        return Err(err(
            "compatibility_threshold".into(),
            format!("must be a positive number, got {}", p.threshold),
        ));
    }
    if let Some(c) = &p.champion {
        check_genome(&c.genome, "champion.genome".into())?;
        if !c.fitness.is_finite() || c.generation > p.generation {
            return Err(err(
                "champion".into(),
                "fitness must be finite and generation not in the future".into(),
            ));
        }
    }
    let max_id = sorted.last().copied().unwrap_or(0);
    let next_species_id = p.next_species_id.max(max_id.saturating_add(1)).max(1);
    let mut tracker = InnovationTracker::new(p.next_node_id, p.next_innovation);
    tracker.raise_above(
        p.genomes
            .iter()
            .chain(p.species.iter().map(|s| &s.representative))
            .chain(p.champion.iter().map(|c| &c.genome)),
    );
    Ok(Population::from_state(
        p.config,
        p.inputs,
        p.outputs,
        p.genomes,
        p.species,
        tracker,
        p.rng,
        p.generation,
        p.evaluations,
        p.threshold,
        next_species_id,
        p.champion,
        p.last_stats,
    ))
}

impl Population {
    /// The whole run state as versioned JSON (a checkpoint that can be read).
    pub fn to_json(&self) -> String {
        let out = PopulationOut {
            format: POPULATION_FORMAT,
            version: FORMAT_VERSION,
            config: &self.config,
            inputs: self.inputs,
            outputs: self.outputs,
            generation: self.generation,
            evaluations: self.evaluations,
            rng: rng_to_hex(&self.rng),
            next_node_id: self.tracker.next_node_id(),
            next_innovation: self.tracker.next_innovation(),
            next_species_id: self.next_species_id,
            compatibility_threshold: self.threshold,
            genomes: &self.genomes,
            species: self
                .species
                .iter()
                .map(|s| SpeciesFile {
                    id: s.id,
                    representative: &s.representative,
                    members: s.members.clone(),
                    best_fitness: s.best_fitness,
                    last_improved: s.last_improved,
                    created: s.created,
                })
                .collect(),
            champion: self.champion.as_ref().map(|c| ChampionFile {
                fitness: c.fitness,
                generation: c.generation,
                genome: &c.genome,
            }),
            last_stats: self.last_stats.as_ref(),
        };
        serde_json::to_string(&out).unwrap_or_default()
    }

    /// Reads and validates a population file; the run continues exactly where
    /// it was saved.
    pub fn from_json(text: &str) -> Result<Population, NeatError> {
        let f: PopulationIn = parse_json(text, POPULATION_JSON)?;
        check_header(POPULATION_JSON, &f.format, POPULATION_FORMAT, f.version)?;
        let what = POPULATION_JSON;
        let rng = rng_from_hex(&f.rng, what)?;
        let mut genomes = Vec::with_capacity(f.genomes.len());
        for (i, g) in f.genomes.into_iter().enumerate() {
            genomes.push(
                g.into_genome()
                    .map_err(|e| genome_error(what, &format!("genomes[{i}]"), e))?,
            );
        }
        let mut species = Vec::with_capacity(f.species.len());
        for (i, s) in f.species.into_iter().enumerate() {
            let representative = s
                .representative
                .into_genome()
                .map_err(|e| genome_error(what, &format!("species[{i}].representative"), e))?;
            species.push(Species {
                id: s.id,
                representative,
                members: s.members,
                best_fitness: s.best_fitness,
                last_improved: s.last_improved,
                created: s.created,
            });
        }
        let champion = match f.champion {
            Some(c) => Some(Champion {
                genome: c
                    .genome
                    .into_genome()
                    .map_err(|e| genome_error(what, "champion.genome", e))?,
                fitness: c.fitness,
                generation: c.generation,
            }),
            None => None,
        };
        assemble(
            LoadedParts {
                config: f.config,
                inputs: f.inputs,
                outputs: f.outputs,
                generation: f.generation,
                evaluations: f.evaluations,
                rng,
                next_node_id: f.next_node_id,
                next_innovation: f.next_innovation,
                next_species_id: f.next_species_id,
                threshold: f.compatibility_threshold,
                genomes,
                species,
                champion,
                last_stats: f.last_stats,
            },
            what,
        )
    }

    /// The whole run state in the compact binary form (what `checkpoint()`
    /// returns to the browser).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = ByteWriter::new();
        w.bytes(POPULATION_MAGIC);
        w.varint(u64::from(FORMAT_VERSION));
        w.str(&serde_json::to_string(&self.config).unwrap_or_default());
        w.varint(self.inputs as u64);
        w.varint(self.outputs as u64);
        w.varint(self.generation);
        w.varint(self.evaluations);
        for word in self.rng.state() {
            w.u64(word);
        }
        w.varint(u64::from(self.tracker.next_node_id()));
        w.varint(u64::from(self.tracker.next_innovation()));
        w.varint(u64::from(self.next_species_id));
        w.f64(self.threshold);
        w.varint(self.genomes.len() as u64);
        for g in &self.genomes {
            write_genome(&mut w, g);
        }
        w.varint(self.species.len() as u64);
        for s in &self.species {
            w.varint(u64::from(s.id));
            write_genome(&mut w, &s.representative);
            w.varint(s.members.len() as u64);
            for &m in &s.members {
                w.varint(m as u64);
            }
            match s.best_fitness {
                Some(f) => {
                    w.u8(1);
                    w.f64(f);
                }
                None => w.u8(0),
            }
            w.varint(s.last_improved);
            w.varint(s.created);
        }
        match &self.champion {
            Some(c) => {
                w.u8(1);
                w.f64(c.fitness);
                w.varint(c.generation);
                write_genome(&mut w, &c.genome);
            }
            None => w.u8(0),
        }
        match &self.last_stats {
            Some(s) => {
                w.u8(1);
                w.str(&serde_json::to_string(s).unwrap_or_default());
            }
            None => w.u8(0),
        }
        w.into_bytes()
    }

    /// Reads and validates a binary population (a checkpoint).
    pub fn from_bytes(bytes: &[u8]) -> Result<Population, NeatError> {
        let what = POPULATION_BIN;
        if bytes.len() > MAX_FILE_BYTES {
            return Err(FormatError::new(what, "", "file exceeds the size limit").into());
        }
        let mut r = ByteReader::new(bytes, what);
        r.expect_bytes(POPULATION_MAGIC, "magic")?;
        read_version(&mut r)?;
        let config_text = r.str("config", MAX_EMBEDDED_JSON)?;
        let config = NeatConfig::from_json(config_text)
            .map_err(|e| NeatError::Config(e.with_key_prefix("config")))?;
        let inputs = r.varint("inputs")? as usize;
        let outputs = r.varint("outputs")? as usize;
        let generation = r.varint("generation")?;
        let evaluations = r.varint("evaluations")?;
        let mut state = [0u64; 4];
        for (i, word) in state.iter_mut().enumerate() {
            *word = r.u64(&format!("rng[{i}]"))?;
        }
        let rng = Rng::from_state(state)
            .ok_or_else(|| r.error("rng", "the all-zero generator state is invalid"))?;
        let next_node_id = r.varint_u32("next_node_id")?;
        let next_innovation = r.varint_u32("next_innovation")?;
        let next_species_id = r.varint_u32("next_species_id")?;
        let threshold = r.f64("compatibility_threshold")?;
        let n = r.count("genomes", MAX_POPULATION, 4)?;
        let mut genomes = Vec::with_capacity(n);
        for i in 0..n {
            genomes.push(read_genome(&mut r, &format!("genomes[{i}]"))?);
        }
        let ns = r.count("species", MAX_SPECIES, 8)?;
        let mut species = Vec::with_capacity(ns);
        for i in 0..ns {
            let f = format!("species[{i}]");
            let id = r.varint_u32(&format!("{f}.id"))?;
            let representative = read_genome(&mut r, &format!("{f}.representative"))?;
            let nm = r.count(&format!("{f}.members"), MAX_POPULATION, 1)?;
            let mut members = Vec::with_capacity(nm);
            for k in 0..nm {
                members.push(r.varint(&format!("{f}.members[{k}]"))? as usize);
            }
            let best_fitness = if r.bool(&format!("{f}.best_fitness"))? {
                Some(r.f64(&format!("{f}.best_fitness"))?)
            } else {
                None
            };
            let last_improved = r.varint(&format!("{f}.last_improved"))?;
            let created = r.varint(&format!("{f}.created"))?;
            species.push(Species {
                id,
                representative,
                members,
                best_fitness,
                last_improved,
                created,
            });
        }
        let champion = if r.bool("champion")? {
            let fitness = r.f64("champion.fitness")?;
            let generation = r.varint("champion.generation")?;
            let genome = read_genome(&mut r, "champion.genome")?;
            Some(Champion {
                genome,
                fitness,
                generation,
            })
        } else {
            None
        };
        let last_stats = if r.bool("last_stats")? {
            let text = r.str("last_stats", MAX_EMBEDDED_JSON)?;
            Some(
                serde_json::from_str::<GenerationStats>(text)
                    .map_err(|e| r.error("last_stats", e.to_string()))?,
            )
        } else {
            None
        };
        r.finish()?;
        assemble(
            LoadedParts {
                config,
                inputs,
                outputs,
                generation,
                evaluations,
                rng,
                next_node_id,
                next_innovation,
                next_species_id,
                threshold,
                genomes,
                species,
                champion,
                last_stats,
            },
            what,
        )
    }
}
