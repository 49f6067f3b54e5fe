//! The modal route's solution ([`super::modal`]): the covariance P̃ in modal coordinates
//! `w = T⁻¹z`, `T = diag(V, I_m)`, and the real covariance `P = Re(T P̃ Tᴴ)`, with the two
//! products a caller needs without forming P: an output covariance `C P Cᵀ` as
//! `(CT) P̃ (CT)ᴴ`, and each coordinate's share of a scalar output's variance.

use nalgebra::{Complex, DMatrix, DVector};

use super::error::LyapunovError;
use super::solution::symmetrized;

#[derive(Debug, Clone, PartialEq)]
pub struct ModalSolution {
    /// P̃, (n+m)×(n+m) complex Hermitian: the modes first (in the caller's eigenvalue order),
    /// then the filter states.
    pub w_cov: DMatrix<Complex<f64>>,
    /// V (n×n), so that `T = diag(V, I_m)`.
    pub eigenvectors: DMatrix<Complex<f64>>,
    /// n.
    pub mechanical: usize,
    /// P = Re(T P̃ Tᴴ), symmetrized.
    pub p: DMatrix<f64>,
    /// The relative residual of p on A_a and BBᵀ ([`super::residual`]).
    pub residual: f64,
    /// `‖V‖_F‖V⁻¹‖_F`: an estimate of cond₂(V) (within a factor n).
    pub condition: f64,
    /// `‖Im T P̃ Tᴴ‖_F / ‖Re T P̃ Tᴴ‖_F` (round-off for a conjugation-closed eigen-set).
    pub imaginary: f64,
}

impl ModalSolution {
    /// The number of states, n + m.
    pub fn states(&self) -> usize {
        self.w_cov.nrows()
    }

    /// T = diag(V, I_m).
    pub fn t_matrix(&self) -> DMatrix<Complex<f64>> {
        let (n, total) = (self.mechanical, self.states());
        let mut t = DMatrix::<Complex<f64>>::identity(total, total);
        t.view_mut((0, 0), (n, n)).copy_from(&self.eigenvectors);
        t
    }

    /// C T for a real C with n + m columns.
    fn ct(&self, c: &DMatrix<f64>) -> Result<DMatrix<Complex<f64>>, LyapunovError> {
        let (n, total) = (self.mechanical, self.states());
        super::check::shape("c", c, c.nrows(), total)?;
        super::check::finite("c", c)?;
        let c = c.map(|v| Complex::new(v, 0.0));
        let mut ct = c.clone();
        ct.columns_mut(0, n).copy_from(&(c.columns(0, n) * &self.eigenvectors));
        Ok(ct)
    }

    /// `C P Cᵀ` (p×p, symmetrized) as `Re((CT) P̃ (CT)ᴴ)`, C real p×(n+m).
    pub fn output_covariance(&self, c: &DMatrix<f64>) -> Result<DMatrix<f64>, LyapunovError> {
        let ct = self.ct(c)?;
        Ok(symmetrized(&super::product::congruence(&ct, &self.w_cov).map(|z| z.re)))
    }

    /// The share of each w-coordinate i in the variance `c P cᵀ` of a scalar output c (n+m
    /// entries): `s_i = Re[(cT)_i Σ_j P̃_ij conj((cT)_j)]`. They sum to `c P cᵀ` exactly (up to
    /// round-off); a conjugate pair's two shares are equal and a caller adds them. A share may
    /// be negative (modes that interfere).
    pub fn shares(&self, c_row: &[f64]) -> Result<Vec<f64>, LyapunovError> {
        if c_row.len() != self.states() {
            return Err(LyapunovError::LengthMismatch {
                name: "c_row",
                len: c_row.len(),
                expected: self.states(),
            });
        }
        let ct = self.ct(&DMatrix::from_row_slice(1, c_row.len(), c_row))?;
        let ct = DVector::from_iterator(ct.len(), ct.iter().copied());
        let weighted = &self.w_cov * ct.conjugate();
        Ok(ct.iter().zip(weighted.iter()).map(|(a, b)| (a * b).re).collect())
    }
}
