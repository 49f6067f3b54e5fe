//! The files of a `simulate` run: `report.json` (settings, step, agreement, validity),
//! `response.csv` and `response.svg`.
//!
//! `response.csv`: header `t [s]`, then for each recorded variable `V`
//! ([`crate::simulate::variables`]) the two columns `V_linear [unit]` and
//! `V_nonlinear [unit]`: the deviation from the trim, one row per output time. For the
//! single tether the variables are the aerostat's x, y, z [m] (inertial frame, anchor at
//! the origin, z up) and phi, theta, psi [rad] (Z-Y-X Euler angles); for a network every
//! body's `payload.x` … `aerostat.psi` (the angles for a streamlined aerostat only) and
//! every line's `tether1.top_tension` … `leash.top_tension` [N].
//!
//! `report.json` format: `{ "tool", "provenance", "title", "case", "wind_speed", "perturbation": {x, y, z, phi,
//! theta, psi}, "duration", "output_interval", "step", "fastest_eigenvalue",
//! "integrator", "agreement": {x: nrms | null, …}, "validity_warnings": [] }` — the
//! agreement is the RMS of (nonlinear − linear) over the RMS of the linear response, one
//! key per recorded variable.

use serde::Serialize;

use super::folder::Files;
use super::json::ToolInfo;
use super::plot::response::{draw, ResponsePanel};
use super::ReportError;
use crate::model::{Case, Provenance};
use crate::simulate::{Perturbation, Simulation};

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

pub fn simulation_files(case: &Case, provenance: &Provenance, s: &Simulation) -> Result<Files, ReportError> {
    let agreement = s
        .variables
        .iter()
        .zip(&s.agreement)
        .map(|(v, a)| {
            (
                v.name.clone(),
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
    for v in &s.variables {
        csv.push_str(&format!(
            ",{}_linear [{}],{}_nonlinear [{}]",
            v.name, v.unit, v.name, v.unit
        ));
    }
    csv.push('\n');
    for (k, t) in s.times.iter().enumerate() {
        csv.push_str(&format!("{t}"));
        for v in 0..s.variables.len() {
            csv.push_str(&format!(",{},{}", s.linear[k][v], s.nonlinear[k][v]));
        }
        csv.push('\n');
    }
    let panels: Vec<ResponsePanel> = (0..s.variables.len())
        .map(|v| ResponsePanel {
            label: &s.variables[v].label,
            unit: s.variables[v].unit,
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
