//! Arguments the tools share (parsed by clap in each binary): the motor
//! mapping choice and the thread pool the evaluations run on.

use crate::files::MotorMapping;

/// `--mapping paper|compact`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum MappingArg {
    /// 6 outputs per joint (the paper's eq. 1).
    Paper,
    /// 2 outputs per degree of freedom.
    Compact,
}

impl From<MappingArg> for MotorMapping {
    fn from(m: MappingArg) -> MotorMapping {
        match m {
            MappingArg::Paper => MotorMapping::Paper,
            MappingArg::Compact => MotorMapping::Compact,
        }
    }
}

/// Runs `f` with `threads` worker threads for the evaluations inside it
/// (a rayon pool; results do not depend on its size).
pub fn with_threads<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> Result<T, String> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| format!("cannot start {threads} threads: {e}"))?;
    Ok(pool.install(f))
}
