//! Design scans: one or two case parameters (any dotted path) against wind speed. Each
//! design point is a full sweep (trims by continuation, tracking, instability ranges
//! bisected to 0.01 m/s); the scan keeps, per point and speed, the smallest damping ratio
//! over the resolved modes (an unresolved chain harmonic is never counted) and each named
//! mode's ζ, and picks the design that maximizes the worst ζ over the wind range (the same
//! speeds for every design: a design with a failed speed is not ranked; a design with an
//! unstable range — any mode, an unresolved one too, which the worst ζ does not count — is
//! ranked only when no design is stable over the whole range). Designs whose
//! worst ζ lie within `settings.report.zeta_resolution` of the largest are tied: then there
//! is no single best design, and the tie is reported ("tied within Δζ = 0.001: …").
//! Points run in parallel (rayon) and the results are collected in grid order, so they
//! are identical for any number of jobs.
//!
//! A parameter's values are numbers or words ([`ScanValue`]: `network.aerostat` =
//! `streamlined`, `sphere`); each is applied as a `--set` is, so a word is a JSON string.
//! Network cases scan as single-tether ones do: each design's model is built by
//! [`model_of`] (passive tether lengths per design), and the ranking is over the resolved
//! modes whatever their names (a sphere has no `aerostat.pitch`).
//!
//! With the response ([`run_scan_with`], `scan --response`): each design point also has,
//! at each speed, its gust response reduced to the payload error rms and the winch power
//! rms ([`response`]); the ranking stays the worst ζ's.

pub mod response;

use rayon::prelude::*;
use serde::Serialize;

use crate::model::{parse_case, Case, CaseError, Provenance};
use crate::ranking::rank;
use crate::sweep::{run_sweep, InstabilityRange};
use crate::trim::system::{model_of, SystemError};

/// One value of a scanned parameter: a number (in the case file's unit) or a word (a
/// string field's value, e.g. `sphere`). Serialized as the bare number or string.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum ScanValue {
    Number(f64),
    Text(String),
}

impl std::fmt::Display for ScanValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Number(v) => write!(f, "{v}"),
            Self::Text(t) => f.write_str(t),
        }
    }
}

impl PartialEq<f64> for ScanValue {
    fn eq(&self, other: &f64) -> bool {
        matches!(self, Self::Number(v) if v == other)
    }
}

/// One scanned parameter: a dotted case path and its values.
#[derive(Debug, Clone, Serialize)]
pub struct ScanParameter {
    pub path: String,
    pub values: Vec<ScanValue>,
}

impl ScanParameter {
    /// A parameter of numeric values.
    pub fn numbers(path: &str, values: &[f64]) -> Self {
        Self {
            path: path.to_string(),
            values: values.iter().copied().map(ScanValue::Number).collect(),
        }
    }

    /// True when every value is a number (a numeric axis); else the axis is categorical.
    pub fn is_numeric(&self) -> bool {
        self.values.iter().all(|v| matches!(v, ScanValue::Number(_)))
    }

    /// Where value `k` sits on a plot's axis: the number itself on a numeric axis, else its
    /// index (0, 1, …) in the list ([`Self::categories`] says which is which).
    pub fn position(&self, k: usize) -> f64 {
        match (&self.values[k], self.is_numeric()) {
            (ScanValue::Number(v), true) => *v,
            _ => k as f64,
        }
    }

    /// Every value's axis position, in order.
    pub fn positions(&self) -> Vec<f64> {
        (0..self.values.len()).map(|k| self.position(k)).collect()
    }

    /// The axis position of `value` (one of the values).
    pub fn position_of(&self, value: &ScanValue) -> f64 {
        self.values
            .iter()
            .position(|v| v == value)
            .map_or(f64::NAN, |k| self.position(k))
    }

    /// A categorical axis' legend, "0 = streamlined, 1 = sphere" (None on a numeric axis).
    pub fn categories(&self) -> Option<String> {
        (!self.is_numeric()).then(|| {
            self.values
                .iter()
                .enumerate()
                .map(|(k, v)| format!("{k} = {v}"))
                .collect::<Vec<_>>()
                .join(", ")
        })
    }
}

/// One design point's results.
#[derive(Debug, Clone, Serialize)]
pub struct ScanPoint {
    /// The parameter values, in parameter order.
    pub design: Vec<ScanValue>,
    /// Smallest ζ over the resolved, non-neutral modes at each wind speed (None: no trim).
    pub min_zeta: Vec<Option<f64>>,
    /// The mode holding that minimum at each speed.
    pub least_damped: Vec<Option<String>>,
    pub instability_ranges: Vec<InstabilityRange>,
    /// Smallest `min_zeta` over the speeds above zero (None when a speed failed).
    pub worst_zeta: Option<f64>,
    /// Speeds without a trim, with the reason.
    pub failures: Vec<(f64, String)>,
    /// With the response: one per wind speed, in speed order ([`response`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub responses: Option<Vec<response::PointResponse>>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Scan {
    /// The scanned case's origin (file, hash, `--set`s); the design values are `parameters`.
    pub provenance: Provenance,
    /// The case name, with the `--set`s when there are any.
    pub title: String,
    /// Δζ: worst ζ closer than this to the largest are tied.
    pub zeta_resolution: f64,
    pub parameters: Vec<ScanParameter>,
    pub wind_speeds: Vec<f64>,
    /// Row-major over the parameters (the last one fastest).
    pub points: Vec<ScanPoint>,
    /// Index of the design with the largest worst ζ when no other is within Δζ of it
    /// (None if none is complete, or on a tie).
    pub best: Option<usize>,
    /// Every design whose worst ζ is within Δζ of the largest, best first (one entry when
    /// `best` is unique; several on a tie).
    pub best_tied: Vec<usize>,
}

/// The case with the design values applied (validated like any `--set`).
pub fn design_case(case: &Case, parameters: &[ScanParameter], design: &[ScanValue]) -> Result<Case, CaseError> {
    let text = serde_json::to_string(case).expect("a case serializes");
    let sets: Vec<String> = parameters
        .iter()
        .zip(design)
        .map(|(p, v)| format!("{}={v}", p.path))
        .collect();
    parse_case(&text, &case.name, &sets)
}

/// Every design of the grid, last parameter fastest.
pub fn grid(parameters: &[ScanParameter]) -> Vec<Vec<ScanValue>> {
    parameters.iter().fold(vec![vec![]], |acc, p| {
        acc.iter()
            .flat_map(|d| p.values.iter().map(move |v| [d.clone(), vec![v.clone()]].concat()))
            .collect()
    })
}

/// Run the scan; `progress` is called once per finished design point.
pub fn run_scan(
    case: &Case,
    provenance: Provenance,
    parameters: &[ScanParameter],
    speeds: &[f64],
    progress: &(dyn Fn() + Sync),
) -> Result<Scan, SystemError> {
    run_scan_with(case, provenance, parameters, speeds, false, progress)
}

/// [`run_scan`], with each design point's gust response at every speed when `with_response`.
pub fn run_scan_with(
    case: &Case,
    provenance: Provenance,
    parameters: &[ScanParameter],
    speeds: &[f64],
    with_response: bool,
    progress: &(dyn Fn() + Sync),
) -> Result<Scan, SystemError> {
    let designs = grid(parameters);
    // Validate every design before any work (bad input is an error, not an outcome).
    let cases: Vec<Case> = designs
        .iter()
        .map(|d| design_case(case, parameters, d))
        .collect::<Result<_, _>>()
        .map_err(|e| SystemError::Case(e.into()))?;
    let points: Vec<ScanPoint> = cases
        .par_iter()
        .zip(designs.par_iter())
        .map(|(c, design)| {
            let point = design_point(c, design, speeds, with_response);
            progress();
            point
        })
        .collect::<Result<_, _>>()?;
    let resolution = case.settings.report.zeta_resolution;
    // A design unstable somewhere in the range (any mode, resolved or not: the worst ζ
    // counts only resolved modes) is ranked only when no design is stable throughout.
    let any_stable = points
        .iter()
        .any(|p| p.worst_zeta.is_some() && p.instability_ranges.is_empty());
    let ranked: Vec<(String, f64)> = points
        .iter()
        .enumerate()
        .filter(|(_, p)| !any_stable || p.instability_ranges.is_empty())
        .filter_map(|(k, p)| p.worst_zeta.map(|z| (k.to_string(), z)))
        .collect();
    let best_tied: Vec<usize> = rank(&ranked, resolution)
        .top
        .iter()
        .map(|k| k.parse().expect("the labels are indices"))
        .collect();
    Ok(Scan {
        title: provenance.title(&case.name),
        provenance,
        zeta_resolution: resolution,
        parameters: parameters.to_vec(),
        wind_speeds: speeds.to_vec(),
        points,
        best: (best_tied.len() == 1).then(|| best_tied[0]),
        best_tied,
    })
}

/// One design's sweep. A network without passive tether lengths (its lift cannot hold it
/// at zero wind) is an outcome: every speed fails with the reason, the design is not ranked.
fn design_point(c: &Case, design: &[ScanValue], speeds: &[f64], with_response: bool) -> Result<ScanPoint, SystemError> {
    let model = match model_of(c) {
        Ok(model) => model,
        Err(e @ SystemError::Lengths { .. }) => {
            return Ok(ScanPoint {
                design: design.to_vec(),
                min_zeta: vec![None; speeds.len()],
                least_damped: vec![None; speeds.len()],
                instability_ranges: vec![],
                worst_zeta: None,
                failures: speeds.iter().map(|u| (*u, e.to_string())).collect(),
                responses: with_response.then(|| {
                    speeds
                        .iter()
                        .map(|&u| response::PointResponse {
                            wind_speed: u,
                            stable: None,
                            status: response::ResponseStatus::Failed,
                            reason: Some(e.to_string()),
                            payload: None,
                            winch_power: None,
                        })
                        .collect()
                }),
            })
        }
        Err(e) => return Err(e),
    };
    let sweep = run_sweep(&model, speeds, &c.settings);
    // Indexed by the point's position in the sweep, which is the speed's in `speeds`.
    let least = sweep.least_damped_per_point();
    let min_zeta: Vec<Option<f64>> = least.iter().map(|l| l.as_ref().map(|l| l.zeta)).collect();
    let least: Vec<Option<String>> = least
        .iter()
        .map(|l| l.as_ref().map(|l| format!("{} {}", l.block.as_str(), l.mode)))
        .collect();
    let failures: Vec<(f64, String)> = sweep
        .points
        .iter()
        .filter_map(|p| p.failure().map(|why| (p.wind_speed, why)))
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
    Ok(ScanPoint {
        design: design.to_vec(),
        min_zeta,
        least_damped: least,
        instability_ranges: sweep.unstable_ranges(),
        worst_zeta,
        failures,
        responses: with_response.then(|| response::point_responses(c, &model, &sweep)),
    })
}

impl Scan {
    /// A design's parameter values in words: `path = v, path2 = w`.
    pub fn design_text(&self, k: usize) -> String {
        self.parameters
            .iter()
            .zip(&self.points[k].design)
            .map(|(par, v)| format!("{} = {v}", par.path))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The best design in words, or the tie: "best design: p = -10 (worst ζ over U > 0:
    /// 0.0065, no unstable range)", "tied within Δζ = 0.001 (no single best design): p =
    /// -10, p = -9 (worst ζ over U > 0: 0.0125 … 0.0125)".
    pub fn best_summary(&self) -> String {
        let Some(&first) = self.best_tied.first() else {
            return "no design has a trim at every wind speed".into();
        };
        let on_edge = |k: usize| {
            self.parameters.iter().zip(&self.points[k].design).any(|(par, v)| {
                par.is_numeric() && par.values.len() > 1 && (*v == par.values[0] || Some(v) == par.values.last())
            })
        };
        let edge = if self.best_tied.iter().any(|&k| on_edge(k)) {
            "; it lies on the edge of the scanned range: widen the range to find the optimum"
        } else {
            ""
        };
        let zeta = |k: usize| self.points[k].worst_zeta.unwrap_or(f64::NAN);
        if self.best_tied.len() == 1 {
            return format!(
                "best design: {} (worst ζ over U > 0: {:.4}{}){edge}",
                self.design_text(first),
                zeta(first),
                if self.points[first].instability_ranges.is_empty() {
                    ", no unstable range"
                } else {
                    ", but unstable in part of the range"
                },
            );
        }
        let designs: Vec<String> = self.best_tied.iter().map(|&k| self.design_text(k)).collect();
        let (lo, hi) = self
            .best_tied
            .iter()
            .map(|&k| zeta(k))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), z| (lo.min(z), hi.max(z)));
        format!(
            "no single best design: tied within Δζ = {}: {} (worst ζ over U > 0: {lo:.4} … {hi:.4}){edge}",
            crate::format::fmt_num(self.zeta_resolution),
            designs.join("; "),
        )
    }
}
