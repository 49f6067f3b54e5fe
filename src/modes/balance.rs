//! Balancing of a real matrix before its eigen-decomposition (Parlett & Reinsch 1969; LAPACK
//! `dgebal`'s scaling step, which faer does not do): a diagonal similarity `B = D⁻¹ A D`
//! with D's entries powers of two, chosen so that each row and column of B have comparable
//! off-diagonal 1-norms.
//!
//! - **Why**: a state matrix mixes positions [m], velocities [m/s], angles and rates, and a
//!   light or stiff chain puts rates of 1e5 … 1e9 1/s beside 1e-1; the unbalanced matrix
//!   loses accuracy in its small eigenvalues and was seen to keep faer's real Schur iteration
//!   from returning. Balancing leaves the eigenvalues exactly unchanged (powers of two scale
//!   without rounding); a right eigenvector of A is `D v` for v of B, a left one `D⁻¹ w`.
//! - **Rule** (radix 2): for each index i with off-diagonal column norm c and row norm r,
//!   both nonzero, take f = 2^k with `c f²` nearest r; apply it when it lowers `c + r` by at
//!   least 5 %; repeat until no index changes, at most [`MAX_SWEEPS`] sweeps.

use nalgebra::DMatrix;

/// Sweeps over the indices at most (the iteration converges in a few for these matrices).
pub const MAX_SWEEPS: usize = 100;

/// `(D⁻¹ A D, diag(D))`.
pub fn balance(a: &DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>) {
    let n = a.nrows();
    let mut b = a.clone();
    let mut d = vec![1.0; n];
    for _ in 0..MAX_SWEEPS {
        let mut changed = false;
        for i in 0..n {
            let c: f64 = (0..n).filter(|&j| j != i).map(|j| b[(j, i)].abs()).sum();
            let r: f64 = (0..n).filter(|&j| j != i).map(|j| b[(i, j)].abs()).sum();
            if !(c > 0.0 && r > 0.0 && c.is_finite() && r.is_finite()) {
                continue;
            }
            // f = 2^k with c f² within a factor 2 of r (c f² is `scaled`).
            let total = c + r;
            let (mut f, mut scaled) = (1.0_f64, c);
            while scaled < r / 2.0 && f < 1e150 {
                f *= 2.0;
                scaled *= 4.0;
            }
            while scaled >= r * 2.0 && f > 1e-150 {
                f /= 2.0;
                scaled /= 4.0;
            }
            if c * f + r / f < 0.95 * total {
                changed = true;
                d[i] *= f;
                for j in 0..n {
                    b[(i, j)] /= f;
                    b[(j, i)] *= f;
                }
            }
        }
        if !changed {
            break;
        }
    }
    (b, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_badly_scaled_matrix_is_balanced_by_an_exact_similarity() {
        let a = DMatrix::from_row_slice(3, 3, &[1.0, 1e6, 0.0, 1e-6, 2.0, 1e4, 0.0, 1e-4, 3.0]);
        let (b, d) = balance(&a);
        for (i, di) in d.iter().enumerate() {
            assert_eq!(di.log2().fract(), 0.0, "power of two: {di}");
            for j in 0..3 {
                assert_eq!(b[(i, j)], a[(i, j)] / di * d[j], "exact similarity at ({i}, {j})");
            }
        }
        let norm = |m: &DMatrix<f64>| m.iter().map(|x| x.abs()).sum::<f64>();
        assert!(norm(&b) < 1e-3 * norm(&a), "balanced: {b}");
    }
}
