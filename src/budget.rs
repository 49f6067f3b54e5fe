//! Work and memory budget of a command, estimated before it runs (no analysis), and refused
//! past a limit (bad input, exit 2).
//!
//! Cost model of one analysis at n elements (N = 6n + 6 states, blocks L = 4n + 2 and
//! T = 2n + 4): the dense eigen-decompositions with right and left eigenvectors dominate,
//! `seconds = SECONDS_PER_CUBE · (L³ + T³) + SECONDS_PER_ELEMENT · n` (trim, coloured FD
//! state matrices, classification are O(n)); memory in flight is [`PEAK_MATRICES`] dense
//! N×N f64 matrices (A and A(h/2), the block copies, complex right and left eigenvectors,
//! faer's scratch), and an analysis a sweep keeps for its report (both state matrices and
//! the modes' eigenvectors, `src/sweep/mod.rs`) is [`KEPT_MATRICES`] of them.
//!
//! Calibration on the project's 2-core machine (`/usr/bin/time aerostab analyze
//! cases/baseline.json --wind 10 --set tether.elements=n`, release build, one run each):
//! n = 50: 0.10 s, 11.6 MB; n = 100: 0.31 s, 25 MB; n = 200: 2.09 s, 81 MB (other runs
//! on the loaded machine: 0.8 s, 5.3 s at n = 100, 200; 8.9 s at n = 300). The model gives
//! 0.04 s, 0.27 s, 2.06 s and 21 MB, 34 MB, 87 MB; at n = 2000 it gives 34 min and 6.9 GB
//! (measured ~45 min, several GB). In a sweep an analysis starts from a continuation trim,
//! so the O(n) term is the per-speed cost of the baseline sweep (1 ms at n = 10).
//!
//! A command's estimate multiplies by the analyses it runs: a sweep's speeds plus its
//! bisection ([`CROSSINGS`] crossings, each `log2(widest speed step / 0.01 m/s)` probes
//! priced at [`PROBE_FRACTION`] of an analysis — an estimate: the crossings are not known
//! before the run); compare: configurations × speeds; scan: grid cells × speeds; converge:
//! every element count; check: the case's check speeds + 2 analytic checks; simulate: the
//! analysis + [`SIMULATE_SECONDS`] (its own `MAX_WORK` limit). The time is divided by the
//! threads that run at once (`--jobs`, at most the cores); the memory counts every analysis
//! held at once: each parallel job's one in flight, a sweep's kept ones, a scan's parallel
//! sweeps.
//!
//! Limits: [`MAX_SECONDS`] (10 minutes), lifted by `--allow-long`; [`MAX_BYTES`] (8 GiB),
//! always refused — past the machine's memory the run would abort after its work anyway.

/// A sweep's instability ranges are bisected until the bracket is narrower than this
/// [m/s]. The sweep (`crate::sweep::CROSSING_RESOLUTION`, re-exported there) bisects to it
/// and the budget prices the bisection with it; it lives here, below both in the pipeline.
pub const CROSSING_RESOLUTION: f64 = 0.01;

/// Estimated run time above this is refused unless `--allow-long` [s].
pub const MAX_SECONDS: f64 = 600.0;
/// Estimated memory above this is always refused [bytes] (8 GiB).
pub const MAX_BYTES: f64 = 8.0 * 1024.0 * 1024.0 * 1024.0;
/// Seconds per (block size)³ of the two blocks' eigen-decompositions.
pub const SECONDS_PER_CUBE: f64 = 3.5e-9;
/// Seconds per element for the rest of an analysis (trim, state matrices, classification).
pub const SECONDS_PER_ELEMENT: f64 = 1e-4;
/// Dense N×N f64 matrices held while an analysis runs.
pub const PEAK_MATRICES: f64 = 6.0;
/// Dense N×N f64 matrices of an analysis a sweep keeps.
pub const KEPT_MATRICES: f64 = 4.0;
/// The process itself [bytes].
pub const BASE_BYTES: f64 = 16.0 * 1024.0 * 1024.0;
/// Crossings a sweep's estimate bisects.
pub const CROSSINGS: f64 = 4.0;
/// A bisection probe's cost in analyses.
pub const PROBE_FRACTION: f64 = 0.25;
/// A simulation's own work at its `MAX_WORK` limit (about three minutes) [s].
pub const SIMULATE_SECONDS: f64 = 180.0;
/// A scan's per-cell results and validated case [bytes], plus [`SCAN_BYTES_PER_SPEED`].
pub const SCAN_CELL_BYTES: f64 = 16.0 * 1024.0;
pub const SCAN_BYTES_PER_SPEED: f64 = 128.0;

#[derive(Debug, thiserror::Error)]
pub enum BudgetError {
    #[error(
        "{command}: estimated run time {} ({analyses:.0} analyses, up to n = {elements} elements, {threads} thread(s)) exceeds the limit of {} ({MAX_SECONDS} s); use fewer tether elements, wind speeds or grid points, or --allow-long to run it anyway",
        duration(*seconds),
        duration(MAX_SECONDS)
    )]
    TooLong {
        command: String,
        seconds: f64,
        analyses: f64,
        elements: usize,
        threads: usize,
    },
    #[error(
        "{command}: estimated memory {} (up to n = {elements} elements, {held:.0} analyses held at once) exceeds the limit of {} (not lifted by --allow-long); use fewer tether elements, wind speeds, grid points or --jobs",
        gib(*bytes),
        gib(MAX_BYTES)
    )]
    TooMuchMemory {
        command: String,
        bytes: f64,
        elements: usize,
        held: f64,
    },
}

fn duration(s: f64) -> String {
    if s < 120.0 {
        format!("{s:.1} s")
    } else if s < 7200.0 {
        format!("{:.1} min", s / 60.0)
    } else {
        format!("{:.3e} h", s / 3600.0)
    }
}

fn gib(b: f64) -> String {
    format!("{:.3} GiB", b / (1024.0 * 1024.0 * 1024.0))
}

/// Seconds of one analysis at `n` elements (the O(n) term as in a sweep).
pub fn analysis_seconds(n: usize) -> f64 {
    let n = n as f64;
    let (l, t) = (4.0 * n + 2.0, 2.0 * n + 4.0);
    SECONDS_PER_CUBE * (l.powi(3) + t.powi(3)) + SECONDS_PER_ELEMENT * n
}

/// Bytes of one dense N×N f64 matrix at `n` elements.
fn matrix_bytes(n: usize) -> f64 {
    let states = 6.0 * n as f64 + 6.0;
    8.0 * states * states
}

/// Threads `--jobs` gives (0: one per core).
pub fn threads(jobs: usize) -> usize {
    let cores = std::thread::available_parallelism().map_or(1, |c| c.get());
    if jobs == 0 {
        cores
    } else {
        jobs
    }
}

/// Threads that run at once: at most the cores.
fn running(threads: usize) -> f64 {
    let cores = std::thread::available_parallelism().map_or(1, |c| c.get());
    threads.clamp(1, cores) as f64
}

/// A command's estimated cost.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// Analyses (probes counted by their fraction).
    pub analyses: f64,
    /// Wall time on the threads that run at once [s].
    pub seconds: f64,
    /// Peak memory [bytes].
    pub bytes: f64,
    /// The largest element count.
    pub elements: usize,
    pub threads: usize,
    /// Analyses held in memory at once.
    pub held: f64,
}

impl Estimate {
    /// `count` analyses at `n`, one after the other (analyze, check, converge).
    pub fn sequential(n: usize, count: f64) -> Self {
        Self {
            analyses: count,
            seconds: count * analysis_seconds(n),
            bytes: BASE_BYTES + PEAK_MATRICES * matrix_bytes(n),
            elements: n,
            threads: 1,
            held: 1.0,
        }
    }

    /// A sweep over `speeds` at `n` elements on `threads` threads.
    pub fn sweep(n: usize, speeds: &[f64], threads: usize) -> Self {
        let count = speeds.len() as f64;
        let widest = speeds.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
        let probes = if widest > CROSSING_RESOLUTION {
            CROSSINGS * (widest / CROSSING_RESOLUTION).log2().ceil()
        } else {
            0.0
        };
        let analyses = count + PROBE_FRACTION * probes;
        let in_flight = (threads as f64).min(count).max(1.0);
        Self {
            analyses,
            seconds: analyses * analysis_seconds(n) / running(threads),
            bytes: BASE_BYTES + (count * KEPT_MATRICES + in_flight * PEAK_MATRICES) * matrix_bytes(n),
            elements: n,
            threads,
            held: count + in_flight,
        }
    }

    /// Run `other` after this one (the memory of the larger, not both).
    pub fn then(self, other: Self) -> Self {
        Self {
            analyses: self.analyses + other.analyses,
            seconds: self.seconds + other.seconds,
            bytes: self.bytes.max(other.bytes),
            elements: self.elements.max(other.elements),
            threads: self.threads.max(other.threads),
            held: self.held.max(other.held),
        }
    }

    /// Extra seconds and bytes (a simulation's own work and output).
    pub fn plus(self, seconds: f64, bytes: f64) -> Self {
        Self {
            seconds: self.seconds + seconds,
            bytes: self.bytes + bytes,
            ..self
        }
    }

    /// A scan over `repeat` × `ns.len()` design points (`ns`: each point's element count
    /// along a `tether.elements` parameter, else the case's one), each a sweep over
    /// `speeds`; `threads` sweeps run at once and every point's result is kept.
    pub fn scan(ns: &[usize], repeat: f64, speeds: &[f64], threads: usize) -> Self {
        let cells = repeat * ns.len() as f64;
        let sweeps: Vec<Self> = ns.iter().map(|&n| Self::sweep(n, speeds, 1)).collect();
        let largest = sweeps
            .iter()
            .copied()
            .fold(Self::sweep(1, speeds, 1), |a, b| if b.bytes > a.bytes { b } else { a });
        let at_once = (threads as f64).min(cells).max(1.0);
        Self {
            analyses: repeat * sweeps.iter().map(|e| e.analyses).sum::<f64>(),
            seconds: repeat * sweeps.iter().map(|e| e.seconds).sum::<f64>() / running(threads),
            bytes: BASE_BYTES
                + at_once * (largest.bytes - BASE_BYTES)
                + cells * (SCAN_CELL_BYTES + SCAN_BYTES_PER_SPEED * speeds.len() as f64),
            elements: largest.elements,
            threads,
            held: largest.held * at_once,
        }
    }

    /// Refuse the run past the limits (the time limit unless `allow_long`).
    pub fn check(&self, command: &str, allow_long: bool) -> Result<(), BudgetError> {
        if self.bytes.is_nan() || self.bytes > MAX_BYTES {
            return Err(BudgetError::TooMuchMemory {
                command: command.to_string(),
                bytes: self.bytes,
                elements: self.elements,
                held: self.held,
            });
        }
        if !allow_long && (self.seconds.is_nan() || self.seconds > MAX_SECONDS) {
            return Err(BudgetError::TooLong {
                command: command.to_string(),
                seconds: self.seconds,
                analyses: self.analyses,
                elements: self.elements,
                threads: self.threads,
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn calibrated_points_and_limits() {
        // The calibration: within a factor 2 of the measured times at n = 100 and 200.
        assert!((0.15..0.6).contains(&analysis_seconds(100)));
        assert!((1.0..4.0).contains(&analysis_seconds(200)));
        let big = Estimate::sequential(2000, 1.0);
        assert!(big.check("analyze", false).is_err());
        assert!(big.check("analyze", true).is_ok());
        assert!(Estimate::sequential(10, 1.0).check("analyze", false).is_ok());
        let speeds: Vec<f64> = (0..=20).map(f64::from).collect();
        let s = Estimate::sweep(2000, &speeds, 2);
        assert!(matches!(s.check("sweep", true), Err(BudgetError::TooMuchMemory { .. })));
    }
}
