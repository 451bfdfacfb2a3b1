//! A quality-diversity run (MAP-Elites over NEAT genomes): batches of
//! offspring bred from the archive's elites with NEAT's own mutation and
//! crossover, evaluated exactly as NEAT generations are, each placed in the
//! cell of its behaviour when it beats that cell's elite.
//!
//! - **The first batch** is NEAT's generation 0 for the same config and
//!   seed (the same genomes, the same episode seed), so a map run and a NEAT
//!   run start from one place and the NEAT by-product baseline
//!   ([`byproduct_archive`]) is a fair comparison.
//! - **NEAT until the first solved elite** (a hybrid emitter): while no
//!   elite meets the task's solved criterion, each batch is the next
//!   generation of that NEAT population, every genome offered to the
//!   archive, so until then the map *is* the NEAT by-product. Speciated NEAT
//!   reaches a walk criterion where breeding from the archive alone did not
//!   (docs/variety.md). **Then NEAT beside the archive**: from the first
//!   solved elite on, batches alternate between the archive's offspring
//!   (below) and NEAT's next generation, so half the evaluations go on with
//!   the population that found the first solved walk (NEAT's by-product kept
//!   finding more solved cells after its first than the archive's offspring
//!   did). Both draw innovation numbers from the run's one tracker (NEAT's
//!   is set to it before it reproduces and read back after); the archive
//!   breeds with its own random stream.
//! - **Selection**: each child's first parent is, with probability
//!   [`FOCUS_SHARE`], a solved elite (or, while none is, one of the best
//!   [`FOCUS_POOL`] share of the filled cells), otherwise any filled cell,
//!   uniformly (Mouret & Clune's original). Uniform picks alone spread
//!   the map but never optimise hard enough to meet a walk criterion in a
//!   NEAT run's budget (docs/variety.md); the focused half breeds from the
//!   best and, once an elite is solved, from the solved ones, whose mutants
//!   mostly stay solved and land in neighbouring cells. Both picks read only
//!   the archive, so a checkpoint of the archive, the RNG and the innovation
//!   counters still resumes bit for bit. Curiosity-weighted selection (Cully
//!   & Demiris 2018) would need a score per cell carried across resumes.
//! - **Variation**: with the config's `mutate_only_prob` one elite is copied
//!   and mutated; otherwise two elites are crossed (the fitter parent's
//!   disjoint genes win) and the child mutated unless `crossover_only_prob`
//!   says not. The run owns one [`InnovationTracker`] for every genome it
//!   makes, so innovation numbers are shared across the archive.
//! - **Episode seeds**: iteration `i` evaluates with
//!   `evolution::evaluation_seed(seed, i)`, the seed NEAT's generation `i`
//!   uses; an elite keeps its seed so its replay is its own episode.
//! - Evaluation is pure, so the archive does not depend on the number of
//!   threads or helpers; everything random is drawn serially from the run's
//!   [`Rng`] in batch order.

use super::archive::{Archive, Elite, MapFigures};
use super::map_spec::MapSpec;
use crate::evolution::{
    evaluate_genomes, evaluation_seed, selection_fitness, EvaluateError, Evaluation, EvolutionTask,
};
use neat::crossover::crossover;
use neat::mutation::mutate;
use neat::{Genome, InnovationTracker, NeatConfig, NeatError, Population, Rng};

/// Mixed into the run seed for the archive's own random stream (NEAT's
/// population draws from the run seed itself).
const ARCHIVE_STREAM: u64 = 0x4152_4348_4956_4531;

/// The share of children whose first parent comes from the focus pool.
pub const FOCUS_SHARE: f64 = 0.5;
/// The focus pool while no elite is solved: this share of the filled cells
/// (at least one), the fittest; once any is solved, the solved elites.
pub const FOCUS_POOL: f64 = 0.1;

/// What a batch's evaluation gives the archive, per genome.
#[derive(Debug, Clone, PartialEq)]
pub struct Scored {
    /// Raw fitness.
    pub fitness: f64,
    /// Evaluation flags.
    pub flags: u8,
    /// The axis values ([`MapSpec::values`]).
    pub values: Vec<f64>,
}

/// One iteration's figures.
#[derive(Debug, Clone, PartialEq)]
pub struct IterationReport {
    /// The iteration (0: the first batch).
    pub iteration: u64,
    /// Genomes evaluated in the run so far, this batch included.
    pub evaluations: u64,
    /// Offspring of this batch that took a cell.
    pub placed: usize,
    /// The map's figures after this batch.
    pub figures: MapFigures,
    /// The best elite's fitness.
    pub best_fitness: f64,
    /// Physics steps this batch took.
    pub creature_steps: u64,
}

/// Why a map run could not go on.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MapError {
    /// A genome did not fit the task, or scores came back in the wrong number.
    #[error("{0}")]
    Evaluate(#[from] EvaluateError),
    /// The NEAT config was refused.
    #[error("{0}")]
    Neat(#[from] NeatError),
}

/// One quality-diversity run on one task.
#[derive(Debug, Clone)]
pub struct MapRun {
    task: EvolutionTask,
    cfg: NeatConfig,
    archive: Archive,
    tracker: InnovationTracker,
    rng: Rng,
    seed: u64,
    iteration: u64,
    evaluations: u64,
    floor: Option<f64>,
    batch: Vec<Genome>,
    /// The NEAT population (`None` only in a map file written before NEAT
    /// went on beside the archive: the archive then breeds every batch).
    neat: Option<Population>,
    /// Whether the batch is NEAT's generation (else the archive's offspring).
    neat_batch: bool,
}

/// The resumable state of a map run (what a map file carries besides the
/// task and the archive).
#[derive(Debug, Clone, PartialEq)]
pub struct MapState {
    /// The run seed.
    pub seed: u64,
    /// The iteration awaiting evaluation.
    pub iteration: u64,
    /// Genomes evaluated so far.
    pub evaluations: u64,
    /// The first batch's lowest fitness (the QD score's zero).
    pub floor: Option<f64>,
    /// The RNG's state.
    pub rng: [u64; 4],
    /// The innovation counters: next node id, next innovation number.
    pub tracker: (u32, u32),
    /// The batch awaiting evaluation.
    pub batch: Vec<Genome>,
    /// The NEAT population (its binary form).
    pub neat: Option<Vec<u8>>,
    /// Whether the batch is NEAT's current generation.
    pub neat_batch: bool,
}

impl MapRun {
    /// A new run of `task` over `spec` with NEAT config `cfg`, seeded `seed`;
    /// its first batch is NEAT's generation 0 (`cfg.population_size` genomes).
    pub fn new(
        task: EvolutionTask,
        spec: MapSpec,
        cfg: NeatConfig,
        seed: u64,
    ) -> Result<MapRun, MapError> {
        let (i, o) = (task.loaded().input_count(), task.loaded().output_count());
        let pop = Population::new(cfg.clone(), i, o, seed)?;
        Ok(MapRun {
            task,
            cfg,
            archive: Archive::new(spec),
            tracker: pop.tracker().clone(),
            rng: Rng::seed_from_u64(seed ^ ARCHIVE_STREAM),
            seed,
            iteration: 0,
            evaluations: 0,
            floor: None,
            batch: pop.genomes().to_vec(),
            neat: Some(pop),
            neat_batch: true,
        })
    }

    /// A run resumed from its state and archive (a map file).
    pub fn resume(
        task: EvolutionTask,
        cfg: NeatConfig,
        archive: Archive,
        state: MapState,
    ) -> Result<MapRun, MapError> {
        cfg.validate().map_err(NeatError::from)?;
        let refuse = |message: String| MapError::Evaluate(EvaluateError { message });
        if state.batch.is_empty() {
            return Err(refuse("the batch awaiting evaluation is empty".into()));
        }
        if state.neat_batch && state.neat.is_none() {
            return Err(refuse(
                "the batch is said to be NEAT's generation, but no NEAT population is saved".into(),
            ));
        }
        for g in state
            .batch
            .iter()
            .chain(archive.cells().iter().flatten().map(|e| &e.genome))
        {
            crate::evolution::check_genome(g, &task)?;
        }
        let rng = Rng::from_state(state.rng).ok_or_else(|| EvaluateError {
            message: "the map's RNG state is all zeros".into(),
        })?;
        let neat = match &state.neat {
            None => None,
            Some(bytes) => {
                let pop = Population::from_bytes(bytes)?;
                let (i, o) = (task.loaded().input_count(), task.loaded().output_count());
                if pop.num_inputs() != i
                    || pop.num_outputs() != o
                    || (state.neat_batch && pop.genomes() != state.batch)
                {
                    return Err(MapError::Evaluate(EvaluateError {
                        message: format!(
                            "the NEAT population ({} genomes, {} inputs, {} outputs) is not the batch awaiting evaluation on a task of {i} inputs and {o} outputs",
                            pop.size(),
                            pop.num_inputs(),
                            pop.num_outputs()
                        ),
                    }));
                }
                Some(pop)
            }
        };
        // Above every id in the file: a map file written before NEAT went on
        // beside the archive kept generation 0's counters while NEAT bred.
        let mut tracker = InnovationTracker::new(state.tracker.0, state.tracker.1);
        tracker.raise_above(
            state
                .batch
                .iter()
                .chain(archive.cells().iter().flatten().map(|e| &e.genome))
                .chain(neat.iter().flat_map(|p| p.genomes())),
        );
        Ok(MapRun {
            task,
            cfg,
            archive,
            tracker,
            rng,
            seed: state.seed,
            iteration: state.iteration,
            evaluations: state.evaluations,
            floor: state.floor,
            batch: state.batch,
            neat_batch: state.neat_batch,
            neat,
        })
    }

    /// The state to save beside the archive.
    pub fn state(&self) -> MapState {
        MapState {
            seed: self.seed,
            iteration: self.iteration,
            evaluations: self.evaluations,
            floor: self.floor,
            rng: self.rng.state(),
            tracker: (self.tracker.next_node_id(), self.tracker.next_innovation()),
            batch: self.batch.clone(),
            neat: self.neat.as_ref().map(Population::to_bytes),
            neat_batch: self.neat_batch,
        }
    }

    /// Whether NEAT alone still breeds the batches (no elite solved yet).
    pub fn breeds_with_neat(&self) -> bool {
        self.neat.is_some() && !self.archive.cells().iter().flatten().any(Elite::solved)
    }

    /// Whether the batch awaiting evaluation is NEAT's generation (else the
    /// archive's offspring).
    pub fn batch_is_neat(&self) -> bool {
        self.neat_batch
    }

    /// The task.
    pub fn task(&self) -> &EvolutionTask {
        &self.task
    }

    /// The NEAT config variation uses.
    pub fn config(&self) -> &NeatConfig {
        &self.cfg
    }

    /// The archive.
    pub fn archive(&self) -> &Archive {
        &self.archive
    }

    /// The iteration awaiting evaluation.
    pub fn iteration(&self) -> u64 {
        self.iteration
    }

    /// Genomes evaluated so far.
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }

    /// The QD score's zero: the first batch's lowest fitness (0 before it).
    pub fn floor(&self) -> f64 {
        self.floor.unwrap_or(0.0)
    }

    /// The map's figures now.
    pub fn figures(&self) -> MapFigures {
        self.archive.figures(self.floor())
    }

    /// The genomes awaiting evaluation (for helpers: any split works).
    pub fn batch(&self) -> &[Genome] {
        &self.batch
    }

    /// The episode seed of the batch awaiting evaluation.
    pub fn evaluation_seed(&self) -> u64 {
        evaluation_seed(self.seed, self.iteration)
    }

    /// Evaluates the batch (natively in parallel; the results do not
    /// depend on the thread count).
    pub fn evaluate(&self) -> Result<Vec<Evaluation>, EvaluateError> {
        evaluate_genomes(&self.task, &self.batch, self.evaluation_seed())
    }

    /// Evaluates the batch and advances: one iteration.
    pub fn step(&mut self) -> Result<IterationReport, MapError> {
        let evals = self.evaluate()?;
        let steps = evals.iter().map(|e| u64::from(e.frames)).sum();
        let scored: Vec<Scored> = evals
            .iter()
            .map(|e| Scored {
                fitness: e.fitness,
                flags: e.flags,
                values: self.archive.spec().values(e),
            })
            .collect();
        self.advance(&scored, steps)
    }

    /// Places the batch's scores (one per genome, in order; from
    /// [`Self::evaluate`] or from helpers) and breeds the next batch.
    pub fn advance(
        &mut self,
        scored: &[Scored],
        creature_steps: u64,
    ) -> Result<IterationReport, MapError> {
        let axes = self.archive.spec().axes.len();
        if let Some((i, s)) = scored
            .iter()
            .enumerate()
            .find(|(_, s)| s.values.len() != axes)
        {
            return Err(MapError::Evaluate(EvaluateError {
                message: format!(
                    "genome {i}: {} values for a grid of {axes} axes",
                    s.values.len()
                ),
            }));
        }
        if scored.len() != self.batch.len() {
            return Err(MapError::Evaluate(EvaluateError {
                message: format!(
                    "{} scores for a batch of {} genomes",
                    scored.len(),
                    self.batch.len()
                ),
            }));
        }
        if self.floor.is_none() {
            self.floor = scored
                .iter()
                .filter(|s| s.flags & crate::evolution::flags::BROKEN == 0 && s.fitness.is_finite())
                .map(|s| s.fitness)
                .reduce(f64::min);
        }
        let seed = self.evaluation_seed();
        let batch = std::mem::take(&mut self.batch);
        let mut placed = 0;
        for (genome, s) in batch.into_iter().zip(scored) {
            if s.flags & crate::evolution::flags::BROKEN != 0 {
                continue;
            }
            let elite = Elite {
                genome,
                fitness: s.fitness,
                flags: s.flags,
                seed,
                values: s.values.clone(),
                iteration: self.iteration,
            };
            if self.archive.insert(elite).is_some() {
                placed += 1;
            }
        }
        self.evaluations += scored.len() as u64;
        let report = IterationReport {
            iteration: self.iteration,
            evaluations: self.evaluations,
            placed,
            figures: self.figures(),
            best_fitness: self
                .archive
                .cells()
                .iter()
                .flatten()
                .map(|e| e.fitness)
                .fold(f64::NEG_INFINITY, f64::max),
            creature_steps,
        };
        self.iteration += 1;
        let n = scored.len();
        if let (true, Some(pop)) = (self.neat_batch, self.neat.as_mut()) {
            let raw: Vec<f64> = scored.iter().map(|s| s.fitness).collect();
            let flag_bytes: Vec<u8> = scored.iter().map(|s| s.flags).collect();
            if report.figures.solved_cells > 0 {
                // NEAT beside the archive: one innovation stream.
                *pop.tracker_mut() = self.tracker.clone();
            }
            pop.advance(&selection_fitness(&raw, &flag_bytes))?;
            self.tracker = pop.tracker().clone();
        }
        let from_neat =
            self.neat.is_some() && (report.figures.solved_cells == 0 || !self.neat_batch);
        self.batch = match (&self.neat, from_neat) {
            (Some(pop), true) => pop.genomes().to_vec(),
            _ => self.breed(n),
        };
        self.neat_batch = from_neat;
        Ok(report)
    }

    /// `n` offspring of the archive's elites (module docs); fresh initial
    /// genomes while the archive is empty.
    fn breed(&mut self, n: usize) -> Vec<Genome> {
        self.tracker.start_generation();
        let filled = self.archive.filled();
        let (inputs, outputs) = (
            self.task.loaded().input_count(),
            self.task.loaded().output_count(),
        );
        let focus = self.archive.best_cells(FOCUS_POOL);
        let mut out = Vec::with_capacity(n);
        for _ in 0..n {
            if filled.is_empty() {
                out.push(Genome::initial(&self.cfg, inputs, outputs, &mut self.rng));
                continue;
            }
            let pick = if self.rng.chance(FOCUS_SHARE) {
                focus[self.rng.below(focus.len())]
            } else {
                filled[self.rng.below(filled.len())]
            };
            let a = self.archive.cells()[pick].as_ref().expect("a filled cell");
            let mut child = a.genome.clone();
            let mutate_only = filled.len() == 1 || self.rng.chance(self.cfg.mutate_only_prob);
            if mutate_only {
                mutate(&mut child, &self.cfg, &mut self.tracker, &mut self.rng);
            } else {
                let pick = filled[self.rng.below(filled.len())];
                let b = self.archive.cells()[pick].as_ref().expect("a filled cell");
                crossover(
                    &a.genome,
                    a.fitness,
                    &b.genome,
                    b.fitness,
                    &self.cfg,
                    &mut self.rng,
                    &mut child,
                );
                if !self.rng.chance(self.cfg.crossover_only_prob) {
                    mutate(&mut child, &self.cfg, &mut self.tracker, &mut self.rng);
                }
            }
            out.push(child);
        }
        out
    }
}

/// The archive a plain NEAT run fills as a by-product: every genome it
/// evaluates in `generations` generations offered to an archive over
/// `spec`, with the first generation's lowest fitness as the QD score's
/// zero. The baseline a map run must beat at the same number of evaluations.
pub fn byproduct_archive(
    task: EvolutionTask,
    spec: MapSpec,
    cfg: NeatConfig,
    seed: u64,
    generations: u64,
) -> Result<(Archive, f64), MapError> {
    let mut evo = crate::evolution::Evolution::with_config(task, cfg, seed)?;
    evo.set_keep_history(false);
    let mut archive = Archive::new(spec);
    let mut floor = None;
    for _ in 0..generations {
        let evals = evo.evaluate()?;
        let seed = evo.evaluation_seed();
        let generation = evo.generation();
        if floor.is_none() {
            floor = evals
                .iter()
                .filter(|e| !e.broken() && e.fitness.is_finite())
                .map(|e| e.fitness)
                .reduce(f64::min);
        }
        for (g, e) in evo.population().genomes().iter().zip(&evals) {
            if e.broken() {
                continue;
            }
            archive.insert(Elite {
                genome: g.clone(),
                fitness: e.fitness,
                flags: e.flags,
                seed,
                values: archive.spec().values(e),
                iteration: generation,
            });
        }
        let raw: Vec<f64> = evals.iter().map(|e| e.fitness).collect();
        let fl: Vec<u8> = evals.iter().map(|e| e.flags).collect();
        let steps = evals.iter().map(|e| u64::from(e.frames)).sum();
        evo.advance(&raw, &fl, None, steps)?;
    }
    Ok((archive, floor.unwrap_or(0.0)))
}
