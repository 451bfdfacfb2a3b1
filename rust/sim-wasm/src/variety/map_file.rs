//! The map file (`<task>-seed<N>.map.json`): a quality-diversity run as the
//! page and the CLI save it, readable (every elite with its cell, values,
//! fitness and genome; the figures per iteration) and resumable bit for bit
//! (the RNG state, the innovation counters and the batch awaiting
//! evaluation; numbers written so they read back to the same bits).
//! The task and creature definitions travel inside, as in run files, so a
//! map continues on any machine.

use super::archive::{Archive, Elite};
use super::map_run::{IterationReport, MapRun, MapState};
use super::map_spec::MapSpec;
use crate::evolution::{EvolutionTask, GenomeJson};
use crate::files::{parse_json_bounded, CreatureDef, LoadError, TaskDef, VarietyDef};
use crate::model::LoadedTask;
use neat::NeatConfig;
use serde::{Deserialize, Serialize};

/// `format` of every map file.
pub const MAP_FORMAT: &str = "creature-farm/map";
/// The version this build writes and reads.
pub const MAP_VERSION: u32 = 1;
/// Largest map file read (4,096 cells of genomes fit well inside).
pub const MAX_MAP_FILE_BYTES: usize = 64 << 20;

/// A whole map run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapFile {
    /// Always [`MAP_FORMAT`].
    pub format: String,
    /// [`MAP_VERSION`].
    pub version: u32,
    /// Task name.
    pub task: String,
    /// The task definition as run.
    pub task_definition: TaskDef,
    /// The creature definition.
    pub creature_definition: CreatureDef,
    /// The NEAT config variation used.
    pub config: NeatConfig,
    /// The grid.
    pub grid: VarietyDef,
    /// Run seed.
    pub seed: u64,
    /// The iteration awaiting evaluation.
    pub iteration: u64,
    /// Genomes evaluated.
    pub evaluations: u64,
    /// The QD score's zero (the first batch's lowest fitness).
    pub floor: Option<f64>,
    /// The RNG state, four 64-bit words in hexadecimal (exact in any reader).
    pub rng: [String; 4],
    /// Next node id and next innovation number.
    pub tracker: [u32; 2],
    /// The batch awaiting evaluation.
    pub batch: Vec<GenomeJson>,
    /// The NEAT population's binary form in lower-case hexadecimal (absent
    /// in files written before NEAT went on beside the archive, after their
    /// first solved elite).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub neat_population: Option<String>,
    /// Whether the batch is NEAT's current generation (else the archive's
    /// offspring); absent in files written before the two alternated.
    /// A file without it holds NEAT's generation exactly when it holds a
    /// population (NEAT bred every batch until the first solved elite, and
    /// none after).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub neat_batch: Option<bool>,
    /// Every filled cell, in cell order.
    pub cells: Vec<CellEntry>,
    /// The figures after every iteration.
    pub history: Vec<IterationEntry>,
}

/// One filled cell.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CellEntry {
    /// Cell index (Σ bin · product of the later axes' bins).
    pub cell: usize,
    /// Its bin along each axis.
    pub bins: Vec<usize>,
    /// The elite's axis values.
    pub values: Vec<f64>,
    /// Its fitness.
    pub fitness: f64,
    /// Its evaluation flags.
    pub flags: u8,
    /// Whether the solved criterion held.
    pub solved: bool,
    /// The episode seed it was evaluated with.
    pub seed: u64,
    /// The iteration that found it.
    pub iteration: u64,
    /// The genome.
    pub genome: GenomeJson,
}

/// One iteration's figures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IterationEntry {
    /// The iteration.
    pub iteration: u64,
    /// Genomes evaluated so far.
    pub evaluations: u64,
    /// Offspring that took a cell.
    pub placed: usize,
    /// Filled cells over all cells.
    pub coverage: f64,
    /// The QD score.
    pub qd_score: f64,
    /// Cells whose elite is solved.
    pub solved_cells: usize,
    /// Solved elites pairwise apart (`variety::DISTINCT_DISTANCE`).
    pub distinct_solved: usize,
    /// The best elite's fitness (`null` while the archive is empty: every
    /// genome so far broken).
    pub best_fitness: Option<f64>,
}

impl From<&IterationReport> for IterationEntry {
    fn from(r: &IterationReport) -> Self {
        IterationEntry {
            iteration: r.iteration,
            evaluations: r.evaluations,
            placed: r.placed,
            coverage: r.figures.coverage,
            qd_score: r.figures.qd_score,
            solved_cells: r.figures.solved_cells,
            distinct_solved: r.figures.distinct_solved,
            best_fitness: r.best_fitness.is_finite().then_some(r.best_fitness),
        }
    }
}

impl MapFile {
    /// The file of `run` with its `history`.
    pub fn of(run: &MapRun, history: &[IterationEntry]) -> MapFile {
        let loaded = run.task().loaded();
        let state = run.state();
        let spec = run.archive().spec();
        MapFile {
            format: MAP_FORMAT.into(),
            version: MAP_VERSION,
            task: loaded.task().name.clone(),
            task_definition: loaded.task().clone(),
            creature_definition: loaded.creature().clone(),
            config: run.config().clone(),
            grid: spec.to_def(),
            seed: state.seed,
            iteration: state.iteration,
            evaluations: state.evaluations,
            floor: state.floor,
            rng: state.rng.map(|w| format!("{w:016x}")),
            tracker: [state.tracker.0, state.tracker.1],
            batch: state.batch.into_iter().map(GenomeJson).collect(),
            neat_population: state.neat.as_deref().map(to_hex),
            neat_batch: Some(state.neat_batch),
            cells: run
                .archive()
                .cells()
                .iter()
                .enumerate()
                .filter_map(|(cell, e)| {
                    let e = e.as_ref()?;
                    Some(CellEntry {
                        cell,
                        bins: spec.bins_of(cell),
                        values: e.values.clone(),
                        fitness: e.fitness,
                        flags: e.flags,
                        solved: e.solved(),
                        seed: e.seed,
                        iteration: e.iteration,
                        genome: GenomeJson(e.genome.clone()),
                    })
                })
                .collect(),
            history: history.to_vec(),
        }
    }

    /// The file as JSON text.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("a map file always serialises")
    }

    /// Parses a map file; errors name the file, field and line:column.
    pub fn from_json(text: &str, file_name: &str) -> Result<MapFile, LoadError> {
        let map: MapFile = parse_json_bounded(text, file_name, MAX_MAP_FILE_BYTES)?;
        let bad = |path: &str, reason: String| LoadError {
            file: file_name.into(),
            path: path.into(),
            line: 0,
            column: 0,
            reason,
        };
        if map.format != MAP_FORMAT {
            return Err(bad(
                "format",
                format!("'{}' is not a map file ({MAP_FORMAT})", map.format),
            ));
        }
        if map.version != MAP_VERSION {
            return Err(bad(
                "version",
                format!(
                    "version {} is not readable here (this build reads {MAP_VERSION})",
                    map.version
                ),
            ));
        }
        Ok(map)
    }

    /// The run this file holds, ready to continue; `file_name` names it in errors.
    pub fn resume(&self, file_name: &str) -> Result<(MapRun, Vec<IterationEntry>), String> {
        let at = |what: &str, e: String| format!("{file_name}: {what}: {e}");
        let loaded = LoadedTask::new(
            self.task_definition.clone(),
            self.creature_definition.clone(),
        )
        .map_err(|e| at("task_definition", e.to_string()))?;
        let spec = MapSpec::resolve(&self.grid, &loaded).map_err(|i| at(&i.path, i.reason))?;
        let task = EvolutionTask::new(loaded).map_err(|e| at("task_definition", e.to_string()))?;
        let mut archive = Archive::new(spec.clone());
        for (i, c) in self.cells.iter().enumerate() {
            if c.cell >= spec.cells() {
                return Err(at(
                    &format!("cells[{i}].cell"),
                    format!("{} is outside the {} cells", c.cell, spec.cells()),
                ));
            }
            archive
                .restore(
                    c.cell,
                    Elite {
                        genome: c.genome.0.clone(),
                        fitness: c.fitness,
                        flags: c.flags,
                        seed: c.seed,
                        values: c.values.clone(),
                        iteration: c.iteration,
                    },
                )
                .map_err(|e| at(&format!("cells[{i}]"), e))?;
        }
        let mut rng = [0u64; 4];
        for (i, (w, text)) in rng.iter_mut().zip(&self.rng).enumerate() {
            *w = u64::from_str_radix(text, 16)
                .map_err(|e| at(&format!("rng[{i}]"), format!("'{text}': {e}")))?;
        }
        let neat = match &self.neat_population {
            None => None,
            Some(text) => Some(from_hex(text).map_err(|e| at("neat_population", e))?),
        };
        let state = MapState {
            seed: self.seed,
            iteration: self.iteration,
            evaluations: self.evaluations,
            floor: self.floor,
            rng,
            tracker: (self.tracker[0], self.tracker[1]),
            batch: self.batch.iter().map(|g| g.0.clone()).collect(),
            neat,
            neat_batch: self.neat_batch.unwrap_or(self.neat_population.is_some()),
        };
        let run = MapRun::resume(task, self.config.clone(), archive, state)
            .map_err(|e| at("batch", e.to_string()))?;
        Ok((run, self.history.clone()))
    }
}

/// `bytes` as lower-case hexadecimal.
fn to_hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// The bytes of hexadecimal `text`, or what is wrong with it.
fn from_hex(text: &str) -> Result<Vec<u8>, String> {
    if text.len() % 2 != 0 {
        return Err(format!(
            "{} hexadecimal digits: not whole bytes",
            text.len()
        ));
    }
    (0..text.len())
        .step_by(2)
        .map(|i| {
            text.get(i..i + 2)
                .and_then(|pair| u8::from_str_radix(pair, 16).ok())
                .ok_or_else(|| format!("byte {i}: not two hexadecimal digits"))
        })
        .collect()
}
