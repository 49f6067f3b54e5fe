//! The real modal subsystem the linear Monte Carlo of maxima runs on (RESPONSE.md section 9).
//!
//! In the real modal coordinates of the mechanics — a real mode's eigenvector v, a complex
//! pair's `[Re v, Im v]`, so that `A V_r = V_r Λ_r` with `Λ_r` made of σ and of
//! `[[σ, ω], [−ω, σ]]` blocks — each mode's coordinates obey
//! `q̇_k = Λ_k q_k + (V_r⁻¹M)_k ξ + (V_r⁻¹B_x)_k n`: they depend on the filter states ξ and
//! the noise only, never on another mode. So any set S of modes with every filter state is an
//! **exact** closed subsystem:
//!
//! ```text
//! ż_S = [[Λ_S, (V_r⁻¹M)_S], [0, F]] z_S + [(V_r⁻¹B_x)_S; B_ξ] n,   y ≈ [C_x V_r,S, C_ξ] z_S
//! ```
//!
//! whose stationary covariance is the corresponding block of the full P carried into these
//! coordinates. The only approximation is in y: the modes left out (each below
//! [`KEEP_SHARE`] of every output's variance) are dropped, and the variance they carried is
//! reported ([`Reduced::retained`]).

use nalgebra::DMatrix;

use super::augmented::Augmented;
use super::modal_basis::ModalBasis;

/// A mode carrying at least this fraction of some output's variance is kept [-].
pub const KEEP_SHARE: f64 = 1e-3;

/// The reduced system.
#[derive(Debug, Clone)]
pub struct Reduced {
    pub a: DMatrix<f64>,
    pub p: DMatrix<f64>,
    pub c: DMatrix<f64>,
    /// Per output: its variance in the reduced system over its full variance.
    pub retained: Vec<f64>,
    /// The modes kept (columns of the complex basis, the first of a pair).
    pub kept: Vec<usize>,
}

/// Why there is no reduced system.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("no real modal basis: {0}")]
pub struct NoReducedSystem(pub String);

/// Build the reduced system of `aug` (full covariance `p`, outputs `c`) with the modal
/// `basis`, keeping the modes whose |share| of some output reaches [`KEEP_SHARE`]
/// (`shares[i][k]`: output i's share of complex coordinate k, as fractions).
pub fn reduce(
    aug: &Augmented,
    p: &DMatrix<f64>,
    c: &DMatrix<f64>,
    basis: &ModalBasis,
    shares: &[Vec<f64>],
) -> Result<Reduced, NoReducedSystem> {
    let n = aug.mechanical;
    let total = aug.a.nrows();
    let m = total - n;
    // Real modal columns: a real mode's Re v; a pair's Re v, Im v (first member only).
    let mut columns = vec![];
    let mut owner = vec![]; // complex column of each real column
    let mut k = 0;
    while k < n {
        let lambda = basis.eigenvalues[k];
        let v = basis.eigenvectors.column(k);
        if lambda.im == 0.0 {
            columns.push(v.map(|z| z.re));
            owner.push(k);
            k += 1;
        } else {
            columns.push(v.map(|z| z.re));
            columns.push(v.map(|z| z.im));
            owner.push(k);
            owner.push(k);
            k += 2;
        }
    }
    let v_r = DMatrix::from_columns(&columns);
    let v_r_inv = v_r
        .clone()
        .lu()
        .try_inverse()
        .ok_or_else(|| NoReducedSystem("the real eigenvector matrix is singular".into()))?;
    // Which complex columns to keep: a pair's two members' shares summed.
    let importance = |col: usize| -> f64 {
        let pair = basis.eigenvalues[col].im != 0.0;
        let mut best: f64 = 0.0;
        for s in shares {
            let mut v = s.get(col).copied().unwrap_or(0.0);
            if pair {
                v += s.get(col + 1).copied().unwrap_or(0.0);
            }
            best = best.max(v.abs());
        }
        best
    };
    let mut keep_real = vec![];
    let mut kept = vec![];
    let mut last = usize::MAX;
    for (r, &col) in owner.iter().enumerate() {
        let share = importance(col);
        if share >= KEEP_SHARE {
            keep_real.push(r);
            if col != last {
                kept.push(col);
                last = col;
            }
        }
    }
    let s = keep_real.len();
    let r = s + m;
    // The real modal form of the full system: z = T w, T = diag(V_r, I).
    let mut t_inv = DMatrix::zeros(r, total);
    for (i, &row) in keep_real.iter().enumerate() {
        for j in 0..n {
            t_inv[(i, j)] = v_r_inv[(row, j)];
        }
    }
    for i in 0..m {
        t_inv[(s + i, n + i)] = 1.0;
    }
    let mut t = DMatrix::zeros(total, r);
    for (i, &col) in keep_real.iter().enumerate() {
        for j in 0..n {
            t[(j, i)] = v_r[(j, col)];
        }
    }
    for i in 0..m {
        t[(n + i, s + i)] = 1.0;
    }
    let a_r = &t_inv * &aug.a * &t;
    let p_r = &t_inv * p * t_inv.transpose();
    let p_r = (&p_r + p_r.transpose()) * 0.5;
    let c_r = c * &t;
    let full = c * p * c.transpose();
    let part = &c_r * &p_r * c_r.transpose();
    let retained = (0..c.nrows())
        .map(|i| {
            if full[(i, i)] > 0.0 {
                part[(i, i)] / full[(i, i)]
            } else {
                1.0
            }
        })
        .collect();
    Ok(Reduced {
        a: a_r,
        p: p_r,
        c: c_r,
        retained,
        kept,
    })
}
