//! Design scans: one or two case parameters (any dotted path) against wind speed. Each
//! design point is a full sweep (trims by continuation, tracking, instability ranges
//! bisected to 0.01 m/s); the scan keeps, per point and speed, the smallest damping ratio
//! over the resolved modes and each named mode's ζ, and picks the design that maximizes
//! the worst-case damping over the wind range. Points run in parallel (rayon) and the
//! results are collected in grid order, so they are identical for any number of jobs.

use rayon::prelude::*;
use serde::Serialize;

use crate::model::{parse_case, Case, CaseError, Model};
use crate::report::sweep_json::{RangeRecord, SweepReport};
use crate::sweep::run_sweep;

/// One scanned parameter: a dotted case path and its values.
#[derive(Debug, Clone, Serialize)]
pub struct ScanParameter {
    pub path: String,
    pub values: Vec<f64>,
}

/// One design point's results.
#[derive(Debug, Clone, Serialize)]
pub struct ScanPoint {
    /// The parameter values, in parameter order.
    pub design: Vec<f64>,
    /// Smallest ζ over the resolved, non-neutral modes at each wind speed (None: no trim).
    pub min_zeta: Vec<Option<f64>>,
    /// The mode holding that minimum at each speed.
    pub least_damped: Vec<Option<String>>,
    pub instability_ranges: Vec<RangeRecord>,
    /// Smallest `min_zeta` over the speeds above zero (None when a speed failed).
    pub worst_zeta: Option<f64>,
    /// Speeds without a trim, with the reason.
    pub failures: Vec<(f64, String)>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Scan {
    pub parameters: Vec<ScanParameter>,
    pub wind_speeds: Vec<f64>,
    /// Row-major over the parameters (the last one fastest).
    pub points: Vec<ScanPoint>,
    /// Index of the design with the largest worst-case damping (None if none is complete).
    pub best: Option<usize>,
}

/// The case with the design values applied (validated like any `--set`).
pub fn design_case(case: &Case, parameters: &[ScanParameter], design: &[f64]) -> Result<Case, CaseError> {
    let text = serde_json::to_string(case).expect("a case serializes");
    let sets: Vec<String> = parameters
        .iter()
        .zip(design)
        .map(|(p, v)| format!("{}={v}", p.path))
        .collect();
    parse_case(&text, &case.name, &sets)
}

/// Every design of the grid, last parameter fastest.
pub fn grid(parameters: &[ScanParameter]) -> Vec<Vec<f64>> {
    parameters.iter().fold(vec![vec![]], |acc, p| {
        acc.iter()
            .flat_map(|d| p.values.iter().map(move |v| [d.clone(), vec![*v]].concat()))
            .collect()
    })
}

/// Run the scan; `progress` is called once per finished design point.
pub fn run_scan(
    case: &Case,
    parameters: &[ScanParameter],
    speeds: &[f64],
    progress: &(dyn Fn() + Sync),
) -> Result<Scan, CaseError> {
    let designs = grid(parameters);
    // Validate every design before any work (bad input is an error, not an outcome).
    let cases: Vec<Case> = designs
        .iter()
        .map(|d| design_case(case, parameters, d))
        .collect::<Result<_, _>>()?;
    let points: Vec<ScanPoint> = cases
        .par_iter()
        .zip(designs.par_iter())
        .map(|(c, design)| {
            let sweep = run_sweep(&Model::from_case(c), speeds, &c.settings);
            let report = SweepReport::new(c, &sweep);
            let mut min_zeta = vec![None; speeds.len()];
            let mut least = vec![None; speeds.len()];
            for l in &report.least_damped {
                if let Some(k) = speeds.iter().position(|u| *u == l.wind_speed) {
                    min_zeta[k] = Some(l.zeta);
                    least[k] = Some(format!("{} {}", l.block.as_str(), l.mode));
                }
            }
            let failures: Vec<(f64, String)> = report
                .points
                .iter()
                .filter(|p| p.status != "analyzed")
                .map(|p| (p.wind_speed, p.reason.clone().unwrap_or_default()))
                .collect();
            // Over the speeds above zero: at U = 0 nothing is damped aerodynamically.
            let worst_zeta = if failures.is_empty() {
                speeds
                    .iter()
                    .zip(&min_zeta)
                    .filter(|(u, _)| **u > 0.0)
                    .filter_map(|(_, z)| *z)
                    .min_by(f64::total_cmp)
            } else {
                None
            };
            progress();
            ScanPoint {
                design: design.clone(),
                min_zeta,
                least_damped: least,
                instability_ranges: report.instability_ranges,
                worst_zeta,
                failures,
            }
        })
        .collect();
    let best = points
        .iter()
        .enumerate()
        .filter_map(|(k, p)| p.worst_zeta.map(|z| (k, z)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(k, _)| k);
    Ok(Scan {
        parameters: parameters.to_vec(),
        wind_speeds: speeds.to_vec(),
        points,
        best,
    })
}
