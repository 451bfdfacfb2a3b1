//! The one file of the bindings that uses the `sim` and `neat` crates.
//!
//! Everything Python can do goes through the plain-Rust facade below (no
//! pyo3 here), so a change of module paths in the core is fixed in the `use`
//! lines of this file alone. Every function returns the core's own error
//! message as a `String`; `lib.rs` raises it as `CreatureFarmError`.
//!
//! No second implementation: tasks load with the CLI's rule (`TaskFiles`:
//! a built-in name, from the copies embedded in the core, or a path),
//! genomes cross as the browser helpers' binary genome lists, evaluation is
//! the core's `Evaluator`, a run is the core's `Session` (as the page's),
//! and run files are `RunFile::from_evolution`, exactly as `evolve` writes.

use sim::evolution::{
    champion_from_text, config_with, with_threads, Evaluator, EvolutionTask, RunFile, RunFiles,
    Session, TaskError,
};
use sim::files::VarietyDef;
use sim::files::{builtin_text, genome_list, CREATURE_SUFFIX, TASK_SUFFIX};
/// A task's two files as text, with the names errors use: what a task is
/// rebuilt from on another process or machine (no file system needed there).
pub use sim::model::TaskFiles as TaskSource;
use sim::variety::{IterationEntry, MapFile, MapRun, MapSpec, MAX_MAP_FILE_BYTES};

/// A task ready to evaluate and evolve, with the text it was built from.
#[derive(Debug, Clone)]
pub struct Task {
    source: TaskSource,
    task: EvolutionTask,
}

/// The message the CLI prints for a task that cannot be evolved.
fn task_error(e: TaskError) -> String {
    match e {
        TaskError::Evaluator(ev) => ev.render(),
        other => other.to_string(),
    }
}

impl Task {
    /// A built-in task by name (the copies of `web/public/creatures` built
    /// into the module, so no folder is needed) or a path to a `.task.json`
    /// file whose creature file lies next to it: the same rule and messages
    /// as `evolve --task`.
    pub fn load(arg: &str) -> Result<Task, String> {
        let source = TaskSource::from_arg(arg).map_err(|e| e.to_string())?;
        source.load().map_err(|e| e.to_string())?;
        // Built from the texts read, so this object is what `from_source`
        // rebuilds elsewhere, bit for bit.
        Task::from_source(source)
    }

    /// A task from its files' text (names used in errors).
    pub fn from_source(source: TaskSource) -> Result<Task, String> {
        let task = EvolutionTask::from_json(
            &source.task_json,
            &source.task_file,
            &source.creature_json,
            &source.creature_file,
        )
        .map_err(task_error)?;
        Ok(Task { source, task })
    }

    /// The texts this task was built from.
    pub fn source(&self) -> &TaskSource {
        &self.source
    }

    /// The task's name.
    pub fn name(&self) -> &str {
        self.task.name()
    }

    /// Genomes per generation (the task's population).
    pub fn population(&self) -> usize {
        self.task.neat_config().population_size
    }

    /// Physics frames per episode.
    pub fn frames(&self) -> u32 {
        self.task.loaded().frames()
    }

    /// Seconds per physics frame.
    pub fn dt(&self) -> f64 {
        f64::from(self.task.loaded().dt())
    }

    /// Network inputs.
    pub fn input_count(&self) -> usize {
        self.task.loaded().input_count()
    }

    /// Network outputs.
    pub fn output_count(&self) -> usize {
        self.task.loaded().output_count()
    }

    /// The task's NEAT config as JSON (before user overrides).
    pub fn neat_config_json(&self) -> String {
        self.task.neat_config().to_json()
    }
}

/// What an evaluation of a list of genomes returns, one entry per genome.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scored {
    /// Raw fitness (before the broken-creature penalty).
    pub fitness: Vec<f64>,
    /// Flag bits (1 solved, 2 broken, 4 ended early, 8 non-finite score).
    pub flags: Vec<u8>,
    /// Behaviour descriptors (species champions keep theirs in run files).
    pub behaviours: Vec<Vec<f64>>,
    /// Physics steps simulated, all genomes together.
    pub creature_steps: u64,
    /// Each genome's values on a map's axes (empty unless a grid was given).
    pub values: Vec<Vec<f64>>,
}

/// Number of genomes in a binary genome list (validated).
pub fn genome_count(genome_list: &[u8]) -> Result<usize, String> {
    genome_list::decode(genome_list)
        .map(|g| g.len())
        .map_err(|e| e.to_string())
}

/// Evaluates a binary genome list on `task` with episode seed `seed`, one
/// genome after another on this thread (a Ray actor is one CPU). Errors name
/// a genome by `first_index` + its position, as the browser's helpers do.
pub fn evaluate(
    task: &Task,
    genome_list: &[u8],
    seed: u64,
    first_index: usize,
    grid: Option<&str>,
) -> Result<Scored, String> {
    let spec = grid.map(|json| grid_spec(task, json)).transpose()?;
    let genomes = genome_list::decode(genome_list).map_err(|e| e.to_string())?;
    let mut evaluator = Evaluator::new(&task.task);
    let mut out = Scored {
        fitness: Vec::with_capacity(genomes.len()),
        flags: Vec::with_capacity(genomes.len()),
        behaviours: Vec::with_capacity(genomes.len()),
        creature_steps: 0,
        values: Vec::new(),
    };
    for (i, g) in genomes.iter().enumerate() {
        let e = evaluator
            .evaluate(g, seed, false)
            .map_err(|e| format!("genome {}: {e}", first_index + i))?;
        out.fitness.push(e.fitness);
        out.flags.push(e.flags);
        out.creature_steps += u64::from(e.frames);
        if let Some(spec) = &spec {
            out.values.push(spec.values(&e));
        }
        out.behaviours.push(e.behaviour);
    }
    Ok(out)
}

/// One evolution run on the driver (`sim::evolution::Session`), and the
/// wall time of each generation as the caller measured it (for the run file).
pub struct Run {
    session: Session,
    walls: Vec<f64>,
    /// Wall seconds of the generations before (a continued run file's).
    wall_before: f64,
}

impl Run {
    /// A new run of `task` seeded `seed`, with the task's NEAT config plus
    /// `overrides` (a JSON object; empty for none).
    pub fn new(task: &Task, seed: u64, overrides: &str) -> Result<Run, String> {
        Ok(Run::starting(Session::start(
            task.task.clone(),
            overrides,
            seed,
            None,
        )?))
    }

    /// A run that starts here (no history before it).
    fn starting(session: Session) -> Run {
        Run {
            session,
            walls: Vec::new(),
            wall_before: 0.0,
        }
    }

    /// A new run of `task` whose first population is a saved champion plus
    /// mutated copies of it (`evolve --from`, the page's *Evolve from
    /// this*): `saved` is a run file's, a genome file's or a share link's
    /// text; the task may be another one than the champion's as long as the
    /// input and output counts fit (the error says what does not).
    pub fn from_champion(
        task: &Task,
        saved: &str,
        seed: u64,
        overrides: &str,
    ) -> Result<Run, String> {
        let champion = champion_from_text(saved, "the saved champion")?;
        let session = Session::start(task.task.clone(), overrides, seed, Some(&champion.genome))?;
        Ok(Run::starting(session))
    }

    /// The run as checkpoint bytes (the playground's `CFSE` format): seed,
    /// population, overrides, solved record; not the history.
    pub fn checkpoint(&self) -> Vec<u8> {
        self.session.checkpoint()
    }

    /// Continues a run from [`Run::checkpoint`]'s bytes on the same task;
    /// the generations after it behave bit for bit as if it never stopped.
    /// Run files written later hold only the generations run since.
    pub fn resume(task: &Task, bytes: &[u8]) -> Result<Run, String> {
        let mut session = Session::restore(bytes, task.task.clone())?;
        session.evolution_mut().set_keep_history(true);
        Ok(Run::starting(session))
    }

    /// Continues a version 2 run file (written by `evolve`, the browser or
    /// this package) from its last generation, bit for bit as the
    /// uninterrupted run; its statistics stay the run's history. Returns the
    /// task to evaluate it on: the file's own definitions with the evaluator
    /// in force, so Ray actors rebuild exactly that task.
    pub fn from_run_file(text: &str) -> Result<(Run, Task), String> {
        let file = RunFile::from_json(text, "run.json").map_err(|e| e.to_string())?;
        let session = Session::continuing(&file)?;
        let mut def = file.task_definition.clone();
        def.evaluator = session.evolution().task().evaluator_source().to_string();
        let task = Task::from_source(TaskSource {
            task_json: serde_json::to_string_pretty(&def).map_err(|e| e.to_string())?,
            task_file: format!("{}{TASK_SUFFIX}", def.name),
            creature_json: file.creature_json(),
            creature_file: format!("{}{CREATURE_SUFFIX}", def.creature),
        })?;
        let walls = file.statistics.iter().map(|s| s.wall_seconds).collect();
        let run = Run {
            session,
            walls,
            wall_before: file.wall_seconds,
        };
        Ok((run, task))
    }

    /// The run seed.
    pub fn seed(&self) -> u64 {
        self.session.evolution().seed()
    }

    /// The generation awaiting evaluation.
    pub fn generation(&self) -> u64 {
        self.session.evolution().generation()
    }

    /// Its episode seed (every genome of the generation uses it).
    pub fn evaluation_seed(&self) -> u64 {
        self.session.evolution().evaluation_seed()
    }

    /// Genomes per generation.
    pub fn population_size(&self) -> usize {
        self.session.evolution().population().size()
    }

    /// The first generation whose champion met the solved criterion.
    pub fn first_solved_generation(&self) -> Option<u64> {
        self.session
            .evolution()
            .first_solved()
            .map(|f| f.generation)
    }

    /// Best fitness of the run so far (after the broken-creature penalty).
    pub fn best_fitness(&self) -> Option<f64> {
        self.session
            .evolution()
            .population()
            .champion_record()
            .map(|c| c.fitness)
    }

    /// Genomes `start..end` of the generation awaiting evaluation as a
    /// binary genome list.
    pub fn genomes(&self, start: usize, end: usize) -> Result<Vec<u8>, String> {
        Ok(genome_list::encode(self.session.genomes_in(start, end)?))
    }

    /// Advances with the whole generation's scores (genome order): the
    /// broken-creature penalty, species champions, the solved record and
    /// NEAT's reproduction. Returns the generation report as JSON (the run
    /// file's `statistics` entry), with `wall_seconds` as given.
    pub fn advance(&mut self, scored: &Scored, wall_seconds: f64) -> Result<String, String> {
        let n = self.population_size();
        if scored.behaviours.len() != n {
            return Err(format!(
                "expected {n} behaviour descriptors (one per genome), got {}",
                scored.behaviours.len()
            ));
        }
        let mut report = self.session.advance(
            &scored.fitness,
            &scored.flags,
            Some(&scored.behaviours),
            scored.creature_steps,
        )?;
        report.wall_seconds = wall_seconds;
        self.walls.push(wall_seconds);
        serde_json::to_string(&report).map_err(|e| e.to_string())
    }

    /// Evaluates and advances one generation here, on `threads` threads
    /// (results do not depend on it). Returns the report as JSON.
    pub fn step(&mut self, threads: usize) -> Result<String, String> {
        let report = with_threads(threads.max(1), || self.session.step())??;
        self.walls.push(report.wall_seconds);
        serde_json::to_string(&report).map_err(|e| e.to_string())
    }

    /// The share link payload (the text after `#/play?c=`) of the last
    /// evaluated generation's champion, as the page's *Share* makes it: a
    /// file of `task` that is an unchanged built-in travels as its name and
    /// hash, any other as its text.
    pub fn share_link(&self, task: &Task) -> Result<String, String> {
        let source = task.source();
        let builtin = |text: &str, file: &str, suffix: &str| -> Option<String> {
            let name = file.strip_suffix(suffix)?;
            let shipped = builtin_text(file)?;
            (shipped == text).then(|| name.to_string())
        };
        let task_builtin = builtin(&source.task_json, &source.task_file, TASK_SUFFIX);
        let creature_builtin = builtin(
            &source.creature_json,
            &source.creature_file,
            CREATURE_SUFFIX,
        );
        let files = RunFiles {
            task_json: &source.task_json,
            creature_json: &source.creature_json,
            task_builtin: task_builtin.as_deref(),
            creature_builtin: creature_builtin.as_deref(),
        };
        Ok(self.session.share_link(files)?.encode())
    }

    /// The run file `evolve` writes for this run (pretty JSON, version 2: it
    /// can continue), with the generations' wall times as measured by the
    /// caller; `wall_seconds` adds to a continued file's.
    pub fn run_file_json(&self, wall_seconds: f64) -> Result<String, String> {
        let mut file = self.session.run_file(self.wall_before + wall_seconds)?;
        for (entry, wall) in file.statistics.iter_mut().zip(&self.walls) {
            entry.wall_seconds = *wall;
        }
        Ok(file.to_json())
    }
}

/// A map's grid from its JSON (a task file's `variety` section) on `task`,
/// refused with the field that is wrong.
fn grid_spec(task: &Task, json: &str) -> Result<MapSpec, String> {
    let def: VarietyDef = serde_json::from_str(json).map_err(|e| format!("the grid: {e}"))?;
    MapSpec::resolve(&def, task.task.loaded())
        .map_err(|i| format!("the grid: {}: {}", i.path, i.reason))
}

/// A quality-diversity map run on the driver (`sim::variety::MapRun`, as
/// `npm run map`), with the figures of every iteration for its map file.
pub struct Map {
    run: MapRun,
    history: Vec<IterationEntry>,
}

impl Map {
    /// A new map of `task` seeded `seed`, with the task's NEAT config plus
    /// `overrides`, over `grid` (a `variety` section's JSON; blank: the
    /// task's grid or the default one).
    pub fn new(task: &Task, seed: u64, overrides: &str, grid: &str) -> Result<Map, String> {
        let spec = if grid.trim().is_empty() {
            MapSpec::for_task(task.task.loaded()).map_err(|e| e.to_string())?
        } else {
            grid_spec(task, grid)?
        };
        let cfg = config_with(&task.task, overrides)?;
        let run = MapRun::new(task.task.clone(), spec, cfg, seed).map_err(|e| e.to_string())?;
        Ok(Map {
            run,
            history: Vec::new(),
        })
    }

    /// Continues a map file (written by `npm run map` or this package) bit
    /// for bit; returns the task to evaluate it on (the file's definitions).
    pub fn from_map_file(text: &str) -> Result<(Map, Task), String> {
        if text.len() > MAX_MAP_FILE_BYTES {
            return Err(format!(
                "the map file has {} bytes, more than the {MAX_MAP_FILE_BYTES} read",
                text.len()
            ));
        }
        let file = MapFile::from_json(text, "map.json").map_err(|e| e.to_string())?;
        let (run, history) = file.resume("map.json")?;
        let def = &file.task_definition;
        let task = Task::from_source(TaskSource {
            task_json: serde_json::to_string_pretty(def).map_err(|e| e.to_string())?,
            task_file: format!("{}{TASK_SUFFIX}", def.name),
            creature_json: serde_json::to_string_pretty(&file.creature_definition)
                .map_err(|e| e.to_string())?,
            creature_file: format!("{}{CREATURE_SUFFIX}", def.creature),
        })?;
        Ok((Map { run, history }, task))
    }

    /// The grid as a `variety` section's JSON (what actors evaluate with).
    pub fn grid_json(&self) -> String {
        serde_json::to_string(&self.run.archive().spec().to_def()).unwrap_or_default()
    }

    /// The iteration awaiting evaluation.
    pub fn iteration(&self) -> u64 {
        self.run.iteration()
    }

    /// Genomes evaluated so far.
    pub fn evaluations(&self) -> u64 {
        self.run.evaluations()
    }

    /// The batch's episode seed.
    pub fn evaluation_seed(&self) -> u64 {
        self.run.evaluation_seed()
    }

    /// Genomes in the batch awaiting evaluation.
    pub fn batch_size(&self) -> usize {
        self.run.batch().len()
    }

    /// Genomes `start..end` of the batch as a binary genome list.
    pub fn genomes(&self, start: usize, end: usize) -> Result<Vec<u8>, String> {
        let batch = self.run.batch();
        if start > end || end > batch.len() {
            return Err(format!(
                "genomes {start}..{end} of a batch of {}",
                batch.len()
            ));
        }
        Ok(genome_list::encode(&batch[start..end]))
    }

    /// Places the whole batch's scores (with the grid's values) and breeds
    /// the next batch; returns the iteration's figures as JSON (the map
    /// file's `history` entry).
    pub fn advance(&mut self, scored: &Scored) -> Result<String, String> {
        let n = self.batch_size();
        if scored.values.len() != n || scored.fitness.len() != n || scored.flags.len() != n {
            return Err(format!(
                "expected {n} scores, flags and rows of the grid's values (one per genome), got {}, {} and {}",
                scored.fitness.len(),
                scored.flags.len(),
                scored.values.len()
            ));
        }
        let placed: Vec<sim::variety::Scored> = (0..n)
            .map(|i| sim::variety::Scored {
                fitness: scored.fitness[i],
                flags: scored.flags[i],
                values: scored.values[i].clone(),
            })
            .collect();
        let report = self
            .run
            .advance(&placed, scored.creature_steps)
            .map_err(|e| e.to_string())?;
        self.recorded(IterationEntry::from(&report))
    }

    /// Evaluates and advances one iteration in this process on `threads`
    /// threads (results do not depend on it).
    pub fn step(&mut self, threads: usize) -> Result<String, String> {
        let run = &mut self.run;
        let report = with_threads(threads.max(1), || run.step())?.map_err(|e| e.to_string())?;
        self.recorded(IterationEntry::from(&report))
    }

    fn recorded(&mut self, entry: IterationEntry) -> Result<String, String> {
        let json = serde_json::to_string(&entry).map_err(|e| e.to_string())?;
        self.history.push(entry);
        Ok(json)
    }

    /// The map file `npm run map` writes for this run (JSON text; resumable).
    pub fn map_file_json(&self) -> String {
        MapFile::of(&self.run, &self.history).to_json()
    }
}
