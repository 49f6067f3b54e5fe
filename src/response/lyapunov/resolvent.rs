//! The direct transfer evaluator `H(jω) = C (jωI − A)⁻¹ B` by one complex LU per ω: O(n³) an
//! evaluation, for small systems, tests and as an oracle independent of any eigen-analysis.

use nalgebra::{Complex, DMatrix};

use super::check::{finite, shape, square};
use super::error::LyapunovError;

/// `C (jωI − A)⁻¹ B` (p×k) for real A (n×n), B (n×k), C (p×n) and a finite ω (rad/s).
pub fn resolvent_transfer(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    c: &DMatrix<f64>,
    omega: f64,
) -> Result<DMatrix<Complex<f64>>, LyapunovError> {
    let n = square("A", a)?;
    shape("B", b, n, b.ncols())?;
    shape("C", c, c.nrows(), n)?;
    finite("A", a)?;
    finite("B", b)?;
    finite("C", c)?;
    if !omega.is_finite() {
        return Err(LyapunovError::InvalidInput {
            name: "omega",
            rule: format!("{omega} must be finite"),
        });
    }
    let shifted = DMatrix::from_fn(n, n, |i, j| Complex::new(-a[(i, j)], if i == j { omega } else { 0.0 }));
    let x = shifted
        .lu()
        .solve(&b.map(|v| Complex::new(v, 0.0)))
        .filter(|x| x.iter().all(|z| z.re.is_finite() && z.im.is_finite()))
        .ok_or(LyapunovError::NonFiniteIntegrand {
            what: "(jωI − A)⁻¹B (jω an eigenvalue of A)",
            omega,
        })?;
    Ok(c.map(|v| Complex::new(v, 0.0)) * x)
}
