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
//!   "payload": {                          network cases only (a body named `payload`)
//!     "position": [x, y, z],                           P at the trim, inertial, m
//!     "desired_position": [x, y, z],                   p_d on the focal hemisphere, m
//!     "focal_line": [x, y, z],                         n̂ = p_d/R, unit
//!     "offset": {                                      e = p − p_d (NETWORK.md §12.1), m
//!       "vector": [x, y, z], "in_plane": ‖(I − n̂n̂ᵀ)e‖, "out_of_plane": n̂ᵀe (+ away
//!       from the reflector), "azimuthal": ê_azᵀe, "zenithal": ê_zeᵀe, "norm": ‖e‖,
//!       "basis": "focal" (ê_az, ê_ze) | "wind" (θ_ze = 0: v̂ for ê_az, û for ê_ze) },
//!     "compliance": {                                  C = ∂p*/∂F (§12.3; analysis/compliance.rs)
//!       "inertial": [[C_xx, C_xy, C_xz], …] rows, m/N, inertial axes,
//!       "stiffness": K = C⁻¹ rows, N/m, "principal_values": C's symmetric part's
//!       eigenvalues ascending, m/N, "principal_axes": [unit vector per value],
//!       "singular_values": descending, m/N, "asymmetry": ‖C − Cᵀ‖_F/‖C‖_F,
//!       "null_directions", "smallest_singular_value", "null_motion" } | null,
//!     "compliance_problem": null | "why C is not defined here"
//!   },
//!   "lines": [{ "name", "top_tension", "bottom_tension", "max_tension", N;
//!               "safety_factor": break strength / max_tension, "max_strain",
//!               "lowest_z": height of the lowest point, ends included, m }],
//!                                         network cases only, one per line, bottom first
//!   "element_damping": [b_e …],                        N·s/m, fixed at the trim
//!   "state_matrix": { "size": 6n+6, "states": [names], "step_error": { "max_change", "relative" } },
//!   "coupling": { "longitudinal_from_lateral", "lateral_from_longitudinal", "matrix_max", "relative" },
//!   "blocks": [{ "name": "longitudinal" | "lateral" | "symmetric" | "antisymmetric" | "full",
//!                "states": [names], "eigenvalues": [[re, im] …],
//!                "least_damped": mode name | null, "stable": bool, "verdict" }],
//!                                         a list, in the analysis' block order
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

use crate::analysis::compliance::{Compliance, ComplianceError};
use crate::analysis::payload::{FocalError, PayloadState};
use crate::analysis::Analysis;
use crate::linearize::{Coupling, StepErrorEstimate};
use crate::model::{Case, Provenance};
use crate::modes::{reference::Reference, Mode};
use crate::settings::Settings;
use crate::trim::{outcome::ConvexStageRecord, summary::LineSummary, Trim, TrimStatus, TrimSummary};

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
    /// No mode unstable or undetermined; with `delay_model: sampled`, the sampled-data
    /// loop's verdict (`sampled_loop.stable`), not the continuous companion's modes'.
    pub stable: bool,
    /// The modes' verdict; with `delay_model: sampled`, `sampled_loop.verdict`.
    pub verdict: crate::modes::Verdict,
}

/// One entry of `blocks`: the block's name, then its report.
#[derive(Debug, Serialize)]
pub struct NamedBlock<'a> {
    pub name: &'static str,
    #[serde(flatten)]
    pub block: BlockReport<'a>,
}

/// C and what is derived from it, as written (rows of the matrices).
#[derive(Debug, Clone, Serialize)]
pub struct ComplianceReport {
    pub inertial: [[f64; 3]; 3],
    pub stiffness: [[f64; 3]; 3],
    pub principal_values: [f64; 3],
    pub principal_axes: [[f64; 3]; 3],
    pub singular_values: [f64; 3],
    pub asymmetry: f64,
    pub null_directions: usize,
    pub smallest_singular_value: f64,
    pub null_motion: f64,
}

fn rows(m: &nalgebra::Matrix3<f64>) -> [[f64; 3]; 3] {
    [0, 1, 2].map(|r| [0, 1, 2].map(|c| m[(r, c)]))
}

impl From<&Compliance> for ComplianceReport {
    fn from(c: &Compliance) -> Self {
        Self {
            inertial: rows(&c.inertial),
            stiffness: rows(&c.stiffness),
            principal_values: c.principal_values,
            principal_axes: [0, 1, 2].map(|k| [0, 1, 2].map(|r| c.principal_axes[(r, k)])),
            singular_values: c.singular_values,
            asymmetry: c.asymmetry,
            null_directions: c.null_directions,
            smallest_singular_value: c.smallest_singular_value,
            null_motion: c.null_motion,
        }
    }
}

/// The payload quantities of a network case (module doc, `payload`).
#[derive(Debug, Clone, Serialize)]
pub struct PayloadReport {
    pub position: [f64; 3],
    pub desired_position: [f64; 3],
    pub focal_line: [f64; 3],
    pub offset: FocalError,
    pub compliance: Option<ComplianceReport>,
    /// Why `compliance` is null (an outcome of the static solve, not an error of the run).
    pub compliance_problem: Option<String>,
}

impl PayloadReport {
    pub fn new(state: &PayloadState, compliance: Option<&Result<Compliance, ComplianceError>>) -> Self {
        let (compliance, compliance_problem) = match compliance {
            Some(Ok(c)) => (Some(c.into()), None),
            Some(Err(e)) => (None, Some(e.to_string())),
            None => (None, Some("the model has no payload body".into())),
        };
        Self {
            position: state.position,
            desired_position: state.desired_position,
            focal_line: state.focal_line,
            offset: state.offset,
            compliance,
            compliance_problem,
        }
    }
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
    /// Network cases only ([`AnalyzeReport::with_payload`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub payload: Option<PayloadReport>,
    /// Every line; written with `payload`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lines: Option<&'a [LineSummary]>,
    pub element_damping: &'a [f64],
    pub state_matrix: MatrixReport<'a>,
    pub coupling: Coupling,
    /// In the analysis' block order.
    pub blocks: Vec<NamedBlock<'a>>,
    pub modes: Vec<&'a Mode>,
    /// No mode unstable or undetermined; with `delay_model: sampled`, the sampled-data
    /// loop's verdict (`sampled_loop.stable`), not the continuous companion's modes'.
    pub stable: bool,
    /// The modes' verdict; with `delay_model: sampled`, `sampled_loop.verdict`.
    pub verdict: crate::modes::Verdict,
    pub references: &'a [Reference],
    /// A controlled network case ([`AnalyzeReport::with_control`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub closed_loop: Option<ClosedLoopReport>,
    /// `delay_model: sampled` ([`AnalyzeReport::with_sampled`], [`crate::margins::sampled::SampledAnalysis`]):
    /// `period` T_s [s], `latency` τ_L [s], `shift` d, `modelled_latency` d·T_s [s],
    /// `effective_delay` (d + 1)·T_s [s], `nyquist` π/T_s [rad/s], `states` (the discrete
    /// entries' names), `modes` (per z with Im z ≥ 0, largest |z| first: `name`, `z`
    /// [re, im], `modulus`, `sigma` = ln|z|/T_s [1/s], `omega` = arg z/T_s [rad/s], `zeta`,
    /// `stability`, `group` and `group_share`, `companion` and `companion_distance` [1/s]),
    /// `spectral_radius`, `least_damped`, `verdict`, `stable`. Absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sampled_loop: Option<crate::margins::sampled::SampledAnalysis>,
}

/// The winch controller of a closed-loop analysis (RESPONSE.md sections 6–7).
#[derive(Debug, Serialize)]
pub struct ClosedLoopReport {
    /// "closed loop: k_p … k_i … k_d …, delay pade(2) τ = … s".
    pub header: String,
    pub kp: f64,
    pub ki: f64,
    pub kd: f64,
    /// `none`, `pade` or `sampled` (then `pade_order` and `delay` are the continuous
    /// companion's: order 2, τ = τ_L + T_s).
    pub delay_model: &'static str,
    pub pade_order: Option<usize>,
    /// τ = τ_L + T_s/2 [s] (Padé), else null.
    pub delay: Option<f64>,
    /// ΔL_j* = L_j* − L_j⁰ at the trim [m], per winch.
    pub payouts: Vec<f64>,
}

impl ClosedLoopReport {
    /// The report of `model`'s controller at the trim state `x`; None without one.
    pub fn of(model: &crate::model::Model, x: &[f64]) -> Option<Self> {
        let c = model.control()?;
        Some(Self {
            header: c.describe(),
            kp: c.gains.kp,
            ki: c.gains.ki,
            kd: c.gains.kd,
            delay_model: match (&c.delay, c.sampled) {
                (_, true) => "sampled",
                (Some(_), false) => "pade",
                (None, false) => "none",
            },
            pade_order: c.delay.as_ref().map(|p| p.order),
            delay: c.delay.as_ref().map(|p| p.delay),
            payouts: crate::trim::controlled::payouts(model, x).unwrap_or_default(),
        })
    }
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
            payload: None,
            lines: None,
            element_damping: &a.damping.0,
            state_matrix: MatrixReport {
                size: a.state_matrix.names.len(),
                states: &a.state_matrix.names,
                step_error: a.state_matrix.step_error,
            },
            coupling: a.coupling,
            blocks: a
                .blocks
                .iter()
                .map(|b| NamedBlock {
                    name: b.kind.as_str(),
                    block: block_report(b),
                })
                .collect(),
            modes: a.modes().collect(),
            stable: a.stable(),
            verdict: a.verdict(),
            references: &a.references,
            closed_loop: None,
            sampled_loop: None,
        }
    }

    /// The report with the sampled-data loop's analysis, whose verdict becomes the report's.
    pub fn with_sampled(mut self, sampled: crate::margins::sampled::SampledAnalysis) -> Self {
        self.stable = sampled.stable;
        self.verdict = sampled.verdict;
        self.sampled_loop = Some(sampled);
        self
    }

    /// The report with the winch controller of `model` (none: unchanged).
    pub fn with_control(mut self, model: &crate::model::Model, a: &Analysis) -> Self {
        self.closed_loop = ClosedLoopReport::of(model, &a.trim.state);
        self
    }

    /// The report with the payload quantities of a network case and its every line
    /// (`a`'s, as given to [`AnalyzeReport::recorded`]).
    pub fn with_payload(mut self, payload: PayloadReport, a: &'a Analysis) -> Self {
        self.payload = Some(payload);
        self.lines = Some(a.summary.lines.as_slice());
        self
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("report types serialize")
    }
}
