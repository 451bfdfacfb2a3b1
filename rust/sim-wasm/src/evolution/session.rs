//! One run session: a population evolving on a task, with everything a host
//! (the page's environment worker, the Python package) keeps around it. An
//! evaluator set mid-run waits for the next generation; replays, share
//! links and exports of the champion use the task that scored its
//! generation, not one set since; a watch and a recorded replay belong to
//! one generation and go when it advances; checkpoints and run files carry
//! the evaluator that will score the next generation. The hosts only
//! convert values at their boundary (`web::SimEnvironment`, `python/src/core.rs`).

use super::champion_link::{champion_link, RunFiles};
use super::checkpoint::{read_checkpoint, write_checkpoint, Restored};
use super::evolution_loop::Evolution;
use super::evolution_task::{config_with, EvolutionTask};
use super::genome_evaluator::{Evaluation, Evaluator, Scores};
use super::report::GenerationReport;
use super::run_file::RunFile;
use super::run_resume::Continuation;
use super::watch::Watch;
use crate::files::ShareLink;
use fitness_lang::Diagnostic;
use neat::Genome;

/// A run and its session state (not `Clone`: a watch holds live physics worlds).
pub struct Session {
    evo: Evolution,
    /// Evaluates genomes in this host (`evaluate_range`), with the task in force.
    evaluator: Evaluator,
    /// An evaluator accepted by `set_evaluator`, in force from the next
    /// `begin_generation`.
    pending: Option<EvolutionTask>,
    /// The task that scored the last advanced generation (replays use it).
    scored_by: Option<EvolutionTask>,
    /// The user's NEAT overrides as given (JSON; blank for none).
    overrides: String,
    /// The current generation watched frame by frame.
    watch: Option<Watch>,
    /// The last generation's champion, recorded once for all who ask.
    replay: Option<Evaluation>,
}

impl Session {
    /// Wraps a run whose overrides are `overrides`.
    fn around(evo: Evolution, overrides: String) -> Session {
        Session {
            evaluator: Evaluator::new(evo.task()),
            evo,
            pending: None,
            scored_by: None,
            overrides,
            watch: None,
            replay: None,
        }
    }

    /// A new run of `task` seeded `seed`, with the task's NEAT config plus
    /// `overrides`; its first population from the seed, or `champion` and
    /// mutated copies of it (*Evolve from this*: the error says what of the
    /// genome does not fit the task).
    pub fn start(
        task: EvolutionTask,
        overrides: &str,
        seed: u64,
        champion: Option<&Genome>,
    ) -> Result<Session, String> {
        let cfg = config_with(&task, overrides)?;
        let evo = match champion {
            None => Evolution::with_config(task, cfg, seed).map_err(|e| e.to_string())?,
            Some(genome) => {
                Evolution::from_champion(task, cfg, genome, seed).map_err(|e| e.to_string())?
            }
        };
        Ok(Session::around(evo, overrides.to_string()))
    }

    /// A session from [`Session::checkpoint`]'s bytes on the same task files.
    pub fn restore(bytes: &[u8], base: EvolutionTask) -> Result<Session, String> {
        let Restored {
            evolution,
            overrides,
        } = read_checkpoint(bytes, base).map_err(|e| e.to_string())?;
        Ok(Session::around(evolution, overrides))
    }

    /// Continues a version 2 run file from its last generation, bit for bit
    /// as the uninterrupted run (its statistics stay the history).
    pub fn continuing(file: &RunFile) -> Result<Session, String> {
        let Restored {
            evolution,
            overrides,
        } = file.continue_run().map_err(|e| e.to_string())?;
        Ok(Session::around(evolution, overrides))
    }

    /// The run.
    pub fn evolution(&self) -> &Evolution {
        &self.evo
    }

    /// The run, to change what the session does not track (history keeping).
    pub fn evolution_mut(&mut self) -> &mut Evolution {
        &mut self.evo
    }

    /// The task that will score the next generation: a pending evaluator's,
    /// else the one in force.
    fn next_task(&self) -> &EvolutionTask {
        self.pending.as_ref().unwrap_or(self.evo.task())
    }

    /// The task that scored the last advanced generation (the one in force
    /// before the first).
    pub fn scoring_task(&self) -> &EvolutionTask {
        self.scored_by.as_ref().unwrap_or(self.evo.task())
    }

    /// Starts the current generation: an evaluator set since the last one
    /// comes into force here (and scores this generation). Returns the
    /// evaluator source in force, for helpers. Nothing else switches it.
    pub fn begin_generation(&mut self) -> Result<&str, String> {
        if let Some(task) = self.pending.take() {
            self.evo.set_task(task).map_err(|e| e.to_string())?;
            self.evaluator.set_task(self.evo.task());
        }
        Ok(self.evo.task().evaluator_source())
    }

    /// Genomes `start..end` of the current generation.
    pub fn genomes_in(&self, start: usize, end: usize) -> Result<&[Genome], String> {
        self.evo.genomes_in(start, end).map_err(|e| e.to_string())
    }

    /// Evaluates genomes `start..end` of the current generation in this
    /// host, with the evaluator in force.
    pub fn evaluate_range(&mut self, start: usize, end: usize) -> Result<Scores, String> {
        let genomes = self.evo.genomes_in(start, end).map_err(|e| e.to_string())?;
        let seed = self.evo.evaluation_seed();
        self.evaluator
            .evaluate_list(genomes, seed, start)
            .map_err(|e| e.to_string())
    }

    /// The generation scored (raw fitness and flags per genome, optional
    /// behaviour descriptors, the physics steps it took): NEAT advances, the
    /// task in force is remembered as the one that scored it, and the
    /// watch and the recorded replay of the generation before are dropped.
    pub fn advance(
        &mut self,
        fitness: &[f64],
        flags: &[u8],
        behaviours: Option<&[Vec<f64>]>,
        creature_steps: u64,
    ) -> Result<GenerationReport, String> {
        let report = self
            .evo
            .advance(fitness, flags, behaviours, creature_steps)
            .map_err(|e| e.to_string())?;
        self.scored(report)
    }

    /// Evaluates and advances one generation in this host (natively on the
    /// caller's thread pool), as [`Session::advance`] records it.
    pub fn step(&mut self) -> Result<GenerationReport, String> {
        self.begin_generation()?;
        let generation = self.evo.generation();
        let report = self
            .evo
            .step()
            .map_err(|e| format!("generation {generation}: {e}"))?;
        self.scored(report)
    }

    fn scored(&mut self, report: GenerationReport) -> Result<GenerationReport, String> {
        self.scored_by = Some(self.evo.task().clone());
        self.replay = None;
        self.watch = None;
        Ok(report)
    }

    /// Compiles a new evaluator, in force from the next generation; an
    /// invalid one (its diagnostics returned) leaves the last valid one.
    pub fn set_evaluator(&mut self, source: &str) -> Result<(), Vec<Diagnostic>> {
        self.pending = Some(self.evo.task().with_evaluator(source)?);
        Ok(())
    }

    /// Replaces the user's NEAT overrides (from the next generation;
    /// `population_size` cannot change in a run).
    pub fn set_neat_overrides(&mut self, json: &str) -> Result<(), String> {
        let cfg = config_with(self.evo.task(), json)?;
        self.evo
            .population_mut()
            .set_config(cfg)
            .map_err(|e| e.to_string())?;
        self.overrides = json.to_string();
        Ok(())
    }

    /// Starts watching the current generation: one episode per genome, all
    /// at frame 0, with the evaluator in force.
    pub fn watch_begin(&mut self) -> Result<(), String> {
        let genomes = self.evo.population().genomes();
        let watch = Watch::begin(self.evo.task(), genomes, self.evo.evaluation_seed())
            .map_err(|e| e.to_string())?;
        self.watch = Some(watch);
        Ok(())
    }

    /// The watch of the current generation, if one began.
    pub fn watch(&self) -> Option<&Watch> {
        self.watch.as_ref()
    }

    /// The watch, to step it.
    pub fn watch_mut(&mut self) -> Option<&mut Watch> {
        self.watch.as_mut()
    }

    /// The last advanced generation's champion, replayed on the episode it
    /// was scored on by the task that scored it (recorded once).
    pub fn replay(&mut self) -> Result<&Evaluation, String> {
        if self.replay.is_none() {
            let last = self
                .evo
                .last_champion()
                .ok_or("no generation has been evaluated yet")?;
            let e = Evaluator::new(self.scoring_task())
                .evaluate(&last.genome, last.seed, true)
                .map_err(|e| e.to_string())?;
            self.replay = Some(e);
        }
        self.replay
            .as_ref()
            .ok_or_else(|| "no replay recorded".into())
    }

    /// The whole session as checkpoint bytes (`CFSE`): population, the
    /// evaluator that scores the next generation, overrides, solved record.
    pub fn checkpoint(&self) -> Vec<u8> {
        write_checkpoint(
            &self.evo,
            self.next_task().evaluator_source(),
            &self.overrides,
        )
    }

    /// The run as a version 2 run file (`wall_seconds` its wall time), able
    /// to continue with the evaluator that scores the next generation.
    pub fn run_file(&self, wall_seconds: f64) -> Result<RunFile, String> {
        let c = Continuation {
            evaluator_source: self.next_task().evaluator_source(),
            neat_overrides: &self.overrides,
        };
        RunFile::from_evolution(&self.evo, wall_seconds, c).map_err(|e| e.to_string())
    }

    /// The share link of the last advanced generation's champion, made from
    /// the files this session was started from, scored by the task that
    /// scored its generation.
    pub fn share_link(&self, files: RunFiles<'_>) -> Result<ShareLink, String> {
        let champion = self
            .evo
            .last_champion()
            .ok_or("no generation has been evaluated yet: nothing to share")?;
        champion_link(
            files,
            self.scoring_task(),
            &self.overrides,
            self.evo.seed(),
            champion,
        )
    }

    /// `f` of the task that scored the last advanced generation and its
    /// champion's replay (an export writes the replay on that task's parts).
    pub fn with_replay<T>(
        &mut self,
        f: impl FnOnce(&EvolutionTask, &Evaluation) -> T,
    ) -> Result<T, String> {
        let task = self.scoring_task().clone();
        Ok(f(&task, self.replay()?))
    }
}
