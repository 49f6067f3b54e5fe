//! Margins against wind speed and latency (RESPONSE.md section 8, "margins against τ_L over
//! 0–0.3 s, for each gain set"; issue 15): a grid of (τ_L, U) points, each a full
//! [`margins`] run of the case with `control.latency` = τ_L [s] (applied and validated as a
//! `--set` is: a refused latency is bad input, before any work) at the wind speed U [m/s].
//!
//! Contract:
//! - the points are in grid order, τ_L outer, U inner (each latency's points contiguous),
//!   computed in parallel (rayon) and collected in that order: the series is the same for
//!   any number of threads;
//! - a failed point (no model for the latency, no trim, an analysis that fails) is an
//!   outcome, not an error: it is recorded with its reason (`margins` null) and the run
//!   goes on;
//! - an unstable nominal loop is a point with margins (its failing modes, no κ_up, κ_low
//!   nor delay margin): [`SeriesPoint::kappa_upper`] and the others are then `None`.

use rayon::prelude::*;
use serde::Serialize;

use super::{margins, Failing, Margins};
use crate::model::{parse_case, Case, CaseError, Model};

/// One (τ_L, U) point: its margins, or why there are none.
#[derive(Debug, Clone, Serialize)]
pub struct SeriesPoint {
    /// U [m/s].
    pub wind_speed: f64,
    /// τ_L [s].
    pub latency: f64,
    /// The full margins report (null when the point failed).
    pub margins: Option<Margins>,
    /// Why the point failed (null when it has margins).
    pub reason: Option<String>,
}

/// The verdict of a point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PointStatus {
    Stable,
    Unstable,
    Failed,
}

impl PointStatus {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Stable => "stable",
            Self::Unstable => "unstable",
            Self::Failed => "failed",
        }
    }
}

impl SeriesPoint {
    pub fn status(&self) -> PointStatus {
        match &self.margins {
            None => PointStatus::Failed,
            Some(m) if m.nominal.stable => PointStatus::Stable,
            Some(_) => PointStatus::Unstable,
        }
    }

    /// The margins of a stable nominal loop (None otherwise).
    fn stable(&self) -> Option<&Margins> {
        self.margins.as_ref().filter(|m| m.nominal.stable)
    }

    /// κ_up [-] of all gains (None: failed, unstable nominal, or none up to the cap).
    pub fn kappa_upper(&self) -> Option<f64> {
        self.stable()?.gain_margin.upper.as_ref().map(|m| m.value)
    }

    /// κ_low [-] of all gains (None: failed, unstable nominal, or none down to the floor).
    pub fn kappa_lower(&self) -> Option<f64> {
        self.stable()?.gain_margin.lower.as_ref().map(|m| m.value)
    }

    /// The delay margin, the largest stable total latency τ_L [s] (None: failed, unstable
    /// nominal, no delay model, or none up to the cap).
    pub fn delay_margin(&self) -> Option<f64> {
        self.stable()?.delay_margin.as_ref().map(|m| m.value)
    }

    /// The crossing mode: κ_up's (else κ_low's) for a stable nominal loop, the most
    /// unstable failing mode of an unstable one.
    pub fn crossing(&self) -> Option<&Failing> {
        let m = self.margins.as_ref()?;
        if m.nominal.stable {
            let g = &m.gain_margin;
            g.upper
                .as_ref()
                .and_then(|u| u.mode.as_ref())
                .or_else(|| g.lower.as_ref().and_then(|l| l.mode.as_ref()))
        } else {
            m.nominal.failing.first()
        }
    }
}

/// The series: the grid's axes and its points (τ_L outer, U inner).
#[derive(Debug, Clone, Serialize)]
pub struct MarginSeries {
    /// U [m/s], in the given order.
    pub wind_speeds: Vec<f64>,
    /// τ_L [s], in the given order.
    pub latencies: Vec<f64>,
    pub points: Vec<SeriesPoint>,
}

/// The case with `control.latency` = `latency` [s], validated as a `--set` is.
pub fn latency_case(case: &Case, latency: f64) -> Result<Case, CaseError> {
    let text = serde_json::to_string(case).expect("a case serializes");
    parse_case(&text, &case.name, &[format!("control.latency={latency}")])
}

/// The margins at every (τ_L, U) of the grid (see the module doc); `progress` is called
/// once per finished point. Err only for a latency the case refuses (bad input).
pub fn margin_series(
    case: &Case,
    speeds: &[f64],
    latencies: &[f64],
    progress: &(dyn Fn() + Sync),
) -> Result<MarginSeries, CaseError> {
    let cases: Vec<Case> = latencies
        .iter()
        .map(|&t| latency_case(case, t))
        .collect::<Result<_, _>>()?;
    let models: Vec<Result<Model, String>> = cases
        .par_iter()
        .map(|c| crate::trim::system::model_of(c).map_err(|e| e.to_string()))
        .collect();
    let grid: Vec<(usize, f64)> = (0..latencies.len())
        .flat_map(|k| speeds.iter().map(move |&u| (k, u)))
        .collect();
    let points = grid
        .par_iter()
        .map(|&(k, u)| {
            let outcome = match &models[k] {
                Ok(model) => margins(model, u, &cases[k].settings).map_err(|e| e.to_string()),
                Err(why) => Err(why.clone()),
            };
            progress();
            let (margins, reason) = match outcome {
                Ok(m) => (Some(m), None),
                Err(why) => (None, Some(why)),
            };
            SeriesPoint {
                wind_speed: u,
                latency: latencies[k],
                margins,
                reason,
            }
        })
        .collect();
    Ok(MarginSeries {
        wind_speeds: speeds.to_vec(),
        latencies: latencies.to_vec(),
        points,
    })
}
