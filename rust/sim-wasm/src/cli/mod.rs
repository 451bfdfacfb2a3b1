//! What the command-line tools (`evolve`, `bench_tasks`, `bench_physics`,
//! `joint_choice`, `fuzz_decoders`, `bench_share`, `import`, `bench_import`) share, behind the feature
//! `cli` (native only): loading a task by name or path, a saved champion (`evolve --from`), the
//! motor-mapping argument, the thread pool, the
//! progress bar and the run summaries. Each binary parses its own flags with
//! clap (derive).

mod args;
mod champions;
mod fuzz;
mod models;
mod progress;
mod summaries;
mod tasks;

pub use args::{with_threads, MappingArg};
pub use champions::{champion_from_file, champion_from_link, champion_from_text, SavedChampion};
pub use fuzz::{mutate, run_target, MemoryProbe, Target, TargetReport};
pub use models::{example_models_dir, read_model, read_models};
pub use progress::progress_bar;
pub use summaries::{gait_summary, generation_line, variety_summary};
pub use tasks::load_task_arg;
