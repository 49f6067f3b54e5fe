//! The turbulence spectra (RESPONSE.md sections 3.1–3.2): one-sided PSDs of a gust
//! component at one station, **per rad/s of temporal frequency ω**, for frozen turbulence
//! carried past the station at its mean wind V.
//!
//! - **Dryden** (MIL-F-8785C), in spatial frequency Ω [rad/m], `∫₀^∞ Φ dΩ = σ²`:
//!   `Φ_u(Ω) = σ²(2L/π)/(1 + (LΩ)²)`, `Φ_v(Ω) = Φ_w(Ω) = σ²(L/π)(1 + 3(LΩ)²)/(1 + (LΩ)²)²`.
//! - **von Kármán** (exact, MIL-F-8785C notation), with `a = 1.339`:
//!   `Φ_u(Ω) = σ²(2L/π)/(1 + (aLΩ)²)^(5/6)`,
//!   `Φ_v(Ω) = Φ_w(Ω) = σ²(L/π)(1 + (8/3)(aLΩ)²)/(1 + (aLΩ)²)^(11/6)`.
//! - **Frozen turbulence** \[choice\]: `Ω = ω/V` and `Φ(ω) = Φ(Ω)/V`, so `∫₀^∞ Φ dω = σ²`.
//! - **Kaimal** (IEC 61400-1 Ed. 3), one-sided per Hz: `S(f) = 4σ²(L/V)/(1 + 6fL/V)^(5/3)`,
//!   `∫₀^∞ S df = σ²`; per rad/s `Φ(ω) = S(ω/2π)/(2π)` (the same variance).
//!
//! Every spectrum is even in ω; [`psd`] reads |ω|. Units: σ [m/s], L [m], V [m/s], ω
//! [rad/s], Φ [(m/s)²/(rad/s)].
//!
//! **Zero mean wind** \[choice\]: [`psd`] is 0 at V = 0. The spec says "at U = 0 there is no
//! turbulence" (σ = I_u U = 0 there), and even at a fixed σ the frozen spectrum's variance
//! collapses onto ω = 0 as V → 0 (τ = L/V → ∞), leaving nothing at any ω > 0. A zero-wind
//! trim is a legitimate case, so this is a value, not an error.
//!
//! **Outside the domain** (σ negative or not finite, L not finite and positive, V negative
//! or not finite, ω NaN) [`psd`] is NaN, so that the caller's finiteness check refuses it
//! where it arises; validate case inputs with [`super::error::non_negative`] and
//! [`super::error::positive`].

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

/// The von Kármán scale factor `a = 1.339`, as MIL-F-8785C prints it. `∫Φ dΩ = σ²` needs
/// `a = Γ(1/3)/(√π Γ(5/6)) = 1.3389853…`, so the exact spectra integrate to
/// `σ² × 1.3389853/1.339`, 1.1e-5 below σ².
pub const VON_KARMAN_A: f64 = 1.339;

/// Which spectrum a case uses (`turbulence.spectrum`); Dryden is the default \[choice\].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SpectrumKind {
    #[default]
    Dryden,
    VonKarman,
    #[serde(alias = "kaimal")]
    KaimalIec,
}

impl SpectrumKind {
    /// The JSON name: `dryden`, `von_karman`, `kaimal_iec`.
    pub fn as_str(self) -> &'static str {
        match self {
            SpectrumKind::Dryden => "dryden",
            SpectrumKind::VonKarman => "von_karman",
            SpectrumKind::KaimalIec => "kaimal_iec",
        }
    }
}

/// A gust component in the wind frame: u along the mean wind û, v = ẑ × û, w = ẑ.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Component {
    U,
    V,
    W,
}

impl Component {
    /// u, v, w in index order.
    pub const ALL: [Component; 3] = [Component::U, Component::V, Component::W];

    /// 0, 1, 2 for u, v, w (the order of a station's gust vector).
    pub fn index(self) -> usize {
        match self {
            Component::U => 0,
            Component::V => 1,
            Component::W => 2,
        }
    }

    /// "u", "v", "w".
    pub fn as_str(self) -> &'static str {
        match self {
            Component::U => "u",
            Component::V => "v",
            Component::W => "w",
        }
    }
}

/// Dryden's spatial PSD `Φ(Ω)` [(m/s)²/(rad/m)] of the component of rms `sigma`, scale
/// `scale_length`, at spatial frequency `big_omega` [rad/m].
pub fn dryden_spatial(component: Component, sigma: f64, scale_length: f64, big_omega: f64) -> f64 {
    let x2 = (scale_length * big_omega).powi(2);
    let s2 = sigma * sigma;
    match component {
        Component::U => s2 * (2.0 * scale_length / PI) / (1.0 + x2),
        Component::V | Component::W => s2 * (scale_length / PI) * ((1.0 + 3.0 * x2) / (1.0 + x2)) / (1.0 + x2),
    }
}

/// The exact von Kármán spatial PSD `Φ(Ω)` [(m/s)²/(rad/m)].
pub fn von_karman_spatial(component: Component, sigma: f64, scale_length: f64, big_omega: f64) -> f64 {
    let x2 = (VON_KARMAN_A * scale_length * big_omega).powi(2);
    let s2 = sigma * sigma;
    match component {
        Component::U => s2 * (2.0 * scale_length / PI) / (1.0 + x2).powf(5.0 / 6.0),
        Component::V | Component::W => {
            s2 * (scale_length / PI) * ((1.0 + (8.0 / 3.0) * x2) / (1.0 + x2)) / (1.0 + x2).powf(5.0 / 6.0)
        }
    }
}

/// Kaimal's one-sided PSD per Hz `S(f) = 4σ²(L/V)/(1 + 6fL/V)^(5/3)` [(m/s)²/Hz], for
/// V > 0 and f ≥ 0.
pub fn kaimal_hz(sigma: f64, scale_length: f64, mean_speed: f64, f_hz: f64) -> f64 {
    let t = scale_length / mean_speed;
    4.0 * sigma * sigma * t / (1.0 + 6.0 * f_hz * t).powf(5.0 / 3.0)
}

/// The one-sided PSD `Φ(ω)` [(m/s)²/(rad/s)] of one gust component of rms `sigma` and
/// scale length `scale_length` (that component's L) at a station of mean wind
/// `mean_speed`, at temporal frequency `omega` [rad/s]. 0 at zero mean wind and at
/// |ω| = ∞; NaN outside the domain (module docs).
pub fn psd(
    kind: SpectrumKind,
    component: Component,
    sigma: f64,
    scale_length: f64,
    mean_speed: f64,
    omega: f64,
) -> f64 {
    let valid = sigma.is_finite()
        && sigma >= 0.0
        && scale_length.is_finite()
        && scale_length > 0.0
        && mean_speed.is_finite()
        && mean_speed >= 0.0
        && !omega.is_nan();
    if !valid {
        return f64::NAN;
    }
    if mean_speed == 0.0 || omega.is_infinite() {
        return 0.0;
    }
    let omega = omega.abs();
    match kind {
        SpectrumKind::Dryden => dryden_spatial(component, sigma, scale_length, omega / mean_speed) / mean_speed,
        SpectrumKind::VonKarman => von_karman_spatial(component, sigma, scale_length, omega / mean_speed) / mean_speed,
        SpectrumKind::KaimalIec => kaimal_hz(sigma, scale_length, mean_speed, omega / (2.0 * PI)) / (2.0 * PI),
    }
}
