//! The frequency-domain route to an output covariance (RESPONSE.md section 4, the reference):
//!
//! ```text
//! σ² = ∫₀^∞ Re Φ_y(ω) dω,   Φ_y = H(jω) Φ_in(ω) H(jω)ᴴ,
//! ```
//!
//! with Φ_in one-sided per rad/s (white noise of intensity W: Φ_in = W/π). The real part is the
//! covariance of a real system (Φ_y(−ω) = conj Φ_y(ω)); it is symmetrized.
//!
//! **Quadrature** [choice of RESPONSE.md]: adaptive Gauss–Kronrod (7, 15) in u = ln ω
//! ([`super::quadrature`], the integrand `Re Φ_y(e^u) e^u`) over [ω_lo, ω_hi] =
//! [`low_factor`·min ω_k, `high_factor`·max ω_k] of the light poles (ω_k, ζ_k) (or the range
//! given). The initial panels are at most `base_panel` wide in u, and at most ζ_k/4 (≈ ζ_kω_k/4
//! in ω) within `pole_halfwidth`·ζ_k of ln ω_k.
//!
//! **Tails**, bounded analytically from a power-law fit of ‖Re Φ_y‖_F:
//! - low, ∫₀^ω_lo: Φ ∝ ω^q from ω_lo and 2ω_lo (q > −1), `Φ(ω_lo) ω_lo/(q + 1)`; its error
//!   estimate is the difference from the flat bound `Φ(ω_lo) ω_lo`;
//! - high, ∫_ω_hi^∞: Φ ∝ ω^−p from ω_hi/2 and ω_hi (p > 1), `Φ(ω_hi) ω_hi/(p − 1)`; its error
//!   estimate is the difference from the same fit one octave lower (ω_hi/4, ω_hi/2).
//!
//! A tail that is not integrable (q ≤ −1, p ≤ 1: an infinite variance, e.g. a direct
//! feed-through of the noise, or a range too short) is an error. The reported error estimate
//! is the sum of the quadrature's and both tails' (Frobenius, absolute).

use nalgebra::{Complex, DMatrix};

use super::error::LyapunovError;
use super::quadrature::{integrate, Tolerance};
use super::solution::symmetrized;

/// A lightly damped pole that the quadrature must resolve: `s = −ζω_n ± jω_n sqrt(1 − ζ²)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightPole {
    /// rad/s, > 0.
    pub omega_n: f64,
    /// > 0.
    pub zeta: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuadratureSettings {
    pub relative_tolerance: f64,
    pub absolute_tolerance: f64,
    pub max_evaluations: usize,
    /// ω_lo = low_factor × min ω_k.
    pub low_factor: f64,
    /// ω_hi = high_factor × max ω_k.
    pub high_factor: f64,
    /// (ω_lo, ω_hi) given instead of from the poles.
    pub range: Option<(f64, f64)>,
    /// Initial panel width in u = ln ω away from the poles.
    pub base_panel: f64,
    /// The refined region around a pole, ± this × ζ_k in u.
    pub pole_halfwidth: f64,
}

impl Default for QuadratureSettings {
    fn default() -> Self {
        Self {
            relative_tolerance: 1e-10,
            absolute_tolerance: 0.0,
            max_evaluations: 500_000,
            low_factor: 1e-4,
            high_factor: 1e3,
            range: None,
            base_panel: 0.25,
            pole_halfwidth: 10.0,
        }
    }
}

/// One tail's bound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tail {
    /// ‖tail integral‖_F (added to the covariance).
    pub norm: f64,
    /// Its error estimate (module docs).
    pub error: f64,
    /// The fitted exponent: q (low, Φ ∝ ω^q) or p (high, Φ ∝ ω^−p).
    pub exponent: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyCovariance {
    /// p×p, symmetric: quadrature plus both tails.
    pub covariance: DMatrix<f64>,
    /// quadrature + low tail + high tail errors (Frobenius norm, absolute).
    pub error_estimate: f64,
    pub quadrature_error: f64,
    pub low_tail: Tail,
    pub high_tail: Tail,
    /// Evaluations of (H, Φ_in).
    pub evaluations: usize,
    /// The quadrature range, rad/s.
    pub omega_lo: f64,
    pub omega_hi: f64,
}

/// The output covariance `∫₀^∞ Re(H Φ_in Hᴴ) dω` (module docs). `h(ω)` is p×k, `phi_in(ω)` k×k
/// Hermitian; their shapes must not change with ω, and every value must be finite.
pub fn frequency_covariance(
    h: impl Fn(f64) -> DMatrix<Complex<f64>>,
    phi_in: impl Fn(f64) -> DMatrix<Complex<f64>>,
    breakpoints: &[LightPole],
    settings: &QuadratureSettings,
) -> Result<FrequencyCovariance, LyapunovError> {
    let (omega_lo, omega_hi) = range(breakpoints, settings)?;
    let evaluations = std::cell::Cell::new(0_usize);
    let shapes = std::cell::Cell::new(None::<(usize, usize)>);
    let spectrum = |omega: f64| -> Result<DMatrix<f64>, LyapunovError> {
        evaluations.set(evaluations.get() + 1);
        let hm = h(omega);
        let (p, k) = *shapes.get().get_or_insert((hm.nrows(), hm.ncols()));
        shapes.set(Some((p, k)));
        same_shape("H(jω)", omega, &hm, p, k)?;
        let phi = phi_in(omega);
        same_shape("Φ_in(ω)", omega, &phi, k, k)?;
        let finite = |m: &DMatrix<Complex<f64>>| m.iter().all(|z| z.re.is_finite() && z.im.is_finite());
        if !finite(&hm) {
            return Err(LyapunovError::NonFiniteIntegrand { what: "H(jω)", omega });
        }
        if !finite(&phi) {
            return Err(LyapunovError::NonFiniteIntegrand {
                what: "Φ_in(ω)", omega
            });
        }
        let out = (&hm * phi * hm.adjoint()).map(|z| z.re);
        if out.iter().all(|v| v.is_finite()) {
            Ok(out)
        } else {
            Err(LyapunovError::NonFiniteIntegrand {
                what: "Φ_y(ω) = H Φ_in Hᴴ",
                omega,
            })
        }
    };
    let points = panel_points(omega_lo.ln(), omega_hi.ln(), breakpoints, settings);
    let tolerance = Tolerance {
        relative: settings.relative_tolerance,
        absolute: settings.absolute_tolerance,
        max_evaluations: settings.max_evaluations,
    };
    let integral = integrate(|u: f64| Ok(spectrum(u.exp())? * u.exp()), &points, &tolerance)?;
    let (low_value, low_tail) = low(&spectrum, omega_lo)?;
    let (high_value, high_tail) = high(&spectrum, omega_hi)?;
    let covariance = symmetrized(&(integral.value + low_value + high_value));
    Ok(FrequencyCovariance {
        covariance,
        error_estimate: integral.error + low_tail.error + high_tail.error,
        quadrature_error: integral.error,
        low_tail,
        high_tail,
        evaluations: evaluations.get(),
        omega_lo,
        omega_hi,
    })
}

fn same_shape(
    what: &'static str,
    omega: f64,
    m: &DMatrix<Complex<f64>>,
    rows: usize,
    columns: usize,
) -> Result<(), LyapunovError> {
    if m.nrows() == rows && m.ncols() == columns {
        Ok(())
    } else {
        Err(LyapunovError::IntegrandShape {
            what,
            omega,
            rows: m.nrows(),
            columns: m.ncols(),
            expected_rows: rows,
            expected_columns: columns,
        })
    }
}

fn invalid(name: &'static str, rule: String) -> LyapunovError {
    LyapunovError::InvalidInput { name, rule }
}

/// (ω_lo, ω_hi), checked.
fn range(poles: &[LightPole], settings: &QuadratureSettings) -> Result<(f64, f64), LyapunovError> {
    let positive = |v: f64| v.is_finite() && v > 0.0;
    for (k, pole) in poles.iter().enumerate() {
        if !(positive(pole.omega_n) && positive(pole.zeta)) {
            return Err(invalid(
                "breakpoints",
                format!(
                    "pole {k} (ω_n = {}, ζ = {}): ω_n and ζ must be positive finite numbers",
                    pole.omega_n, pole.zeta
                ),
            ));
        }
    }
    let checks = [
        (
            "QuadratureSettings.relative_tolerance",
            settings.relative_tolerance,
            false,
        ),
        (
            "QuadratureSettings.absolute_tolerance",
            settings.absolute_tolerance,
            false,
        ),
        ("QuadratureSettings.low_factor", settings.low_factor, true),
        ("QuadratureSettings.high_factor", settings.high_factor, true),
        ("QuadratureSettings.base_panel", settings.base_panel, true),
        ("QuadratureSettings.pole_halfwidth", settings.pole_halfwidth, true),
    ];
    for (name, value, strictly) in checks {
        if !(value.is_finite() && (value > 0.0 || (!strictly && value == 0.0))) {
            let rule = if strictly { "positive" } else { "≥ 0" };
            return Err(invalid(name, format!("{value} must be a finite number {rule}")));
        }
    }
    if settings.relative_tolerance == 0.0 && settings.absolute_tolerance == 0.0 {
        return Err(invalid(
            "QuadratureSettings",
            "relative_tolerance and absolute_tolerance are both 0: no tolerance can be met".to_string(),
        ));
    }
    let (lo, hi) = match settings.range {
        Some(r) => r,
        None => {
            let omegas = poles.iter().map(|p| p.omega_n);
            let min = omegas.clone().fold(f64::INFINITY, f64::min);
            let max = omegas.fold(0.0, f64::max);
            if poles.is_empty() {
                return Err(invalid(
                    "breakpoints",
                    "no light pole and no QuadratureSettings.range: the range is undefined".to_string(),
                ));
            }
            (settings.low_factor * min, settings.high_factor * max)
        }
    };
    if !(positive(lo) && positive(hi) && lo < hi) {
        return Err(invalid(
            "QuadratureSettings.range",
            format!("({lo}, {hi}) must be positive finite with ω_lo < ω_hi"),
        ));
    }
    Ok((lo, hi))
}

/// The initial panel boundaries in u: a uniform grid at most `base_panel` wide, merged with
/// each pole's finer grid (step ζ/4 over ± pole_halfwidth·ζ around ln ω_k), sorted.
fn panel_points(u_lo: f64, u_hi: f64, poles: &[LightPole], settings: &QuadratureSettings) -> Vec<f64> {
    let grid = |a: f64, b: f64, step: f64| {
        let count = ((b - a) / step).ceil().max(1.0) as usize;
        (0..=count).map(move |i| a + (b - a) * i as f64 / count as f64)
    };
    let mut points: Vec<f64> = grid(u_lo, u_hi, settings.base_panel).collect();
    for pole in poles {
        let centre = pole.omega_n.ln();
        let half = settings.pole_halfwidth * pole.zeta;
        let (a, b) = ((centre - half).max(u_lo), (centre + half).min(u_hi));
        if a < b {
            points.extend(grid(a, b, (pole.zeta / 4.0).min(settings.base_panel)));
        }
    }
    points.sort_by(f64::total_cmp);
    let merge = 1e-9 * settings.base_panel;
    points.dedup_by(|later, kept| *later - *kept <= merge);
    if let Some(last) = points.last_mut() {
        *last = u_hi;
    }
    points
}

type Spectrum<'a> = dyn Fn(f64) -> Result<DMatrix<f64>, LyapunovError> + 'a;

/// ∫₀^ω_lo Φ dω from Φ ∝ ω^q.
fn low(spectrum: &Spectrum, omega: f64) -> Result<(DMatrix<f64>, Tail), LyapunovError> {
    let at = spectrum(omega)?;
    let above = spectrum(2.0 * omega)?;
    let (n0, n1) = (at.norm(), above.norm());
    if n0 == 0.0 {
        let error = n1 * omega;
        return Ok((
            at,
            Tail {
                norm: 0.0,
                error,
                exponent: 0.0,
            },
        ));
    }
    let q = if n1 == 0.0 {
        f64::INFINITY
    } else {
        (n1 / n0).ln() / std::f64::consts::LN_2
    };
    if q <= -1.0 {
        return Err(LyapunovError::TailNotIntegrable {
            end: "low",
            exponent: q,
            omega,
        });
    }
    let flat = n0 * omega;
    let value = &at * (omega / (q + 1.0));
    let norm = value.norm();
    Ok((
        value,
        Tail {
            norm,
            error: (norm - flat).abs(),
            exponent: q,
        },
    ))
}

/// ∫_ω_hi^∞ Φ dω from Φ ∝ ω^−p.
fn high(spectrum: &Spectrum, omega: f64) -> Result<(DMatrix<f64>, Tail), LyapunovError> {
    let at = spectrum(omega)?;
    let n0 = at.norm();
    let n1 = spectrum(omega / 2.0)?.norm();
    let n2 = spectrum(omega / 4.0)?.norm();
    if n0 == 0.0 {
        // Φ vanishes at ω_hi: bound the tail by the octave below it, Φ(ω_hi/2)·ω_hi/2.
        return Ok((
            at,
            Tail {
                norm: 0.0,
                error: n1 * omega / 2.0,
                exponent: f64::INFINITY,
            },
        ));
    }
    let decay = |upper: f64, lower: f64| (lower / upper).ln() / std::f64::consts::LN_2;
    let p = decay(n0, n1);
    if p <= 1.0 {
        return Err(LyapunovError::TailNotIntegrable {
            end: "high",
            exponent: -p,
            omega,
        });
    }
    let value = &at * (omega / (p - 1.0));
    let norm = value.norm();
    let p_lower = decay(n1, n2);
    let error = if p_lower > 1.0 {
        (norm - n0 * omega / (p_lower - 1.0)).abs()
    } else {
        norm
    };
    Ok((
        value,
        Tail {
            norm,
            error,
            exponent: p,
        },
    ))
}
