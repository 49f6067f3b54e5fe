//! Shared helpers of the `monte_carlo_*` tests: stable systems with a known stationary
//! covariance, random matrices from the module's own portable generator.
#![allow(dead_code)]

use aerostab::response::monte_carlo::rng::{Normal, Xoshiro256StarStar};
use nalgebra::DMatrix;

/// A matrix of N(0, 1) entries from `seed`.
pub fn random_matrix(rows: usize, columns: usize, seed: u64) -> DMatrix<f64> {
    let mut normal = Normal::new(Xoshiro256StarStar::seed_from_u64(seed));
    DMatrix::from_fn(rows, columns, |_, _| normal.sample())
}

/// A random orthogonal matrix (the Q of a QR of a random matrix).
pub fn random_orthogonal(n: usize, seed: u64) -> DMatrix<f64> {
    random_matrix(n, n, seed).qr().q()
}

/// `‖x − y‖_max / ‖y‖_max`.
pub fn relative_error(x: &DMatrix<f64>, y: &DMatrix<f64>) -> f64 {
    (x - y).abs().max() / y.abs().max()
}

/// Oscillators `ẍ + 2ζω ẋ + ω² x = w`, `E[w w'] = W δ`, states (x, ẋ) per oscillator:
/// A block-diagonal and its stationary covariance, `σ_x² = W/(4ζω³)`, `σ_ẋ² = W/(4ζω)`,
/// `E[x ẋ] = 0` (Crandall & Mark 1963).
pub fn oscillators(omegas: &[f64], zetas: &[f64], w: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = 2 * omegas.len();
    let mut a = DMatrix::zeros(n, n);
    let mut p = DMatrix::zeros(n, n);
    for (j, (&om, &ze)) in omegas.iter().zip(zetas).enumerate() {
        let i = 2 * j;
        a[(i, i + 1)] = 1.0;
        a[(i + 1, i)] = -om * om;
        a[(i + 1, i + 1)] = -2.0 * ze * om;
        p[(i, i)] = w / (4.0 * ze * om * om * om);
        p[(i + 1, i + 1)] = w / (4.0 * ze * om);
    }
    (a, p)
}

/// `(T A Tᵀ, T P Tᵀ)` for a random orthogonal T: the same process in rotated coordinates
/// (P stays the stationary covariance of the rotated A, now with off-diagonal terms).
pub fn rotated(a: &DMatrix<f64>, p: &DMatrix<f64>, seed: u64) -> (DMatrix<f64>, DMatrix<f64>) {
    let t = random_orthogonal(a.nrows(), seed);
    let p = &t * p * t.transpose();
    (&t * a * t.transpose(), (&p + p.transpose()) * 0.5)
}

/// The stationary covariance `A P + P Aᵀ + Q = 0` by the Kronecker form (small r only).
pub fn lyapunov(a: &DMatrix<f64>, q: &DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows();
    let ident = DMatrix::<f64>::identity(n, n);
    let k = ident.kronecker(a) + a.kronecker(&ident);
    let rhs = nalgebra::DVector::from_iterator(n * n, q.iter().map(|v| -v));
    let x = k.lu().solve(&rhs).expect("A is Hurwitz");
    let p = DMatrix::from_column_slice(n, n, x.as_slice());
    (&p + p.transpose()) * 0.5
}
