//! The files of a `simulate` run: `report.json` (settings, step, agreement, validity),
//! `response.csv` and `response.svg`.
//!
//! `response.csv`: header `t [s]`, then for each aerostat variable `V` of x, y, z [m]
//! (inertial frame, anchor at the origin, z up) and phi, theta, psi [rad] (Z-Y-X Euler
//! angles) the two columns `V_linear [unit]` and `V_nonlinear [unit]`: the deviation from
//! the trim, one row per output time.
//!
//! `report.json` format: `{ "tool", "provenance", "title", "case", "wind_speed", "perturbation": {x, y, z, phi,
//! theta, psi}, "duration", "output_interval", "step", "fastest_eigenvalue",
//! "integrator", "agreement": {x: nrms | null, …}, "validity_warnings": [] }` — the
//! agreement is the RMS of (nonlinear − linear) over the RMS of the linear response.

use serde::Serialize;

use super::folder::Files;
use super::json::ToolInfo;
use super::plot::response::{draw, ResponsePanel};
use super::ReportError;
use crate::model::{Case, Provenance};
use crate::simulate::{Perturbation, Simulation, VARIABLES};

#[derive(Serialize)]
struct SimulationReport<'a> {
    tool: ToolInfo,
    provenance: &'a Provenance,
    title: String,
    case: &'a Case,
    wind_speed: f64,
    perturbation: Perturbation,
    duration: f64,
    output_interval: f64,
    step: f64,
    fastest_eigenvalue: f64,
    integrator: &'static str,
    agreement: serde_json::Map<String, serde_json::Value>,
    validity_warnings: &'a [crate::trim::ValidityWarning],
}

pub const INTEGRATOR: &str = "fixed-step RK4, h = Δt_out / ceil(Δt_out·|λ|max) (h|λ|max ≤ 1); linear: exp(A Δt_out)";

/// The unit of each of [`VARIABLES`].
pub const UNITS: [&str; 6] = ["m", "m", "m", "rad", "rad", "rad"];

pub fn simulation_files(case: &Case, provenance: &Provenance, s: &Simulation) -> Result<Files, ReportError> {
    let agreement = VARIABLES
        .iter()
        .zip(s.agreement)
        .map(|(v, a)| {
            (
                v.to_string(),
                a.map(serde_json::Value::from).unwrap_or(serde_json::Value::Null),
            )
        })
        .collect();
    let report = SimulationReport {
        tool: ToolInfo::current(),
        provenance,
        title: provenance.title(&case.name),
        case,
        wind_speed: s.wind_speed,
        perturbation: s.perturbation,
        duration: s.duration,
        output_interval: s.output_interval,
        step: s.step,
        fastest_eigenvalue: s.fastest_eigenvalue,
        integrator: INTEGRATOR,
        agreement,
        validity_warnings: &s.validity_warnings,
    };
    let mut csv = String::from("t [s]");
    for (v, unit) in VARIABLES.iter().zip(UNITS) {
        csv.push_str(&format!(",{v}_linear [{unit}],{v}_nonlinear [{unit}]"));
    }
    csv.push('\n');
    for (k, t) in s.times.iter().enumerate() {
        csv.push_str(&format!("{t}"));
        for v in 0..6 {
            csv.push_str(&format!(",{},{}", s.linear[k][v], s.nonlinear[k][v]));
        }
        csv.push('\n');
    }
    let units = UNITS;
    let labels = ["x", "y", "z", "φ", "θ", "ψ"];
    let panels: Vec<ResponsePanel> = (0..6)
        .map(|v| ResponsePanel {
            label: labels[v],
            unit: units[v],
            linear: s.linear.iter().map(|r| r[v]).collect(),
            nonlinear: s.nonlinear.iter().map(|r| r[v]).collect(),
        })
        .collect();
    let title = format!(
        "{}: response at U = {} m/s, linear (solid) and nonlinear (dashed)",
        provenance.title(&case.name),
        s.wind_speed
    );
    let svg = draw(&title, &s.times, &panels).map_err(|message| ReportError::Plot {
        plot: "response.svg".into(),
        message,
    })?;
    Ok(vec![
        (
            "report.json".into(),
            serde_json::to_string_pretty(&report).expect("serializes").into_bytes(),
        ),
        ("response.csv".into(), csv.into_bytes()),
        ("response.svg".into(), svg.into_bytes()),
    ])
}
