//! The frequency-domain route in production (RESPONSE.md section 4): for a spectrum without
//! a rational filter (`kaimal_iec`) or the IEC coherence, which only this route computes.
//!
//! ```text
//! Σ_y = ∫₀^∞ H_g(jω) Φ_gg(ω) H_g(jω)ᴴ dω,    H_g = C_x (jωI − A)⁻¹ (B_g + jω B_ġ) + C_g
//! ```
//!
//! - `B_g`, the gust inertia's `B_ġ` ([`super::augmented`]; zero without it) and `C_g`, the
//!   columns of C at the stations' gust velocities (the filters of [`super::augmented`]
//!   give the structure: their own dynamics play no part here), evaluated through the
//!   analysis' modes ([`super::transfer`]).
//! - `Φ_gg` couples only like components (u with u, …), between stations a and b:
//!   `none`: diagonal; `full`: `sqrt(Φ_aa Φ_bb)` (coherence 1, no phase between the
//!   stations' own spectra); `frequency` (IEC 61400-1): `Coh·sqrt(Φ_aa Φ_bb)`,
//!   `Coh = exp(−12 sqrt((f r/U)² + (0.12 r/L_c)²))`, r the stations' separation normal to
//!   the mean wind, U and L_c (= 8.1 Λ₁) at the mean of their speeds and heights [choice],
//!   all components, no convective phase [choice of section 4].
//! - Rates: `∫ ω² H Φ Hᴴ dω`, finite only for outputs whose H_g vanishes at high frequency:
//!   that read no gust directly (`C_g = 0`) and, with gust inertia, none of the velocities
//!   a gust acceleration moves (`C_x B_ġ = 0`: H_g → C_x B_ġ); the others' rate variance
//!   is infinite, as in the Lyapunov route (`C B_n ≠ 0`).
//! - Quadrature: adaptive in log ω with panels ≤ ζ_kω_k/4 near the light poles, tails
//!   bounded analytically, error estimate reported ([`super::lyapunov::frequency`]); with
//!   gust inertia the range reaches 100 × every mode's |λ| (H_g tends to a constant, so the
//!   fast, well-damped modes are not yet in the power-law tail at 1e3 × the light poles).

use nalgebra::{Complex, DMatrix, Vector3};

use super::augmented::Augmented;
use super::covariance::{Method, OutputCovariance, Summary};
use super::error::ResponseError;
use super::lyapunov::{frequency_covariance, LightPole, QuadratureSettings};
use super::modal_basis::modal_basis;
use super::stations::Station;
use super::transfer::ModalTransfer;
use crate::analysis::Analysis;
use crate::model::turbulence::spectrum::{psd, Component};
use crate::model::turbulence::{iec_coherence, iec_coherence_scale};
use crate::model::turbulence_case::{Coherence, TurbulenceSpec};

/// A lightly damped mode, for the quadrature's refinement: ζ below this.
const LIGHT_ZETA: f64 = 0.3;

/// With gust inertia, the quadrature's upper end is at least this × the largest |λ|.
const ABOVE_EVERY_MODE: f64 = 100.0;

/// A gust-inertia feed `|C_x B_ġ|` below this (relative to the largest of B_ġ and of the
/// output's row) is zero, as [`super::covariance`]'s noise feed.
const INERTIA_FEED_TOLERANCE: f64 = 1e-12;

/// The separation of two stations normal to the mean wind `toward` (unit) [m].
fn cross_wind_separation(a: &Station, b: &Station, toward: &Vector3<f64>) -> f64 {
    let d = Vector3::from(a.position) - Vector3::from(b.position);
    (d - toward * d.dot(toward)).norm()
}

/// Φ_gg(ω): 3 rows per station (u, v, w).
fn gust_spectrum(
    stations: &[&Station],
    spec: &TurbulenceSpec,
    toward: &Vector3<f64>,
    omega: f64,
) -> DMatrix<Complex<f64>> {
    let k = 3 * stations.len();
    let own: Vec<f64> = stations
        .iter()
        .flat_map(|s| {
            Component::ALL.map(|c| {
                psd(
                    spec.spectrum,
                    c,
                    s.sigma[c.index()],
                    s.scale_length[c.index()],
                    s.mean_speed,
                    omega,
                )
            })
        })
        .collect();
    let f_hz = omega / (2.0 * std::f64::consts::PI);
    DMatrix::from_fn(k, k, |i, j| {
        let (a, ca, b, cb) = (i / 3, i % 3, j / 3, j % 3);
        if ca != cb {
            return Complex::new(0.0, 0.0);
        }
        if a == b {
            return Complex::new(own[i], 0.0);
        }
        let coherence = match spec.coherence {
            Coherence::None => 0.0,
            Coherence::Full => 1.0,
            Coherence::Frequency => {
                let (sa, sb) = (stations[a], stations[b]);
                let speed = 0.5 * (sa.mean_speed + sb.mean_speed);
                let scale = iec_coherence_scale(0.5 * (sa.height + sb.height));
                iec_coherence(f_hz, cross_wind_separation(sa, sb, toward), speed, scale)
            }
        };
        Complex::new(coherence * (own[i] * own[j]).sqrt(), 0.0)
    })
}

/// The output covariance of `aug`'s outputs `c` by the frequency route.
pub fn frequency_statistics(
    aug: &Augmented,
    analysis: &Analysis,
    stations: &[Station],
    spec: &TurbulenceSpec,
    c: &DMatrix<f64>,
    toward: &Vector3<f64>,
) -> Result<(OutputCovariance, Summary), ResponseError> {
    let basis = modal_basis(analysis).ok_or_else(|| ResponseError::Lyapunov {
        reason: "the frequency route needs the analysis' full modal basis".into(),
    })?;
    let transfer = ModalTransfer::new(aug, c, &basis.eigenvalues, &basis.eigenvectors)
        .map_err(|e| ResponseError::Lyapunov { reason: e.to_string() })?;
    let turbulent: Vec<&Station> = stations.iter().filter(|s| s.turbulent()).collect();
    let poles: Vec<LightPole> = analysis
        .modes()
        .filter_map(|m| {
            let zeta = m.metrics.zeta?;
            (zeta > 0.0 && zeta < LIGHT_ZETA && m.metrics.omega_n > 0.0).then_some(LightPole {
                omega_n: m.metrics.omega_n,
                zeta,
            })
        })
        .collect();
    let mut settings = QuadratureSettings {
        relative_tolerance: 1e-8,
        ..QuadratureSettings::default()
    };
    // With gust inertia H_g → C_x B_ġ: the integrand decays only like Φ_gg above the modes,
    // so the range must pass every mode, the well-damped fast ones too (the light poles'
    // 1e3 × max ω_k leaves the leash's node modes in the fitted tail: 2e-6 on set B's leash
    // tension).
    if aug.gust_acceleration_input.iter().any(|v| *v != 0.0) && !poles.is_empty() {
        let fastest = analysis
            .blocks
            .iter()
            .flat_map(|b| b.eigenvalues.iter())
            .map(|l| l.norm())
            .fold(0.0_f64, f64::max);
        let light = |f: fn(f64, f64) -> f64, start: f64| poles.iter().map(|p| p.omega_n).fold(start, f);
        settings.range = Some((
            settings.low_factor * light(f64::min, f64::INFINITY),
            (settings.high_factor * light(f64::max, 0.0)).max(ABOVE_EVERY_MODE * fastest),
        ));
    }
    let spectrum = |w: f64| gust_spectrum(&turbulent, spec, toward, w);
    let lyapunov = |e: super::lyapunov::LyapunovError| ResponseError::Lyapunov { reason: e.to_string() };
    let result = frequency_covariance(|w| transfer.from_gusts(w), spectrum, &poles, &settings).map_err(lyapunov)?;
    // Rates: only the outputs whose H_g vanishes at high frequency (no direct gust reading,
    // no velocity a gust acceleration moves).
    let n = aug.mechanical;
    let gust_columns: Vec<usize> = aug.gust_states.iter().flat_map(|(_, s)| s.iter().copied()).collect();
    let through_inertia = c.columns(0, n) * &aug.gust_acceleration_input;
    let scale = crate::numeric::max_abs(aug.gust_acceleration_input.iter().copied());
    let smooth: Vec<usize> = (0..c.nrows())
        .filter(|&i| {
            let c_norm = c.row(i).iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            gust_columns.iter().all(|&g| c[(i, g)] == 0.0)
                && c.row(i).iter().skip(n).all(|v| *v == 0.0)
                && through_inertia
                    .row(i)
                    .iter()
                    .all(|v| v.abs() <= INERTIA_FEED_TOLERANCE * scale * c_norm)
        })
        .collect();
    let mut rate_variance = vec![None; c.nrows()];
    if !smooth.is_empty() {
        let rows = |w: f64| {
            let h = transfer.from_gusts(w);
            DMatrix::from_fn(smooth.len(), h.ncols(), |i, j| h[(smooth[i], j)] * Complex::new(0.0, w))
        };
        if let Ok(rates) = frequency_covariance(rows, spectrum, &poles, &settings) {
            for (k, &i) in smooth.iter().enumerate() {
                rate_variance[i] = Some(rates.covariance[(k, k)].max(0.0));
            }
        }
    }
    let summary = Summary {
        method: Method::Frequency,
        residual: result.error_estimate / result.covariance.norm().max(f64::MIN_POSITIVE),
        modal_condition: None,
        fallback_reason: Some(format!(
            "the {} spectrum{} has no Lyapunov route",
            spec.spectrum.as_str(),
            if spec.coherence == Coherence::Frequency {
                " with the IEC coherence"
            } else {
                ""
            }
        )),
        states: aug.a.nrows(),
        quadrature_error: Some(result.error_estimate),
    };
    Ok((
        OutputCovariance::without_shares(result.covariance, rate_variance),
        summary,
    ))
}
