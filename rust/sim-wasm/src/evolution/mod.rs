//! Evolving controllers: a task ready to evolve ([`EvolutionTask`]: compiled
//! evaluator and NEAT config), evaluating genomes on it ([`Evaluator`]), the
//! generation loop ([`Evolution`]) and its reports, run files, watch mode
//! (a generation stepped frame by frame), the environment checkpoint
//! (`CFSE`), share links of champions (made and opened), the run session
//! the page and Python host ([`Session`]), and natively the
//! saved champion a run starts from and the thread pool it evaluates on. `flags` stays a module: the bit names of an evaluation's flag byte.

mod champion_link;
mod checkpoint;
mod evolution_loop;
mod evolution_task;
mod genome_evaluator;
mod report;
mod run_file;
mod run_resume;
#[cfg(not(target_arch = "wasm32"))]
mod saved_champion;
mod session;
mod stand_calibration;
#[cfg(not(target_arch = "wasm32"))]
mod thread_pool;
mod watch;

pub use champion_link::{
    builtin_names, champion_link, load_files, open_genome, open_link, open_run_champion,
    OpenedLink, RunFiles,
};
pub use checkpoint::{read_checkpoint, write_checkpoint, CheckpointError, Restored};
pub use evolution_loop::{
    evaluate_genomes, evaluation_seed, Evolution, FirstSolved, LastChampion, SpeciesChampion,
    StepError, MAX_JS_SEED,
};
pub use evolution_task::{config_with, neat_config_for, EvolutionTask, TaskError};
pub use genome_evaluator::{
    check_genome, evaluate, flags, selection_fitness, EvaluateError, Evaluation, Evaluator, Scores,
};
pub use report::{GenerationReport, ReportView, SpeciesView};
pub use run_file::{
    species_variety, BehaviourSummary, ChampionEntry, GenomeJson, NoGenerations, RunFile,
    SpeciesEntry, MAX_RUN_FILE_BYTES, RUN_FORMAT, RUN_VERSION, RUN_VERSION_LOOK_ONLY,
};
pub use run_resume::{Continuation, ResumeError, ResumeState};
#[cfg(not(target_arch = "wasm32"))]
pub use saved_champion::{
    champion_from_file, champion_from_link, champion_from_text, SavedChampion,
};
pub use session::Session;
pub use stand_calibration::{
    calibrated_stand, import_task_templates, CalibratedStand, FIRST_GENERATION_SAMPLE, MAX_TIP_DEG,
    PROBE_SEEDS, TIP_MARGIN_DEG, TIP_STEP_DEG,
};
#[cfg(not(target_arch = "wasm32"))]
pub use thread_pool::with_threads;
pub use watch::Watch;
