//! Turbulence (RESPONSE.md section 3; section 4's `"iec"` coherence; section 10 checks 3
//! and 6): the **law** layer of the gust input — pure functions of σ, L, V and ω.
//!
//! - **Frame**: a station's gust `(u, v, w)` is in the wind frame W: u along the mean wind
//!   û, v = ẑ × û (cross-wind, horizontal), w = ẑ (up). For the single tether (θ_w = 180°)
//!   û = −x̂, v̂ = −ŷ.
//! - **Units**: SI in every argument and result — metres, seconds, m/s, rad/s (Hz only in
//!   Kaimal's per-Hz `S(f)` and the IEC coherence, as those standards write them).
//!   MIL-F-8785C's feet appear only inside the height rule ([`scales`]).
//!
//! The laws (details, sources and domains in each file):
//!
//! - **Spectra** ([`spectrum`], sections 3.1–3.2), one-sided per rad/s, `∫₀^∞ Φ dω = σ²`,
//!   by frozen turbulence `Ω = ω/V`, `Φ(ω) = Φ(Ω)/V`, `τ = L/V` \[choice\]:
//!   - Dryden (the default \[choice\]): `Φ_u = σ²(2τ/π)/(1 + (τω)²)`,
//!     `Φ_v = Φ_w = σ²(τ/π)(1 + 3(τω)²)/(1 + (τω)²)²`;
//!   - von Kármán (exact): `Φ_u = σ²(2τ/π)/(1 + (1.339τω)²)^(5/6)`,
//!     `Φ_v = σ²(τ/π)(1 + (8/3)(1.339τω)²)/(1 + (1.339τω)²)^(11/6)`;
//!   - Kaimal (IEC 61400-1): `S(f) = 4σ²(L/V)/(1 + 6fL/V)^(5/3)` per Hz, `Φ(ω) = S(ω/2π)/2π`.
//!   - Zero mean wind: no turbulence, Φ = 0 \[choice\].
//! - **Shaping filters** ([`rational`], [`filter`]) for unit-intensity white noise,
//!   `|H(jω)|²/π = Φ(ω)`: `H_u = σ√(2τ)/(1 + τs)`, `H_v = σ√τ(1 + √3τs)/(1 + τs)²` exactly
//!   (Dryden; 1 and 2 states, the double pole never diagonalized); MIL-HDBK-1797's rational
//!   approximations for von Kármán (u: 2 states, v, w: 3), scaled by the c factors \[choice\]
//!   so that σ is the true rms. Kaimal has none (frequency route only). Observable canonical
//!   form, gust = state 0; stationary variance by Lyapunov (check 3).
//! - **Scales and intensities** ([`scales`]): MIL-F-8785C low altitude (`L_w = h`,
//!   `L_u = L_v = h/(0.177 + 0.000823h)^1.2`, `σ_v = σ_u = I_u U`,
//!   `σ_w = σ_u(0.177 + 0.000823h)^0.4`, h in ft clamped to [10, 1000] \[choice\], scales and
//!   σ_w/σ_u alike) and IEC 61400-1 Ed. 3 (`(8.1, 2.7, 0.66)Λ₁`, `(1, 0.8, 0.5)σ_u`).
//! - **Coherence** ([`coherence`], section 4): `Coh = exp(−12 sqrt((fr/U)² + (0.12r/L_c)²))`,
//!   `L_c = 8.1Λ₁`, all components, no convective phase \[choice\].
//! - **Errors** ([`error`]): a σ or τ that breaks its rule, named (`sigma_u`, `tau_w`, …);
//!   Kaimal's missing filter. The spectra, scales and coherence are pure laws that give
//!   NaN outside their domain (their docs say where); the filter constructor refuses.

pub mod coherence;
pub mod error;
pub mod filter;
pub mod rational;
pub mod scales;
pub mod spectrum;

pub use coherence::{iec_coherence, iec_coherence_scale};
pub use error::TurbulenceError;
pub use filter::{shaping_filter, ShapingFilter};
pub use scales::{iec_scale_lengths, iec_sigmas, mil_scale_lengths, mil_sigmas};
pub use spectrum::{psd, Component, SpectrumKind};
