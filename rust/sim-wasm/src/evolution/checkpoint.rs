//! The environment checkpoint (magic `CFSE`): a whole playground run as bytes,
//! so a browser tab can save it and continue it bit for bit later.
//!
//! Layout (neat's binary primitives): magic, version varint, run seed u64,
//! evaluator source, NEAT overrides JSON, the population's own binary form
//! (`CFPN`) as a blob, the run champion's flags, then the first-solved
//! record and the last champion, each behind a presence byte. The task and
//! creature files are not stored: the caller passes the same ones again.

use super::evolution_loop::{Evolution, FirstSolved, LastChampion};
use super::evolution_task::EvolutionTask;
use super::genome_evaluator::check_genome;
use neat::binary::{ByteReader, ByteWriter};
use neat::{Genome, Population};
use std::fmt;

const MAGIC: &[u8; 4] = b"CFSE";
const VERSION: u64 = 1;
const WHAT: &str = "environment checkpoint";
/// Largest evaluator source or overrides text accepted.
const MAX_TEXT: usize = 1 << 20;
/// Largest population or genome blob accepted.
const MAX_BLOB: usize = 256 << 20;

/// Why checkpoint bytes could not be restored (the message names the field).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct CheckpointError {
    /// What is wrong.
    pub message: String,
}

fn err(e: impl fmt::Display) -> CheckpointError {
    CheckpointError {
        message: e.to_string(),
    }
}

/// A run restored from checkpoint bytes.
#[derive(Debug)]
pub struct Restored {
    /// The run, as it was when saved (its history empty: the checkpoint does
    /// not carry the statistics; a run file does).
    pub evolution: Evolution,
    /// The user's NEAT overrides JSON at the time.
    pub overrides: String,
}

/// The checkpoint of `evo`: `evaluator_source` is the evaluator in force for
/// the next generation, `overrides` the user's NEAT overrides JSON.
pub fn write_checkpoint(evo: &Evolution, evaluator_source: &str, overrides: &str) -> Vec<u8> {
    let mut w = ByteWriter::new();
    w.bytes(MAGIC);
    w.varint(VERSION);
    w.u64(evo.seed());
    w.str(evaluator_source);
    w.str(overrides);
    w.blob(&evo.population().to_bytes());
    w.u8(evo.champion_flags());
    match evo.first_solved() {
        Some(f) => {
            w.u8(1);
            w.varint(f.generation);
            w.f64(f.fitness);
            w.blob(&f.genome.to_bytes());
        }
        None => w.u8(0),
    }
    match evo.last_champion() {
        Some(c) => {
            w.u8(1);
            w.varint(c.generation);
            w.u64(c.seed);
            w.f64(c.fitness);
            w.u8(c.flags);
            w.blob(&c.genome.to_bytes());
        }
        None => w.u8(0),
    }
    w.into_bytes()
}

/// Restores a run from [`write_checkpoint`]'s bytes on `base`, the task loaded from the
/// same task and creature files (its evaluator is replaced by the saved one
/// when they differ).
pub fn read_checkpoint(bytes: &[u8], base: EvolutionTask) -> Result<Restored, CheckpointError> {
    let mut r = ByteReader::new(bytes, WHAT);
    r.expect_bytes(MAGIC, "magic").map_err(err)?;
    let v = r.varint("version").map_err(err)?;
    if v != VERSION {
        return Err(err(format!("{WHAT}: unsupported version {v}")));
    }
    let seed = r.u64("seed").map_err(err)?;
    let source = r.str("evaluator", MAX_TEXT).map_err(err)?.to_string();
    let overrides = r.str("overrides", MAX_TEXT).map_err(err)?.to_string();
    let pop = Population::from_bytes(r.blob("population", MAX_BLOB).map_err(err)?).map_err(err)?;
    let champion_flags = r.u8("champion_flags").map_err(err)?;
    let task = if source == base.evaluator_source() {
        base
    } else {
        base.with_evaluator(&source).map_err(|d| {
            err(format!(
                "{WHAT}: its evaluator no longer compiles: {}",
                fitness_lang::render_all(&d, &source)
            ))
        })?
    };
    let (i, o) = (task.loaded().input_count(), task.loaded().output_count());
    if pop.num_inputs() != i || pop.num_outputs() != o {
        return Err(err(format!(
            "{WHAT}: the population has {} inputs and {} outputs but the task needs {i} and {o}",
            pop.num_inputs(),
            pop.num_outputs()
        )));
    }
    let mut evo = Evolution::from_parts(task, pop, seed);
    evo.set_champion_flags(champion_flags);
    if r.bool("first_solved").map_err(err)? {
        let generation = r.varint("first_solved.generation").map_err(err)?;
        let fitness = r.f64("first_solved.fitness").map_err(err)?;
        let genome = Genome::from_bytes(r.blob("first_solved.genome", MAX_BLOB).map_err(err)?)
            .map_err(err)?;
        evo.set_first_solved(Some(FirstSolved {
            generation,
            fitness,
            genome,
        }));
    }
    if r.bool("last_champion").map_err(err)? {
        let generation = r.varint("last_champion.generation").map_err(err)?;
        let seed = r.u64("last_champion.seed").map_err(err)?;
        let fitness = r.f64("last_champion.fitness").map_err(err)?;
        let flags = r.u8("last_champion.flags").map_err(err)?;
        let genome = Genome::from_bytes(r.blob("last_champion.genome", MAX_BLOB).map_err(err)?)
            .map_err(err)?;
        check_genome(&genome, evo.task()).map_err(err)?;
        evo.set_last_champion(Some(LastChampion {
            generation,
            seed,
            fitness,
            flags,
            genome,
        }));
    }
    r.finish().map_err(err)?;
    Ok(Restored {
        evolution: evo,
        overrides,
    })
}
