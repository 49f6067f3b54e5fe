//! `aerostab bench`: where the time goes, at several tether discretizations. Figures, not
//! assertions: the targets of issue 6 are read off this output (see BENCHMARKS.md).
//! A network case has its own timings ([`network`]).

pub mod error;
pub mod network;
pub mod response;

pub use error::BenchError;
pub use network::{bench_network, NetworkBenchRow};

use std::sync::Arc;
use std::time::Instant;

use serde::Serialize;

use crate::analysis::{analyze, AnalysisError};
use crate::linearize::fd::{jacobian, jacobian_coloured, steps};
use crate::linearize::split::split;
use crate::model::loads::Loads;
use crate::model::{state_derivative_into, Case, ElementDamping, Model};
use crate::modes::eigen::{eigen_decomposition, eigenvalues};
use crate::report::sweep_files::sweep_files;
use crate::report::sweep_json::SweepReport;
use crate::sweep::{default_speeds, run_sweep};
use crate::trim::{trim, trim_from};

#[derive(Debug, Clone, Serialize)]
pub struct BenchRow {
    pub elements: usize,
    pub states: usize,
    /// One evaluation of f [µs].
    pub f_eval_us: f64,
    /// Trim from scratch [ms].
    pub trim_ms: f64,
    /// Trim by continuation from U − 1 m/s, reusing its Jacobian factorization, and with
    /// a fresh Jacobian every Newton iteration [ms].
    pub trim_continuation_ms: f64,
    pub trim_continuation_fresh_ms: f64,
    /// State matrix, one step size, plain and coloured [ms].
    pub matrix_plain_ms: f64,
    pub matrix_coloured_ms: f64,
    /// Coloured matrix time in units of f evaluations.
    pub matrix_coloured_in_f_evals: f64,
    /// Eigenpairs of the longitudinal and lateral blocks [ms].
    pub eigen_longitudinal_ms: f64,
    pub eigen_lateral_ms: f64,
    /// Eigenvalues only (no vectors) of the longitudinal and lateral blocks [ms].
    pub eigenvalues_longitudinal_ms: f64,
    pub eigenvalues_lateral_ms: f64,
    /// A whole analysis at one speed (trim, two matrices, eigen, classification) [ms].
    pub analysis_ms: f64,
    /// The 21-speed sweep 0…20 m/s with its report files rendered [s] (when run; the
    /// median of [`SWEEP_RUNS`] runs), and the part of it that renders the files.
    pub sweep_s: Option<f64>,
    pub sweep_reports_s: Option<f64>,
}

/// Sweeps are timed this many times; the median is reported.
pub const SWEEP_RUNS: usize = 3;

fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1e3
}

/// Time `f` over at least `min` seconds (and 3 runs); mean per run [s].
fn timed(min: f64, mut f: impl FnMut()) -> f64 {
    let start = Instant::now();
    let mut runs = 0;
    while runs < 3 || start.elapsed().as_secs_f64() < min {
        f();
        runs += 1;
    }
    start.elapsed().as_secs_f64() / runs as f64
}

pub fn bench(case: &Case, elements: &[usize], sweep_up_to: usize) -> Result<Vec<BenchRow>, BenchError> {
    let u = 10.0;
    let mut rows = vec![];
    for &n in elements {
        let failed = |wind_speed: f64| {
            move |source: AnalysisError| BenchError::Analysis {
                elements: n,
                wind_speed,
                source,
            }
        };
        let mut c = case.clone();
        if let Some(t) = c.tether.as_mut() {
            t.elements = n;
        }
        let model = Model::from_case(&c).map_err(|e| BenchError::Case {
            elements: n,
            source: Arc::new(e),
        })?;
        let layout = model.layout();
        let t0 = Instant::now();
        let t = trim(&model, u, &c.settings.trim).map_err(|e| failed(u)(e.into()))?;
        let trim_ms = ms(t0);
        if !t.converged() {
            return Err(failed(u)(AnalysisError::NoTrim { trim: Box::new(t) }));
        }
        let seed = trim(&model, u - 1.0, &c.settings.trim).map_err(|e| failed(u - 1.0)(e.into()))?;
        let continuation = |reuse: bool| {
            let mut s = c.settings.trim.clone();
            s.reuse_jacobian = reuse;
            timed(0.2, || {
                let _ = trim_from(&model, u, &s, &seed);
            })
        };
        let (trim_continuation, trim_continuation_fresh) = (continuation(true), continuation(false));
        let damping = ElementDamping::at_trim(model.tether(), model.gravity, &vec![3000.0; n]);
        let mut xdot = vec![0.0; layout.len()];
        let mut buffer = Loads::default();
        let f_eval = timed(0.2, || {
            state_derivative_into(&model, &damping, u, &t.state, &mut xdot, &mut buffer);
        });
        let h = steps(layout, &c.settings.linearize, 1.0);
        let plain = timed(0.2, || {
            let _ = jacobian(&model, &damping, u, &t.state, &h);
        });
        let coloured = timed(0.2, || {
            let _ = jacobian_coloured(&model, &damping, u, &t.state, &h);
        });
        let a = jacobian_coloured(&model, &damping, u, &t.state, &h);
        let (blocks, _) = split(layout, &a, false);
        let eig = |k: usize| {
            timed(0.2, || {
                let _ = eigen_decomposition(&blocks[k].matrix);
            })
        };
        let (eigen_longitudinal, eigen_lateral) = (eig(0), eig(1));
        let values = |k: usize| {
            timed(0.2, || {
                let _ = eigenvalues(&blocks[k].matrix);
            })
        };
        let (values_longitudinal, values_lateral) = (values(0), values(1));
        let t0 = Instant::now();
        analyze(&model, u, &c.settings).map_err(failed(u))?;
        let analysis_ms = ms(t0);
        // The median of three runs: this shared machine's noise is ±30 % on one.
        let timings = (n <= sweep_up_to).then(|| {
            let mut runs: Vec<(f64, f64)> = (0..SWEEP_RUNS)
                .map(|_| {
                    let t0 = Instant::now();
                    let sweep = run_sweep(&model, &default_speeds(), &c.settings);
                    let t1 = Instant::now();
                    let report = SweepReport::new(&c, &sweep);
                    let _ = sweep_files(&report, false);
                    (t0.elapsed().as_secs_f64(), t1.elapsed().as_secs_f64())
                })
                .collect();
            runs.sort_by(|a, b| a.0.total_cmp(&b.0));
            runs[SWEEP_RUNS / 2]
        });
        let (sweep_s, sweep_reports_s) = (timings.map(|t| t.0), timings.map(|t| t.1));
        rows.push(BenchRow {
            elements: n,
            states: layout.len(),
            f_eval_us: f_eval * 1e6,
            trim_ms,
            trim_continuation_ms: trim_continuation * 1e3,
            trim_continuation_fresh_ms: trim_continuation_fresh * 1e3,
            matrix_plain_ms: plain * 1e3,
            matrix_coloured_ms: coloured * 1e3,
            matrix_coloured_in_f_evals: coloured / f_eval,
            eigen_longitudinal_ms: eigen_longitudinal * 1e3,
            eigen_lateral_ms: eigen_lateral * 1e3,
            eigenvalues_longitudinal_ms: values_longitudinal * 1e3,
            eigenvalues_lateral_ms: values_lateral * 1e3,
            analysis_ms,
            sweep_s,
            sweep_reports_s,
        });
    }
    Ok(rows)
}
