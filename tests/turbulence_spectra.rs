//! The spectra (RESPONSE.md sections 3.1–3.2, section 10 check 6): each integrates to σ²,
//! the filters' `|H|²/π` too, Kaimal's per-Hz and per-rad/s forms agree, and as τ → ∞ at
//! fixed σ the spectrum concentrates at ω = 0 with its variance fixed.

use std::f64::consts::PI;

use aerostab::model::turbulence::spectrum::{kaimal_hz, VON_KARMAN_A};
use aerostab::model::turbulence::{psd, shaping_filter, Component, SpectrumKind};

/// A numerical integral of a spectrum against σ²: Simpson's rule in ln ω, 200 intervals a
/// decade over 14 decades, plus the tails in closed form (below: Φ(0)·ω_lo, off by
/// (τω_lo)² = 1e-14; above: the power law, off by O(1/(τω_hi)) of a tail of at most
/// 2e-5 σ²). Measured ≤ 2.3e-12 on every spectrum here: 1e-6 (the brief's tolerance) is far
/// from flaking, yet below the 1.1e-5 by which MIL's rounded von Kármán a misses σ².
const QUADRATURE_TOL: f64 = 1e-6;

/// `∫₀^∞ phi dω` with `phi ~ ω^−slope` above `hi` (slope > 1) and flat below `lo`.
fn integral(phi: impl Fn(f64) -> f64, lo: f64, hi: f64, slope: f64) -> f64 {
    let n = 2 * ((hi / lo).log10() * 100.0).ceil() as usize;
    let (x0, x1) = (lo.ln(), hi.ln());
    let h = (x1 - x0) / n as f64;
    let g = |k: usize| {
        let omega = (x0 + k as f64 * h).exp();
        phi(omega) * omega
    };
    let inner: f64 = (1..n).map(|k| if k % 2 == 1 { 4.0 * g(k) } else { 2.0 * g(k) }).sum();
    let body = h / 3.0 * (g(0) + inner + g(n));
    body + phi(lo) * lo + phi(hi) * hi / (slope - 1.0)
}

/// `∫₀^∞ phi dω` over 1e-7/τ … 1e7/τ.
fn variance(phi: impl Fn(f64) -> f64, tau: f64, slope: f64) -> f64 {
    integral(phi, 1e-7 / tau, 1e7 / tau, slope)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// (σ, L, V) triples: a set-B station, a low one in light wind, set A's scale.
const STATIONS: [(f64, f64, f64); 3] = [(0.8, 292.0, 10.0), (0.25, 83.3, 3.0), (1.9, 876.0, 17.3)];

#[test]
fn dryden_spectra_integrate_to_sigma_squared() {
    for component in Component::ALL {
        for (sigma, length, speed) in STATIONS {
            let phi = |omega| psd(SpectrumKind::Dryden, component, sigma, length, speed, omega);
            let v = variance(phi, length / speed, 2.0);
            assert!(
                rel(v, sigma * sigma) < QUADRATURE_TOL,
                "{component:?} σ = {sigma}: ∫Φ = {v}"
            );
        }
    }
}

#[test]
fn von_karman_spectra_integrate_to_sigma_squared_with_mils_rounded_a() {
    // ∫Φ = σ² a*/a with a* = Γ(1/3)/(√π Γ(5/6)) and MIL's a = 1.339.
    let (gamma_third, gamma_five_sixths) = (2.678_938_534_707_748, 1.128_787_029_908_126);
    let ratio = gamma_third / (PI.sqrt() * gamma_five_sixths) / VON_KARMAN_A;
    assert!((ratio - 1.0).abs() < 1.2e-5, "a*/a = {ratio}");
    for component in Component::ALL {
        for (sigma, length, speed) in STATIONS {
            let phi = |omega| psd(SpectrumKind::VonKarman, component, sigma, length, speed, omega);
            let v = variance(phi, length / speed, 5.0 / 3.0);
            assert!(
                rel(v, sigma * sigma * ratio) < QUADRATURE_TOL,
                "{component:?} σ = {sigma}: ∫Φ = {v}"
            );
        }
    }
}

#[test]
fn the_filters_spectra_integrate_to_sigma_squared() {
    // An independent check of the c factors: the frequency route, not the Lyapunov one.
    for kind in [SpectrumKind::Dryden, SpectrumKind::VonKarman] {
        for component in Component::ALL {
            let (sigma, tau) = (1.3, 25.0);
            let f = shaping_filter(kind, component, sigma, tau).unwrap();
            let v = variance(|omega| f.transfer(omega).norm_sqr() / PI, tau, 2.0);
            assert!(
                rel(v, sigma * sigma) < QUADRATURE_TOL,
                "{kind:?} {component:?}: ∫|H|²/π = {v}"
            );
        }
    }
}

#[test]
fn kaimal_integrates_to_sigma_squared_per_hz_and_per_rad_per_s() {
    for (sigma, length, speed) in [
        (0.6, 340.2, 6.0),
        (0.48, 113.4, 6.0),
        (0.3, 27.72, 6.0),
        (1.2, 340.2, 15.0),
    ] {
        let t = length / speed;
        // Per Hz, the −5/3 tail above F in closed form: σ²(1 + 6FL/U)^−2/3.
        let (lo, hi) = (1e-7 / t, 1e3 / t);
        let body = integral(|f| kaimal_hz(sigma, length, speed, f), lo, hi, 5.0 / 3.0)
            - kaimal_hz(sigma, length, speed, hi) * hi * 1.5;
        let tail = sigma * sigma * (1.0 + 6.0 * hi * t).powf(-2.0 / 3.0);
        assert!(
            rel(body + tail, sigma * sigma) < QUADRATURE_TOL,
            "∫S df = {}",
            body + tail
        );
        // Per rad/s: Φ(ω) = S(ω/2π)/2π, the same variance, and S(f) = 2πΦ(2πf) pointwise.
        let phi = |omega| psd(SpectrumKind::KaimalIec, Component::U, sigma, length, speed, omega);
        let v = variance(phi, t, 5.0 / 3.0);
        assert!(rel(v, sigma * sigma) < QUADRATURE_TOL, "∫Φ dω = {v}");
        for f in [0.0, 1e-3, 0.05, 0.3, 2.0] {
            let s = kaimal_hz(sigma, length, speed, f);
            assert!(rel(2.0 * PI * phi(2.0 * PI * f), s) < 1e-14, "f = {f}");
        }
    }
}

/// The share of `phi`'s variance above `omega0`.
fn share_above(phi: impl Fn(f64) -> f64 + Copy, tau: f64, slope: f64, omega0: f64) -> f64 {
    let above = integral(phi, omega0, 1e7 / tau, slope) - phi(omega0) * omega0;
    above / variance(phi, tau, slope)
}

#[test]
fn tau_to_infinity_at_fixed_sigma_concentrates_the_spectrum_at_zero() {
    let (sigma, speed, omega0) = (0.9, 10.0, 0.1);
    for (kind, slope) in [(SpectrumKind::Dryden, 2.0), (SpectrumKind::VonKarman, 5.0 / 3.0)] {
        for component in Component::ALL {
            let mut previous = f64::INFINITY;
            for tau in [10.0, 1e3, 1e5] {
                let length = tau * speed;
                let exact = |omega| psd(kind, component, sigma, length, speed, omega);
                let filter = shaping_filter(kind, component, sigma, tau).unwrap();
                let rational = |omega| filter.transfer(omega).norm_sqr() / PI;
                // The variance stays σ² (the filter's exactly; the exact von Kármán's to a*/a).
                assert!(rel(variance(rational, tau, 2.0), sigma * sigma) < QUADRATURE_TOL);
                assert!(rel(variance(exact, tau, slope), sigma * sigma) < 2e-5);
                // ... while the share above ω₀ falls at least tenfold per factor 100 in τ
                // (as (τω₀)^−1 for Dryden, (τω₀)^−2/3 for von Kármán).
                let share = share_above(exact, tau, slope, omega0).max(share_above(rational, tau, 2.0, omega0));
                assert!(
                    share < previous / 10.0,
                    "{kind:?} {component:?} τ = {tau}: share above ω₀ {share}"
                );
                previous = share;
                if kind == SpectrumKind::Dryden && component == Component::U {
                    let closed = 1.0 - 2.0 / PI * (tau * omega0).atan();
                    assert!((share - closed).abs() < QUADRATURE_TOL, "{share} against {closed}");
                }
            }
            assert!(
                previous < 2e-3,
                "{kind:?} {component:?}: {previous} of the variance above ω₀ at τ = 1e5 s"
            );
        }
    }
}

#[test]
fn psd_domain_zero_wind_and_symmetry() {
    for kind in [SpectrumKind::Dryden, SpectrumKind::VonKarman, SpectrumKind::KaimalIec] {
        for component in Component::ALL {
            let at = |sigma, length, speed, omega| psd(kind, component, sigma, length, speed, omega);
            // No turbulence at zero mean wind, at any ω.
            for omega in [0.0, 0.01, 3.0] {
                assert_eq!(at(0.8, 292.0, 0.0, omega), 0.0);
            }
            assert_eq!(at(0.8, 292.0, 10.0, -0.7), at(0.8, 292.0, 10.0, 0.7));
            assert_eq!(at(0.8, 292.0, 10.0, f64::INFINITY), 0.0);
            let phi = at(0.8, 292.0, 10.0, 1e150);
            assert!(phi.is_finite() && phi >= 0.0, "{phi}");
            for (sigma, length, speed, omega) in [
                (f64::NAN, 292.0, 10.0, 1.0),
                (-0.8, 292.0, 10.0, 1.0),
                (0.8, 0.0, 10.0, 1.0),
                (0.8, f64::INFINITY, 10.0, 1.0),
                (0.8, 292.0, -1.0, 1.0),
                (0.8, 292.0, f64::NAN, 1.0),
                (0.8, 292.0, 10.0, f64::NAN),
            ] {
                assert!(
                    at(sigma, length, speed, omega).is_nan(),
                    "{kind:?}: {sigma} {length} {speed} {omega}"
                );
            }
        }
    }
}
