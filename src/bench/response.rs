//! `aerostab bench CASE --response`: the gust response's cost against the eigen-analysis of
//! the same point (issue 14's target: the covariance at one wind speed costs no more than 3×
//! the eigen-analysis), and the 0…20 m/s response sweep (target: under 0.2 s). At
//! [`RESPONSE_WIND`] (the case's default turbulence, Dryden, I_u = 0.08):
//!
//! - the eigen-analysis: eigenvalues and eigenvectors of every block of the analysis' split
//!   [ms] (what an analysis spends in faer);
//! - the response's parts: the augmented matrix A_a (coloured central differences), the
//!   outputs' rows C, the covariance (the modal route on the analysis' eigenvectors, with
//!   the output statistics), the matrix-sign route on the whole A_a for comparison, and
//!   the linear Monte Carlo of the maxima [ms];
//! - the covariance as a multiple of the eigen-analysis: the two are timed in alternation
//!   (eigen-analysis, covariance, eigen-analysis, …) so that both see the same load of the
//!   machine, and the multiple is the median of the [`RUNS`] paired ratios;
//! - the sweep 0…20 m/s with and without the response at every speed (Rice maxima, as
//!   `sweep --response` runs it) [s], and their difference.
//!
//! Each figure is the median of [`RUNS`] runs. Figures, not assertions: BENCHMARKS.md.

use std::time::Instant;

use serde::Serialize;

use super::BenchError;
use crate::analysis::analyze;
use crate::linearize::split::split_at;
use crate::model::Case;
use crate::modes::eigen::eigen_decomposition;
use crate::response::lyapunov::{sign_lyapunov, SignSettings};
use crate::response::{augmented, covariance, outputs, respond_with, Maxima};
use crate::sweep::responses::sweep_responses;
use crate::sweep::{default_speeds, run_sweep};
use crate::trim::system::model_of;

/// Runs per figure (the median is reported).
pub const RUNS: usize = 7;

/// The wind speed of the single-point timings [m/s].
pub const RESPONSE_WIND: f64 = 10.0;

#[derive(Debug, Clone, Serialize)]
pub struct ResponseBench {
    pub wind_speed: f64,
    pub states: usize,
    pub augmented_states: usize,
    pub eigen_ms: f64,
    pub augmented_matrix_ms: f64,
    pub output_rows_ms: f64,
    pub covariance_ms: f64,
    pub sign_route_ms: f64,
    pub maxima_ms: f64,
    pub covariance_over_eigen: f64,
    pub sweep_s: f64,
    pub sweep_with_response_s: f64,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn once_ms(f: impl FnOnce()) -> f64 {
    let t = Instant::now();
    f();
    t.elapsed().as_secs_f64() * 1e3
}

fn time_ms(mut f: impl FnMut()) -> f64 {
    median((0..RUNS).map(|_| once_ms(&mut f)).collect())
}

/// Time the response of `case` at `wind`.
pub fn bench_response(case: &Case, wind: f64) -> Result<ResponseBench, BenchError> {
    let system = |e: crate::trim::system::SystemError| BenchError::Setup(e.to_string());
    let failed = |e: String| BenchError::Setup(e);
    let model = model_of(case).map_err(system)?;
    let a = analyze(&model, wind, &case.settings).map_err(|e| failed(e.to_string()))?;
    let spec = case.turbulence.clone().unwrap_or_default();
    let (blocks, _, _) = split_at(&model, &a.trim.state, wind, &a.state_matrix.a, model.frozen_rotation());
    let r = respond_with(case, &model, &a, &spec, Maxima::RiceOnly).map_err(|e| failed(e.to_string()))?;
    let settings = &case.settings.linearize;
    let augment = || {
        augmented::augment(&model, &a.damping, wind, &a.trim.state, &r.stations, &spec, settings)
            .map_err(|e| failed(e.to_string()))
    };
    let aug = augment()?;
    let augmented_matrix_ms = time_ms(|| {
        let _ = augment();
    });
    let focal = crate::analysis::payload::focal_frame(case);
    let (list, _) = outputs::outputs(&aug.model, focal.as_ref());
    let output_rows_ms = time_ms(|| {
        let _ = outputs::linearize_outputs(&aug.model, &a.damping, wind, &list, &aug.state, settings);
    });
    let (_, c) = outputs::linearize_outputs(&aug.model, &a.damping, wind, &list, &aug.state, settings);
    let eigen = || {
        for b in &blocks {
            let _ = eigen_decomposition(&b.matrix);
        }
    };
    let covariance = || {
        if let Ok(s) = covariance::solve(&aug, &a) {
            let _ = covariance::output_statistics(&s, &aug, &c);
        }
    };
    let (mut eigen_runs, mut covariance_runs) = (vec![], vec![]);
    for _ in 0..RUNS {
        eigen_runs.push(once_ms(eigen));
        covariance_runs.push(once_ms(covariance));
    }
    let covariance_over_eigen = median(
        eigen_runs
            .iter()
            .zip(&covariance_runs)
            .map(|(e, c)| c / e.max(f64::MIN_POSITIVE))
            .collect(),
    );
    let (eigen_ms, covariance_ms) = (median(eigen_runs), median(covariance_runs));
    let q = &aug.noise * aug.noise.transpose();
    let sign_route_ms = time_ms(|| {
        let _ = sign_lyapunov(&aug.a, &q, &SignSettings::default());
    });
    let full_ms = time_ms(|| {
        let _ = respond_with(case, &model, &a, &spec, Maxima::MonteCarlo);
    });
    let quick_ms = time_ms(|| {
        let _ = respond_with(case, &model, &a, &spec, Maxima::RiceOnly);
    });
    let speeds = default_speeds();
    let sweep_s = time_ms(|| {
        let _ = run_sweep(&model, &speeds, &case.settings);
    }) / 1e3;
    let sweep_with_response_s = time_ms(|| {
        let s = run_sweep(&model, &speeds, &case.settings);
        let _ = sweep_responses(case, &model, &s, Maxima::RiceOnly);
    }) / 1e3;
    Ok(ResponseBench {
        wind_speed: wind,
        states: a.state_matrix.a.nrows(),
        augmented_states: aug.a.nrows(),
        eigen_ms,
        augmented_matrix_ms,
        output_rows_ms,
        covariance_ms,
        sign_route_ms,
        maxima_ms: (full_ms - quick_ms).max(0.0),
        covariance_over_eigen,
        sweep_s,
        sweep_with_response_s,
    })
}
