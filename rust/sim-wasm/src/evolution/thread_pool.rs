//! The thread pool a native run evaluates on (not compiled for wasm32): the
//! CLI's `--threads` and Python's `Evolution.step(threads)`.

/// Runs `f` with `threads` worker threads for the evaluations inside it
/// (a rayon pool; results do not depend on its size).
pub fn with_threads<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> Result<T, String> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| format!("cannot start {threads} threads: {e}"))?;
    Ok(pool.install(f))
}
