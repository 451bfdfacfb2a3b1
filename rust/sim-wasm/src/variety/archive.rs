//! The archive of a quality-diversity map: the best genome found so far in
//! every cell of the grid (MAP-Elites, Mouret & Clune 2015), and the figures
//! that say how full and how good the map is.

use super::map_spec::MapSpec;
use neat::Genome;

/// The best genome of one cell.
#[derive(Debug, Clone, PartialEq)]
pub struct Elite {
    /// The genome.
    pub genome: Genome,
    /// Its fitness (raw: broken creatures never enter the archive).
    pub fitness: f64,
    /// Its evaluation flags (`evolution::flags`).
    pub flags: u8,
    /// The episode seed it was evaluated with (a replay uses it).
    pub seed: u64,
    /// Its axis values (the cell is their bins).
    pub values: Vec<f64>,
    /// The iteration that found it (0: the first batch).
    pub iteration: u64,
}

impl Elite {
    /// Whether the task's solved criterion held in its episode.
    pub fn solved(&self) -> bool {
        self.flags & crate::evolution::flags::SOLVED != 0
    }
}

/// How full and how good a map is.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MapFigures {
    /// Filled cells over all cells (0…1).
    pub coverage: f64,
    /// Σ over filled cells of (elite fitness − `floor`); with `floor` the
    /// lowest fitness of the first batch, every filled cell adds ≥ 0.
    pub qd_score: f64,
    /// Cells whose elite meets the solved criterion.
    pub solved_cells: usize,
    /// Solved elites pairwise further apart than
    /// [`DISTINCT_DISTANCE`] on the map (a greedy pick, fittest first).
    pub distinct_solved: usize,
}

/// How far apart two solved elites must be to count as distinct: a
/// Euclidean distance of 0.15 on the map with every axis scaled to 0…1,
/// i.e. about one and a half bins of a ten-bin axis.
pub const DISTINCT_DISTANCE: f64 = 0.15;

/// The best genome per cell.
#[derive(Debug, Clone, PartialEq)]
pub struct Archive {
    spec: MapSpec,
    cells: Vec<Option<Elite>>,
}

impl Archive {
    /// An empty archive over `spec`'s grid.
    pub fn new(spec: MapSpec) -> Archive {
        let cells = vec![None; spec.cells()];
        Archive { spec, cells }
    }

    /// The grid.
    pub fn spec(&self) -> &MapSpec {
        &self.spec
    }

    /// Every cell, in cell order (`None`: empty).
    pub fn cells(&self) -> &[Option<Elite>] {
        &self.cells
    }

    /// The filled cells' indices, in cell order.
    pub fn filled(&self) -> Vec<usize> {
        (0..self.cells.len())
            .filter(|&i| self.cells[i].is_some())
            .collect()
    }

    /// The cells the map run's focused selection breeds from: every solved
    /// elite when there is one, else the best `share` of the filled cells
    /// (at least one when any is filled), the fitter first, the lower cell
    /// index on a tie, so the order is total and a pick from it deterministic.
    pub fn best_cells(&self, share: f64) -> Vec<usize> {
        let solved: Vec<usize> = self
            .filled()
            .into_iter()
            .filter(|&c| self.cells[c].as_ref().is_some_and(Elite::solved))
            .collect();
        if !solved.is_empty() {
            return solved;
        }
        let fitness = |c: usize| {
            self.cells[c]
                .as_ref()
                .map_or(f64::NEG_INFINITY, |e| e.fitness)
        };
        let mut ranked = self.filled();
        let keep = ((share * ranked.len() as f64).ceil() as usize).max(1);
        ranked.sort_by(|&a, &b| fitness(b).total_cmp(&fitness(a)).then(a.cmp(&b)));
        ranked.truncate(keep);
        ranked
    }

    /// Puts `elite` in the cell of its values when that cell is empty or
    /// its elite ranks strictly below: solved first, then fitness (a
    /// solved elite is the motion an animator keeps, so no fitter unsolved
    /// one displaces it; an equal one stays: the first found keeps its
    /// place, so insertion order alone decides ties). Returns the cell when
    /// it was placed.
    pub fn insert(&mut self, elite: Elite) -> Option<usize> {
        if !elite.fitness.is_finite() {
            return None;
        }
        let cell = self.spec.cell_of(&elite.values)?;
        let slot = &mut self.cells[cell];
        match slot {
            Some(old) if (old.solved(), old.fitness) >= (elite.solved(), elite.fitness) => None,
            _ => {
                *slot = Some(elite);
                Some(cell)
            }
        }
    }

    /// Restores one cell (from a map file); an error names a cell that does
    /// not exist or does not match its values.
    pub(crate) fn restore(&mut self, cell: usize, elite: Elite) -> Result<(), String> {
        if elite.values.len() != self.spec.axes.len() {
            return Err(format!(
                "cell {cell}: {} values for a grid of {} axes",
                elite.values.len(),
                self.spec.axes.len()
            ));
        }
        match self.spec.cell_of(&elite.values) {
            Some(c) if c == cell => {
                self.cells[cell] = Some(elite);
                Ok(())
            }
            _ => Err(format!(
                "cell {cell}: its values {:?} do not fall in it",
                elite.values
            )),
        }
    }

    /// The map's figures, fitness counted above `floor`.
    pub fn figures(&self, floor: f64) -> MapFigures {
        let filled: Vec<&Elite> = self.cells.iter().flatten().collect();
        let qd_score = filled.iter().map(|e| (e.fitness - floor).max(0.0)).sum();
        MapFigures {
            coverage: filled.len() as f64 / self.cells.len().max(1) as f64,
            qd_score,
            solved_cells: filled.iter().filter(|e| e.solved()).count(),
            distinct_solved: self.distinct_solved(DISTINCT_DISTANCE).len(),
        }
    }

    /// Cells of solved elites pairwise further apart than `distance` (map
    /// units, module [`MapSpec::distance`]): fittest first, each kept when
    /// it is far enough from every one kept before; ties by cell order.
    pub fn distinct_solved(&self, distance: f64) -> Vec<usize> {
        self.most_different(distance, true)
    }

    /// Like [`Self::distinct_solved`] over every filled cell when
    /// `solved_only` is false (a variety pack of a task nobody solved yet):
    /// solved elites first, then the fittest, as a cell ranks them.
    pub fn most_different(&self, distance: f64, solved_only: bool) -> Vec<usize> {
        let mut order: Vec<usize> = (0..self.cells.len())
            .filter(|&i| match &self.cells[i] {
                Some(e) => e.solved() || !solved_only,
                None => false,
            })
            .collect();
        // Ranked as cells rank elites: solved first, then fitter.
        let rank = |i: usize| {
            self.cells[i]
                .as_ref()
                .map_or((false, f64::NEG_INFINITY), |e| (e.solved(), e.fitness))
        };
        order.sort_by(|&a, &b| {
            let ((sa, fa), (sb, fb)) = (rank(a), rank(b));
            sb.cmp(&sa).then(fb.total_cmp(&fa)).then(a.cmp(&b))
        });
        let mut kept: Vec<usize> = Vec::new();
        for i in order {
            let v = &self.cells[i].as_ref().expect("filled").values;
            let far = kept.iter().all(|&k| {
                let w = &self.cells[k].as_ref().expect("filled").values;
                self.spec.distance(v, w) > distance
            });
            if far {
                kept.push(i);
            }
        }
        kept
    }
}
