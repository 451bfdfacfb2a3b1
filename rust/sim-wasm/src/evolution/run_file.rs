//! Run files (`<task>-seed<seed>.run.json`): one whole evolution run, written
//! by the `evolve` command and opened later by the browser.
//!
//! Versioned JSON (`"format": "creature-farm/run"`, `"version": 2`) holding
//! everything needed to look at, replay or continue a run without the
//! original files: the task and creature definitions as used (motor mapping
//! applied), the NEAT config, the seed, the champion genome, the champion of
//! the first solved generation, per-generation statistics, each final
//! species' champion with its behaviour descriptor, the variety between
//! those behaviours, and (version 2, `resume`) the whole population
//! checkpoint with the evaluator and NEAT overrides in force, so the run
//! continues bit for bit ([`RunFile::continue_run`]). Version 1 files still
//! open for looking and replays; continuing one says why it cannot. Genomes
//! are embedded as NEAT genome-file objects. The CLI, the browser and Python
//! write the same format through [`RunFile::from_evolution`].
//!
//! Loading treats the file as hostile like every other file: bounded size,
//! unknown keys refused, the task and creature re-validated, every genome
//! validated and checked against the task's input and output counts; errors
//! name the field path and line:column.

use super::checkpoint::Restored;
use super::evolution_loop::Evolution;
use super::report::GenerationReport;
use super::run_resume::{continue_run, Continuation, ResumeError, ResumeState, RunParts};
use crate::files::CreatureDef;
use crate::files::{parse_json_bounded, Issue, LoadError, Source};
use crate::files::{MotorMapping, TaskDef};
use crate::model::LoadedTask;
use crate::scoring::Variety;
use neat::{Genome, NeatConfig};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// `format` value of run files.
pub const RUN_FORMAT: &str = "creature-farm/run";
/// Current version (2: with `resume`, the population to continue from).
pub const RUN_VERSION: u32 = 2;
/// The version before `resume`: opens for looking and replays only.
pub const RUN_VERSION_LOOK_ONLY: u32 = 1;
/// Largest run file accepted, in bytes.
pub const MAX_RUN_FILE_BYTES: usize = 64 << 20;

/// A genome embedded as a NEAT genome-file JSON object.
#[derive(Debug, Clone, PartialEq)]
pub struct GenomeJson(pub Genome);

impl Serialize for GenomeJson {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let value: serde_json::Value =
            serde_json::from_str(&self.0.to_json()).map_err(serde::ser::Error::custom)?;
        value.serialize(s)
    }
}

impl<'de> Deserialize<'de> for GenomeJson {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let value = serde_json::Value::deserialize(d)?;
        Genome::from_json(&value.to_string())
            .map(GenomeJson)
            .map_err(serde::de::Error::custom)
    }
}

/// A genome with how it did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChampionEntry {
    /// Generation it was evaluated in.
    pub generation: u64,
    /// Fitness (after the broken-creature penalty).
    pub fitness: f64,
    /// Whether it met the solved criterion.
    pub solved: bool,
    /// The genome.
    pub genome: GenomeJson,
}

/// A species' champion in the last generation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeciesEntry {
    /// Species id.
    pub species: u32,
    /// Members.
    pub size: usize,
    /// The champion's fitness.
    pub fitness: f64,
    /// Whether it met the solved criterion.
    pub solved: bool,
    /// Its behaviour descriptor (components in `behaviour.components` order).
    pub behaviour: Vec<f64>,
    /// The genome.
    pub genome: GenomeJson,
}

/// The behaviour descriptors' layout and the variety among species champions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BehaviourSummary {
    /// Component names (see `sim::behaviour`).
    pub components: Vec<String>,
    /// Pairwise distances between the species champions' descriptors.
    pub variety: Variety,
}

/// A whole run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunFile {
    /// Always [`RUN_FORMAT`].
    pub format: String,
    /// [`RUN_VERSION`].
    pub version: u32,
    /// Task name.
    pub task: String,
    /// The task definition as evolved (motor mapping applied).
    pub task_definition: TaskDef,
    /// The creature definition.
    pub creature_definition: CreatureDef,
    /// Motor mapping used.
    pub motor_mapping: MotorMapping,
    /// Run seed.
    pub seed: u64,
    /// NEAT config used.
    pub config: NeatConfig,
    /// Generations evaluated.
    pub generations: u64,
    /// First generation whose champion met the solved criterion.
    pub solved_generation: Option<u64>,
    /// Wall-clock seconds of the whole run.
    pub wall_seconds: f64,
    /// The run's best genome.
    pub champion: ChampionEntry,
    /// The champion of the first solved generation.
    pub first_solved: Option<ChampionEntry>,
    /// One entry per generation.
    pub statistics: Vec<GenerationReport>,
    /// Species champions of the last generation.
    pub species_champions: Vec<SpeciesEntry>,
    /// Behaviour layout and variety.
    pub behaviour: BehaviourSummary,
    /// What continuing needs (version 2; absent in version 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub resume: Option<ResumeState>,
}

/// Reasons a run cannot be written yet.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("no generation was evaluated, so there is no champion to save")]
pub struct NoGenerations;

/// Pairwise behaviour distances among species champions.
pub fn species_variety(evolution: &Evolution) -> Variety {
    let descriptors: Vec<&[f64]> = evolution
        .species_champions()
        .iter()
        .map(|c| c.behaviour.as_slice())
        .collect();
    Variety::of(&descriptors)
}

impl RunFile {
    /// Collects a run from an evolution that evaluated at least one
    /// generation; `continuation` is the evaluator in force for the next
    /// generation and the user's NEAT overrides.
    pub fn from_evolution(
        evolution: &Evolution,
        wall_seconds: f64,
        continuation: Continuation<'_>,
    ) -> Result<RunFile, NoGenerations> {
        let task = evolution.task().loaded();
        let pop = evolution.population();
        let champion = pop.champion_record().ok_or(NoGenerations)?;
        let solved = |f: u8| f & super::genome_evaluator::flags::SOLVED != 0;
        Ok(RunFile {
            format: RUN_FORMAT.to_string(),
            version: RUN_VERSION,
            task: task.task().name.clone(),
            task_definition: task.task().clone(),
            creature_definition: task.creature().clone(),
            motor_mapping: task.task().motor_mapping,
            seed: evolution.seed(),
            config: pop.config().clone(),
            generations: pop.generation(),
            solved_generation: evolution.first_solved().map(|f| f.generation),
            wall_seconds,
            champion: ChampionEntry {
                generation: champion.generation,
                fitness: champion.fitness,
                solved: solved(evolution.champion_flags()),
                genome: GenomeJson(champion.genome.clone()),
            },
            first_solved: evolution.first_solved().map(|f| ChampionEntry {
                generation: f.generation,
                fitness: f.fitness,
                solved: true,
                genome: GenomeJson(f.genome.clone()),
            }),
            statistics: evolution.history().to_vec(),
            species_champions: evolution
                .species_champions()
                .iter()
                .map(|c| SpeciesEntry {
                    species: c.species,
                    size: c.size,
                    fitness: c.fitness,
                    solved: solved(c.flags),
                    behaviour: c.behaviour.clone(),
                    genome: GenomeJson(c.genome.clone()),
                })
                .collect(),
            behaviour: BehaviourSummary {
                components: task.behaviour_spec().names().to_vec(),
                variety: species_variety(evolution),
            },
            resume: Some(ResumeState::of(evolution, continuation)),
        })
    }

    /// Whether this file can continue (version 2), or why not.
    pub fn can_continue(&self) -> Result<(), ResumeError> {
        match &self.resume {
            Some(_) => Ok(()),
            None => Err(ResumeError {
                path: "version".to_string(),
                message: format!(
                    "this is a version {} run file: it holds the champion and the statistics \
                     but not the population, so it can be looked at and replayed but not \
                     continued (run files of version {RUN_VERSION} can); start a new run from \
                     its champion instead (evolve --from)",
                    self.version
                ),
            }),
        }
    }

    /// The run, ready to evaluate generation [`RunFile::generations`] bit for
    /// bit as the uninterrupted run would (its statistics as history).
    pub fn continue_run(&self) -> Result<Restored, ResumeError> {
        self.can_continue()?;
        let Some(resume) = &self.resume else {
            return Err(ResumeError {
                path: "resume".to_string(),
                message: "missing".to_string(),
            });
        };
        continue_run(RunParts {
            task: &self.task_definition,
            creature: &self.creature_definition,
            seed: self.seed,
            generations: self.generations,
            statistics: &self.statistics,
            resume,
        })
    }

    /// The embedded task definition as task-file JSON (what the page and
    /// `load_files` read).
    pub fn task_json(&self) -> String {
        serde_json::to_string_pretty(&self.task_definition).unwrap_or_default()
    }

    /// The embedded creature definition as creature-file JSON.
    pub fn creature_json(&self) -> String {
        serde_json::to_string_pretty(&self.creature_definition).unwrap_or_default()
    }

    /// The run as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Reads and validates a run file; `file_name` is used in errors.
    pub fn from_json(text: &str, file_name: &str) -> Result<RunFile, LoadError> {
        let run: RunFile = parse_json_bounded(text, file_name, MAX_RUN_FILE_BYTES)?;
        let source = Source {
            file: file_name.to_string(),
            text: text.to_string(),
        };
        let err = |path: &str, reason: String| source.error(Issue::new(path, reason));
        if run.format != RUN_FORMAT {
            return Err(err(
                "format",
                format!("expected \"{RUN_FORMAT}\", got \"{}\"", run.format),
            ));
        }
        if run.version != RUN_VERSION && run.version != RUN_VERSION_LOOK_ONLY {
            return Err(err(
                "version",
                format!(
                    "unsupported version {} (this build reads versions \
                     {RUN_VERSION_LOOK_ONLY} and {RUN_VERSION})",
                    run.version
                ),
            ));
        }
        match (run.version, run.resume.is_some()) {
            (RUN_VERSION, false) => {
                return Err(err(
                    "version",
                    format!("a version {RUN_VERSION} run file needs `resume` (the population to continue from)"),
                ))
            }
            (RUN_VERSION_LOOK_ONLY, true) => {
                return Err(err(
                    "resume",
                    format!("only version {RUN_VERSION} run files have this field"),
                ))
            }
            _ => {}
        }
        // The embedded definitions are checked like files of their own, with
        // errors located in this file under their field.
        let inside = |prefix: &str, e: LoadError| {
            let path = if e.path.is_empty() {
                prefix.to_string()
            } else {
                format!("{prefix}.{}", e.path)
            };
            err(&path, e.reason)
        };
        run.task_definition
            .validate()
            .map_err(|e| inside("task_definition", e))?;
        run.creature_definition
            .validate()
            .map_err(|e| inside("creature_definition", e))?;
        let loaded = LoadedTask::new(run.task_definition.clone(), run.creature_definition.clone())
            .map_err(|e| inside("task_definition", e))?;
        if run.motor_mapping != run.task_definition.motor_mapping {
            return Err(err(
                "motor_mapping",
                "differs from task_definition.motor_mapping".to_string(),
            ));
        }
        run.config
            .validate()
            .map_err(|e| err(&format!("config.{}", e.key), e.message))?;
        let (i, o) = (loaded.input_count(), loaded.output_count());
        let check = |path: String, g: &Genome| {
            if g.num_inputs() != i || g.num_outputs() != o {
                Err(err(
                    &path,
                    format!(
                        "genome has {} inputs and {} outputs; the task needs {i} and {o}",
                        g.num_inputs(),
                        g.num_outputs()
                    ),
                ))
            } else {
                Ok(())
            }
        };
        check("champion.genome".to_string(), &run.champion.genome.0)?;
        if let Some(f) = &run.first_solved {
            check("first_solved.genome".to_string(), &f.genome.0)?;
        }
        for (k, s) in run.species_champions.iter().enumerate() {
            check(format!("species_champions[{k}].genome"), &s.genome.0)?;
        }
        if run.resume.is_some() {
            // Continuing must work for a file that opens: decode it once here.
            run.continue_run().map_err(|e| err(&e.path, e.message))?;
        }
        Ok(run)
    }
}
