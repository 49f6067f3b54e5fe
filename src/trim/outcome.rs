//! What a trim returns: an outcome with its status, residuals and iteration counts — a
//! failed trim is a result to report, not an error (the Clarabel `SolverStatus` idea).

use std::sync::Arc;

use serde::Serialize;

use super::conic::ConicStatus;
use super::newton::JacobianFactor;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TrimStatus {
    /// Static residual below the tolerance.
    Converged,
    /// No static equilibrium exists (message says why, with numbers).
    NoEquilibrium,
    /// The convex tether stage did not solve.
    ConvexStageFailed,
    /// Newton found no step that lowers the residual.
    LineSearchFailed,
    /// Newton hit a singular Jacobian or its iteration limit.
    NewtonStalled,
    /// The x-z plane equilibrium is not a 3-D one: the aerostat is not mirror-symmetric.
    NotSymmetric,
}

/// The convex first stage's record.
#[derive(Debug, Clone, Serialize)]
pub struct ConvexStageRecord {
    pub alternations: usize,
    pub qp_iterations: u32,
    pub qp_status: ConicStatus,
    /// Largest node move in the last alternation [m].
    pub last_change: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct Trim {
    /// Reference wind speed U [m/s].
    pub wind_speed: f64,
    pub status: TrimStatus,
    /// Why, when not converged.
    pub message: Option<String>,
    /// The full state at the trim (velocities zero); the best estimate when not converged.
    pub state: Vec<f64>,
    /// Full 3-D static residual ‖·‖∞, scaled (forces / net lift, moments / (net lift·|r₁|)).
    pub residual: f64,
    /// ‖f(X)‖∞ over all 6n + 6 state derivatives at the trim [m/s², rad/s²].
    pub state_residual: f64,
    /// ‖f(X)‖∞ over the lateral states only (zero by symmetry).
    pub lateral_residual: f64,
    /// Newton iterations (fresh Jacobians).
    pub newton_iterations: usize,
    /// Chord steps with a reused Jacobian factorization (`settings.trim.reuse_jacobian`).
    pub reused_jacobian_steps: usize,
    /// The last Newton factorization, for a neighbouring trim to reuse.
    #[serde(skip)]
    pub jacobian: Option<Arc<JacobianFactor>>,
    /// Present when the convex stage ran (not on a continuation from a previous trim).
    pub convex_stage: Option<ConvexStageRecord>,
}

impl Trim {
    pub fn converged(&self) -> bool {
        self.status == TrimStatus::Converged
    }
}
