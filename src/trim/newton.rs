//! Damped Newton with a backtracking line search, for a square residual `r(u) = 0`.
//!
//! The Jacobian is taken by central differences (step `1e-6 · max(|u_i|, 1)`; the
//! residual is smooth away from slack elements and fin stall), the step solved by LU,
//! and the step length halved until `½‖r‖²` decreases by the Armijo fraction 1e-4.
//! The outcome is returned whatever happens; it is never an error. With a [`Colouring`]
//! the Jacobian's columns are perturbed in groups that reach disjoint rows (the trim's:
//! 9 groups at any n, `residual::residual_colouring`), the same matrix bit for bit.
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

/// A step with a reused Jacobian is accepted when `‖r_new‖∞ ≤ REUSE_CONTRACTION · ‖r‖∞`:
/// a chord rate of 1/4 or better reaches round-off from a neighbouring speed's trim in a
/// handful of steps; a slower one is not worth keeping.
pub const REUSE_CONTRACTION: f64 = 0.25;
/// Reused-Jacobian steps per solve at most (each contracts 4×: 30 cover 18 decades).
pub const MAX_REUSED_STEPS: usize = 30;

/// An LU factorization of a residual Jacobian, kept for reuse.
#[derive(Debug)]
pub struct JacobianFactor {
    lu: LU<f64, Dyn, Dyn>,
}

impl JacobianFactor {
    fn of(j: DMatrix<f64>) -> Self {
        Self { lu: j.lu() }
    }

    pub fn size(&self) -> usize {
        self.lu.l().nrows()
    }

    /// The Newton step `−J⁻¹r` (None when J is singular).
    fn step(&self, r: &[f64]) -> Option<DVector<f64>> {
        self.lu
            .solve(&-DVector::from_column_slice(r))
            .filter(|s| s.iter().all(|v| v.is_finite()))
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

/// Columns of a Jacobian that may be perturbed together: no two columns of a group
/// influence the same residual row. `rows[j]` lists the rows column j influences (every
/// other entry of the column is structurally zero).
#[derive(Debug, Clone)]
pub struct Colouring {
    pub groups: Vec<Vec<usize>>,
    pub rows: Vec<Vec<usize>>,
}

/// [`jacobian`] with the columns of each group of `colouring` perturbed together: two
/// residual evaluations per group instead of per column. Each entry comes from the same
/// arithmetic on the same residual values as in the plain version (the other columns of
/// the group do not reach its row), so the matrix is bit-for-bit the plain one.
pub fn jacobian_coloured(residual: &dyn Fn(&[f64]) -> Vec<f64>, u: &[f64], colouring: &Colouring) -> DMatrix<f64> {
    let m = u.len();
    let mut j = DMatrix::zeros(m, m);
    let mut up = u.to_vec();
    let step = |c: usize| fd_step(u[c]);
    for group in &colouring.groups {
        for &c in group {
            up[c] = u[c] + step(c);
        }
        let rp = residual(&up);
        for &c in group {
            up[c] = u[c] - step(c);
        }
        let rm = residual(&up);
        for &c in group {
            up[c] = u[c];
            let h = step(c);
            for &row in &colouring.rows[c] {
                j[(row, c)] = (rp[row] - rm[row]) / (2.0 * h);
            }
        }
    }
    j
}

/// Central-difference Jacobian of `residual` at `u`.
pub fn jacobian(residual: &dyn Fn(&[f64]) -> Vec<f64>, u: &[f64]) -> DMatrix<f64> {
    let m = u.len();
    let mut j = DMatrix::zeros(m, m);
    let mut up = u.to_vec();
    for c in 0..m {
        let h = fd_step(u[c]);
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
    /// Grouped columns ([`jacobian_coloured`]): the same matrix, fewer residuals.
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
        let j = match method {
            JacobianMethod::Plain => jacobian(residual, &u),
            JacobianMethod::Coloured(c) => jacobian_coloured(residual, &u, c),
        };
        let fresh = Arc::new(JacobianFactor::of(j));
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
