//! The brute-force Lyapunov solver, an independent oracle for small systems: with column-major
//! `vec`, `vec(A P + P Aᵀ) = (I ⊗ A + A ⊗ I) vec P`, so `A P + P Aᵀ + Q = 0` is one n²×n² LU
//! solve, O(n⁶): n ≤ [`MAX_KRONECKER_ORDER`].
//!
//! The same Kronecker form solves the small Sylvester equations `F_a X + X F_bᵀ = G` of the
//! modal route's filter blocks ([`sylvester`]).

use nalgebra::{DMatrix, DVector};

use super::check::{finite, shape, square};
use super::error::LyapunovError;
use super::residual::relative_residual;
use super::solution::{symmetrized, LyapunovSolution};

/// The largest n the brute force accepts (n² = 144 unknowns; the dense LU is O(n⁶)).
pub const MAX_KRONECKER_ORDER: usize = 12;

/// Solve `A P + P Aᵀ + Q = 0` by the Kronecker form (n ≤ [`MAX_KRONECKER_ORDER`]).
pub fn kronecker_lyapunov(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<LyapunovSolution, LyapunovError> {
    let n = square("A", a)?;
    shape("Q", q, n, n)?;
    finite("A", a)?;
    finite("Q", q)?;
    if n > MAX_KRONECKER_ORDER {
        return Err(LyapunovError::TooLarge {
            size: n * n,
            max: MAX_KRONECKER_ORDER * MAX_KRONECKER_ORDER,
        });
    }
    let x = sylvester(a, a, &(-q)).ok_or(LyapunovError::Singular {
        what: "the Kronecker matrix I ⊗ A + A ⊗ I",
        iteration: 0,
    })?;
    let p = symmetrized(&x);
    let residual = relative_residual(a, &p, q);
    Ok(LyapunovSolution {
        p,
        iterations: 0,
        residual,
    })
}

/// X with `F_a X + X F_bᵀ = G` (F_a: r×r, F_b: s×s, G: r×s), by `(I_s ⊗ F_a + F_b ⊗ I_r) vec X
/// = vec G`; `None` when that matrix is singular (F_a and −F_b share an eigenvalue) or the
/// solution is not finite. The caller keeps the sizes small.
pub fn sylvester(fa: &DMatrix<f64>, fb: &DMatrix<f64>, g: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let (r, s) = (fa.nrows(), fb.nrows());
    let mut k = DMatrix::<f64>::zeros(r * s, r * s);
    for j in 0..s {
        for i in 0..r {
            let row = j * r + i;
            for l in 0..r {
                k[(row, j * r + l)] += fa[(i, l)];
            }
            for l in 0..s {
                k[(row, l * r + i)] += fb[(j, l)];
            }
        }
    }
    let rhs = DVector::from_column_slice(g.as_slice());
    let x = k.lu().solve(&rhs)?;
    if x.iter().all(|v| v.is_finite()) {
        Some(DMatrix::from_column_slice(r, s, x.as_slice()))
    } else {
        None
    }
}
