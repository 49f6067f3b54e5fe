//! Dense products in one fixed order, so that every result is bit-identical on every
//! machine: nalgebra's `DMatrix` product calls `matrixmultiply`, whose kernel (and so its
//! summation order and use of FMA) is chosen at run time from the CPU's features. Here each
//! entry of `A B` is `Σ_k a_ik b_kj` summed over `k` ascending, one rounding per operation
//! (Rust never contracts `a * b + c` into an FMA). Also the checks shared by the module:
//! finiteness, shape, symmetry.

use nalgebra::DMatrix;

use super::error::MonteCarloError;

/// `A B`, column by column: `c[:, j] += a[:, k] b[k, j]` for `k` ascending (contiguous
/// columns, so the compiler can vectorise without changing any entry's order).
pub fn mul(a: &DMatrix<f64>, b: &DMatrix<f64>) -> DMatrix<f64> {
    assert_eq!(a.ncols(), b.nrows(), "mul: inner dimensions");
    let (n, m) = (a.nrows(), b.ncols());
    let mut c = DMatrix::zeros(n, m);
    let a_s = a.as_slice();
    for j in 0..m {
        let c_col = &mut c.as_mut_slice()[j * n..(j + 1) * n];
        for k in 0..a.ncols() {
            let bkj = b[(k, j)];
            let a_col = &a_s[k * n..(k + 1) * n];
            for (ci, ai) in c_col.iter_mut().zip(a_col) {
                *ci += ai * bkj;
            }
        }
    }
    c
}

/// `y = A x` in the same order as [`mul`] (into a caller's buffer, no allocation).
pub fn mul_vec_into(a: &DMatrix<f64>, x: &[f64], y: &mut [f64]) {
    let n = a.nrows();
    debug_assert_eq!(a.ncols(), x.len());
    debug_assert_eq!(y.len(), n);
    y.fill(0.0);
    add_mul_vec(a, x, y);
}

/// `y += A x` in the same order as [`mul`].
pub fn add_mul_vec(a: &DMatrix<f64>, x: &[f64], y: &mut [f64]) {
    let n = a.nrows();
    let a_s = a.as_slice();
    for (k, xk) in x.iter().enumerate() {
        let a_col = &a_s[k * n..(k + 1) * n];
        for (yi, ai) in y.iter_mut().zip(a_col) {
            *yi += ai * xk;
        }
    }
}

/// The induced 1-norm `max_j Σ_i |a_ij|`.
pub fn one_norm(a: &DMatrix<f64>) -> f64 {
    a.column_iter()
        .map(|c| c.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// `(A + Aᵀ)/2`.
pub fn symmetric_part(a: &DMatrix<f64>) -> DMatrix<f64> {
    DMatrix::from_fn(a.nrows(), a.ncols(), |i, j| 0.5 * (a[(i, j)] + a[(j, i)]))
}

/// Every entry finite, else the first (column-major) that is not, as an input error.
pub fn check_finite(what: &'static str, a: &DMatrix<f64>) -> Result<(), MonteCarloError> {
    match first_non_finite(a) {
        Some((row, column, value)) => Err(MonteCarloError::NonFiniteInput {
            what,
            row,
            column,
            value,
        }),
        None => Ok(()),
    }
}

/// Every entry finite, else the first that is not, as a result (overflow) error.
pub fn check_finite_result(what: &'static str, a: &DMatrix<f64>) -> Result<(), MonteCarloError> {
    match first_non_finite(a) {
        Some((row, column, value)) => Err(MonteCarloError::NonFiniteResult {
            what,
            row,
            column,
            value,
        }),
        None => Ok(()),
    }
}

fn first_non_finite(a: &DMatrix<f64>) -> Option<(usize, usize, f64)> {
    let n = a.nrows().max(1);
    a.as_slice()
        .iter()
        .position(|v| !v.is_finite())
        .map(|k| (k % n, k / n, a.as_slice()[k]))
}

/// `a` is `rows`×`columns`, else a shape error with `expected` as the rule.
pub fn check_shape(
    what: &'static str,
    a: &DMatrix<f64>,
    rows: usize,
    columns: usize,
    expected: &str,
) -> Result<(), MonteCarloError> {
    if a.nrows() == rows && a.ncols() == columns {
        Ok(())
    } else {
        Err(MonteCarloError::Shape {
            what,
            rows: a.nrows(),
            columns: a.ncols(),
            expected: expected.to_string(),
        })
    }
}

/// Symmetric within `relative × max|a_ij|` (a covariance from a solver carries round-off;
/// anything larger is a wrong input, not round-off).
pub fn check_symmetric(what: &'static str, a: &DMatrix<f64>, relative: f64) -> Result<(), MonteCarloError> {
    let scale = a.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let tolerance = relative * scale;
    for j in 0..a.ncols() {
        for i in 0..j {
            let asymmetry = (a[(i, j)] - a[(j, i)]).abs();
            if asymmetry > tolerance {
                return Err(MonteCarloError::NotSymmetric {
                    what,
                    row: i,
                    column: j,
                    asymmetry,
                    tolerance,
                });
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_match_nalgebra_to_round_off() {
        let a = DMatrix::from_fn(5, 3, |i, j| (i as f64 + 1.0) * 0.3 - j as f64 * 0.7);
        let b = DMatrix::from_fn(3, 4, |i, j| (i * j) as f64 * 0.11 - 0.5);
        let diff = (mul(&a, &b) - &a * &b).abs().max();
        assert!(diff < 1e-14, "mul differs from nalgebra by {diff}");
        let x = [0.5, -1.5, 2.0];
        let mut y = [0.0; 5];
        mul_vec_into(&a, &x, &mut y);
        let expected = &a * nalgebra::DVector::from_column_slice(&x);
        for (yi, ei) in y.iter().zip(expected.iter()) {
            assert!((yi - ei).abs() < 1e-14);
        }
        assert_eq!(one_norm(&DMatrix::from_row_slice(2, 2, &[1.0, -4.0, -2.0, 1.0])), 5.0);
    }

    #[test]
    fn checks_name_the_entry() {
        let mut a = DMatrix::<f64>::identity(3, 3);
        a[(2, 1)] = f64::NAN;
        assert!(matches!(
            check_finite("A", &a),
            Err(MonteCarloError::NonFiniteInput { row: 2, column: 1, .. })
        ));
        let mut s = DMatrix::<f64>::identity(3, 3);
        s[(0, 2)] = 1e-3;
        assert!(matches!(
            check_symmetric("P", &s, 1e-8),
            Err(MonteCarloError::NotSymmetric { row: 0, column: 2, .. })
        ));
        assert!(check_shape("C", &s, 3, 2, "k×3").is_err());
    }
}
