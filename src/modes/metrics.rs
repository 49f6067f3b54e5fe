//! Modal metrics of an eigenvalue (MODEL.md section 10).
//!
//! For `λ = σ ± i ω_d`: `ω_n = |λ|` [rad/s], `ζ = −σ/ω_n` (positive = damped),
//! `τ_n = 2π/ω_n`, `τ_d = 2π/ω_d` [s]; a real eigenvalue gives the time to half
//! (σ < 0) or double (σ > 0) amplitude `ln 2/|σ|`. A real part within the neutral band
//! (|σ| ≤ max(neutral rate, 10 × finite-difference uncertainty)) is neutral: zero wind
//! has no aerodynamic damping and a neutral yaw.

use nalgebra::Complex;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stability {
    Stable,
    Neutral,
    Unstable,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ModeMetrics {
    pub sigma: f64,
    pub omega_d: f64,
    pub omega_n: f64,
    /// None for λ = 0 (|λ| within the neutral band).
    pub zeta: Option<f64>,
    /// None for λ = 0 (|λ| within the neutral band) and for a real eigenvalue.
    pub period_n: Option<f64>,
    /// None for a real eigenvalue.
    pub period_d: Option<f64>,
    /// Real, decaying eigenvalues only.
    pub time_to_half: Option<f64>,
    /// Real, growing eigenvalues only.
    pub time_to_double: Option<f64>,
    pub stability: Stability,
}

impl ModeMetrics {
    /// Metrics of `lambda` (its ω_d is taken as |Im λ|), neutral within `neutral_band`.
    pub fn of(lambda: Complex<f64>, neutral_band: f64) -> Self {
        let sigma = lambda.re;
        let omega_d = lambda.im.abs();
        let omega_n = lambda.norm();
        let tau = std::f64::consts::TAU;
        let real = omega_d == 0.0;
        // A zero eigenvalue (within the neutral band): no frequency, damping or period.
        let zero = omega_n <= neutral_band;
        let stability = if sigma.abs() <= neutral_band {
            Stability::Neutral
        } else if sigma < 0.0 {
            Stability::Stable
        } else {
            Stability::Unstable
        };
        let ln2 = std::f64::consts::LN_2;
        Self {
            sigma,
            omega_d,
            omega_n,
            zeta: (!zero).then(|| -sigma / omega_n),
            // A real root does not oscillate: its time constant is the time to half/double.
            period_n: (!zero && !real).then(|| tau / omega_n),
            period_d: (!zero && !real).then(|| tau / omega_d),
            time_to_half: (!zero && real && sigma < 0.0).then(|| ln2 / -sigma),
            time_to_double: (!zero && real && sigma > 0.0).then(|| ln2 / sigma),
            stability,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn damped_oscillator() {
        // ω_n = 2, ζ = 0.1: λ = −0.2 ± i 2 sqrt(0.99).
        let m = ModeMetrics::of(Complex::new(-0.2, 2.0 * 0.99f64.sqrt()), 1e-9);
        assert!((m.omega_n - 2.0).abs() < 1e-12);
        assert!((m.zeta.unwrap() - 0.1).abs() < 1e-12);
        assert!((m.period_n.unwrap() - std::f64::consts::PI).abs() < 1e-12);
        assert_eq!(m.stability, Stability::Stable);
        assert!(m.time_to_half.is_none());
    }

    #[test]
    fn real_and_zero_eigenvalues() {
        let grow = ModeMetrics::of(Complex::new(0.5, 0.0), 1e-9);
        assert_eq!(grow.stability, Stability::Unstable);
        assert!((grow.time_to_double.unwrap() - 2f64.ln() / 0.5).abs() < 1e-12);
        assert!(grow.period_d.is_none() && grow.period_n.is_none());
        let zero = ModeMetrics::of(Complex::new(0.0, 0.0), 1e-9);
        assert_eq!(zero.stability, Stability::Neutral);
        assert!(zero.zeta.is_none() && zero.period_n.is_none());
    }
}
