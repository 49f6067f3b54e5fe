//! The exact discrete system of a stationary Gauss–Markov process `ż = A z + w` sampled at
//! Δt: `z_{k+1} = Φ z_k + L ε_k`, `ε_k ~ N(0, I)`, with `Φ = e^{AΔt}` and
//! `L Lᵀ = Q_d = P − Φ P Φᵀ`, where P (r×r) is the stationary covariance
//! (`A P + P Aᵀ + Q = 0`). The identity is exact for a stationary process: `P = Φ P Φᵀ + Q_d`
//! is the covariance one step on. It needs no Q, but loses digits when Δt is short against a
//! time constant (`Q_d ≈ 2|λ|Δt P` is a difference of nearly equal matrices); the clipped
//! fraction reports that loss.
//!
//! Factors come from the symmetric eigen-decomposition (nalgebra `SymmetricEigen`,
//! `M = V Λ Vᵀ`, `F = V √max(Λ, 0)`, columns of zero eigenvalues dropped), which accepts a
//! semidefinite matrix where a Cholesky factor would fail. Negative eigenvalues are
//! round-off; they are clipped to zero and `Σ|negative| / trace` is reported.
//!
//! A is checked to be Hurwitz through Φ: `‖Φ^(2^k)‖₁ < ½` for some k ≤ 64 proves the
//! spectral radius of Φ below 1, i.e. every eigenvalue of A in the open left half plane.

use nalgebra::{DMatrix, SymmetricEigen};

use super::dense::{check_finite, check_finite_result, check_shape, check_symmetric, mul, one_norm, symmetric_part};
use super::error::MonteCarloError;
use super::expm::expm;

/// P must be symmetric within this fraction of its largest entry (a Lyapunov solver's
/// round-off, ~1e-14; a larger asymmetry is a wrong input).
const P_SYMMETRY: f64 = 1e-8;

/// Squarings of Φ tried before A is declared not Hurwitz (Φ^(2^64): 1.8e19 steps).
const MAX_SQUARINGS: u32 = 64;

/// The exact discrete system and the factors that drive it.
#[derive(Debug, Clone)]
pub struct DiscreteSystem {
    /// `Φ = e^{AΔt}`.
    pub phi: DMatrix<f64>,
    /// `Q_d = P − Φ P Φᵀ`, symmetrized.
    pub q_d: DMatrix<f64>,
    /// `L` (r×m, m ≤ r) with `L Lᵀ = Q_d` after clipping.
    pub noise_factor: DMatrix<f64>,
    /// `F` (r×m′) with `F Fᵀ = P` after clipping: `z₀ = F ξ` starts a stationary record.
    pub initial_factor: DMatrix<f64>,
    /// `Σ|negative eigenvalues of Q_d| / trace Q_d` (0 when none is negative).
    pub clipped_fraction: f64,
    /// The same for P.
    pub initial_clipped_fraction: f64,
}

/// The discrete system of A (r×r, Hurwitz) with stationary covariance P at step `dt`.
pub fn discrete_system(a: &DMatrix<f64>, p: &DMatrix<f64>, dt: f64) -> Result<DiscreteSystem, MonteCarloError> {
    let r = a.nrows();
    check_shape("A", a, r, r, "a square matrix")?;
    if r == 0 {
        return Err(MonteCarloError::Shape {
            what: "A",
            rows: 0,
            columns: 0,
            expected: "at least one state".into(),
        });
    }
    check_shape("P", p, r, r, &format!("{r}×{r}, the shape of A"))?;
    check_finite("A", a)?;
    check_finite("P", p)?;
    if !(dt.is_finite() && dt > 0.0) {
        return Err(MonteCarloError::BadDt { dt });
    }
    check_symmetric("P", p, P_SYMMETRY)?;
    let p = symmetric_part(p);
    let phi = expm(&(a * dt))?;
    check_hurwitz(&phi, dt)?;
    let q_d = symmetric_part(&(&p - mul(&mul(&phi, &p), &phi.transpose())));
    check_finite_result("Q_d", &q_d)?;
    let (noise_factor, clipped_fraction) = factor("Q_d", &q_d)?;
    let (initial_factor, initial_clipped_fraction) = factor("P", &p)?;
    Ok(DiscreteSystem {
        phi,
        q_d,
        noise_factor,
        initial_factor,
        clipped_fraction,
        initial_clipped_fraction,
    })
}

/// Some `‖Φ^(2^k)‖₁ < ½`, else not Hurwitz.
fn check_hurwitz(phi: &DMatrix<f64>, dt: f64) -> Result<(), MonteCarloError> {
    let mut power = phi.clone();
    let mut last_norm = one_norm(&power);
    for squarings in 0..=MAX_SQUARINGS {
        if last_norm < 0.5 {
            return Ok(());
        }
        if !last_norm.is_finite() || squarings == MAX_SQUARINGS {
            return Err(MonteCarloError::NotHurwitz {
                dt,
                squarings,
                last_norm,
            });
        }
        power = mul(&power, &power);
        last_norm = one_norm(&power);
    }
    unreachable!("the loop returns at MAX_SQUARINGS")
}

/// `F` with `F Fᵀ = M` (negative eigenvalues clipped, zero columns dropped) and the clipped
/// fraction `Σ|negative| / trace M`.
fn factor(what: &'static str, m: &DMatrix<f64>) -> Result<(DMatrix<f64>, f64), MonteCarloError> {
    let r = m.nrows();
    let eigen = SymmetricEigen::new(m.clone());
    check_finite_result(what, &eigen.eigenvectors)?;
    let values = eigen.eigenvalues.as_slice();
    let negative: f64 = values.iter().filter(|v| **v < 0.0).map(|v| -v).sum();
    let trace: f64 = values.iter().sum();
    if !trace.is_finite() {
        return Err(MonteCarloError::NonFiniteResult {
            what,
            row: 0,
            column: 0,
            value: trace,
        });
    }
    let clipped_fraction = if negative == 0.0 {
        0.0
    } else if trace > 0.0 {
        negative / trace
    } else {
        return Err(MonteCarloError::NotCovariance { what, trace, negative });
    };
    let kept: Vec<usize> = (0..r).filter(|&j| values[j] > 0.0).collect();
    let f = DMatrix::from_fn(r, kept.len(), |i, c| {
        eigen.eigenvectors[(i, kept[c])] * values[kept[c]].sqrt()
    });
    Ok((f, clipped_fraction))
}
