//! A deadline for faer's eigen-solvers: each decomposition runs on a worker thread and the
//! caller waits at most [`limit`] for it.
//!
//! - **Why**: faer 0.24.4's real Schur iteration was seen not to return on a badly scaled
//!   matrix (a light chain, node rates ~1e9 1/s: its aggressive-early-deflation sort loop in
//!   `real_schur.rs`). Balancing ([`super::balance`]) fixed that matrix; this is the net for
//!   one it does not fix: the analysis fails with [`ModesError::Deadline`] (a sweep records
//!   the speed and goes on) instead of hanging the command.
//! - **Cost**: one thread and one copy of the matrix per decomposition (microseconds against
//!   milliseconds); the worker is joined before the result is returned, so its thread-local
//!   faer buffer is freed inside the address-space gate's count ([`super::gate`]). A worker past its deadline cannot be stopped: it keeps one core until it
//!   returns or the process ends.
//! - **Limit**: [`BASE_SECONDS`] plus [`PER_CUBE`] × n³ — a hundred times the measured
//!   decomposition time (≈ 0.5 s at n = 1206 with eigenvectors, BENCHMARKS.md), so no
//!   honest solve on this machine comes near it.

use std::sync::mpsc;
use std::time::Duration;

use super::error::ModesError;

/// The part of the limit that does not depend on the size [s].
pub const BASE_SECONDS: f64 = 30.0;
/// Seconds per n³: 100 × 0.5 s / 1206³.
pub const PER_CUBE: f64 = 100.0 * 0.5 / (1206.0 * 1206.0 * 1206.0);

/// The deadline of a decomposition of an n × n matrix.
pub fn limit(n: usize) -> Duration {
    let n = n as f64;
    Duration::from_secs_f64(BASE_SECONDS + PER_CUBE * n * n * n)
}

/// `f()` on a worker thread, waited for at most [`limit`]`(n)`. A worker that panics
/// panics the caller too (as running `f` in place would); a worker that cannot be started
/// runs `f` in place.
pub fn within<T: Send + 'static>(
    n: usize,
    f: impl FnOnce() -> Result<T, ModesError> + Send + 'static,
) -> Result<T, ModesError> {
    let (tx, rx) = mpsc::channel();
    let job = std::sync::Arc::new(std::sync::Mutex::new(Some(f)));
    let worker_job = job.clone();
    let spawned = std::thread::Builder::new()
        .name("aerostab-eigen".into())
        .spawn(move || {
            let f = worker_job.lock().unwrap_or_else(|e| e.into_inner()).take();
            if let Some(f) = f {
                let _ = tx.send(f());
            }
        });
    let worker = match spawned {
        Ok(worker) => worker,
        Err(_) => {
            let f = job.lock().unwrap_or_else(|e| e.into_inner()).take();
            return match f {
                Some(f) => f(),
                None => unreachable!("the worker was not started, so it took nothing"),
            };
        }
    };
    let limit = limit(n);
    match rx.recv_timeout(limit) {
        Ok(result) => {
            // Wait for the worker to end, its thread-local buffers freed (faer's packing
            // buffer, super::gate): the gate's count of buffers must stay true.
            let _ = worker.join();
            result
        }
        Err(mpsc::RecvTimeoutError::Timeout) => Err(ModesError::Deadline {
            size: n,
            seconds: limit.as_secs_f64(),
        }),
        Err(mpsc::RecvTimeoutError::Disconnected) => panic!("the eigen-solver's worker thread panicked"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_result_comes_back_and_the_limit_grows_with_the_size() {
        assert_eq!(within(3, || Ok::<_, ModesError>(7)).unwrap(), 7);
        assert!(matches!(
            within(3, || Err::<(), _>(ModesError::NoConvergence { size: 3 })),
            Err(ModesError::NoConvergence { size: 3 })
        ));
        assert!(limit(384) < Duration::from_secs(32));
        assert!(limit(12006) > Duration::from_secs(3600));
    }
}
