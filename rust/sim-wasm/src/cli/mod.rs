//! What the command-line tools (`evolve`, `bench_tasks`, `bench_physics`,
//! `joint_choice`, `fuzz_decoders`) share, behind the feature `cli` (native only): loading a
//! task by name or path, a saved champion (`evolve --from`), the motor-mapping argument, the thread pool, the
//! progress bar and the run summaries. Each binary parses its own flags with
//! clap (derive).

mod args;
mod champions;
mod fuzz;
mod progress;
mod summaries;
mod tasks;

pub use args::{with_threads, MappingArg};
pub use champions::{champion_from_file, champion_from_link, SavedChampion};
pub use fuzz::{mutate, run_target, MemoryProbe, Target, TargetReport};
pub use progress::progress_bar;
pub use summaries::{generation_line, variety_summary};
pub use tasks::load_task_arg;
