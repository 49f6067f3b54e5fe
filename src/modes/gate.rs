//! Address space for faer's matrix products under a limit (`ulimit -v`, RLIMIT_AS).
//!
//! Cause: faer's products go through `private-gemm-x86`, which reserves on first use, per
//! thread and for the thread's whole life, a packing buffer of 2 × the L3 size that
//! `/sys/devices/system/cpu/cpu*/cache` reports. This 2-core VM reports 480 MiB of L3, so
//! each thread reserves 960 MiB of address space (untouched: the resident memory does not
//! grow, which is why it only shows under RLIMIT_AS). `sweep --jobs 4` under `ulimit -v
//! 4000000` therefore reserved 4 × 960 MiB and aborted (`memory allocation of 1006632960
//! bytes failed`); it is neither malloc arenas nor thread stacks (2 MiB each).
//!
//! Contract: without an address-space limit [`run`] calls `f` in place (no cost). With
//! one, `f` runs on a short-lived scoped thread — its buffer is released when it ends —
//! and at most [`permits`] such threads at once, `(limit − RESERVE) / buffer` clamped to
//! at least 1, so the buffers never hold more than the limit minus [`RESERVE`]. The
//! result does not depend on it (the same sequential faer code runs either way).

use std::sync::{Condvar, Mutex, OnceLock};

/// Address space kept for everything else (binary, heap, arenas, stacks) [bytes].
pub const RESERVE: u64 = 3 << 29;
/// The buffer assumed when the L3 size cannot be read [bytes].
pub const DEFAULT_BUFFER: u64 = 1 << 30;

struct Gate {
    permits: usize,
    busy: Mutex<usize>,
    freed: Condvar,
}

/// The address-space limit, None when unlimited.
fn address_limit() -> Option<u64> {
    let mut r = libc::rlimit {
        rlim_cur: 0,
        rlim_max: 0,
    };
    // SAFETY: getrlimit writes the struct it is given and nothing else.
    let ok = unsafe { libc::getrlimit(libc::RLIMIT_AS, &mut r) } == 0;
    (ok && r.rlim_cur != libc::RLIM_INFINITY).then_some(r.rlim_cur)
}

/// 2 × the largest cache `/sys` reports for cpu0 (what private-gemm-x86 reserves).
fn buffer_bytes() -> u64 {
    let largest = (0..8)
        .filter_map(|k| std::fs::read_to_string(format!("/sys/devices/system/cpu/cpu0/cache/index{k}/size")).ok())
        .filter_map(|s| {
            let s = s.trim();
            let (digits, unit) = s.split_at(s.find(|c: char| !c.is_ascii_digit()).unwrap_or(s.len()));
            let scale = match unit {
                "K" => 1 << 10,
                "M" => 1 << 20,
                "G" => 1 << 30,
                _ => 1,
            };
            digits.parse::<u64>().ok().map(|d| d.saturating_mul(scale))
        })
        .max();
    largest.map_or(DEFAULT_BUFFER, |l| l.saturating_mul(2).max(1 << 20))
}

fn gate() -> Option<&'static Gate> {
    static GATE: OnceLock<Option<Gate>> = OnceLock::new();
    GATE.get_or_init(|| {
        address_limit().map(|limit| Gate {
            permits: usize::try_from(limit.saturating_sub(RESERVE) / buffer_bytes())
                .unwrap_or(usize::MAX)
                .max(1),
            busy: Mutex::new(0),
            freed: Condvar::new(),
        })
    })
    .as_ref()
}

/// How many faer calls may run at once: None when there is no address-space limit.
pub fn permits() -> Option<usize> {
    gate().map(|g| g.permits)
}

/// Run faer work `f` within the address-space limit (see the module doc).
pub fn run<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    let Some(g) = gate() else {
        return f();
    };
    let lock = |m: &'static Mutex<usize>| m.lock().unwrap_or_else(|e| e.into_inner());
    {
        let mut busy = lock(&g.busy);
        while *busy >= g.permits {
            busy = g.freed.wait(busy).unwrap_or_else(|e| e.into_inner());
        }
        *busy += 1;
    }
    let result = std::thread::scope(|s| s.spawn(f).join());
    *lock(&g.busy) -= 1;
    g.freed.notify_one();
    match result {
        Ok(value) => value,
        Err(panic) => std::panic::resume_unwind(panic),
    }
}
