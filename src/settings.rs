//! Numerical settings, with their defaults beside each field.
//!
//! This module only declares them (serde, defaults); it does not check them. The rules
//! (positive tolerances, iteration limits, ranges) are checked with the rest of the case
//! in `model::validate` when a case is read or parsed (`model::load_case`,
//! `model::parse_case`, which also apply `--set`): a case from those is valid, settings
//! included. A library caller that builds a `Settings` value itself gets no check.
//!
//! They live in a case file's optional `settings` section, can be changed with
//! `--set settings.trim.residual_tolerance=1e-11`, and are written into every report so
//! that a run can be reproduced exactly.

use serde::{Deserialize, Serialize};

/// All numerical settings of one run.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
#[serde(deny_unknown_fields)]
pub struct Settings {
    #[serde(default)]
    pub trim: TrimSettings,
    #[serde(default)]
    pub linearize: LinearizeSettings,
    #[serde(default)]
    pub modes: ModeSettings,
    #[serde(default)]
    pub tracking: TrackSettings,
    #[serde(default)]
    pub report: ReportSettings,
}

/// Trim solver (MODEL.md section 7).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct TrimSettings {
    /// Converged when every static residual, forces divided by the net lift and moments by
    /// net lift × attachment arm, is below this. Round-off is ~1e-12. Default 1e-10.
    pub residual_tolerance: f64,
    /// Newton iterations at most. Default 50.
    pub max_newton_iterations: usize,
    /// Newton reuses the last Jacobian factorization — its own previous one, or in a sweep
    /// the neighbouring speed's — while each such step cuts the residual at least 4×, and
    /// takes a fresh Jacobian otherwise; the reused steps polish the root to round-off, so
    /// the trim is the same to round-off and only the path is cheaper
    /// (`max_newton_iterations` counts fresh Jacobians). Default true.
    pub reuse_jacobian: bool,
    /// Convex-stage alternations (tether QP ↔ aerostat loads) at most. Default 30.
    pub max_alternations: usize,
    /// The alternation stops when no node moves more than this [m]. Default 1e-6.
    pub alternation_tolerance: f64,
}

impl Default for TrimSettings {
    fn default() -> Self {
        Self {
            residual_tolerance: 1e-10,
            max_newton_iterations: 50,
            reuse_jacobian: true,
            max_alternations: 30,
            alternation_tolerance: 1e-6,
        }
    }
}

/// Finite-difference state matrix (MODEL.md section 8).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct LinearizeSettings {
    /// Central-difference step for positions [m]. Default 1e-5.
    pub step_position: f64,
    /// Step for velocities [m/s]. Default 1e-5.
    pub step_velocity: f64,
    /// Step for Euler angles [rad]. Default 1e-6.
    pub step_angle: f64,
    /// Step for body rates [rad/s]. Default 1e-6.
    pub step_rate: f64,
    /// Refuse to linearize at a trim whose scaled residual exceeds this. Default 1e-7.
    pub max_trim_residual: f64,
    /// Perturb non-interacting columns together (the same matrix, bit for bit, with
    /// 2 × 30 evaluations of f instead of 2 × (6n + 6)). Default true.
    pub coloured: bool,
}

impl Default for LinearizeSettings {
    fn default() -> Self {
        Self {
            step_position: 1e-5,
            step_velocity: 1e-5,
            step_angle: 1e-6,
            step_rate: 1e-6,
            max_trim_residual: 1e-7,
            coloured: true,
        }
    }
}

/// Mode metrics and classification (MODEL.md sections 10–11).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct ModeSettings {
    /// A mode is named after a motion family (transverse swing, axial, roll, pitch, yaw)
    /// when that family holds at least this share of its kinetic energy; otherwise it is
    /// `mixed:<a>+<b>`. Default 0.5 (a majority).
    pub dominance: f64,
    /// A real part with |σ| below this [1/s] is neutral, not stable or unstable: doubling
    /// in more than ln2/1e-6 s ≈ 8 days. Default 1e-6.
    pub neutral_rate: f64,
    /// A real part within 10× its finite-difference uncertainty has an undecided sign: it
    /// is neutral while that band is at most this [1/s] (growth, if any, doubles in more
    /// than ln2/1e-4 s ≈ 1.9 h, far slower than any mode the reports rank), and
    /// `undetermined` otherwise — never stable or unstable (`modes/metrics.rs`).
    /// Default 1e-4.
    pub max_neutral_uncertainty: f64,
    /// A chain harmonic is resolved (ranked as least damped, reported without
    /// `(unresolved)`) when its expected relative discretization error of ω and ζ — from the
    /// chain's frequency ratio sin(kπ/2n)/(kπ/2n) and, for transverse harmonics, the drag
    /// lumping's damping factor (`modes/discretization.rs`) — is at most this. In (0, 1].
    /// Default 0.05: with `element_mean` drag at n = 10 only harmonic 1 is resolved
    /// (harmonic 2's ζ is 8 % low), with `node` drag harmonics 1–3.
    pub max_discretization_error: f64,
}

impl Default for ModeSettings {
    fn default() -> Self {
        Self {
            dominance: 0.5,
            neutral_rate: 1e-6,
            max_neutral_uncertainty: 1e-4,
            max_discretization_error: 0.05,
        }
    }
}

/// How reports rank configurations and designs (`compare`, `scan`).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct ReportSettings {
    /// Damping ratios that differ by less than this [-] are a tie: `compare` names no most
    /// or least damped configuration among them and `scan` no single best design ("tied
    /// within Δζ = 0.001: a, b, c"). Default 1e-3: the discretization error of ζ at the
    /// shipped cases' element count is of that size for the low modes the reports rank
    /// (`aerostab converge cases/baseline.json --wind 10`: ζ moves by 2e-4 (pendulum),
    /// 3e-4 (pitch) and 9e-4 (axial spring) from n = 10 to 20), and the finite-difference
    /// uncertainty of the eigenvalues (`fd_uncertainty`, ~1e-9 relative) is far below it;
    /// a smaller difference is not a property of the design. In [0, 0.1].
    pub zeta_resolution: f64,
}

impl Default for ReportSettings {
    fn default() -> Self {
        Self { zeta_resolution: 1e-3 }
    }
}

/// Mode tracker (`modes/track.rs`): the match score of modes at neighbouring speeds. It
/// lives here, below every stage, so that settings import nothing from the pipeline.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct TrackSettings {
    /// Frequency-closeness scale s of the match score. Default 1.0: a frequency that
    /// doubles between neighbouring speeds (an aerodynamic mode at low U, ω ∝ U) still
    /// scores half its MAC; the eigenvectors decide.
    pub frequency_scale: f64,
    /// A pair scoring below this is not the same mode. Default 0.1.
    pub min_score: f64,
    /// A match with MAC below this is flagged as low-confidence. Default 0.8.
    pub low_mac: f64,
}

impl Default for TrackSettings {
    fn default() -> Self {
        Self {
            frequency_scale: 1.0,
            min_score: 0.1,
            low_mac: 0.8,
        }
    }
}
