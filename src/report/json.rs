//! The `analyze` JSON report. Format (all SI; angles in degrees only where named `_deg`;
//! eigenvalues as `[re, im]` in 1/s; `null` where a quantity is undefined, never NaN):
//!
//! ```text
//! {
//!   "tool": { "name": "aerostab", "version": "…" },
//!   "provenance": { "case_file": path | null, "case_fnv1a64": 16 hex digits | null,
//!                   "overrides": [{ "key", "value" } …] },            every --set, in order
//!   "title": "baseline" | "baseline (modified: aerostat.fins.area = 20)",
//!   "case": { …the case as run, after --set… },
//!   "settings": { …numerical settings used… },
//!   "wind_speed": U,                                   m/s
//!   "trim": {
//!     "status": "converged" | "no_equilibrium" | …, "message": null | "…",
//!     "residual": scaled static residual, "state_residual": ‖f(X*)‖∞,
//!     "lateral_residual": ‖f_lat(X*)‖∞, "newton_iterations": k,
//!     "reused_jacobian_steps": chord steps with a reused factorization,
//!     "convex_stage": { "alternations", "qp_iterations", "qp_status", "last_change" } | null,
//!     "pitch_deg", "aerostat_position": [x, y, z], "attachment_position": [x, y, z],
//!     "top_tension", "max_tension", "element_tensions": [anchor … top], "safety_factor",
//!     "blow_down_deg", "top_elevation_deg", "anchor_elevation_deg", "airspeed",
//!     "fins": [{ "name", "alpha_deg", "stalled" }], "validity_warnings": ["…"]
//!   },
//!   "element_damping": [b_e …],                        N·s/m, fixed at the trim
//!   "state_matrix": { "size": 6n+6, "states": [names], "step_error": { "max_change", "relative" } },
//!   "coupling": { "longitudinal_from_lateral", "lateral_from_longitudinal", "matrix_max", "relative" },
//!   "blocks": { "longitudinal" | "lateral" | "full": { "states": [names], "eigenvalues": [[re, im] …],
//!               "least_damped": mode name | null, "stable": bool } },
//!   "modes": [{ "block", "name", "eigenvalue": [re, im], "sigma", "omega_d", "omega_n",
//!               "zeta", "period_n", "period_d", "time_to_half", "time_to_double",
//!               "stability": "stable" | "neutral" | "unstable",
//!               "energy_shares": { "tether_axial", "tether_normal", "tether_lateral",
//!                 "aerostat_axial", "aerostat_normal", "aerostat_lateral", "roll", "pitch",
//!                 "yaw", "split_excess", "groups": [{ "group", "direction", "share" }]
//!                 (every line's and body's shares; only for a topology other than the
//!                 single tether) } (modes/energy.rs),
//!               "confidence", "harmonic", "fd_uncertainty": |λ(h/2) − λ(h)|,
//!               "condition": κ = 1/|wᴴv| | null (defective),
//!               "discretization_error": { "omega", "zeta": f | null } | null  expected
//!                 relative errors of a chain harmonic (modes/discretization.rs),
//!               "resolved": bool (that error ≤ settings.modes.max_discretization_error),
//!               "reference": {…} | null }],
//!   "stable": bool,
//!   "references": [{ "block", "mode", "point_mass", "lumped_chain", "heavy_spring",
//!                    "continuum", "formula" }]                           periods in s
//! }
//! ```

use serde::{Deserialize, Serialize};

use super::block_map::BlockMap;
use crate::analysis::Analysis;
use crate::linearize::{Coupling, StepErrorEstimate};
use crate::model::{Case, Provenance};
use crate::modes::{reference::Reference, Mode};
use crate::settings::Settings;
use crate::trim::{outcome::ConvexStageRecord, Trim, TrimStatus, TrimSummary};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ToolInfo {
    pub name: String,
    pub version: String,
}

impl ToolInfo {
    pub fn current() -> Self {
        Self {
            name: env!("CARGO_PKG_NAME").into(),
            version: env!("CARGO_PKG_VERSION").into(),
        }
    }
}

/// A trim's record and summary, flattened into one JSON object.
#[derive(Debug, Serialize)]
pub struct TrimReport<'a> {
    pub status: TrimStatus,
    pub message: Option<&'a str>,
    pub residual: f64,
    pub state_residual: f64,
    pub lateral_residual: f64,
    pub newton_iterations: usize,
    pub reused_jacobian_steps: usize,
    pub convex_stage: Option<&'a ConvexStageRecord>,
    #[serde(flatten)]
    pub summary: Option<&'a TrimSummary>,
}

impl<'a> TrimReport<'a> {
    pub fn new(trim: &'a Trim, summary: Option<&'a TrimSummary>) -> Self {
        Self {
            status: trim.status,
            message: trim.message.as_deref(),
            residual: trim.residual,
            state_residual: trim.state_residual,
            lateral_residual: trim.lateral_residual,
            newton_iterations: trim.newton_iterations,
            reused_jacobian_steps: trim.reused_jacobian_steps,
            convex_stage: trim.convex_stage.as_ref(),
            summary,
        }
    }
}

#[derive(Debug, Serialize)]
pub struct MatrixReport<'a> {
    pub size: usize,
    pub states: &'a [String],
    pub step_error: StepErrorEstimate,
}

#[derive(Debug, Serialize)]
pub struct BlockReport<'a> {
    pub states: &'a [String],
    pub eigenvalues: Vec<[f64; 2]>,
    pub least_damped: Option<&'a str>,
    /// No mode unstable or undetermined.
    pub stable: bool,
    pub verdict: crate::modes::Verdict,
}

#[derive(Debug, Serialize)]
pub struct AnalyzeReport<'a> {
    pub tool: ToolInfo,
    pub provenance: Provenance,
    pub title: String,
    pub case: &'a Case,
    pub settings: &'a Settings,
    pub wind_speed: f64,
    pub trim: TrimReport<'a>,
    pub element_damping: &'a [f64],
    pub state_matrix: MatrixReport<'a>,
    pub coupling: Coupling,
    /// Keyed by block name, in the analysis' block order.
    pub blocks: BlockMap<BlockReport<'a>>,
    pub modes: Vec<&'a Mode>,
    /// No mode unstable or undetermined.
    pub stable: bool,
    pub verdict: crate::modes::Verdict,
    pub references: &'a [Reference],
}

fn block_report(b: &crate::analysis::BlockAnalysis) -> BlockReport<'_> {
    BlockReport {
        states: &b.states,
        eigenvalues: b.eigenvalues.iter().map(|c| [c.re, c.im]).collect(),
        least_damped: b.least_damped().map(|m| m.name.as_str()),
        stable: b.verdict().is_stable(),
        verdict: b.verdict(),
    }
}

impl<'a> AnalyzeReport<'a> {
    /// The report of a case built in memory; a case read from a file:
    /// [`AnalyzeReport::recorded`].
    pub fn new(case: &'a Case, a: &'a Analysis) -> Self {
        Self::recorded(case, a, Provenance::in_memory())
    }

    /// The report of `case`, whose origin is `provenance`.
    pub fn recorded(case: &'a Case, a: &'a Analysis, provenance: Provenance) -> Self {
        Self {
            tool: ToolInfo::current(),
            title: provenance.title(&case.name),
            provenance,
            case,
            settings: &case.settings,
            wind_speed: a.wind_speed,
            trim: TrimReport::new(&a.trim, Some(&a.summary)),
            element_damping: &a.damping.0,
            state_matrix: MatrixReport {
                size: a.state_matrix.names.len(),
                states: &a.state_matrix.names,
                step_error: a.state_matrix.step_error,
            },
            coupling: a.coupling,
            blocks: BlockMap::of(&a.blocks, |b| b.kind, block_report),
            modes: a.modes().collect(),
            stable: a.stable(),
            verdict: a.verdict(),
            references: &a.references,
        }
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("report types serialize")
    }
}
