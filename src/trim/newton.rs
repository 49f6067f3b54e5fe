//! Damped Newton with a backtracking line search, for a square residual `r(u) = 0`.
//!
//! The Jacobian is taken by central differences (step `1e-6 · max(|u_i|, 1)`; the
//! residual is smooth away from slack elements and fin stall), the step solved by LU,
//! and the step length halved until `½‖r‖²` decreases by the Armijo fraction 1e-4.
//! The outcome is returned whatever happens; it is never an error.

use nalgebra::{DMatrix, DVector};

#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum NewtonStatus {
    Converged,
    /// The Jacobian was singular.
    SingularJacobian,
    /// No step length reduced the residual.
    LineSearchFailed,
    MaxIterations,
    /// The residual could not be evaluated (non-finite value).
    NonFinite,
}

#[derive(Debug, Clone)]
pub struct NewtonOutcome {
    pub status: NewtonStatus,
    pub u: Vec<f64>,
    /// ‖r‖∞ at `u`.
    pub residual: f64,
    pub iterations: usize,
}

fn max_abs(r: &[f64]) -> f64 {
    crate::numeric::max_abs(r.iter().copied())
}

fn finite(r: &[f64]) -> bool {
    r.iter().all(|v| v.is_finite())
}

/// Central-difference Jacobian of `residual` at `u`.
pub fn jacobian(residual: &dyn Fn(&[f64]) -> Vec<f64>, u: &[f64]) -> DMatrix<f64> {
    let m = u.len();
    let mut j = DMatrix::zeros(m, m);
    let mut up = u.to_vec();
    for c in 0..m {
        let h = 1e-6 * u[c].abs().max(1.0);
        up[c] = u[c] + h;
        let rp = residual(&up);
        up[c] = u[c] - h;
        let rm = residual(&up);
        up[c] = u[c];
        for row in 0..m {
            j[(row, c)] = (rp[row] - rm[row]) / (2.0 * h);
        }
    }
    j
}

/// Solve `residual(u) = 0` from `u0` to `‖r‖∞ ≤ tolerance`.
pub fn solve(
    residual: &dyn Fn(&[f64]) -> Vec<f64>,
    u0: Vec<f64>,
    tolerance: f64,
    max_iterations: usize,
) -> NewtonOutcome {
    let mut u = u0;
    let mut r = residual(&u);
    let outcome = |status, u: Vec<f64>, r: &[f64], iterations| NewtonOutcome {
        status,
        residual: max_abs(r),
        u,
        iterations,
    };
    if !finite(&r) {
        return outcome(NewtonStatus::NonFinite, u, &r, 0);
    }
    for iteration in 0..max_iterations {
        if max_abs(&r) <= tolerance {
            return outcome(NewtonStatus::Converged, u, &r, iteration);
        }
        let j = jacobian(residual, &u);
        let Some(step) = j.lu().solve(&-DVector::from_column_slice(&r)) else {
            return outcome(NewtonStatus::SingularJacobian, u, &r, iteration);
        };
        let merit = 0.5 * r.iter().map(|v| v * v).sum::<f64>();
        let mut length = 1.0;
        let mut accepted = None;
        for _ in 0..40 {
            let trial: Vec<f64> = u.iter().zip(step.iter()).map(|(a, d)| a + length * d).collect();
            let rt = residual(&trial);
            if finite(&rt) {
                let mt = 0.5 * rt.iter().map(|v| v * v).sum::<f64>();
                // Armijo with the Newton direction: directional derivative is −2·merit.
                if mt <= (1.0 - 2e-4 * length) * merit {
                    accepted = Some((trial, rt));
                    break;
                }
            }
            length *= 0.5;
        }
        match accepted {
            Some((trial, rt)) => {
                u = trial;
                r = rt;
            }
            None => return outcome(NewtonStatus::LineSearchFailed, u, &r, iteration + 1),
        }
    }
    let status = if max_abs(&r) <= tolerance {
        NewtonStatus::Converged
    } else {
        NewtonStatus::MaxIterations
    };
    outcome(status, u, &r, max_iterations)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_nonlinear_system() {
        // x² + y² = 4, x y = 1 near (1.9, 0.5).
        let r = |u: &[f64]| vec![u[0] * u[0] + u[1] * u[1] - 4.0, u[0] * u[1] - 1.0];
        let out = solve(&r, vec![2.0, 0.3], 1e-12, 30);
        assert_eq!(out.status, NewtonStatus::Converged);
        assert!(out.residual <= 1e-12);
    }

    #[test]
    fn reports_failure_without_a_root() {
        // x² + 1 = 0 has no real root: Newton must stall, not claim convergence.
        let r = |u: &[f64]| vec![u[0] * u[0] + 1.0];
        let out = solve(&r, vec![0.5], 1e-12, 30);
        assert_ne!(out.status, NewtonStatus::Converged);
    }
}
