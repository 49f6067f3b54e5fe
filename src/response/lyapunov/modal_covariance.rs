//! The modal route's covariance in factored form ([`super::modal`]): P̃, the covariance of the
//! modal coordinates `w = T⁻¹z`, `T = diag(V, I_m)`, never multiplied out. What a caller needs
//! is read from it without forming the real covariance `P = Re(T P̃ Tᴴ)` (an O(n³) product):
//!
//! - an output covariance `C P Cᵀ = Re((CT) P̃ (CT)ᴴ)`, `CT = [C_x V, C_ξ]`: O(p n²) for p
//!   outputs, with each coordinate's share of every output's variance from the same product;
//! - P applied to real vectors, `P G = Re(T P̃ Tᴴ G)`: O(n² k) for k columns (the probe
//!   residual, [`super::probe`]);
//! - P itself, [`ModalCovariance::full`], for a caller that really needs it (O(n³)).

use nalgebra::{Complex, DMatrix, DVector};

use super::error::LyapunovError;
use super::product::{adjoint_times_real, congruence, product, real_times_complex};
use super::solution::symmetrized;

type C64 = Complex<f64>;

#[derive(Debug, Clone, PartialEq)]
pub struct ModalCovariance {
    /// P̃, (n+m)×(n+m) complex Hermitian: the modes first (in the caller's eigenvalue order),
    /// then the filter states.
    pub w_cov: DMatrix<C64>,
    /// V (n×n), so that `T = diag(V, I_m)`.
    pub eigenvectors: DMatrix<C64>,
    /// n.
    pub mechanical: usize,
    /// `‖V‖_F‖V⁻¹‖_F`: an estimate of cond₂(V) (within a factor n).
    pub condition: f64,
    /// The probe estimate of the relative residual of P on A_a and BBᵀ ([`super::probe`]).
    pub residual: f64,
    /// The probe estimate of `‖Im T P̃ Tᴴ‖_F / ‖Re T P̃ Tᴴ‖_F` ([`super::probe`]).
    pub imaginary: f64,
}

/// Output covariances and shares read from P̃ ([`ModalCovariance::output_shares`]).
#[derive(Debug, Clone, PartialEq)]
pub struct OutputShares {
    /// `C P Cᵀ`, p×p, symmetrized.
    pub covariance: DMatrix<f64>,
    /// Per output k, per w-coordinate i: `Re[(CT)_ki Σ_j P̃_ij conj((CT)_kj)]`; they sum to
    /// `(C P Cᵀ)_kk` (up to round-off).
    pub shares: Vec<Vec<f64>>,
}

impl ModalCovariance {
    /// The number of states, n + m.
    pub fn states(&self) -> usize {
        self.w_cov.nrows()
    }

    /// T = diag(V, I_m).
    pub fn t_matrix(&self) -> DMatrix<C64> {
        let (n, total) = (self.mechanical, self.states());
        let mut t = DMatrix::<C64>::identity(total, total);
        t.view_mut((0, 0), (n, n)).copy_from(&self.eigenvectors);
        t
    }

    /// C T for a real C with n + m columns.
    fn ct(&self, c: &DMatrix<f64>) -> Result<DMatrix<C64>, LyapunovError> {
        let (n, total) = (self.mechanical, self.states());
        super::check::shape("c", c, c.nrows(), total)?;
        super::check::finite("c", c)?;
        let mut ct = c.map(|v| Complex::new(v, 0.0));
        ct.columns_mut(0, n)
            .copy_from(&real_times_complex(&c.columns(0, n).clone_owned(), &self.eigenvectors));
        Ok(ct)
    }

    /// `C P Cᵀ` (p×p, symmetrized) as `Re((CT) P̃ (CT)ᴴ)`, C real p×(n+m).
    pub fn output_covariance(&self, c: &DMatrix<f64>) -> Result<DMatrix<f64>, LyapunovError> {
        Ok(self.output_shares(c)?.covariance)
    }

    /// `C P Cᵀ` and every output's coordinate shares, from the one product `X = P̃ (CT)ᴴ`:
    /// `C P Cᵀ = Re((CT) X)`, share `s_ki = Re((CT)_ki X_ik)`.
    pub fn output_shares(&self, c: &DMatrix<f64>) -> Result<OutputShares, LyapunovError> {
        let ct = self.ct(c)?;
        let x = product(&self.w_cov, &ct.adjoint());
        let covariance = symmetrized(&product(&ct, &x).map(|z| z.re));
        let shares = (0..ct.nrows())
            .map(|k| (0..ct.ncols()).map(|i| (ct[(k, i)] * x[(i, k)]).re).collect())
            .collect();
        Ok(OutputShares { covariance, shares })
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

    /// `T P̃ Tᴴ G` for a real G with n + m rows (the caller has checked the shape): its real
    /// part is P G, its imaginary part round-off for a conjugation-closed eigen-set.
    pub fn apply(&self, g: &DMatrix<f64>) -> DMatrix<C64> {
        let (n, total) = (self.mechanical, self.states());
        assert_eq!(g.nrows(), total, "apply: rows");
        let mut tg = g.map(|v| Complex::new(v, 0.0));
        tg.rows_mut(0, n)
            .copy_from(&adjoint_times_real(&self.eigenvectors, &g.rows(0, n).clone_owned()));
        let mut out = product(&self.w_cov, &tg);
        let top = product(&self.eigenvectors, &out.rows(0, n).clone_owned());
        out.rows_mut(0, n).copy_from(&top);
        out
    }

    /// P = Re(T P̃ Tᴴ), symmetrized, and `‖Im T P̃ Tᴴ‖_F / ‖Re T P̃ Tᴴ‖_F` (O(n³)).
    pub fn full(&self) -> (DMatrix<f64>, f64) {
        let (n, total) = (self.mechanical, self.states());
        let m = total - n;
        let v = &self.eigenvectors;
        let p_qq = self.w_cov.view((0, 0), (n, n)).clone_owned();
        let p_qx = self.w_cov.view((0, n), (n, m)).clone_owned();
        let vp = product(v, &p_qx);
        let mut full = DMatrix::<C64>::zeros(total, total);
        full.view_mut((0, 0), (n, n)).copy_from(&congruence(v, &p_qq));
        full.view_mut((0, n), (n, m)).copy_from(&vp);
        full.view_mut((n, 0), (m, n)).copy_from(&vp.adjoint());
        full.view_mut((n, n), (m, m))
            .copy_from(&self.w_cov.view((n, n), (m, m)));
        let real = full.map(|c| c.re);
        let imaginary = if real.norm() > 0.0 {
            full.map(|c| c.im).norm() / real.norm()
        } else {
            0.0
        };
        (symmetrized(&real), imaginary)
    }
}
