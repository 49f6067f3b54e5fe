//! Turbulence (RESPONSE.md section 3; section 4's `"iec"` coherence; section 10 checks 3
//! and 6): the **law** layer of the gust input — pure functions of σ, L, V and ω.
//!
//! - **Frame**: a station's gust `(u, v, w)` is in the wind frame W: u along the mean wind
//!   û, v = ẑ × û (cross-wind, horizontal), w = ẑ (up). For the single tether (θ_w = 180°)
//!   û = −x̂, v̂ = −ŷ.
//! - **Units**: SI in every argument and result — metres, seconds, m/s, rad/s (Hz only in
//!   Kaimal's per-Hz `S(f)` and the IEC coherence, as those standards write them).
//!   MIL-F-8785C's feet appear only inside the height rule ([`scales`]).
//! - **Spectra** ([`spectrum`]): Dryden (the default [choice]), exact von Kármán and Kaimal
//!   (IEC), one-sided per rad/s of ω, by frozen turbulence `Ω = ω/V`, `Φ(ω) = Φ(Ω)/V`
//!   [choice]; `∫₀^∞ Φ dω = σ²`. Zero mean wind: no turbulence (Φ = 0) [choice].
//! - **Shaping filters** ([`rational`], [`filter`]): for unit-intensity white noise,
//!   `|H(jω)|²/π = Φ(ω)` exactly for Dryden (u: 1 state; v, w: 2, a double pole), and
//!   MIL-HDBK-1797's rational approximations for von Kármán (u: 2, v, w: 3), scaled by the
//!   c factors [choice] so that σ is the true rms. Kaimal has none (frequency route only).
//!   `τ = L/V`.
//! - **Scales and intensities** ([`scales`]): MIL-F-8785C low altitude (h clamped to
//!   [10, 1000] ft [choice], scales and σ_w/σ_u alike) and IEC 61400-1 Ed. 3.
//! - **Coherence** ([`coherence`]): IEC 61400-1's exponential law, all components, no
//!   convective phase [choice].
//! - **Errors** ([`error`]): a σ or τ that breaks its rule, named; Kaimal's missing filter.
//!   The spectra, scales and coherence are pure laws that give NaN outside their domain
//!   (their docs say where); the filter constructor refuses.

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
