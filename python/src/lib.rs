//! `creature_farm._core`: the pyo3 layer over [`core`], nothing more.
//!
//! Each method converts Python values, calls the facade in `core.rs` (the
//! only file that knows the `sim` and `neat` crates) with the GIL released
//! for anything that simulates, and raises the core's message unchanged as
//! `CreatureFarmError` (a `ValueError`). No input makes this code panic:
//! ranges, counts and byte lists are all checked by the core.
#![deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod core;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyBytes;

pyo3::create_exception!(
    creature_farm._core,
    CreatureFarmError,
    PyValueError,
    "An error from Creature Farm's core (bad task file, genome list, range, config...); the message is the core's."
);

fn err(message: String) -> PyErr {
    CreatureFarmError::new_err(message)
}

/// A task's (task_json, creature_json, task_file, creature_file).
type SourceTuple = (String, String, String, String);

/// A task ready to evaluate and evolve (task file + creature file, evaluator
/// compiled, NEAT config built). Pickles as its files' text, so a Ray actor
/// on another machine rebuilds the very same task.
#[pyclass(frozen, module = "creature_farm._core")]
struct Task {
    inner: core::Task,
}

#[pymethods]
impl Task {
    /// A built-in task name or a path to a `.task.json` file (creature next to it).
    #[staticmethod]
    fn load(name_or_path: &str) -> PyResult<Task> {
        core::Task::load(name_or_path)
            .map(|inner| Task { inner })
            .map_err(err)
    }

    /// A task from the text of its task file and creature file.
    #[staticmethod]
    #[pyo3(signature = (task_json, creature_json, task_file = "task.json", creature_file = "creature.json"))]
    fn from_json(
        task_json: String,
        creature_json: String,
        task_file: &str,
        creature_file: &str,
    ) -> PyResult<Task> {
        core::Task::from_source(core::TaskSource {
            task_json,
            task_file: task_file.to_string(),
            creature_json,
            creature_file: creature_file.to_string(),
        })
        .map(|inner| Task { inner })
        .map_err(err)
    }

    #[getter]
    fn name(&self) -> &str {
        self.inner.name()
    }

    #[getter]
    fn population(&self) -> usize {
        self.inner.population()
    }

    #[getter]
    fn frames(&self) -> u32 {
        self.inner.frames()
    }

    #[getter]
    fn dt(&self) -> f64 {
        self.inner.dt()
    }

    #[getter]
    fn input_count(&self) -> usize {
        self.inner.input_count()
    }

    #[getter]
    fn output_count(&self) -> usize {
        self.inner.output_count()
    }

    /// The task's NEAT config as JSON (before user overrides).
    fn neat_config_json(&self) -> String {
        self.inner.neat_config_json()
    }

    /// (task_json, creature_json, task_file, creature_file).
    fn source(&self) -> SourceTuple {
        let s = self.inner.source();
        (
            s.task_json.clone(),
            s.creature_json.clone(),
            s.task_file.clone(),
            s.creature_file.clone(),
        )
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, SourceTuple)> {
        let rebuild = slf.get_type().getattr("from_json")?;
        Ok((rebuild, slf.get().source()))
    }

    fn __repr__(&self) -> String {
        format!(
            "Task({:?}, population={}, frames={})",
            self.inner.name(),
            self.inner.population(),
            self.inner.frames()
        )
    }
}

/// Raw scores as plain Python values: (fitness, flags, behaviours,
/// creature_steps, values on a map's axes).
type ScoredTuple<'py> = (
    Vec<f64>,
    Bound<'py, PyBytes>,
    Vec<Vec<f64>>,
    u64,
    Vec<Vec<f64>>,
);

fn scored_tuple(py: Python<'_>, s: core::Scored) -> ScoredTuple<'_> {
    (
        s.fitness,
        PyBytes::new(py, &s.flags),
        s.behaviours,
        s.creature_steps,
        s.values,
    )
}

/// Evaluates a binary genome list with one episode seed, on this thread;
/// with `grid_json` (a map's grid) also each genome's values on its axes.
#[pyfunction]
#[pyo3(signature = (task, genomes, seed, first_index = 0, grid_json = None))]
fn evaluate<'py>(
    py: Python<'py>,
    task: &Bound<'py, Task>,
    genomes: &[u8],
    seed: u64,
    first_index: usize,
    grid_json: Option<&str>,
) -> PyResult<ScoredTuple<'py>> {
    let task = &task.get().inner;
    let scored = py
        .detach(|| core::evaluate(task, genomes, seed, first_index, grid_json))
        .map_err(err)?;
    Ok(scored_tuple(py, scored))
}

/// Number of genomes in a binary genome list (validated).
#[pyfunction]
fn genome_count(genomes: &[u8]) -> PyResult<usize> {
    core::genome_count(genomes).map_err(err)
}

/// One evolution run (the NEAT population and its records), on the driver.
#[pyclass(module = "creature_farm._core")]
struct Evolution {
    inner: core::Run,
}

#[pymethods]
impl Evolution {
    #[new]
    #[pyo3(signature = (task, seed, overrides_json = ""))]
    fn new(task: &Bound<'_, Task>, seed: u64, overrides_json: &str) -> PyResult<Evolution> {
        core::Run::new(&task.get().inner, seed, overrides_json)
            .map(|inner| Evolution { inner })
            .map_err(err)
    }

    /// A new run on `task` whose first population is a saved champion (a
    /// run file's, genome file's or share link's text) plus mutated copies.
    #[staticmethod]
    #[pyo3(signature = (task, saved, seed, overrides_json = ""))]
    fn from_champion(
        task: &Bound<'_, Task>,
        saved: &str,
        seed: u64,
        overrides_json: &str,
    ) -> PyResult<Evolution> {
        core::Run::from_champion(&task.get().inner, saved, seed, overrides_json)
            .map(|inner| Evolution { inner })
            .map_err(err)
    }

    /// Continues a run from `checkpoint()`'s bytes on the same task.
    #[staticmethod]
    fn resume(task: &Bound<'_, Task>, checkpoint: &[u8]) -> PyResult<Evolution> {
        core::Run::resume(&task.get().inner, checkpoint)
            .map(|inner| Evolution { inner })
            .map_err(err)
    }

    /// Continues a version 2 run file from its last generation; returns the
    /// run and the task (the file's definitions, evaluator in force) to
    /// evaluate it on.
    #[staticmethod]
    fn from_run_file(py: Python<'_>, text: &str) -> PyResult<(Evolution, Task)> {
        let (run, task) = py.detach(|| core::Run::from_run_file(text)).map_err(err)?;
        Ok((Evolution { inner: run }, Task { inner: task }))
    }

    /// The run as checkpoint bytes (population, seed, overrides, solved record).
    fn checkpoint<'py>(&self, py: Python<'py>) -> Bound<'py, PyBytes> {
        PyBytes::new(py, &self.inner.checkpoint())
    }

    #[getter]
    fn seed(&self) -> u64 {
        self.inner.seed()
    }

    #[getter]
    fn generation(&self) -> u64 {
        self.inner.generation()
    }

    #[getter]
    fn evaluation_seed(&self) -> u64 {
        self.inner.evaluation_seed()
    }

    #[getter]
    fn population_size(&self) -> usize {
        self.inner.population_size()
    }

    #[getter]
    fn first_solved_generation(&self) -> Option<u64> {
        self.inner.first_solved_generation()
    }

    #[getter]
    fn best_fitness(&self) -> Option<f64> {
        self.inner.best_fitness()
    }

    /// Genomes `start..end` of the generation awaiting evaluation (all by default).
    #[pyo3(signature = (start = 0, end = None))]
    fn genomes<'py>(
        &self,
        py: Python<'py>,
        start: usize,
        end: Option<usize>,
    ) -> PyResult<Bound<'py, PyBytes>> {
        let end = end.unwrap_or_else(|| self.inner.population_size());
        let bytes = self.inner.genomes(start, end).map_err(err)?;
        Ok(PyBytes::new(py, &bytes))
    }

    /// Advances with the whole generation's raw scores; returns the report JSON.
    #[pyo3(signature = (fitness, flags, behaviours, creature_steps, wall_seconds = 0.0))]
    fn advance(
        &mut self,
        py: Python<'_>,
        fitness: Vec<f64>,
        flags: &[u8],
        behaviours: Vec<Vec<f64>>,
        creature_steps: u64,
        wall_seconds: f64,
    ) -> PyResult<String> {
        let scored = core::Scored {
            fitness,
            flags: flags.to_vec(),
            behaviours,
            creature_steps,
            values: Vec::new(),
        };
        let inner = &mut self.inner;
        py.detach(|| inner.advance(&scored, wall_seconds))
            .map_err(err)
    }

    /// Evaluates and advances one generation in this process on `threads` threads.
    #[pyo3(signature = (threads = 1))]
    fn step(&mut self, py: Python<'_>, threads: usize) -> PyResult<String> {
        let inner = &mut self.inner;
        py.detach(|| inner.step(threads)).map_err(err)
    }

    /// The share link payload (after `#/play?c=`) of the last generation's
    /// champion on `task` (this run's task), as the page's Share makes it.
    fn share_link(&self, task: &Bound<'_, Task>) -> PyResult<String> {
        self.inner.share_link(&task.get().inner).map_err(err)
    }

    /// The run file JSON `evolve` writes for this run.
    #[pyo3(signature = (wall_seconds = 0.0))]
    fn run_file_json(&self, wall_seconds: f64) -> PyResult<String> {
        self.inner.run_file_json(wall_seconds).map_err(err)
    }
}

/// A quality-diversity map run (MAP-Elites over NEAT genomes), on the driver.
#[pyclass(module = "creature_farm._core")]
struct Map {
    inner: core::Map,
}

#[pymethods]
impl Map {
    #[new]
    #[pyo3(signature = (task, seed, overrides_json = "", grid_json = ""))]
    fn new(
        task: &Bound<'_, Task>,
        seed: u64,
        overrides_json: &str,
        grid_json: &str,
    ) -> PyResult<Map> {
        core::Map::new(&task.get().inner, seed, overrides_json, grid_json)
            .map(|inner| Map { inner })
            .map_err(err)
    }

    /// Continues a map file; returns the map and the task to evaluate it on.
    #[staticmethod]
    fn from_map_file(py: Python<'_>, text: &str) -> PyResult<(Map, Task)> {
        let (map, task) = py.detach(|| core::Map::from_map_file(text)).map_err(err)?;
        Ok((Map { inner: map }, Task { inner: task }))
    }

    /// The grid as JSON (for `evaluate(..., grid_json=...)`).
    fn grid_json(&self) -> String {
        self.inner.grid_json()
    }

    #[getter]
    fn iteration(&self) -> u64 {
        self.inner.iteration()
    }

    #[getter]
    fn evaluations(&self) -> u64 {
        self.inner.evaluations()
    }

    #[getter]
    fn evaluation_seed(&self) -> u64 {
        self.inner.evaluation_seed()
    }

    #[getter]
    fn batch_size(&self) -> usize {
        self.inner.batch_size()
    }

    /// Genomes `start..end` of the batch awaiting evaluation (all by default).
    #[pyo3(signature = (start = 0, end = None))]
    fn genomes<'py>(
        &self,
        py: Python<'py>,
        start: usize,
        end: Option<usize>,
    ) -> PyResult<Bound<'py, PyBytes>> {
        let end = end.unwrap_or_else(|| self.inner.batch_size());
        let bytes = self.inner.genomes(start, end).map_err(err)?;
        Ok(PyBytes::new(py, &bytes))
    }

    /// Places the whole batch's raw scores and axis values; returns the
    /// iteration's figures as JSON.
    fn advance(
        &mut self,
        py: Python<'_>,
        fitness: Vec<f64>,
        flags: &[u8],
        values: Vec<Vec<f64>>,
        creature_steps: u64,
    ) -> PyResult<String> {
        let scored = core::Scored {
            fitness,
            flags: flags.to_vec(),
            behaviours: Vec::new(),
            creature_steps,
            values,
        };
        let inner = &mut self.inner;
        py.detach(|| inner.advance(&scored)).map_err(err)
    }

    /// Evaluates and advances one iteration in this process on `threads` threads.
    #[pyo3(signature = (threads = 1))]
    fn step(&mut self, py: Python<'_>, threads: usize) -> PyResult<String> {
        let inner = &mut self.inner;
        py.detach(|| inner.step(threads)).map_err(err)
    }

    /// The map file JSON `npm run map` writes for this run.
    fn map_file_json(&self) -> String {
        self.inner.map_file_json()
    }
}

/// The native module.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("CreatureFarmError", m.py().get_type::<CreatureFarmError>())?;
    m.add_class::<Task>()?;
    m.add_class::<Evolution>()?;
    m.add_class::<Map>()?;
    m.add_function(wrap_pyfunction!(evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(genome_count, m)?)?;
    Ok(())
}
