//! The modal route's solution with P formed ([`super::modal::modal_lyapunov`]): the factored
//! covariance P̃ ([`super::modal_covariance`]), the real covariance `P = Re(T P̃ Tᴴ)` and its
//! exact relative residual. The output products read P̃, never P.

use nalgebra::{Complex, DMatrix};

use super::error::LyapunovError;
use super::modal_covariance::ModalCovariance;

#[derive(Debug, Clone, PartialEq)]
pub struct ModalSolution {
    /// P̃ and V, with the probe estimates.
    pub modal: ModalCovariance,
    /// P = Re(T P̃ Tᴴ), symmetrized.
    pub p: DMatrix<f64>,
    /// The relative residual of p on A_a and BBᵀ ([`super::residual`]), exact.
    pub residual: f64,
    /// `‖V‖_F‖V⁻¹‖_F`: an estimate of cond₂(V) (within a factor n).
    pub condition: f64,
    /// `‖Im T P̃ Tᴴ‖_F / ‖Re T P̃ Tᴴ‖_F` (round-off for a conjugation-closed eigen-set), exact.
    pub imaginary: f64,
}

impl ModalSolution {
    /// The number of states, n + m.
    pub fn states(&self) -> usize {
        self.modal.states()
    }

    /// T = diag(V, I_m).
    pub fn t_matrix(&self) -> DMatrix<Complex<f64>> {
        self.modal.t_matrix()
    }

    /// `C P Cᵀ` (p×p, symmetrized) as `Re((CT) P̃ (CT)ᴴ)`, C real p×(n+m).
    pub fn output_covariance(&self, c: &DMatrix<f64>) -> Result<DMatrix<f64>, LyapunovError> {
        self.modal.output_covariance(c)
    }

    /// Each w-coordinate's share of the variance of the scalar output `c_row`
    /// ([`ModalCovariance::shares`]).
    pub fn shares(&self, c_row: &[f64]) -> Result<Vec<f64>, LyapunovError> {
        self.modal.shares(c_row)
    }
}
