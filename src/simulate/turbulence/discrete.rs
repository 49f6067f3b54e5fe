//! The linear simulation's own discrete system, exactly: one classical RK4 step of
//! `ż = A z + B n` with the noise held over the step is the linear map
//!
//! ```text
//! z_{k+1} = Φ z_k + Γ n_k,   Φ = Σ_{j=0}^{4} (hA)^j / j!,   Γ = h Σ_{j=0}^{3} (hA)^j / (j+1)! · B
//! ```
//!
//! (RK4 reproduces the exponential's Taylor series to fourth order, and its input term
//! to the same order). With `n_k ~ N(0, I/h)` its stationary covariance solves the
//! discrete Lyapunov equation `P_d = Φ P_d Φᵀ + Γ Γᵀ / h`, summed here by Smith's
//! doubling (`P ← P + M P Mᵀ`, `M ← M²` from `P = ΓΓᵀ/h`, `M = Φ`) until ‖M‖∞ < 1e-18.
//!
//! `C P_d Cᵀ` is what the linear simulation's sample variances estimate without bias
//! (once stationary): its departure from the continuous Lyapunov covariance `C P Cᵀ` is
//! the discretization bias of the zero-order-held noise at step h (for one real mode λ,
//! `P_d/P = 2 tanh(λh/2)/(λh) ≈ 1 − (λh)²/12`, before RK4's own error).

use nalgebra::DMatrix;

/// The RK4 map of one step h.
#[derive(Debug, Clone)]
pub struct Rk4Map {
    pub phi: DMatrix<f64>,
    pub gamma: DMatrix<f64>,
}

/// Φ and Γ of one RK4 step h of `ż = a z + b n`.
pub fn rk4_map(a: &DMatrix<f64>, b: &DMatrix<f64>, h: f64) -> Rk4Map {
    let n = a.nrows();
    let ha = a * h;
    let identity = DMatrix::<f64>::identity(n, n);
    // Horner: ψ = I + X/2 + X²/6 + X³/24, Φ = I + X ψ.
    let inner = &identity / 6.0 + &ha / 24.0;
    let mid = &identity / 2.0 + &ha * inner;
    let psi = &identity + &ha * mid;
    let phi = &identity + &ha * &psi;
    let gamma = psi * b * h;
    Rk4Map { phi, gamma }
}

/// The doubling did not converge: Φ is not a contraction (it is, for h|λ|max ≤ 1 on a
/// Hurwitz matrix).
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("the discrete Lyapunov sum did not converge in {iterations} doublings (‖Φ^(2^k)‖∞ = {remaining:e}): the RK4 map is not a contraction")]
pub struct NotContracting {
    pub iterations: usize,
    pub remaining: f64,
}

/// At most this many doublings (2^80 steps).
const MAX_DOUBLINGS: usize = 80;

/// The stationary covariance of `z_{k+1} = Φ z_k + Γ n_k`, `n_k ~ N(0, I/h)`.
pub fn stationary_covariance(map: &Rk4Map, h: f64) -> Result<DMatrix<f64>, NotContracting> {
    let mut p = &map.gamma * map.gamma.transpose() / h;
    let mut m = map.phi.clone();
    for _ in 0..MAX_DOUBLINGS {
        p = &p + &m * &p * m.transpose();
        m = &m * &m;
        let norm = m
            .row_iter()
            .map(|r| r.iter().map(|v| v.abs()).sum::<f64>())
            .fold(0.0, f64::max);
        if !norm.is_finite() {
            break;
        }
        if norm < 1e-18 {
            // Symmetrize the round-off.
            return Ok((&p + p.transpose()) * 0.5);
        }
    }
    let remaining = m
        .row_iter()
        .map(|r| r.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    Err(NotContracting {
        iterations: MAX_DOUBLINGS,
        remaining,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A scalar mode: Φ, Γ are the Taylor polynomials, and P_d is the geometric sum
    /// Γ²/(h(1 − Φ²)) to round-off.
    #[test]
    fn scalar_mode_has_the_geometric_sum() {
        let (lambda, b, h) = (-3.0, 2.0, 0.1);
        let map = rk4_map(&DMatrix::from_element(1, 1, lambda), &DMatrix::from_element(1, 1, b), h);
        let x: f64 = lambda * h;
        let phi = 1.0 + x + x * x / 2.0 + x.powi(3) / 6.0 + x.powi(4) / 24.0;
        let gamma = h * b * (1.0 + x / 2.0 + x * x / 6.0 + x.powi(3) / 24.0);
        assert!((map.phi[(0, 0)] - phi).abs() < 1e-15);
        assert!((map.gamma[(0, 0)] - gamma).abs() < 1e-15);
        let p = stationary_covariance(&map, h).unwrap()[(0, 0)];
        let exact = gamma * gamma / (h * (1.0 - phi * phi));
        assert!((p / exact - 1.0).abs() < 1e-13, "{p} vs {exact}");
        // Near the continuous b²/(2|λ|), with the ZOH bias ≈ −(λh)²/12 = −0.75 %.
        let continuous = b * b / (2.0 * -lambda);
        assert!((p / continuous - 1.0 + x * x / 12.0).abs() < 2e-3, "{}", p / continuous);
    }

    /// A growing mode never contracts: refused, not looped forever.
    #[test]
    fn growing_mode_is_refused() {
        let map = rk4_map(
            &DMatrix::from_element(1, 1, 0.01),
            &DMatrix::from_element(1, 1, 1.0),
            1e-3,
        );
        assert!(stationary_covariance(&map, 1e-3).is_err());
    }
}
