//! The evolution loop: a NEAT population evaluated on a task, generation after
//! generation, with the bookkeeping the CLI, the benchmark and the playground
//! share (solved generation, species champions and their behaviours).
//!
//! One generation: every genome is evaluated with the same episode seed
//! ([`Evolution::evaluation_seed`], drawn from the run seed and the generation
//! number), natively in parallel on the current rayon pool; broken creatures
//! get the worst fitness ([`selection_fitness`]); then NEAT speciates and
//! reproduces. Evaluation is pure, so results do not depend on the number of
//! threads or on how the browser splits genomes over helper workers.
//!
//! The task counts as solved in the first generation whose champion (its best
//! genome by fitness, the one the playground replays) meets the task's solved
//! criterion.

use super::evolution_task::EvolutionTask;
use super::genome_evaluator::{flags, selection_fitness, EvaluateError, Evaluation, Evaluator};
use super::report::GenerationReport;
use neat::{Genome, NeatConfig, NeatError, Population};

/// The best genome of one species in the last evaluated generation.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeciesChampion {
    /// Species id (stable within the run).
    pub species: u32,
    /// Members in that generation.
    pub size: usize,
    /// The champion's fitness (after the broken-creature penalty).
    pub fitness: f64,
    /// Its evaluation flags.
    pub flags: u8,
    /// Its behaviour descriptor (empty when the caller had none).
    pub behaviour: Vec<f64>,
    /// The genome.
    pub genome: Genome,
}

/// The champion of the first solved generation.
#[derive(Debug, Clone, PartialEq)]
pub struct FirstSolved {
    /// The generation.
    pub generation: u64,
    /// Its fitness.
    pub fitness: f64,
    /// The genome.
    pub genome: Genome,
}

/// The champion of the last evaluated generation, kept for replays.
#[derive(Debug, Clone, PartialEq)]
pub struct LastChampion {
    /// The generation it was evaluated in.
    pub generation: u64,
    /// The seed it was evaluated with (a replay uses it to reproduce the episode).
    pub seed: u64,
    /// Its fitness (after penalty).
    pub fitness: f64,
    /// Its flags.
    pub flags: u8,
    /// The genome.
    pub genome: Genome,
}

/// Largest episode seed, 2^53 − 1, so the browser can carry it as a number.
pub const MAX_JS_SEED: u64 = (1 << 53) - 1;

/// The episode seed of `generation` in a run seeded `run_seed` (below 2^53).
pub fn evaluation_seed(run_seed: u64, generation: u64) -> u64 {
    crate::math::mix(run_seed ^ crate::math::mix(generation.wrapping_add(0x9e37_79b9_7f4a_7c15)))
        & MAX_JS_SEED
}

/// Evaluates `genomes` (in order) with one seed; natively in parallel on the
/// current rayon pool (results do not depend on its size), serially in WASM.
pub fn evaluate_genomes(
    task: &EvolutionTask,
    genomes: &[Genome],
    seed: u64,
) -> Result<Vec<Evaluation>, EvaluateError> {
    #[cfg(not(target_arch = "wasm32"))]
    {
        use rayon::prelude::*;
        genomes
            .par_iter()
            .map_init(|| Evaluator::new(task), |ev, g| ev.evaluate(g, seed, false))
            .collect()
    }
    #[cfg(target_arch = "wasm32")]
    {
        let mut ev = Evaluator::new(task);
        genomes
            .iter()
            .map(|g| ev.evaluate(g, seed, false))
            .collect()
    }
}

/// One evolution run on one task.
#[derive(Debug, Clone)]
pub struct Evolution {
    task: EvolutionTask,
    pop: Population,
    seed: u64,
    history: Vec<GenerationReport>,
    first_solved: Option<FirstSolved>,
    champion_flags: u8,
    species_champions: Vec<SpeciesChampion>,
    last_champion: Option<LastChampion>,
    keep_history: bool,
}

impl Evolution {
    /// A new run of `task` with the task's NEAT config, seeded `seed`.
    pub fn new(task: EvolutionTask, seed: u64) -> Result<Evolution, NeatError> {
        let cfg = task.neat_config().clone();
        Evolution::with_config(task, cfg, seed)
    }

    /// A new run with an explicit NEAT config (the task's plus user overrides).
    pub fn with_config(
        task: EvolutionTask,
        cfg: NeatConfig,
        seed: u64,
    ) -> Result<Evolution, NeatError> {
        let (i, o) = (task.loaded().input_count(), task.loaded().output_count());
        let pop = Population::new(cfg, i, o, seed)?;
        Ok(Evolution::from_parts(task, pop, seed))
    }

    /// A new run whose first population is `genome` (a saved or shared
    /// champion) plus copies of it with mutated weights, the innovation
    /// counters above its ids (*Evolve from this*, `evolve --from`). The task
    /// may differ from the genome's as long as the input and output counts
    /// fit; the error says what does not.
    pub fn from_champion(
        task: EvolutionTask,
        cfg: NeatConfig,
        genome: &Genome,
        seed: u64,
    ) -> Result<Evolution, EvaluateError> {
        super::genome_evaluator::check_genome(genome, &task)?;
        let pop = Population::from_genome(cfg, genome, seed).map_err(|e| EvaluateError {
            message: e.to_string(),
        })?;
        Ok(Evolution::from_parts(task, pop, seed))
    }

    /// Resumes a run from a population (e.g. a checkpoint).
    pub fn from_parts(task: EvolutionTask, pop: Population, seed: u64) -> Evolution {
        Evolution {
            task,
            pop,
            seed,
            history: Vec::new(),
            first_solved: None,
            champion_flags: 0,
            species_champions: Vec::new(),
            last_champion: None,
            keep_history: true,
        }
    }

    /// Whether [`Self::history`] keeps every generation's report (the default;
    /// run files need it). A long browser session, whose page keeps its own
    /// charts, turns it off so memory stays flat.
    pub fn set_keep_history(&mut self, keep: bool) {
        self.keep_history = keep;
        if !keep {
            self.history.clear();
        }
    }

    /// The task.
    pub fn task(&self) -> &EvolutionTask {
        &self.task
    }

    /// Replaces the task's evaluator or settings (same input/output counts);
    /// applies from the next evaluation.
    pub fn set_task(&mut self, task: EvolutionTask) -> Result<(), EvaluateError> {
        let (i, o) = (task.loaded().input_count(), task.loaded().output_count());
        if i != self.pop.num_inputs() || o != self.pop.num_outputs() {
            return Err(EvaluateError {
                message: format!(
                    "the new task needs {i} inputs and {o} outputs; this run has {} and {}",
                    self.pop.num_inputs(),
                    self.pop.num_outputs()
                ),
            });
        }
        self.task = task;
        Ok(())
    }

    /// The population.
    pub fn population(&self) -> &Population {
        &self.pop
    }

    /// The population, for config changes between generations.
    pub fn population_mut(&mut self) -> &mut Population {
        &mut self.pop
    }

    /// The run seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The generation awaiting evaluation.
    pub fn generation(&self) -> u64 {
        self.pop.generation()
    }

    /// The episode seed of the generation awaiting evaluation.
    pub fn evaluation_seed(&self) -> u64 {
        evaluation_seed(self.seed, self.pop.generation())
    }

    /// Reports of the generations evaluated in this run (those of a run file
    /// it continues included).
    pub fn history(&self) -> &[GenerationReport] {
        &self.history
    }

    /// Restores the reports of the generations evaluated before (from a run
    /// file), so a continued run writes the whole run's statistics.
    pub fn set_history(&mut self, history: Vec<GenerationReport>) {
        self.history = history;
        self.history.iter_mut().for_each(compact);
    }

    /// The champion of the first solved generation, if any.
    pub fn first_solved(&self) -> Option<&FirstSolved> {
        self.first_solved.as_ref()
    }

    /// Restores the first-solved record (from a checkpoint).
    pub fn set_first_solved(&mut self, first: Option<FirstSolved>) {
        self.first_solved = first;
    }

    /// Restores the champion's flags (from a checkpoint).
    pub fn set_champion_flags(&mut self, flags: u8) {
        self.champion_flags = flags;
    }

    /// Flags of the run's best genome when it was evaluated.
    pub fn champion_flags(&self) -> u8 {
        self.champion_flags
    }

    /// The best genome of each species in the last evaluated generation, by
    /// species creation order.
    pub fn species_champions(&self) -> &[SpeciesChampion] {
        &self.species_champions
    }

    /// The last evaluated generation's champion.
    pub fn last_champion(&self) -> Option<&LastChampion> {
        self.last_champion.as_ref()
    }

    /// Restores the last champion (from a checkpoint).
    pub fn set_last_champion(&mut self, last: Option<LastChampion>) {
        self.last_champion = last;
    }

    /// Genomes `start..end` of the generation awaiting evaluation (for
    /// helpers or an evaluation in parts); an error names a bad range.
    pub fn genomes_in(&self, start: usize, end: usize) -> Result<&[Genome], EvaluateError> {
        let genomes = self.pop.genomes();
        if start > end || end > genomes.len() {
            return Err(EvaluateError {
                message: format!(
                    "genome range {start}..{end} is outside the population of {}",
                    genomes.len()
                ),
            });
        }
        Ok(&genomes[start..end])
    }

    /// Species id of every genome of the generation awaiting evaluation (the
    /// playground colours creatures by it).
    pub fn species_of_genomes(&self) -> Vec<u32> {
        let mut out = vec![0u32; self.pop.size()];
        for sp in self.pop.species() {
            for &m in &sp.members {
                if let Some(slot) = out.get_mut(m) {
                    *slot = sp.id;
                }
            }
        }
        out
    }

    /// Evaluates the generation awaiting evaluation (no recording).
    pub fn evaluate(&self) -> Result<Vec<Evaluation>, EvaluateError> {
        evaluate_genomes(&self.task, self.pop.genomes(), self.evaluation_seed())
    }

    /// Takes the raw fitness and flags of every genome (from [`Self::evaluate`]
    /// or from browser helpers), applies the broken-creature penalty,
    /// records species champions and the solved generation, and advances NEAT.
    /// `behaviours` (one descriptor per genome) are optional; `creature_steps`
    /// is the physics steps the evaluation took (the sum of the episodes'
    /// frames), reported as is.
    pub fn advance(
        &mut self,
        raw_fitness: &[f64],
        flag_bytes: &[u8],
        behaviours: Option<&[Vec<f64>]>,
        creature_steps: u64,
    ) -> Result<GenerationReport, NeatError> {
        let n = self.pop.size();
        if raw_fitness.len() != n || flag_bytes.len() != n {
            return Err(NeatError::FitnessCount {
                expected: n,
                got: raw_fitness.len().min(flag_bytes.len()),
            });
        }
        let fitness = selection_fitness(raw_fitness, flag_bytes);
        let generation = self.pop.generation();
        let seed = self.evaluation_seed();
        let mut champions = Vec::with_capacity(self.pop.species().len());
        for sp in self.pop.species() {
            let Some(&best) = sp
                .members
                .iter()
                .max_by(|&&a, &&b| fitness[a].total_cmp(&fitness[b]).then(b.cmp(&a)))
            else {
                continue;
            };
            champions.push(SpeciesChampion {
                species: sp.id,
                size: sp.members.len(),
                fitness: fitness[best],
                flags: flag_bytes[best],
                behaviour: behaviours
                    .and_then(|b| b.get(best))
                    .cloned()
                    .unwrap_or_default(),
                genome: self.pop.genomes()[best].clone(),
            });
        }
        let previous_best = self.pop.champion_record().map(|c| c.fitness);
        // The generation champion by NEAT's rule (the first of the best), copied
        // before `advance` replaces the genomes.
        let mut ci = 0;
        for (i, &f) in fitness.iter().enumerate() {
            if f > fitness[ci] {
                ci = i;
            }
        }
        let champion_genome = self.pop.genomes()[ci].clone();
        let stats = self.pop.advance(&fitness)?;
        debug_assert_eq!(stats.champion_index, ci);
        let champion_flags = flag_bytes[ci];
        if previous_best.is_none_or(|b| stats.best_fitness > b) {
            self.champion_flags = champion_flags;
        }
        let champion_solved = champion_flags & flags::SOLVED != 0;
        if champion_solved && self.first_solved.is_none() {
            self.first_solved = Some(FirstSolved {
                generation,
                fitness: fitness[ci],
                genome: champion_genome.clone(),
            });
        }
        self.last_champion = Some(LastChampion {
            generation,
            seed,
            fitness: fitness[ci],
            flags: champion_flags,
            genome: champion_genome,
        });
        self.species_champions = champions;
        let report = GenerationReport {
            neat: stats,
            solved_count: flag_bytes
                .iter()
                .filter(|f| *f & flags::SOLVED != 0)
                .count(),
            broken_count: flag_bytes
                .iter()
                .filter(|f| *f & flags::BROKEN != 0)
                .count(),
            energy_flagged_count: flag_bytes
                .iter()
                .filter(|f| *f & flags::FREE_ENERGY != 0)
                .count(),
            champion_solved,
            first_solved_generation: self.first_solved.as_ref().map(|f| f.generation),
            evaluation_seed: seed,
            creature_steps,
            wall_seconds: 0.0,
        };
        if self.keep_history {
            let mut kept = report.clone();
            compact(&mut kept);
            self.history.push(kept);
        }
        Ok(report)
    }

    /// Evaluates and advances one generation; natively also times it.
    pub fn step(&mut self) -> Result<GenerationReport, StepError> {
        self.step_inspecting(|_, _| {})
    }

    /// [`Self::step`], showing `inspect` the generation's genomes and their
    /// evaluations (same order) before NEAT replaces them: how `evolve
    /// --flagged-genomes` saves the episodes the energy audit broke.
    pub fn step_inspecting(
        &mut self,
        inspect: impl FnOnce(&[Genome], &[Evaluation]),
    ) -> Result<GenerationReport, StepError> {
        #[cfg(not(target_arch = "wasm32"))]
        let t0 = std::time::Instant::now();
        let results = self.evaluate().map_err(StepError::Evaluate)?;
        inspect(self.pop.genomes(), &results);
        let raw: Vec<f64> = results.iter().map(|e| e.fitness).collect();
        let fl: Vec<u8> = results.iter().map(|e| e.flags).collect();
        let steps: u64 = results.iter().map(|e| e.frames as u64).sum();
        let behaviours: Vec<Vec<f64>> = results.into_iter().map(|e| e.behaviour).collect();
        let report = self
            .advance(&raw, &fl, Some(&behaviours), steps)
            .map_err(StepError::Neat)?;
        #[cfg(not(target_arch = "wasm32"))]
        let report = self.with_wall_seconds(report, t0.elapsed().as_secs_f64());
        Ok(report)
    }

    /// `report` (the last one advanced) with its wall time, in the history too.
    #[cfg(not(target_arch = "wasm32"))]
    fn with_wall_seconds(&mut self, mut report: GenerationReport, s: f64) -> GenerationReport {
        report.wall_seconds = s;
        if self.keep_history {
            if let Some(last) = self.history.last_mut() {
                last.wall_seconds = s;
            }
        }
        report
    }
}

/// Frees a kept report's spare capacity (its species list), so the history
/// costs what it holds: 184 bytes plus 32 per species a generation (0.5 KiB
/// on quadbot-stand, docs/run-files.md).
fn compact(report: &mut GenerationReport) {
    report.neat.species.shrink_to_fit();
}

/// Why a generation could not be run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StepError {
    /// A genome did not fit the task (never for genomes this run made).
    #[error("{0}")]
    Evaluate(EvaluateError),
    /// NEAT refused the fitness (never for finite fitness).
    #[error("{0}")]
    Neat(NeatError),
}
