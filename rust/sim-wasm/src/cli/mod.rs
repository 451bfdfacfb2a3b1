//! What the command-line tools (`evolve`, `bench_tasks`, `bench_physics`,
//! `joint_choice`, `fuzz_decoders`) share, behind the feature `cli` (native only): loading a
//! task by name or path, the motor-mapping argument, the thread pool, the
//! progress bar and the run summaries. Each binary parses its own flags with
//! clap (derive).

mod args;
mod fuzz;
mod progress;
mod summaries;
mod tasks;

pub use args::{with_threads, MappingArg};
pub use fuzz::{mutate, run_target, MemoryProbe, Target, TargetReport};
pub use progress::progress_bar;
pub use summaries::{gait_summary, generation_line, variety_summary};
pub use tasks::load_task_arg;
