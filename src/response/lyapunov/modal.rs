//! The block-triangular modal route to the covariance of an augmented system, the fast route
//! of production: it reuses the eigen-decomposition the analysis already has.
//!
//! The state is `z = [x; ξ]` (x: n mechanical states, ξ: m filter states) with
//!
//! ```text
//! ż = A_a z + B n,   A_a = [[A, M], [0, F]],   B = [B_x; B_ξ],   E[n nᵀ] = I δ,
//! ```
//!
//! A = V Λ V⁻¹ diagonalizable (the caller's eigenvalues and unit eigenvectors, conjugate pairs
//! both present), F block diagonal in the given blocks (each possibly defective: never
//! diagonalized). With `z = T w`, `T = diag(V, I_m)`, `M̃ = V⁻¹M`, `B̃_x = V⁻¹B_x`, the
//! covariance `P̃ = T⁻¹ P T⁻ᴴ` of w splits into three solves (`P_ξq = P_qξᴴ`):
//!
//! - (ξξ) `F P_ξξ + P_ξξ Fᵀ + B_ξB_ξᵀ = 0`, block pair by block pair ([`super::modal_blocks`]);
//! - (qξ) `Λ P_qξ + P_qξ Fᵀ + M̃ P_ξξ + B̃_x B_ξᵀ = 0`: per mode i and F-block b,
//!   `(λ_i I + F_b) p = −r` with p, r the block's part of row i, transposed;
//! - (qq) `P_qq,ij = −R_ij/(λ_i + conj λ_j)`, `R = M̃ P_ξq + P_qξ M̃ᴴ + B̃_x B̃_xᴴ`.
//!
//! [`modal_covariance`] stops there: P̃ in factored form ([`super::modal_covariance`]), with
//! the relative residual and the imaginary part estimated on random probes
//! ([`super::probe`]: P applied to 2k vectors in O(n² k)). Its cost is V⁻¹ (one complex LU,
//! O(n³)) and O(n² (m + k)) products. [`modal_lyapunov`] also forms `P = Re(T P̃ Tᴴ)`,
//! symmetrized, and its exact relative residual (two more O(n³) products each).
//!
//! **Accuracy** degrades with the condition of V: round-off in P̃ is amplified by up to
//! cond(V)² in P. The solution reports `condition = ‖V‖_F‖V⁻¹‖_F` (≥ n, = n for orthonormal V)
//! and the relative residual on A_a and BBᵀ; a caller falls back to
//! [`super::sign::sign_lyapunov`] above a threshold of its choice (a near-defective A, e.g. two
//! coalescing modes, has a large condition). `imaginary` is `‖Im T P̃ Tᴴ‖_F / ‖Re T P̃ Tᴴ‖_F`,
//! round-off when the eigen-set is closed under conjugation, large when it is not. The
//! residual on the whole A_a also measures how far V and Λ are from A's eigenpairs (the
//! caller's eigen-decomposition may leave out couplings).

use std::ops::Range;

use nalgebra::{Complex, DMatrix};

use super::check::{finite, shape, square};
use super::error::LyapunovError;
use super::modal_blocks::{check_blocks, filter_covariance};
use super::modal_covariance::ModalCovariance;
use super::modal_solution::ModalSolution;
use super::probe::probe_residual;
use super::product::{complex_times_real, product};
use super::residual::relative_residual;

/// The augmented system and A's eigen-decomposition (module docs).
#[derive(Debug, Clone, Copy)]
pub struct ModalProblem<'a> {
    /// A_a, (n+m)×(n+m): read for M, F and the residual (its A block only for the residual).
    pub a_aug: &'a DMatrix<f64>,
    /// n, the mechanical states (the first n).
    pub mechanical: usize,
    /// F's diagonal blocks, absolute ranges covering n..n+m in order.
    pub filter_blocks: &'a [Range<usize>],
    /// λ_i of A, n of them.
    pub eigenvalues: &'a [Complex<f64>],
    /// V, n×n, column i the eigenvector of λ_i.
    pub eigenvectors: &'a DMatrix<Complex<f64>>,
    /// B, (n+m)×k: unit-intensity noise input.
    pub noise: &'a DMatrix<f64>,
}

fn complex(m: &DMatrix<f64>) -> DMatrix<Complex<f64>> {
    m.map(|v| Complex::new(v, 0.0))
}

/// Solve the augmented covariance equation by the modal route and form P with its exact
/// relative residual (module docs).
pub fn modal_lyapunov(problem: &ModalProblem) -> Result<ModalSolution, LyapunovError> {
    let modal = modal_covariance(problem)?;
    let (p, imaginary) = modal.full();
    finite("the modal solution P", &p)?;
    let noise = problem.noise;
    let residual = relative_residual(problem.a_aug, &p, &(noise * noise.transpose()));
    Ok(ModalSolution {
        condition: modal.condition,
        modal,
        p,
        residual,
        imaginary,
    })
}

/// Solve the augmented covariance equation by the modal route, P̃ in factored form with the
/// probe estimates of the residual and the imaginary part (module docs).
pub fn modal_covariance(problem: &ModalProblem) -> Result<ModalCovariance, LyapunovError> {
    let a_aug = problem.a_aug;
    let total = square("a_aug", a_aug)?;
    let n = problem.mechanical;
    if n > total {
        return Err(LyapunovError::InvalidInput {
            name: "mechanical",
            rule: format!("{n} mechanical states exceed the {total} states of a_aug"),
        });
    }
    let m = total - n;
    finite("a_aug", a_aug)?;
    let noise = problem.noise;
    shape("noise", noise, total, noise.ncols())?;
    finite("noise", noise)?;
    if problem.eigenvalues.len() != n {
        return Err(LyapunovError::LengthMismatch {
            name: "eigenvalues",
            len: problem.eigenvalues.len(),
            expected: n,
        });
    }
    if let Some(k) = problem
        .eigenvalues
        .iter()
        .position(|l| !(l.re.is_finite() && l.im.is_finite()))
    {
        return Err(LyapunovError::NonFinite {
            name: "eigenvalues",
            row: k,
            column: 0,
        });
    }
    let v = problem.eigenvectors;
    shape("eigenvectors", v, n, n)?;
    finite("eigenvectors", v)?;
    check_blocks(a_aug, n, problem.filter_blocks)?;

    let v_inv = match super::product::inverse(v) {
        Some(inverse) => inverse,
        _ => {
            return Err(LyapunovError::Singular {
                what: "the eigenvector matrix V",
                iteration: 0,
            })
        }
    };
    let condition = v.norm() * v_inv.norm();
    let lambda = problem.eigenvalues;
    let m_t = complex_times_real(&v_inv, &a_aug.view((0, n), (n, m)).clone_owned());
    let bx_t = complex_times_real(&v_inv, &noise.rows(0, n).clone_owned());
    let b_xi = noise.rows(n, m).clone_owned();

    // (ξξ)
    let g = &b_xi * b_xi.transpose();
    let p_xx = filter_covariance(a_aug, n, problem.filter_blocks, &g)?;
    let p_xx_c = complex(&p_xx);

    // (qξ): row i of P_qξ, block b: (λ_i I + F_b) pᵀ = −r_{i,b}ᵀ.
    let r = &m_t * &p_xx_c + &bx_t * complex(&b_xi.transpose());
    let mut p_qx = DMatrix::<Complex<f64>>::zeros(n, m);
    for (ib, block) in problem.filter_blocks.iter().enumerate() {
        let (start, len) = (block.start - n, block.len());
        let f_b = complex(&a_aug.view((block.start, block.start), (len, len)).clone_owned());
        for (i, &l) in lambda.iter().enumerate() {
            let rhs = -r.view((i, start), (1, len)).transpose();
            if rhs.iter().all(|c| *c == Complex::new(0.0, 0.0)) {
                continue;
            }
            let shifted = &f_b + DMatrix::<Complex<f64>>::identity(len, len) * l;
            let p = shifted
                .lu()
                .solve(&rhs)
                .filter(|p| p.iter().all(|c| c.re.is_finite() && c.im.is_finite()))
                .ok_or(LyapunovError::SingularPair {
                    what: "λ_i I + F_b (mode i, filter block b)",
                    first: i,
                    second: ib,
                })?;
            p_qx.view_mut((i, start), (1, len)).copy_from(&p.transpose());
        }
    }

    // (qq)
    let mp = product(&m_t, &p_qx.adjoint());
    let rr = &mp + mp.adjoint() + product(&bx_t, &bx_t.adjoint());
    let mut p_qq = DMatrix::<Complex<f64>>::zeros(n, n);
    for j in 0..n {
        for i in 0..n {
            let denominator = lambda[i] + lambda[j].conj();
            if denominator == Complex::new(0.0, 0.0) {
                return Err(LyapunovError::SingularPair {
                    what: "the modal pair's λ_i + conj λ_j",
                    first: i,
                    second: j,
                });
            }
            p_qq[(i, j)] = -rr[(i, j)] / denominator;
        }
    }
    let p_qq = (&p_qq + p_qq.adjoint()) * Complex::new(0.5, 0.0);

    let mut w_cov = DMatrix::<Complex<f64>>::zeros(total, total);
    w_cov.view_mut((0, 0), (n, n)).copy_from(&p_qq);
    w_cov.view_mut((0, n), (n, m)).copy_from(&p_qx);
    w_cov.view_mut((n, 0), (m, n)).copy_from(&p_qx.adjoint());
    w_cov.view_mut((n, n), (m, m)).copy_from(&p_xx_c);

    let mut modal = ModalCovariance {
        w_cov,
        eigenvectors: v.clone(),
        mechanical: n,
        condition,
        // Filled in from the probes below (they apply this P̃).
        residual: 0.0,
        imaginary: 0.0,
    };
    finite("the modal solution P̃", &modal.w_cov)?;
    let estimate = probe_residual(a_aug, noise, |g| modal.apply(g));
    modal.residual = estimate.residual;
    modal.imaginary = estimate.imaginary;
    Ok(modal)
}
