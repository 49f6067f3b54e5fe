//! The rational gust laws in dimensionless frequency `ŝ = τs` (RESPONSE.md sections 3.1–3.2),
//! for unit-intensity white noise (`E[n(t)n(t')] = δ(t − t')`, `|H(jω)|²/π = Φ(ω)`):
//! `H(s) = σ √τ · g · N(τs)/D(τs)`.
//!
//! | law          | g             | N(ŝ)                           | D(ŝ)                                     |
//! |--------------|---------------|--------------------------------|------------------------------------------|
//! | Dryden u     | √2            | 1                              | 1 + ŝ                                    |
//! | Dryden v, w  | 1             | 1 + √3 ŝ                       | (1 + ŝ)²                                 |
//! | von Kármán u | c_u √2        | 1 + 0.25ŝ                      | 1 + 1.357ŝ + 0.1987ŝ²                    |
//! | von Kármán v, w | c_v        | 1 + 2.7478ŝ + 0.3398ŝ²         | 1 + 2.9958ŝ + 1.9754ŝ² + 0.1539ŝ³        |
//!
//! - MIL-F-8785C prints the gains with an extra 1/√π, for noise of intensity π: the
//!   process is the same.
//! - **c factors** \[choice\]: with c = 1 the von Kármán variances are 0.9687σ² (u) and
//!   0.9623σ² (v, w), as the spec prints them to four digits. `c = (variance at c = 1)^−½`
//!   is computed here from the coefficients ([`white_noise_variance`]: 0.968713736 and
//!   0.962335912), so that σ is the true rms exactly; the printed 0.9687^−½ and 0.9623^−½
//!   would leave the variance 1.4e-5 and 3.7e-5 above σ².
//! - Kaimal's −5/3 law is not rational: [`TurbulenceError::NoRationalFilter`].
//!
//! Every law has relative degree 1 (no direct feed-through): gust velocities have finite
//! variance, their derivatives do not.

use super::error::TurbulenceError;
use super::spectrum::{Component, SpectrumKind};

/// One dimensionless law: `H(s) = σ √τ · gain · N(τs)/D(τs)`, polynomials in ascending
/// powers of ŝ, `D(0) = N(0) = 1`.
#[derive(Debug, Clone, PartialEq)]
pub struct RationalLaw {
    pub gain: f64,
    pub numerator: Vec<f64>,
    pub denominator: Vec<f64>,
}

const VK_U_NUM: [f64; 2] = [1.0, 0.25];
const VK_U_DEN: [f64; 3] = [1.0, 1.357, 0.1987];
const VK_V_NUM: [f64; 3] = [1.0, 2.7478, 0.3398];
const VK_V_DEN: [f64; 4] = [1.0, 2.9958, 1.9754, 0.1539];

/// The law of `kind`'s `component`, or `NoRationalFilter` for Kaimal.
pub fn rational_law(kind: SpectrumKind, component: Component) -> Result<RationalLaw, TurbulenceError> {
    let law = |gain: f64, num: &[f64], den: &[f64]| RationalLaw {
        gain,
        numerator: num.to_vec(),
        denominator: den.to_vec(),
    };
    let sqrt2 = std::f64::consts::SQRT_2;
    match (kind, component) {
        (SpectrumKind::Dryden, Component::U) => Ok(law(sqrt2, &[1.0], &[1.0, 1.0])),
        (SpectrumKind::Dryden, Component::V | Component::W) => Ok(law(1.0, &[1.0, 3f64.sqrt()], &[1.0, 2.0, 1.0])),
        (SpectrumKind::VonKarman, Component::U) => Ok(law(von_karman_c(component) * sqrt2, &VK_U_NUM, &VK_U_DEN)),
        (SpectrumKind::VonKarman, Component::V | Component::W) => {
            Ok(law(von_karman_c(component), &VK_V_NUM, &VK_V_DEN))
        }
        (SpectrumKind::KaimalIec, _) => Err(TurbulenceError::NoRationalFilter { kind }),
    }
}

/// The von Kármán c factor of `component`: `(variance at c = 1, σ = 1)^−½`.
pub fn von_karman_c(component: Component) -> f64 {
    let variance = match component {
        Component::U => 2.0 * white_noise_variance(&VK_U_NUM, &VK_U_DEN),
        Component::V | Component::W => white_noise_variance(&VK_V_NUM, &VK_V_DEN),
    };
    variance.sqrt().recip()
}

/// The stationary variance `(1/2π) ∫ |N(jx)/D(jx)|² dx` of a strictly proper
/// `N(ŝ)/D(ŝ)` (ascending coefficients, degree of D 1 to 3, D Hurwitz) driven by unit
/// white noise: the classical closed forms of the variance integrals I₁–I₃ (e.g. Åström
/// 1970, *Introduction to Stochastic Control Theory*), on the monic `(b_{m−1}ŝ^{m−1}+…+b₀)/(ŝ^m+…+a₀)`:
///
/// - m = 1: `b₀²/(2a₀)`;
/// - m = 2: `(b₁²a₀ + b₀²)/(2a₀a₁)`;
/// - m = 3: `(b₂²a₀a₁ + (b₁² − 2b₀b₂)a₀ + b₀²a₂)/(2a₀(a₁a₂ − a₀))`.
///
/// NaN for another degree or a numerator that is not of lower degree.
pub fn white_noise_variance(numerator: &[f64], denominator: &[f64]) -> f64 {
    let m = denominator.len().saturating_sub(1);
    if m == 0 || numerator.len() > m {
        return f64::NAN;
    }
    let lead = denominator[m];
    let a = |k: usize| denominator[k] / lead;
    let b = |k: usize| numerator.get(k).copied().unwrap_or(0.0) / lead;
    match m {
        1 => b(0).powi(2) / (2.0 * a(0)),
        2 => (b(1).powi(2) * a(0) + b(0).powi(2)) / (2.0 * a(0) * a(1)),
        3 => {
            (b(2).powi(2) * a(0) * a(1) + (b(1).powi(2) - 2.0 * b(0) * b(2)) * a(0) + b(0).powi(2) * a(2))
                / (2.0 * a(0) * (a(1) * a(2) - a(0)))
        }
        _ => f64::NAN,
    }
}
