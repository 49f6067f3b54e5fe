//! `aerostab bench` on a network case (NETWORK.md; issue 13's targets: set C symmetric
//! analysed in under 50 ms, a 0…6 m/s sweep by 0.5 m/s in under 1 s). Per ground-tether
//! element count n_t (`network.tether_elements`; the leash as in the case), at
//! [`NETWORK_WIND`]:
//!
//! - one f evaluation [µs];
//! - the model from the case [ms]: for `"tether_lengths": "passive"` this is the passive
//!   lengths' solve (zero-wind trims until P sits at p_d), else only the build;
//! - the trim from scratch with the lengths given (the model built) [ms], and both
//!   together: what an `analyze` of a passive case pays before linearizing;
//! - the state matrix as an analysis builds it (h and h/2, coloured) and one coloured
//!   matrix at one step [ms];
//! - per block of the trim's split (symmetric/antisymmetric on a mirror plane, else full):
//!   its size, eigenvalues with eigenvectors and eigenvalues only [ms];
//! - a whole analysis with the model built (trim, A, split, eigen, classification) [ms],
//!   the median of [`ANALYSIS_RUNS`] runs;
//! - the sweep [`network_speeds`] (13 speeds) with tracking and its report files rendered
//!   (not written) [s], the median of [`super::SWEEP_RUNS`] runs, and the part that renders.
//!
//! The analysis and the sweep are also given in CPU time of the process (all threads;
//! [`cpu_seconds`]): on this shared 2-core machine the wall times of a loaded hour are 2–3×
//! the idle ones, the CPU times are not.
//!
//! Figures, not assertions: BENCHMARKS.md records them.

use std::time::Instant;

use serde::Serialize;

use super::{ms, timed, BenchError, SWEEP_RUNS};
use crate::analysis::{analyze, AnalysisError};
use crate::linearize::fd::{jacobian_coloured, steps};
use crate::linearize::split::split_at;
use crate::linearize::state_matrix;
use crate::model::loads::Loads;
use crate::model::network_case::TetherLengths;
use crate::model::state::BlockKind;
use crate::model::{state_derivative_into, Case, ElementDamping};
use crate::modes::eigen::{eigen_decomposition, eigenvalues};
use crate::report::sweep_files::sweep_files;
use crate::report::sweep_json::SweepReport;
use crate::sweep::run_sweep;
use crate::trim::summary::TrimSummary;
use crate::trim::system::model_of;
use crate::trim::trim;

/// Runs of the whole analysis, of which the median is reported (one run's noise on this
/// shared machine is ±30 %).
pub const ANALYSIS_RUNS: usize = 5;

/// The wind speed of the single-speed timings [m/s]: set C's operating range is 0…6 m/s.
pub const NETWORK_WIND: f64 = 3.0;

/// The sweep's speeds: 0, 0.5, …, 6 m/s (13).
pub fn network_speeds() -> Vec<f64> {
    (0..=12).map(|k| 0.5 * k as f64).collect()
}

#[derive(Debug, Clone, Serialize)]
pub struct BlockTiming {
    pub kind: BlockKind,
    pub states: usize,
    /// Eigenvalues with right and left eigenvectors [ms].
    pub eigen_ms: f64,
    /// Eigenvalues only [ms].
    pub eigenvalues_ms: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct NetworkBenchRow {
    pub tether_elements: usize,
    pub leash_elements: usize,
    pub states: usize,
    /// The case's lengths are the passive ones (solved when the model is built).
    pub passive: bool,
    pub f_eval_us: f64,
    /// The model from the case (the passive lengths' solve, when passive) [ms].
    pub model_ms: f64,
    /// Trim from scratch, lengths given [ms].
    pub trim_ms: f64,
    /// The state matrix as an analysis builds it (h and h/2) [ms].
    pub state_matrix_ms: f64,
    /// One coloured matrix at one step [ms].
    pub matrix_coloured_ms: f64,
    pub blocks: Vec<BlockTiming>,
    /// A whole analysis with the model built [ms], and its CPU time [ms].
    pub analysis_ms: f64,
    pub analysis_cpu_ms: f64,
    /// The sweep of [`network_speeds`] with its report files rendered [s] (median), and
    /// the part of it that renders the files (when run: n_t up to `sweep_up_to`).
    pub sweep_s: Option<f64>,
    pub sweep_reports_s: Option<f64>,
    /// The CPU time of that median sweep, all threads [s].
    pub sweep_cpu_s: Option<f64>,
}

/// The CPU time this process has used so far, all threads [s] (`CLOCK_PROCESS_CPUTIME_ID`).
pub fn cpu_seconds() -> f64 {
    let mut t = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: `t` is a valid timespec the call writes; the clock id is a constant.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut t) };
    if rc == 0 {
        t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9
    } else {
        f64::NAN
    }
}

/// The timings of `case` (a network case) at each ground-tether count of `elements`, with
/// the sweep for counts up to `sweep_up_to`.
pub fn bench_network(case: &Case, elements: &[usize], sweep_up_to: usize) -> Result<Vec<NetworkBenchRow>, BenchError> {
    let u = NETWORK_WIND;
    let mut rows = vec![];
    for &n in elements {
        let failed = |source: AnalysisError| BenchError::Analysis {
            elements: n,
            wind_speed: u,
            source,
        };
        let mut c = case.clone();
        let net = c.network.as_mut().expect("a network case");
        net.tether_elements = n;
        let passive = matches!(net.tether_lengths, TetherLengths::Keyword(_));
        let leash_elements = net.leash.elements;
        let system = |source| BenchError::System {
            elements: n,
            source: Box::new(source),
        };
        let t0 = Instant::now();
        let model = model_of(&c).map_err(system)?;
        let model_ms = ms(t0);
        let layout = model.layout();
        let t0 = Instant::now();
        let t = trim(&model, u, &c.settings.trim).map_err(|e| failed(e.into()))?;
        let trim_ms = ms(t0);
        if !t.converged() {
            return Err(failed(AnalysisError::NoTrim { trim: Box::new(t) }));
        }
        let summary = TrimSummary::of(&model, &t);
        let damping = ElementDamping::at_trim_of_lines(model.lines(), model.gravity, &summary.element_tensions);
        let mut xdot = vec![0.0; layout.len()];
        let mut buffer = Loads::default();
        let f_eval = timed(0.2, || {
            state_derivative_into(&model, &damping, u, &t.state, &mut xdot, &mut buffer);
        });
        let sm_time = timed(0.2, || {
            let _ = state_matrix(&model, &damping, &t, &c.settings.linearize);
        });
        let h = steps(layout, &c.settings.linearize, 1.0);
        let coloured = timed(0.2, || {
            let _ = jacobian_coloured(&model, &damping, u, &t.state, &h);
        });
        let sm = state_matrix(&model, &damping, &t, &c.settings.linearize).map_err(|e| failed(e.into()))?;
        let (split, _, _) = split_at(&model, &t.state, u, &sm.a, model.frozen_rotation());
        let blocks = split
            .iter()
            .map(|b| BlockTiming {
                kind: b.kind,
                states: b.matrix.nrows(),
                eigen_ms: 1e3
                    * timed(0.2, || {
                        let _ = eigen_decomposition(&b.matrix);
                    }),
                eigenvalues_ms: 1e3
                    * timed(0.2, || {
                        let _ = eigenvalues(&b.matrix);
                    }),
            })
            .collect();
        // The median of ANALYSIS_RUNS (by wall time, with that run's CPU time).
        let mut analyses = Vec::with_capacity(ANALYSIS_RUNS);
        for _ in 0..ANALYSIS_RUNS {
            let (t0, cpu0) = (Instant::now(), cpu_seconds());
            analyze(&model, u, &c.settings).map_err(failed)?;
            analyses.push((ms(t0), (cpu_seconds() - cpu0) * 1e3));
        }
        analyses.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        let (analysis_ms, analysis_cpu_ms) = analyses[ANALYSIS_RUNS / 2];
        // The median of three runs: this shared machine's noise is ±30 % on one.
        let speeds = network_speeds();
        let timings = (n <= sweep_up_to).then(|| {
            let mut runs: Vec<(f64, f64, f64)> = (0..SWEEP_RUNS)
                .map(|_| {
                    let (t0, cpu0) = (Instant::now(), cpu_seconds());
                    let sweep = run_sweep(&model, &speeds, &c.settings);
                    let t1 = Instant::now();
                    let report = SweepReport::new(&c, &sweep);
                    let _ = sweep_files(&report, false);
                    let cpu = cpu_seconds() - cpu0;
                    (t0.elapsed().as_secs_f64(), t1.elapsed().as_secs_f64(), cpu)
                })
                .collect();
            runs.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
            runs[SWEEP_RUNS / 2]
        });
        let (sweep_s, sweep_reports_s, sweep_cpu_s) =
            (timings.map(|t| t.0), timings.map(|t| t.1), timings.map(|t| t.2));
        rows.push(NetworkBenchRow {
            tether_elements: n,
            leash_elements,
            states: layout.len(),
            passive,
            f_eval_us: f_eval * 1e6,
            model_ms,
            trim_ms,
            state_matrix_ms: sm_time * 1e3,
            matrix_coloured_ms: coloured * 1e3,
            blocks,
            analysis_ms,
            analysis_cpu_ms,
            sweep_s,
            sweep_reports_s,
            sweep_cpu_s,
        });
    }
    Ok(rows)
}
