//! `threads=`: batches run on rayon's global pool (all cores) or on a pool
//! of the requested size, built once per size and kept.

use crate::errors::value_error;
use pyo3::PyResult;
use rayon::{ThreadPool, ThreadPoolBuilder};
use std::sync::{Arc, Mutex};

/// A thread pool to run on (`None`: rayon's global pool).
pub type Pool = Option<Arc<ThreadPool>>;

static POOLS: Mutex<Vec<(usize, Arc<ThreadPool>)>> = Mutex::new(Vec::new());

/// The pool for `threads` (`None`: the global pool, one thread per core).
pub fn pool(threads: Option<usize>) -> PyResult<Pool> {
    let Some(n) = threads else { return Ok(None) };
    if n == 0 {
        return Err(value_error(
            "threads must be at least 1 (or None for all cores)",
        ));
    }
    let mut pools = POOLS.lock().unwrap_or_else(|p| p.into_inner());
    if let Some((_, p)) = pools.iter().find(|(k, _)| *k == n) {
        return Ok(Some(p.clone()));
    }
    let p = ThreadPoolBuilder::new()
        .num_threads(n)
        .thread_name(|i| format!("fwdkin-{i}"))
        .build()
        .map_err(|e| value_error(format!("threads={n}: cannot start the threads: {e}")))?;
    let p = Arc::new(p);
    pools.push((n, p.clone()));
    Ok(Some(p))
}

/// Runs `f` on `pool` (or on the calling thread with the global pool).
pub fn install<T: Send>(pool: &Pool, f: impl FnOnce() -> T + Send) -> T {
    match pool {
        Some(p) => p.install(f),
        None => f(),
    }
}
