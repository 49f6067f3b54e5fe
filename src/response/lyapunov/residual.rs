//! The relative residual of a Lyapunov solution, the one accuracy measure every route reports:
//!
//! `‖A P + P Aᵀ + Q‖_F / (2‖A‖_F‖P‖_F + ‖Q‖_F)`
//!
//! A backward-stable solver gives a few units of round-off (≈ 1e-16 × a modest factor); the
//! denominator bounds the numerator's terms, so the measure lies in [0, 1] for any P.

use nalgebra::DMatrix;

/// The relative residual of `P` in `A P + P Aᵀ + Q = 0` (square, equal shapes; the caller
/// has checked them; P need not be symmetric). 0 when A, P and Q are all zero.
pub fn relative_residual(a: &DMatrix<f64>, p: &DMatrix<f64>, q: &DMatrix<f64>) -> f64 {
    let r = a * p + p * a.transpose() + q;
    let denominator = 2.0 * a.norm() * p.norm() + q.norm();
    if denominator == 0.0 {
        0.0
    } else {
        r.norm() / denominator
    }
}
