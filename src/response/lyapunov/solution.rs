//! A solution of `A P + P Aᵀ + Q = 0` with its accuracy and cost.

use nalgebra::DMatrix;

#[derive(Debug, Clone, PartialEq)]
pub struct LyapunovSolution {
    /// P, symmetric (symmetrized exactly: `(P + Pᵀ)/2`).
    pub p: DMatrix<f64>,
    /// Iterations the route used (0 for a direct route).
    pub iterations: usize,
    /// `‖AP + PAᵀ + Q‖_F / (2‖A‖_F‖P‖_F + ‖Q‖_F)` ([`super::residual`]).
    pub residual: f64,
}

/// `(m + mᵀ)/2`.
pub fn symmetrized(m: &DMatrix<f64>) -> DMatrix<f64> {
    (m + m.transpose()) * 0.5
}
