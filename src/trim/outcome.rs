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

impl TrimStatus {
    /// The status as reports spell it: its serde (snake_case) name, e.g. `no_equilibrium`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Converged => "converged",
            Self::NoEquilibrium => "no_equilibrium",
            Self::ConvexStageFailed => "convex_stage_failed",
            Self::LineSearchFailed => "line_search_failed",
            Self::NewtonStalled => "newton_stalled",
            Self::NotSymmetric => "not_symmetric",
        }
    }
}

impl Trim {
    pub fn converged(&self) -> bool {
        self.status == TrimStatus::Converged
    }
}

/// A trim's message is a few lines: at most this many characters ([`brief`]).
pub const MAX_MESSAGE_CHARS: usize = 1200;
/// At most this many distinct reasons are listed in one message ([`listing`]).
pub const MAX_LISTED: usize = 8;

/// The message cut to [`MAX_MESSAGE_CHARS`] (at a character boundary), saying how much was cut.
pub fn brief(message: String) -> String {
    let total = message.chars().count();
    if total <= MAX_MESSAGE_CHARS {
        return message;
    }
    let kept: String = message.chars().take(MAX_MESSAGE_CHARS).collect();
    format!("{kept}… ({} more characters cut)", total - MAX_MESSAGE_CHARS)
}

/// Items joined by ", " with repeats merged (`x (×3)`, in order of first appearance) and at
/// most [`MAX_LISTED`] distinct ones shown (`… and k more`); "none" when empty.
pub fn listing(items: impl IntoIterator<Item = String>) -> String {
    let mut distinct: Vec<(String, usize)> = vec![];
    for item in items {
        match distinct.iter_mut().find(|(s, _)| *s == item) {
            Some((_, n)) => *n += 1,
            None => distinct.push((item, 1)),
        }
    }
    if distinct.is_empty() {
        return "none".into();
    }
    let hidden = distinct.len().saturating_sub(MAX_LISTED);
    let mut shown: Vec<String> = distinct
        .into_iter()
        .take(MAX_LISTED)
        .map(|(s, n)| if n > 1 { format!("{s} (×{n})") } else { s })
        .collect();
    if hidden > 0 {
        shown.push(format!("… and {hidden} more"));
    }
    shown.join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_stay_short() {
        let same = std::iter::repeat_n("0.0° (stable, vertical force NaN N)".to_string(), 500);
        assert_eq!(listing(same), "0.0° (stable, vertical force NaN N) (×500)");
        let many = listing((0..100).map(|k| k.to_string()));
        assert_eq!(many, "0, 1, 2, 3, 4, 5, 6, 7, … and 92 more");
        assert_eq!(listing(std::iter::empty()), "none");
        let long = brief("é".repeat(5000));
        assert!(long.chars().count() < MAX_MESSAGE_CHARS + 40, "{}", long.len());
        assert!(long.ends_with("(3800 more characters cut)"));
        assert_eq!(brief("short".into()), "short");
    }

    #[test]
    fn status_text_is_the_serde_name() {
        use TrimStatus::*;
        for s in [
            Converged,
            NoEquilibrium,
            ConvexStageFailed,
            LineSearchFailed,
            NewtonStalled,
            NotSymmetric,
        ] {
            assert_eq!(serde_json::to_value(s).unwrap(), s.as_str(), "{s:?}");
        }
    }
}
