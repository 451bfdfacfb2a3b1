//! What the command-line tools (`evolve`, `bench_tasks`, `bench_physics`,
//! `joint_choice`, `fuzz_decoders`, `bench_share`, `import`, `bench_import`) share, behind the feature
//! `cli` (native only): the motor-mapping argument, the example models, the
//! fuzzer, the progress bar and the run summaries. Each binary parses its
//! own flags with clap (derive). What the Python package shares with them
//! (a task by name or path, a saved champion, the thread pool) lives in
//! `model` and `evolution`, so the package links neither clap nor indicatif.

mod args;
mod fuzz;
mod models;
mod progress;
mod summaries;

pub use args::MappingArg;
pub use fuzz::{mutate, run_target, MemoryProbe, Target, TargetReport};
pub use models::{example_models_dir, read_model, read_models};
pub use progress::progress_bar;
pub use summaries::{gait_summary, generation_line, variety_summary};
