//! Numerical settings, with their defaults beside each field, and their rules.
//!
//! The rules (positive tolerances, iteration limits, finite-difference step ranges) live
//! in one place, [`Settings::problems`], which lists every rule broken, each with the
//! setting's dotted path in a case file (`settings.trim.residual_tolerance`). Two entries
//! run it: case validation (`model::validate`, when a case is read or parsed by
//! `model::load_case`/`model::parse_case`, which also apply `--set`, or handed to
//! `model::Model::from_case`), so a case from those is valid, settings included; and
//! [`Settings::validated`], for a library caller that builds or edits a `Settings` value
//! itself. The fields stay public (serde, `--set`, tests perturb them), so the stages that
//! take a `&Settings` (`trim`, `analysis::analyze`, `sweep::run_sweep`) trust it: a value
//! that came from neither entry is the caller's to validate.
//!
//! They live in a case file's optional `settings` section, can be changed with
//! `--set settings.trim.residual_tolerance=1e-11`, and are written into every report so
//! that a run can be reproduced exactly.

use std::fmt;

use serde::{Deserialize, Serialize};

use crate::format::fmt_num;

/// Iteration limits above this are typos.
pub const MAX_ITERATIONS: usize = 1000;

/// Finite-difference steps for positions [m] and velocities [m/s] that give a usable
/// state matrix.
pub const FD_STEP_RANGE_TRANSLATION: (f64, f64) = (1e-8, 1e-2);
/// … for Euler angles [rad] and body rates [rad/s].
pub const FD_STEP_RANGE_ROTATION: (f64, f64) = (1e-9, 1e-3);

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

/// One rule a setting breaks: its dotted path in a case file (`settings.trim.…`) and the
/// rule in words (case validation reports it as a `model::Problem` of the same field and
/// rule).
#[derive(Debug, Clone, PartialEq)]
pub struct SettingProblem {
    pub field: String,
    pub rule: String,
}

impl fmt::Display for SettingProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.rule)
    }
}

/// Settings that break at least one rule of [`Settings::problems`]; all of them listed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("settings: {} problem(s):\n{}", problems.len(), problems.iter().map(|p| format!("  - {p}")).collect::<Vec<_>>().join("\n"))]
pub struct SettingsError {
    pub problems: Vec<SettingProblem>,
}

/// A problem a [`Rules`] collects: a field and the rule it breaks.
pub trait FieldProblem {
    fn of(field: String, rule: String) -> Self;
}

impl FieldProblem for SettingProblem {
    fn of(field: String, rule: String) -> Self {
        Self { field, rule }
    }
}

/// Collects problems, field by field, with the common number rules: for
/// [`Settings::problems`] and for the case validation (`model::validate`), so a rule reads
/// the same wherever it is checked.
pub struct Rules<P> {
    pub problems: Vec<P>,
}

impl<P> Default for Rules<P> {
    fn default() -> Self {
        Self { problems: vec![] }
    }
}

impl<P: FieldProblem> Rules<P> {
    pub fn new() -> Self {
        Self::default()
    }
    pub fn fail(&mut self, field: &str, rule: impl Into<String>) {
        self.problems.push(P::of(field.to_string(), rule.into()));
    }
    pub fn finite(&mut self, field: &str, value: f64) -> bool {
        if !value.is_finite() {
            self.fail(field, format!("must be a finite number, got {}", fmt_num(value)));
            return false;
        }
        true
    }
    pub fn positive(&mut self, field: &str, value: f64) {
        if self.finite(field, value) && value <= 0.0 {
            self.fail(field, format!("must be > 0, got {}", fmt_num(value)));
        }
    }
    pub fn non_negative(&mut self, field: &str, value: f64) {
        if self.finite(field, value) && value < 0.0 {
            self.fail(field, format!("must be >= 0, got {}", fmt_num(value)));
        }
    }
}

impl Settings {
    /// Every rule these settings break, in a fixed order; empty when they are valid. The
    /// one home of the settings rules: case validation lists these among a case's problems.
    pub fn problems(&self) -> Vec<SettingProblem> {
        let mut c: Rules<SettingProblem> = Rules::new();
        let s = self;
        // Upper bounds: a scaled residual of 1e-3 is no equilibrium, a node moving 1 m is no
        // converged alternation, and more than 1000 iterations is a typo, not a solver setting.
        for (field, value, hi) in [
            ("settings.trim.residual_tolerance", s.trim.residual_tolerance, 1e-3),
            ("settings.trim.alternation_tolerance", s.trim.alternation_tolerance, 1.0),
            (
                "settings.linearize.max_trim_residual",
                s.linearize.max_trim_residual,
                1e-3,
            ),
            ("settings.modes.neutral_rate", s.modes.neutral_rate, 1e-2),
            (
                "settings.modes.max_neutral_uncertainty",
                s.modes.max_neutral_uncertainty,
                1e-2,
            ),
        ] {
            if c.finite(field, value) && value > hi {
                c.fail(
                    field,
                    format!("must be at most {}, got {}", fmt_num(hi), fmt_num(value)),
                );
            }
        }
        c.positive("settings.trim.residual_tolerance", s.trim.residual_tolerance);
        for (field, value) in [
            ("settings.trim.max_newton_iterations", s.trim.max_newton_iterations),
            ("settings.trim.max_alternations", s.trim.max_alternations),
        ] {
            if value == 0 {
                c.fail(field, "must be at least 1");
            } else if value > MAX_ITERATIONS {
                c.fail(field, format!("must be at most {MAX_ITERATIONS}, got {value}"));
            }
        }
        c.positive("settings.trim.alternation_tolerance", s.trim.alternation_tolerance);
        // Central differences lose ε|f|/h to round-off and h²|f'''| to truncation: outside
        // these ranges one of the two swamps the state matrix (1e-16 rad gives σ = +0.008 1/s
        // at U = 1 m/s where the true value is −0.0009).
        for (field, value, (lo, hi)) in [
            (
                "settings.linearize.step_position",
                s.linearize.step_position,
                FD_STEP_RANGE_TRANSLATION,
            ),
            (
                "settings.linearize.step_velocity",
                s.linearize.step_velocity,
                FD_STEP_RANGE_TRANSLATION,
            ),
            (
                "settings.linearize.step_angle",
                s.linearize.step_angle,
                FD_STEP_RANGE_ROTATION,
            ),
            (
                "settings.linearize.step_rate",
                s.linearize.step_rate,
                FD_STEP_RANGE_ROTATION,
            ),
        ] {
            if c.finite(field, value) && !(lo..=hi).contains(&value) {
                c.fail(
                    field,
                    format!("must be in [{lo:e}, {hi:e}] (a usable central-difference step), got {value:e}"),
                );
            }
        }
        c.positive("settings.linearize.max_trim_residual", s.linearize.max_trim_residual);
        let d = s.modes.dominance;
        if c.finite("settings.modes.dominance", d) && !(d > 0.0 && d <= 1.0) {
            c.fail(
                "settings.modes.dominance",
                format!("must be in (0, 1], got {}", fmt_num(d)),
            );
        }
        let e = s.modes.max_discretization_error;
        if c.finite("settings.modes.max_discretization_error", e) && !(e > 0.0 && e <= 1.0) {
            c.fail(
                "settings.modes.max_discretization_error",
                format!("must be in (0, 1], got {}", fmt_num(e)),
            );
        }
        c.non_negative("settings.modes.neutral_rate", s.modes.neutral_rate);
        c.non_negative(
            "settings.modes.max_neutral_uncertainty",
            s.modes.max_neutral_uncertainty,
        );
        let r = s.report.zeta_resolution;
        if c.finite("settings.report.zeta_resolution", r) && !(0.0..=0.1).contains(&r) {
            c.fail(
                "settings.report.zeta_resolution",
                format!("must be in [0, 0.1], got {}", fmt_num(r)),
            );
        }
        c.positive("settings.tracking.frequency_scale", s.tracking.frequency_scale);
        for (field, v) in [
            ("settings.tracking.min_score", s.tracking.min_score),
            ("settings.tracking.low_mac", s.tracking.low_mac),
        ] {
            if c.finite(field, v) && !(0.0..=1.0).contains(&v) {
                c.fail(field, format!("must be in [0, 1], got {}", fmt_num(v)));
            }
        }
        c.problems
    }

    /// These settings when they break no rule of [`Self::problems`], else every problem:
    /// the validating constructor for a library caller that builds or edits settings
    /// itself (`Settings { .. }.validated()?`).
    pub fn validated(self) -> Result<Self, SettingsError> {
        let problems = self.problems();
        if problems.is_empty() {
            Ok(self)
        } else {
            Err(SettingsError { problems })
        }
    }
}
