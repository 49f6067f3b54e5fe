//! Rotational added inertia of a prolate spheroid (Lamb), MODEL.md section 5.1.
//!
//! For the spheroid of volume V and fineness ratio f = a/b:
//! `b = (3V/(4π f))^(1/3)`, `a = f b`, `e = sqrt(1 − 1/f²)`,
//! `α₀ = 2(1−e²)/e³ (½ ln((1+e)/(1−e)) − e)`,
//! `β₀ = 1/e² − (1−e²)/(2e³) ln((1+e)/(1−e))`,
//! `k' = e⁴(β₀−α₀) / ((2−e²)(2e² − (2−e²)(β₀−α₀)))`,
//! `ΔI_yy = ΔI_zz = k' ρV (a² + b²)/5`, `ΔI_xx = 0`; also `k₁ = α₀/(2−α₀)`,
//! `k₂ = β₀/(2−β₀)`. Units: kg·m².

/// Lamb's coefficients for a prolate spheroid of fineness ratio `f` (> 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LambCoefficients {
    pub k1: f64,
    pub k2: f64,
    pub k_prime: f64,
}

pub fn lamb_coefficients(f: f64) -> LambCoefficients {
    let e = (1.0 - 1.0 / (f * f)).sqrt();
    let log = ((1.0 + e) / (1.0 - e)).ln();
    let e2 = e * e;
    let e3 = e2 * e;
    let alpha0 = 2.0 * (1.0 - e2) / e3 * (0.5 * log - e);
    let beta0 = 1.0 / e2 - (1.0 - e2) / (2.0 * e3) * log;
    let d = beta0 - alpha0;
    let k_prime = e2 * e2 * d / ((2.0 - e2) * (2.0 * e2 - (2.0 - e2) * d));
    LambCoefficients {
        k1: alpha0 / (2.0 - alpha0),
        k2: beta0 / (2.0 - beta0),
        k_prime,
    }
}

/// (ΔI_xx, ΔI_yy, ΔI_zz) for volume `volume` [m³], air density `rho` and fineness `f`.
pub fn lamb_added_inertia(volume: f64, rho: f64, f: f64) -> [f64; 3] {
    let b = (3.0 * volume / (4.0 * std::f64::consts::PI * f)).cbrt();
    let a = f * b;
    let k = lamb_coefficients(f).k_prime;
    let d = k * rho * volume * (a * a + b * b) / 5.0;
    [0.0, d, d]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// MODEL.md 5.1 quotes f = 2.5 → k₁ = 0.156, k₂ = 0.762, k' = 0.365 (Lamb's table,
    /// three figures, so 5e-4 absolute).
    #[test]
    fn lamb_table_values_at_fineness_2_5() {
        let c = lamb_coefficients(2.5);
        assert!((c.k1 - 0.156).abs() < 5e-4, "k1 = {}", c.k1);
        assert!((c.k2 - 0.762).abs() < 5e-4, "k2 = {}", c.k2);
        assert!((c.k_prime - 0.365).abs() < 5e-4, "k' = {}", c.k_prime);
    }

    /// Sphere limit (f → 1): k₁ = k₂ = ½, k' → 0.
    #[test]
    fn sphere_limit() {
        let c = lamb_coefficients(1.0 + 1e-4);
        assert!((c.k1 - 0.5).abs() < 1e-3 && (c.k2 - 0.5).abs() < 1e-3);
        assert!(c.k_prime.abs() < 1e-3);
    }
}
