//! The population: genomes, species, innovation tracker and RNG of one run, and
//! the generational step [`Population::advance`].
//!
//! One generation (Stanley & Miikkulainen 2002, section 3.3):
//! 1. fitness comes in for every genome; the run's champion and each species'
//!    best are updated;
//! 2. species whose best fitness has not improved for `stagnation_limit`
//!    generations are removed, except the `protected_species` best;
//! 3. explicit fitness sharing: a species' share of the offspring is
//!    proportional to the sum of its members' fitness divided by its size
//!    (its mean fitness), rounded with the largest-remainder method so the
//!    population size stays exact;
//! 4. each species copies its champion unchanged (when it has at least
//!    `elitism_min_species_size` members; the best species always does), and
//!    fills the rest of its share from its fittest `survival_threshold` by
//!    mutation alone or crossover (rarely with another species) and mutation;
//! 5. the offspring are speciated against representatives drawn at random from
//!    the previous generation's members, and the threshold is adapted towards
//!    `target_species`.
//!
//! Everything random draws from the population's own [`Rng`], so one config and
//! seed give one run, and a checkpoint taken between generations resumes it bit
//! for bit.

use crate::config::{ConfigError, NeatConfig};
use crate::crossover::crossover;
use crate::error::NeatError;
use crate::genome::{initial_connection_pairs, Genome};
use crate::innovation::InnovationTracker;
use crate::mutation::mutate;
use crate::rng::Rng;
use crate::species::{distance, Species};
use crate::stats::{GenerationStats, SpeciesStats};

/// The best genome of a run so far.
#[derive(Clone, Debug, PartialEq)]
pub struct Champion {
    /// A copy of the genome.
    pub genome: Genome,
    /// Its fitness.
    pub fitness: f64,
    /// The generation in which it was evaluated.
    pub generation: u64,
}

/// Reusable buffers of [`Population::advance`], so a generation does not
/// allocate a fresh genome per offspring. Not part of the state.
#[derive(Clone, Debug, Default)]
struct Scratch {
    children: Vec<Genome>,
    hints: Vec<u32>,
    ranked: Vec<usize>,
    ranked_start: Vec<usize>,
    pool_len: Vec<usize>,
    species_best: Vec<f64>,
    alloc: Vec<usize>,
}

/// One NEAT run.
#[derive(Clone)]
pub struct Population {
    pub(crate) config: NeatConfig,
    pub(crate) inputs: usize,
    pub(crate) outputs: usize,
    pub(crate) genomes: Vec<Genome>,
    pub(crate) species: Vec<Species>,
    pub(crate) tracker: InnovationTracker,
    pub(crate) rng: Rng,
    pub(crate) generation: u64,
    pub(crate) evaluations: u64,
    pub(crate) threshold: f64,
    pub(crate) next_species_id: u32,
    pub(crate) champion: Option<Champion>,
    pub(crate) last_stats: Option<GenerationStats>,
    scratch: Scratch,
}

impl std::fmt::Debug for Population {
    /// A summary (the full state is what `to_json` writes).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Population")
            .field("generation", &self.generation)
            .field("size", &self.genomes.len())
            .field("inputs", &self.inputs)
            .field("outputs", &self.outputs)
            .field("species", &self.species.len())
            .field("evaluations", &self.evaluations)
            .field("threshold", &self.threshold)
            .field("rng", &self.rng)
            .finish_non_exhaustive()
    }
}

impl PartialEq for Population {
    /// Equal state (scratch buffers excluded).
    fn eq(&self, other: &Self) -> bool {
        self.config == other.config
            && self.inputs == other.inputs
            && self.outputs == other.outputs
            && self.genomes == other.genomes
            && self.species == other.species
            && self.tracker.next_node_id() == other.tracker.next_node_id()
            && self.tracker.next_innovation() == other.tracker.next_innovation()
            && self.rng == other.rng
            && self.generation == other.generation
            && self.evaluations == other.evaluations
            && self.threshold.to_bits() == other.threshold.to_bits()
            && self.next_species_id == other.next_species_id
            && self.champion == other.champion
            && self.last_stats == other.last_stats
    }
}

/// The largest-remainder split of `total` into parts proportional to
/// `weights` (ties go to the earlier part). Deterministic and exact.
pub(crate) fn apportion(weights: &[f64], total: usize, out: &mut Vec<usize>) {
    out.clear();
    let sum: f64 = weights.iter().sum();
    if weights.is_empty() {
        return;
    }
    if !(sum > 0.0 && sum.is_finite()) {
        out.resize(weights.len(), 0);
        for k in 0..total {
            out[k % weights.len()] += 1;
        }
        return;
    }
    let mut fractions: Vec<(f64, usize)> = Vec::with_capacity(weights.len());
    let mut given = 0;
    for (i, &w) in weights.iter().enumerate() {
        let quota = total as f64 * w / sum;
        let whole = quota.floor() as usize;
        out.push(whole);
        given += whole;
        fractions.push((quota - whole as f64, i));
    }
    // Largest fractional part first; equal fractions by index.
    fractions.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    let mut k = 0;
    while given < total {
        out[fractions[k % fractions.len()].1] += 1;
        given += 1;
        k += 1;
    }
    while given > total {
        // Rounding can only overshoot through float error; take from the largest.
        let (i, _) = out
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(&a.0)))
            .unwrap_or((0, &0));
        out[i] -= 1;
        given -= 1;
    }
}

impl Population {
    /// A new run: `cfg.population_size` initial genomes with `inputs` inputs and
    /// `outputs` outputs, speciated, with every random choice drawn from `seed`.
    pub fn new(
        cfg: NeatConfig,
        inputs: usize,
        outputs: usize,
        seed: u64,
    ) -> Result<Population, NeatError> {
        cfg.validate()?;
        cfg.check_io(inputs, outputs)?;
        let mut rng = Rng::seed_from_u64(seed);
        let genomes: Vec<Genome> = (0..cfg.population_size)
            .map(|_| Genome::initial(&cfg, inputs, outputs, &mut rng))
            .collect();
        let pairs = initial_connection_pairs(
            cfg.initial_connection,
            inputs as u32,
            outputs as u32,
            cfg.initial_hidden as u32,
        );
        let first_free_node = (inputs + 1 + outputs + cfg.initial_hidden) as u32;
        let tracker = InnovationTracker::new(first_free_node, pairs.len() as u32);
        let threshold = cfg.compatibility_threshold;
        let mut pop = Population {
            config: cfg,
            inputs,
            outputs,
            genomes,
            species: Vec::new(),
            tracker,
            rng,
            generation: 0,
            evaluations: 0,
            threshold,
            next_species_id: 1,
            champion: None,
            last_stats: None,
            scratch: Scratch::default(),
        };
        let hints = vec![0u32; pop.genomes.len()];
        pop.speciate(&hints);
        Ok(pop)
    }

    /// A new run seeded from one genome (e.g. a shared champion): the first
    /// genome is an exact copy, the others copies with mutated weights. The
    /// innovation counters start above the genome's ids.
    pub fn from_genome(
        cfg: NeatConfig,
        genome: &Genome,
        seed: u64,
    ) -> Result<Population, NeatError> {
        cfg.validate()?;
        cfg.check_io(genome.num_inputs(), genome.num_outputs())?;
        genome.validate_for(cfg.allow_recurrent)?;
        let mut pop = Population::new(cfg, genome.num_inputs(), genome.num_outputs(), seed)?;
        for (i, g) in pop.genomes.iter_mut().enumerate() {
            g.copy_from(genome);
            if i > 0 {
                crate::mutation::mutate_weights(g, &pop.config, &mut pop.rng);
            }
        }
        pop.tracker.raise_above(std::iter::once(genome));
        pop.species.clear();
        let hints = vec![0u32; pop.genomes.len()];
        pop.speciate(&hints);
        Ok(pop)
    }

    /// Assembles a population from loaded parts (used by the file formats,
    /// which validate them first).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn from_state(
        config: NeatConfig,
        inputs: usize,
        outputs: usize,
        genomes: Vec<Genome>,
        species: Vec<Species>,
        tracker: InnovationTracker,
        rng: Rng,
        generation: u64,
        evaluations: u64,
        threshold: f64,
        next_species_id: u32,
        champion: Option<Champion>,
        last_stats: Option<GenerationStats>,
    ) -> Population {
        Population {
            config,
            inputs,
            outputs,
            genomes,
            species,
            tracker,
            rng,
            generation,
            evaluations,
            threshold,
            next_species_id,
            champion,
            last_stats,
            scratch: Scratch::default(),
        }
    }

    /// The run's config.
    pub fn config(&self) -> &NeatConfig {
        &self.config
    }

    /// Replaces the config between generations (parameters changed while a
    /// run goes on apply from the next `advance`). Refused, leaving the run
    /// unchanged, when the new config is invalid, changes `population_size`
    /// (the genomes awaiting evaluation are already made) or forbids recurrent
    /// links while the run allows them (existing genomes may have cycles);
    /// `initial_*` keys only affect new runs.
    pub fn set_config(&mut self, cfg: NeatConfig) -> Result<(), NeatError> {
        cfg.validate()?;
        cfg.check_io(self.inputs, self.outputs)?;
        if cfg.population_size != self.config.population_size {
            return Err(ConfigError {
                key: "population_size".to_string(),
                message: format!(
                    "cannot change during a run (it is {}); start a new run",
                    self.config.population_size
                ),
                line: 0,
                column: 0,
            }
            .into());
        }
        if self.config.allow_recurrent && !cfg.allow_recurrent {
            return Err(ConfigError {
                key: "allow_recurrent".to_string(),
                message: "cannot be switched off during a run (genomes may already have cycles); start a new run".to_string(),
                line: 0,
                column: 0,
            }
            .into());
        }
        self.config = cfg;
        Ok(())
    }

    /// The genomes awaiting evaluation, in a fixed order: `advance` takes their
    /// fitness in the same order.
    pub fn genomes(&self) -> &[Genome] {
        &self.genomes
    }

    /// Number of genomes.
    pub fn size(&self) -> usize {
        self.genomes.len()
    }

    /// Number of network inputs of every genome.
    pub fn num_inputs(&self) -> usize {
        self.inputs
    }

    /// Number of network outputs of every genome.
    pub fn num_outputs(&self) -> usize {
        self.outputs
    }

    /// The generation awaiting evaluation (0 for the initial population).
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// Genomes evaluated so far.
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }

    /// The current species (members index [`genomes`](Self::genomes)).
    pub fn species(&self) -> &[Species] {
        &self.species
    }

    /// The current compatibility threshold.
    pub fn compatibility_threshold(&self) -> f64 {
        self.threshold
    }

    /// The best genome of the run so far (after the first `advance`).
    pub fn champion(&self) -> Option<&Genome> {
        self.champion.as_ref().map(|c| &c.genome)
    }

    /// The champion with its fitness and generation.
    pub fn champion_record(&self) -> Option<&Champion> {
        self.champion.as_ref()
    }

    /// Statistics of the last `advance`.
    pub fn last_stats(&self) -> Option<&GenerationStats> {
        self.last_stats.as_ref()
    }

    /// The innovation tracker (its counters are part of the checkpoint).
    pub fn tracker(&self) -> &InnovationTracker {
        &self.tracker
    }

    /// The innovation tracker, to share one innovation stream with genomes
    /// made outside the population (a quality-diversity archive breeding
    /// beside it): set it before [`advance`](Self::advance), read it after.
    pub fn tracker_mut(&mut self) -> &mut InnovationTracker {
        &mut self.tracker
    }

    /// The generator's state (part of the checkpoint).
    pub fn rng(&self) -> &Rng {
        &self.rng
    }

    /// Takes the fitness of every genome (same order as
    /// [`genomes`](Self::genomes)), then speciates and reproduces: afterwards
    /// `genomes()` is the next generation. Returns the statistics of the
    /// evaluated generation. Fitness may be negative; it must be finite.
    pub fn advance(&mut self, fitness: &[f64]) -> Result<GenerationStats, NeatError> {
        let n = self.genomes.len();
        if fitness.len() != n {
            return Err(NeatError::FitnessCount {
                expected: n,
                got: fitness.len(),
            });
        }
        if let Some((index, &value)) = fitness.iter().enumerate().find(|(_, f)| !f.is_finite()) {
            return Err(NeatError::Fitness { index, value });
        }
        let mut scratch = std::mem::take(&mut self.scratch);
        let stats = self.step(fitness, &mut scratch);
        self.scratch = scratch;
        self.last_stats = Some(stats.clone());
        Ok(stats)
    }

    fn step(&mut self, fitness: &[f64], s: &mut Scratch) -> GenerationStats {
        let n = self.genomes.len();
        let generation = self.generation;
        self.evaluations += n as u64;

        // 1. Champion and per-species bests.
        let mut best_index = 0;
        for (i, &f) in fitness.iter().enumerate() {
            if f > fitness[best_index] {
                best_index = i;
            }
        }
        let best = fitness[best_index];
        let mean = fitness.iter().sum::<f64>() / n as f64;
        if self.champion.as_ref().is_none_or(|c| best > c.fitness) {
            match &mut self.champion {
                Some(c) => {
                    c.genome.copy_from(&self.genomes[best_index]);
                    c.fitness = best;
                    c.generation = generation;
                }
                None => {
                    self.champion = Some(Champion {
                        genome: self.genomes[best_index].clone(),
                        fitness: best,
                        generation,
                    })
                }
            }
        }
        s.species_best.clear();
        for sp in &mut self.species {
            let sbest = sp
                .members
                .iter()
                .map(|&m| fitness[m])
                .fold(f64::NEG_INFINITY, f64::max);
            if sp.best_fitness.is_none_or(|b| sbest > b) {
                sp.best_fitness = Some(sbest);
                sp.last_improved = generation;
            }
            s.species_best.push(sbest);
        }
        let species_stats: Vec<SpeciesStats> = self
            .species
            .iter()
            .zip(&s.species_best)
            .map(|(sp, &b)| SpeciesStats {
                id: sp.id,
                size: sp.members.len(),
                best_fitness: b,
                stagnation: generation - sp.last_improved,
            })
            .collect();
        let champion_genome = &self.genomes[best_index];
        let (champion_nodes, champion_hidden, champion_connections) = (
            champion_genome.nodes().len(),
            champion_genome.hidden_count(),
            champion_genome.enabled_count(),
        );
        let best_species = self
            .species
            .iter()
            .position(|sp| sp.members.contains(&best_index))
            .unwrap_or(0);

        // 2. Stagnation: rank species by this generation's best, protect the top.
        let count = self.species.len();
        let mut rank: Vec<usize> = (0..count).collect();
        rank.sort_by(|&a, &b| {
            s.species_best[b]
                .total_cmp(&s.species_best[a])
                .then(a.cmp(&b))
        });
        let mut keep = vec![false; count];
        for (r, &i) in rank.iter().enumerate() {
            let sp = &self.species[i];
            keep[i] = r < self.config.protected_species
                || generation - sp.last_improved < u64::from(self.config.stagnation_limit);
        }
        if !keep.iter().any(|&k| k) {
            keep[best_species] = true;
        }
        let removed = keep.iter().filter(|&&k| !k).count();

        // 3. Offspring shares from shared (mean) fitness, shifted to be >= 0.
        let min_kept = self
            .species
            .iter()
            .zip(&keep)
            .filter(|(_, &k)| k)
            .flat_map(|(sp, _)| sp.members.iter().map(|&m| fitness[m]))
            .fold(f64::INFINITY, f64::min);
        let shift = if min_kept < 0.0 { -min_kept } else { 0.0 };
        let mut shares: Vec<f64> = Vec::with_capacity(count);
        for (sp, &k) in self.species.iter().zip(&keep) {
            if k {
                let sum: f64 = sp.members.iter().map(|&m| fitness[m] + shift).sum();
                shares.push(sum / sp.members.len() as f64);
            } else {
                shares.push(0.0);
            }
        }
        if shares.iter().sum::<f64>() <= 0.0 {
            // Nobody scored: share by size among kept species.
            for (i, sp) in self.species.iter().enumerate() {
                shares[i] = if keep[i] {
                    sp.members.len() as f64
                } else {
                    0.0
                };
            }
        }
        apportion(&shares, n, &mut s.alloc);
        if keep[best_species] && s.alloc[best_species] == 0 {
            let donor = (0..count)
                .max_by_key(|&i| (s.alloc[i], usize::MAX - i))
                .unwrap_or(0);
            s.alloc[donor] -= 1;
            s.alloc[best_species] += 1;
        }

        // Rank each species' members by fitness (stable: ties by index).
        s.ranked.clear();
        s.ranked_start.clear();
        s.pool_len.clear();
        for sp in &self.species {
            s.ranked_start.push(s.ranked.len());
            let start = s.ranked.len();
            s.ranked.extend_from_slice(&sp.members);
            s.ranked[start..].sort_by(|&a, &b| fitness[b].total_cmp(&fitness[a]).then(a.cmp(&b)));
            let size = sp.members.len();
            let pool =
                ((self.config.survival_threshold * size as f64).floor() as usize + 1).min(size);
            s.pool_len.push(pool.max(1));
        }
        s.ranked_start.push(s.ranked.len());
        let breeding: Vec<usize> = (0..count).filter(|&i| s.alloc[i] > 0).collect();

        // 4. Offspring.
        self.tracker.start_generation();
        while s.children.len() < n {
            s.children.push(Genome::empty());
        }
        s.children.truncate(n);
        s.hints.clear();
        let cfg = &self.config;
        let mut k = 0;
        for &si in &breeding {
            let sp = &self.species[si];
            let ranked = &s.ranked[s.ranked_start[si]..s.ranked_start[si + 1]];
            let pool = &ranked[..s.pool_len[si]];
            let alloc = s.alloc[si];
            let elites = if cfg.elitism > 0
                && (sp.members.len() >= cfg.elitism_min_species_size || si == best_species)
            {
                cfg.elitism.min(alloc).min(ranked.len())
            } else {
                0
            };
            for &e in &ranked[..elites] {
                s.children[k].copy_from(&self.genomes[e]);
                s.hints.push(sp.id);
                k += 1;
            }
            for _ in elites..alloc {
                let p1 = pool[self.rng.below(pool.len())];
                let child = &mut s.children[k];
                if self.rng.chance(cfg.mutate_only_prob) {
                    child.copy_from(&self.genomes[p1]);
                    mutate(child, cfg, &mut self.tracker, &mut self.rng);
                } else {
                    let p2 = if breeding.len() > 1 && self.rng.chance(cfg.interspecies_mating_prob)
                    {
                        let mut other = breeding[self.rng.below(breeding.len() - 1)];
                        if other == si {
                            other = breeding[breeding.len() - 1];
                        }
                        let oranked = &s.ranked[s.ranked_start[other]..s.ranked_start[other + 1]];
                        oranked[self.rng.below(s.pool_len[other])]
                    } else {
                        pool[self.rng.below(pool.len())]
                    };
                    crossover(
                        &self.genomes[p1],
                        fitness[p1],
                        &self.genomes[p2],
                        fitness[p2],
                        cfg,
                        &mut self.rng,
                        child,
                    );
                    if p1 == p2 || !self.rng.chance(cfg.crossover_only_prob) {
                        mutate(child, cfg, &mut self.tracker, &mut self.rng);
                    }
                }
                s.hints.push(sp.id);
                k += 1;
            }
        }
        debug_assert_eq!(k, n);

        // 5. Representatives from the previous generation, then speciation.
        let mut next_species: Vec<Species> = Vec::with_capacity(breeding.len());
        for (i, mut sp) in std::mem::take(&mut self.species).into_iter().enumerate() {
            if s.alloc[i] == 0 {
                continue;
            }
            let pick = sp.members[self.rng.below(sp.members.len())];
            sp.representative.copy_from(&self.genomes[pick]);
            next_species.push(sp);
        }
        self.species = next_species;
        std::mem::swap(&mut self.genomes, &mut s.children);
        self.generation += 1;
        let hints = std::mem::take(&mut s.hints);
        self.speciate(&hints);
        s.hints = hints;

        GenerationStats {
            generation,
            best_fitness: best,
            mean_fitness: mean,
            best_ever_fitness: self.champion.as_ref().map_or(best, |c| c.fitness),
            species_count: species_stats.len(),
            species: species_stats,
            champion_index: best_index,
            champion_nodes,
            champion_hidden_nodes: champion_hidden,
            champion_connections,
            evaluations: self.evaluations,
            compatibility_threshold: self.threshold,
            stagnant_species_removed: removed,
        }
    }

    /// Places every genome in the first compatible species, trying first the
    /// species named by `hints[i]` (the parents' species, usually the match),
    /// then the others in creation order; a genome compatible with none founds a
    /// new species. Empty species are dropped, then the threshold adapts.
    fn speciate(&mut self, hints: &[u32]) {
        for sp in &mut self.species {
            sp.members.clear();
        }
        for (i, g) in self.genomes.iter().enumerate() {
            let hinted = self.species.iter().position(|sp| sp.id == hints[i]);
            let mut home = None;
            if let Some(h) = hinted {
                if distance(g, &self.species[h].representative, &self.config) < self.threshold {
                    home = Some(h);
                }
            }
            if home.is_none() {
                home = self.species.iter().enumerate().position(|(j, sp)| {
                    Some(j) != hinted
                        && distance(g, &sp.representative, &self.config) < self.threshold
                });
            }
            match home {
                Some(h) => self.species[h].members.push(i),
                None => {
                    let id = self.next_species_id;
                    self.next_species_id = self.next_species_id.wrapping_add(1).max(1);
                    self.species.push(Species {
                        id,
                        representative: g.clone(),
                        members: vec![i],
                        best_fitness: None,
                        last_improved: self.generation,
                        created: self.generation,
                    });
                }
            }
        }
        self.species.retain(|sp| !sp.members.is_empty());
        let target = self.config.target_species;
        if target > 0 {
            let count = self.species.len();
            if count < target {
                self.threshold =
                    (self.threshold - self.config.threshold_step).max(self.config.threshold_min);
            } else if count > target {
                self.threshold += self.config.threshold_step;
            }
        }
    }
}

#[cfg(test)]
#[path = "population_tests.rs"]
mod tests;
