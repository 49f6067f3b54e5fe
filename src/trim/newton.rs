//! Damped Newton with a backtracking line search, for a square residual `r(u) = 0`.
//!
//! The Jacobian is taken by central differences (step `1e-6 · max(|u_i|, 1)`; the
//! residual is smooth away from slack elements and fin stall), the step solved by LU,
//! and the step length halved until `½‖r‖²` decreases by the Armijo fraction 1e-4.
//! The outcome is returned whatever happens; it is never an error. With a [`Colouring`]
//! the Jacobian's columns are perturbed in groups that reach disjoint rows (the one routine
//! of [`crate::jacobian`]; the trim's colouring comes from the state layout,
//! `residual::residual_colouring`, 9 groups at any n), the same matrix bit for bit, and
//! it is stored and factorized as a band ([`Banded`], [`BandedLu`]: bandwidths from the
//! pattern, 4 and 4 for the trim at any n), so a Newton iteration
//! costs O(n) at any n instead of a dense O(n³) LU. The band LU chooses the pivots of
//! dense partial-pivoting LU on the same matrix; without a colouring (the plain Jacobian,
//! kept as the oracle) the matrix is dense and so is its LU.
//!
//! Jacobian reuse (when given a factorization, or from the second iteration on): each
//! step first tries the full step with the last LU factorization — this solve's previous
//! Jacobian or a neighbouring trim's — and keeps it only when it at least multiplies ‖r‖∞
//! by [`REUSE_CONTRACTION`] (a chord step: one residual and a back-substitution instead of
//! 2m residuals and an LU); otherwise it takes a fresh Jacobian at the current point and a
//! line-searched Newton step. Reused steps go on below the tolerance while they contract,
//! so the root ends at round-off like plain Newton's, not just under the tolerance: the
//! trim, and the state matrix taken at it, are the same to round-off. Convergence is the
//! same residual test; the iteration limit counts fresh Jacobians, as without reuse.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector, Dyn, LU};

use super::banded::Banded;
use super::banded_lu::BandedLu;
use crate::jacobian::{self, Colouring};

/// A step with a reused Jacobian is accepted when `‖r_new‖∞ ≤ REUSE_CONTRACTION · ‖r‖∞`:
/// a chord rate of 1/4 or better reaches round-off from a neighbouring speed's trim in a
/// handful of steps; a slower one is not worth keeping.
pub const REUSE_CONTRACTION: f64 = 0.25;
/// Reused-Jacobian steps per solve at most (each contracts 4×: 30 cover 18 decades).
pub const MAX_REUSED_STEPS: usize = 30;

/// An LU factorization of a residual Jacobian, kept for reuse.
#[derive(Debug)]
pub struct JacobianFactor {
    lu: Factorization,
    size: usize,
}

#[derive(Debug)]
enum Factorization {
    /// Of a plain (dense) Jacobian.
    Dense(LU<f64, Dyn, Dyn>),
    /// Of a coloured (banded) one.
    Banded(BandedLu),
}

impl JacobianFactor {
    fn of(j: DMatrix<f64>) -> Self {
        Self {
            size: j.nrows(),
            lu: Factorization::Dense(j.lu()),
        }
    }

    fn of_banded(j: Banded) -> Self {
        Self {
            size: j.size(),
            lu: Factorization::Banded(BandedLu::new(j)),
        }
    }

    pub fn size(&self) -> usize {
        self.size
    }

    /// The Newton step `−J⁻¹r` (None when J is singular or the step is not finite).
    fn step(&self, r: &[f64]) -> Option<Vec<f64>> {
        let minus_r: Vec<f64> = r.iter().map(|v| -v).collect();
        match &self.lu {
            Factorization::Dense(lu) => lu.solve(&DVector::from_vec(minus_r)).map(|s| s.as_slice().to_vec()),
            Factorization::Banded(lu) => lu.solve(&minus_r),
        }
        .filter(|s| finite(s))
    }
}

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
    /// Newton iterations: fresh Jacobians computed.
    pub iterations: usize,
    /// Steps taken with a reused factorization.
    pub reused_steps: usize,
    /// The last factorization used, for the next solve to reuse.
    pub factor: Option<Arc<JacobianFactor>>,
}

fn max_abs(r: &[f64]) -> f64 {
    crate::numeric::max_abs(r.iter().copied())
}

fn finite(r: &[f64]) -> bool {
    r.iter().all(|v| v.is_finite())
}

/// The central-difference step of unknown value `x`.
fn fd_step(x: f64) -> f64 {
    1e-6 * x.abs().max(1.0)
}

/// The residual as the function [`jacobian::central_differences`] differentiates.
fn as_function(residual: &dyn Fn(&[f64]) -> Vec<f64>) -> impl FnMut(&[f64], &mut [f64]) + '_ {
    move |u: &[f64], out: &mut [f64]| out.copy_from_slice(&residual(u))
}

/// The central-difference steps of unknowns `u`.
fn fd_steps(u: &[f64]) -> Vec<f64> {
    u.iter().map(|&x| fd_step(x)).collect()
}

/// The residual Jacobian with the columns of each group of `colouring` perturbed together
/// ([`jacobian::central_differences`]: bit for bit the plain [`jacobian`]), stored as a band
/// of the pattern's bandwidths: no m × m storage.
pub fn jacobian_banded(residual: &dyn Fn(&[f64]) -> Vec<f64>, u: &[f64], colouring: &Colouring) -> Banded {
    let (kl, ku) = colouring.pattern.bandwidths();
    let mut j = Banded::zeros(u.len(), kl, ku);
    jacobian::central_differences(&mut as_function(residual), u, &fd_steps(u), colouring, &mut j);
    j
}

/// [`jacobian_banded`] as a dense matrix, to compare with the plain [`jacobian`].
pub fn jacobian_coloured(residual: &dyn Fn(&[f64]) -> Vec<f64>, u: &[f64], colouring: &Colouring) -> DMatrix<f64> {
    jacobian_banded(residual, u, colouring).to_dense()
}

/// Central-difference Jacobian of `residual` at `u`, column by column.
pub fn jacobian(residual: &dyn Fn(&[f64]) -> Vec<f64>, u: &[f64]) -> DMatrix<f64> {
    let m = u.len();
    jacobian::dense_jacobian(&mut as_function(residual), u, &fd_steps(u), &Colouring::plain(m, m))
}

/// How a solve may reuse Jacobians.
#[derive(Debug, Clone, Default)]
pub struct Reuse {
    /// Try stale factorizations at all (off: a fresh Jacobian every iteration).
    pub enabled: bool,
    /// A factorization to start from (a neighbouring trim's).
    pub initial: Option<Arc<JacobianFactor>>,
}

/// How fresh Jacobians are taken.
#[derive(Debug, Clone, Copy, Default)]
pub enum JacobianMethod<'a> {
    /// Column by column.
    #[default]
    Plain,
    /// Grouped columns ([`jacobian_banded`]): the same matrix, fewer residuals, banded
    /// storage and LU.
    Coloured(&'a Colouring),
}

/// Solve `residual(u) = 0` from `u0` to `‖r‖∞ ≤ tolerance`; at most `max_iterations`
/// fresh Jacobians (Newton iterations) and [`MAX_REUSED_STEPS`] steps with a reused one.
pub fn solve(
    residual: &dyn Fn(&[f64]) -> Vec<f64>,
    u0: Vec<f64>,
    tolerance: f64,
    max_iterations: usize,
    reuse: Reuse,
    method: JacobianMethod,
) -> NewtonOutcome {
    let mut u = u0;
    let mut r = residual(&u);
    let mut factor = reuse.initial.filter(|f| reuse.enabled && f.size() == u.len());
    let (mut iterations, mut reused_steps) = (0, 0);
    let outcome = |status, u: Vec<f64>, r: &[f64], iterations, reused_steps, factor| NewtonOutcome {
        status,
        residual: max_abs(r),
        u,
        iterations,
        reused_steps,
        factor,
    };
    if !finite(&r) {
        return outcome(NewtonStatus::NonFinite, u, &r, 0, 0, factor);
    }
    loop {
        let norm = max_abs(&r);
        // A reused factorization first, also below the tolerance: the chord steps polish
        // the root to round-off (where they stop contracting), as the last quadratic
        // step of plain Newton does.
        if let Some(f) = factor
            .as_ref()
            .filter(|_| reuse.enabled && reused_steps < MAX_REUSED_STEPS)
        {
            if let Some(step) = f.step(&r) {
                let trial: Vec<f64> = u.iter().zip(step.iter()).map(|(a, d)| a + d).collect();
                let rt = residual(&trial);
                if finite(&rt) && max_abs(&rt) <= REUSE_CONTRACTION * norm {
                    u = trial;
                    r = rt;
                    reused_steps += 1;
                    continue;
                }
            }
        }
        if norm <= tolerance {
            return outcome(NewtonStatus::Converged, u, &r, iterations, reused_steps, factor);
        }
        if iterations == max_iterations {
            return outcome(NewtonStatus::MaxIterations, u, &r, iterations, reused_steps, factor);
        }
        let fresh = Arc::new(match method {
            JacobianMethod::Plain => JacobianFactor::of(jacobian(residual, &u)),
            JacobianMethod::Coloured(c) => JacobianFactor::of_banded(jacobian_banded(residual, &u, c)),
        });
        iterations += 1;
        factor = Some(fresh.clone());
        let Some(step) = fresh.step(&r) else {
            return outcome(NewtonStatus::SingularJacobian, u, &r, iterations, reused_steps, factor);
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
            None => return outcome(NewtonStatus::LineSearchFailed, u, &r, iterations, reused_steps, factor),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::jacobian::Pattern;

    #[test]
    fn solves_a_nonlinear_system() {
        // x² + y² = 4, x y = 1 near (1.9, 0.5).
        let r = |u: &[f64]| vec![u[0] * u[0] + u[1] * u[1] - 4.0, u[0] * u[1] - 1.0];
        let out = solve(&r, vec![2.0, 0.3], 1e-12, 30, Reuse::default(), JacobianMethod::Plain);
        assert_eq!(out.status, NewtonStatus::Converged);
        assert!(out.residual <= 1e-12);
        assert_eq!(out.reused_steps, 0);
    }

    /// With reuse, a neighbouring problem's factorization solves the next one to the same
    /// tolerance with fewer Jacobians; the root is the same.
    #[test]
    fn reused_jacobian_reaches_the_same_root_with_fewer_jacobians() {
        let family = |c: f64| move |u: &[f64]| vec![u[0] * u[0] + u[1] * u[1] - c, u[0] * u[1] - 1.0];
        let on = |initial| Reuse { enabled: true, initial };
        let first = solve(&family(4.0), vec![2.0, 0.3], 1e-12, 30, on(None), JacobianMethod::Plain);
        assert_eq!(first.status, NewtonStatus::Converged);
        let plain = solve(
            &family(4.1),
            first.u.clone(),
            1e-12,
            30,
            Reuse::default(),
            JacobianMethod::Plain,
        );
        let reused = solve(
            &family(4.1),
            first.u.clone(),
            1e-12,
            30,
            on(first.factor.clone()),
            JacobianMethod::Plain,
        );
        assert_eq!(reused.status, NewtonStatus::Converged);
        assert!(reused.residual <= 1e-12);
        assert!(reused.iterations < plain.iterations, "{reused:?} vs {plain:?}");
        for (a, b) in reused.u.iter().zip(&plain.u) {
            assert!((a - b).abs() < 1e-10, "{:?} vs {:?}", reused.u, plain.u);
        }
    }

    /// A chain-like system (each residual reaches its neighbours): the colouring's band is
    /// tridiagonal, and Newton on the banded Jacobian and LU takes the same iterations to
    /// the same root as on the dense ones.
    #[test]
    fn banded_newton_matches_dense_newton_on_a_chain() {
        let m = 40;
        let r = move |u: &[f64]| -> Vec<f64> {
            (0..m)
                .map(|i| {
                    let left = if i > 0 { u[i - 1] } else { 0.0 };
                    let right = if i + 1 < m { u[i + 1] } else { 0.0 };
                    left - 4.0 * u[i] + right - 0.1 * u[i].powi(3) + 1.0 + 0.1 * i as f64
                })
                .collect()
        };
        let rows: Vec<Vec<usize>> = (0..m)
            .map(|c| (c.saturating_sub(1)..(c + 2).min(m)).collect())
            .collect();
        let groups: Vec<Vec<usize>> = (0..3).map(|g| (g..m).step_by(3).collect()).collect();
        let colouring = Colouring::of(Pattern::new(rows, m));
        assert_eq!(colouring.groups, groups);
        assert_eq!(colouring.pattern.bandwidths(), (1, 1));
        let banded = jacobian_banded(&r, &vec![0.3; m], &colouring);
        assert_eq!((banded.lower_bandwidth(), banded.upper_bandwidth()), (1, 1));
        let on = || Reuse {
            enabled: true,
            initial: None,
        };
        let dense = solve(&r, vec![0.0; m], 1e-13, 30, on(), JacobianMethod::Plain);
        let band = solve(&r, vec![0.0; m], 1e-13, 30, on(), JacobianMethod::Coloured(&colouring));
        assert_eq!(dense.status, NewtonStatus::Converged, "dense: {:?}", dense.status);
        assert_eq!(band.status, NewtonStatus::Converged, "banded: {:?}", band.status);
        assert_eq!(
            (band.iterations, band.reused_steps),
            (dense.iterations, dense.reused_steps)
        );
        for (a, b) in band.u.iter().zip(&dense.u) {
            assert!((a - b).abs() <= 1e-14, "{a} vs {b}");
        }
        assert_eq!(band.factor.map(|f| f.size()), Some(m));
    }

    #[test]
    fn reports_failure_without_a_root() {
        // x² + 1 = 0 has no real root: Newton must stall, not claim convergence.
        let r = |u: &[f64]| vec![u[0] * u[0] + 1.0];
        let out = solve(
            &r,
            vec![0.5],
            1e-12,
            30,
            Reuse {
                enabled: true,
                initial: None,
            },
            JacobianMethod::Plain,
        );
        assert_ne!(out.status, NewtonStatus::Converged);
    }

    /// A stale factorization that contracts too slowly (J₀ = 2J: rate exactly 1/2) is
    /// dropped for a fresh one: the solve converges in as few Newton iterations as plain
    /// Newton, not linearly against the iteration budget.
    #[test]
    fn a_slowly_contracting_factorization_is_replaced() {
        let r = |u: &[f64]| vec![3.0 * u[0] - 1.0];
        let stale = Arc::new(JacobianFactor::of(DMatrix::from_element(1, 1, 6.0)));
        let reuse = Reuse {
            enabled: true,
            initial: Some(stale),
        };
        let out = solve(&r, vec![0.3], 1e-14, 2, reuse, JacobianMethod::Plain);
        assert_eq!(out.status, NewtonStatus::Converged, "{out:?}");
        assert_eq!(out.iterations, 1, "{out:?}");
    }
}
