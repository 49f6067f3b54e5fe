//! The matrix-sign-function route to `A P + P Aᵀ + Q = 0` (Roberts 1971, "Linear model
//! reduction and solution of the algebraic Riccati equation by use of the sign function";
//! Benner & Quintana-Ortí 1999, "Solving stable generalized Lyapunov equations with the matrix
//! sign function"), for a Hurwitz A and any symmetric Q.
//!
//! `Z = [[A, Q], [0, −Aᵀ]]` is similar to `diag(A, −Aᵀ)` through `[[I, P], [0, I]]`, so
//! `sign Z = [[−I, 2P], [0, I]]`. Newton's iteration `Z ← (cZ + (cZ)⁻¹)/2` keeps the block
//! form, and with `(cZ)⁻¹ = [[A⁻¹, A⁻¹QA⁻ᵀ], [0, −A⁻ᵀ]]/c` it reads
//!
//! ```text
//! A_{k+1} = (c A_k + A_k⁻¹/c)/2
//! Q_{k+1} = (c Q_k + A_k⁻¹ Q_k A_k⁻ᵀ/c)/2          (= (c Q_k + c (cA_k)⁻¹ Q_k (cA_k)⁻ᵀ)/2)
//! ```
//!
//! with A_k → −I and Q_k → 2P. The scale c (determinantal `|det A_k|^(−1/n)`, or the norm
//! scale `sqrt(‖A_k⁻¹‖_F/‖A_k‖_F)`) speeds up the first iterations and is switched off once the
//! relative change of A_k falls below `scaling_off`, which restores quadratic convergence.
//! The iteration stops when `‖A_{k+1} + I‖_F/√n ≤ tolerance`, after one more unscaled step
//! (which squares the error of Q_k). Cost: one LU-inverse and three n×n products a step, each
//! step O(n³); typically 8–20 steps.
//!
//! A is not checked for stability (the caller has its eigenvalues). If A has eigenvalues in
//! the right half-plane the iteration converges to a sign with +1 eigenvalues, which is
//! reported as [`LyapunovError::NotStable`] (their number is `(n + tr sign A)/2`); an
//! eigenvalue on the imaginary axis gives a singular iterate or no convergence. Neither is
//! ever a NaN result.

use nalgebra::DMatrix;

use super::check::{finite, shape, square};
use super::error::LyapunovError;
use super::residual::relative_residual;
use super::solution::{symmetrized, LyapunovSolution};

/// How the Newton iterate is scaled.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SignScaling {
    /// `c = |det A_k|^(−1/n)` (from the LU factors, in logarithms: no overflow).
    Determinant,
    /// `c = sqrt(‖A_k⁻¹‖_F / ‖A_k‖_F)`.
    Norm,
    /// `c = 1` (plain Newton; slow when A's eigenvalues span decades).
    None,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SignSettings {
    pub scaling: SignScaling,
    /// Stop when `‖A_{k+1} + I‖_F/√n ≤ tolerance` (then one more step).
    pub tolerance: f64,
    pub max_iterations: usize,
    /// Scaling stops once `‖A_{k+1} − A_k‖_F/‖A_{k+1}‖_F` falls below this.
    pub scaling_off: f64,
}

impl Default for SignSettings {
    fn default() -> Self {
        Self {
            scaling: SignScaling::Determinant,
            tolerance: 1e-10,
            max_iterations: 100,
            scaling_off: 1e-2,
        }
    }
}

/// Solve `A P + P Aᵀ + Q = 0` by the sign function (module docs). Q is symmetrized first.
pub fn sign_lyapunov(
    a: &DMatrix<f64>,
    q: &DMatrix<f64>,
    settings: &SignSettings,
) -> Result<LyapunovSolution, LyapunovError> {
    let n = square("A", a)?;
    shape("Q", q, n, n)?;
    finite("A", a)?;
    finite("Q", q)?;
    check_settings(settings)?;
    if n == 0 {
        return Ok(LyapunovSolution {
            p: DMatrix::zeros(0, 0),
            iterations: 0,
            residual: 0.0,
        });
    }
    let identity = DMatrix::<f64>::identity(n, n);
    let root_n = (n as f64).sqrt();
    let mut ak = a.clone();
    let mut qk = symmetrized(q);
    let mut scaling = settings.scaling;
    let mut polishing = false;
    let (mut last_change, mut distance) = (f64::INFINITY, f64::INFINITY);
    for iteration in 1..=settings.max_iterations {
        let singular = LyapunovError::Singular {
            what: "the sign iterate A_k",
            iteration,
        };
        let lu = ak.clone().lu();
        let log_det: f64 = lu.u().diagonal().iter().map(|u| u.abs().ln()).sum();
        let inverse = match lu.try_inverse() {
            Some(inverse) if inverse.iter().all(|v| v.is_finite()) => inverse,
            _ => return Err(singular),
        };
        let c = match scaling {
            SignScaling::Determinant => (-log_det / n as f64).exp(),
            SignScaling::Norm => (inverse.norm() / ak.norm()).sqrt(),
            SignScaling::None => 1.0,
        };
        if !(c.is_finite() && c > 0.0) {
            return Err(singular);
        }
        let next = (&ak * c + &inverse / c) * 0.5;
        let q_next = symmetrized(&((&qk * c + &inverse * &qk * inverse.transpose() / c) * 0.5));
        if !(next.iter().chain(q_next.iter()).all(|v| v.is_finite())) {
            return Err(singular);
        }
        last_change = (&next - &ak).norm();
        distance = (&next + &identity).norm() / root_n;
        ak = next;
        qk = q_next;
        if polishing {
            let p = &qk * 0.5;
            let residual = relative_residual(a, &p, q);
            return Ok(LyapunovSolution {
                p,
                iterations: iteration,
                residual,
            });
        }
        if distance <= settings.tolerance {
            polishing = true;
            scaling = SignScaling::None;
            continue;
        }
        let relative_change = last_change / ak.norm();
        if relative_change <= settings.tolerance {
            // Converged to a sign that is not −I: tr sign A = n₊ − n₋.
            let unstable = ((n as f64 + ak.trace()) / 2.0).round().max(0.0) as usize;
            if unstable > 0 {
                return Err(LyapunovError::NotStable {
                    iterations: iteration,
                    unstable,
                });
            }
        }
        if relative_change < settings.scaling_off {
            scaling = SignScaling::None;
        }
    }
    Err(LyapunovError::NoConvergence {
        iterations: settings.max_iterations,
        last_change,
        distance,
    })
}

fn check_settings(settings: &SignSettings) -> Result<(), LyapunovError> {
    let rule = |name, rule: &str| {
        Err(LyapunovError::InvalidInput {
            name,
            rule: rule.to_string(),
        })
    };
    if !(settings.tolerance.is_finite() && settings.tolerance > 0.0) {
        return rule("SignSettings.tolerance", "must be a positive finite number");
    }
    if settings.max_iterations == 0 {
        return rule("SignSettings.max_iterations", "must be at least 1");
    }
    if !(settings.scaling_off.is_finite() && settings.scaling_off >= 0.0) {
        return rule("SignSettings.scaling_off", "must be a finite number ≥ 0");
    }
    Ok(())
}
