//! Shaping filters (RESPONSE.md section 3, section 10 checks 3 and 6): realisation,
//! stationary variance, `|H|²/π = Φ` for Dryden, the von Kármán approximation error, the
//! τ → 0 white-noise limit, and the refusals.

use aerostab::model::turbulence::rational::{von_karman_c, white_noise_variance};
use aerostab::model::turbulence::{psd, shaping_filter, Component, ShapingFilter, SpectrumKind, TurbulenceError};
use nalgebra::DMatrix;

/// The Lyapunov variance against σ²: a Kronecker solve of at most 9 unknowns on the
/// balanced system (entries O(1/t₀) for any τ); measured ≤ 5e-16 relative for τ from 1e-4
/// to 1e7 s, so 1e-12 is round-off with a wide margin, and far below any wrong gain.
const VARIANCE_TOL: f64 = 1e-12;
/// `|H(jω)|²/π` against the Dryden Φ(ω): the same rational function evaluated two ways
/// (a 2 × 2 complex solve against the closed form), a few ulps apart.
const DRYDEN_IDENTITY_TOL: f64 = 1e-12;

const RATIONAL: [SpectrumKind; 2] = [SpectrumKind::Dryden, SpectrumKind::VonKarman];
const TAUS: [f64; 7] = [1e-4, 0.01, 1.0, 37.0, 1e3, 1e5, 1e7];

fn filter(kind: SpectrumKind, component: Component, sigma: f64, tau: f64) -> ShapingFilter {
    shaping_filter(kind, component, sigma, tau).expect("a valid filter")
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// ω from 1e-4/τ to 1e4/τ, 20 a decade.
fn omegas(tau: f64) -> impl Iterator<Item = f64> {
    (0..=160).map(move |k| 10f64.powf(-4.0 + k as f64 / 20.0) / tau)
}

#[test]
fn each_filter_has_the_variance_sigma_squared() {
    for kind in RATIONAL {
        for component in Component::ALL {
            for tau in TAUS {
                for sigma in [0.3, 2.5] {
                    let v = filter(kind, component, sigma, tau).stationary_variance();
                    assert!(
                        rel(v, sigma * sigma) < VARIANCE_TOL,
                        "{kind:?} {component:?} τ = {tau}, σ = {sigma}: variance {v} (relative error {:e})",
                        rel(v, sigma * sigma)
                    );
                }
            }
        }
    }
}

#[test]
fn dryden_filters_reproduce_the_spectrum_exactly() {
    let (sigma, length, speed) = (0.8, 292.0, 10.0);
    let tau = length / speed;
    for component in Component::ALL {
        let f = filter(SpectrumKind::Dryden, component, sigma, tau);
        for omega in omegas(tau) {
            let h2 = f.transfer(omega).norm_sqr() / std::f64::consts::PI;
            let phi = psd(SpectrumKind::Dryden, component, sigma, length, speed, omega);
            assert!(
                rel(h2, phi) < DRYDEN_IDENTITY_TOL,
                "{component:?} at ω = {omega}: |H|²/π = {h2}, Φ = {phi}"
            );
        }
    }
}

#[test]
fn the_realisation_is_the_observable_canonical_form() {
    let (sigma, tau) = (1.5, 4.0);
    let u = filter(SpectrumKind::Dryden, Component::U, sigma, tau);
    assert_eq!(u.dynamics, DMatrix::from_row_slice(1, 1, &[-1.0 / tau]));
    assert!(rel(u.noise_gain[0], sigma * (2.0 / tau).sqrt()) < 1e-15);
    assert_eq!(u.state_suffixes, ["u1"]);
    // H_v = σ√τ (1 + √3τs)/(1 + τs)² = (σ√3/√τ s + σ/τ^{3/2})/(s² + 2s/τ + 1/τ²).
    let v = filter(SpectrumKind::Dryden, Component::V, sigma, tau);
    let expected = DMatrix::from_row_slice(2, 2, &[-2.0 / tau, 1.0, -1.0 / (tau * tau), 0.0]);
    assert!((&v.dynamics - &expected).abs().max() < 1e-16, "{}", v.dynamics);
    assert!(rel(v.noise_gain[0], sigma * 3f64.sqrt() / tau.sqrt()) < 1e-15);
    assert!(rel(v.noise_gain[1], sigma / tau.powf(1.5)) < 1e-15);
    // The double pole is a Jordan block: (A + I/τ)² = 0 but A + I/τ ≠ 0.
    let shifted = &v.dynamics + DMatrix::identity(2, 2) / tau;
    assert!((&shifted * &shifted).abs().max() < 1e-17);
    assert!(shifted.abs().max() > 0.1);
    let names = |kind, component| filter(kind, component, sigma, tau).state_suffixes;
    assert_eq!(names(SpectrumKind::Dryden, Component::W), ["w1", "w2"]);
    assert_eq!(names(SpectrumKind::VonKarman, Component::U), ["u1", "u2"]);
    assert_eq!(names(SpectrumKind::VonKarman, Component::V), ["v1", "v2", "v3"]);
    assert_eq!(names(SpectrumKind::VonKarman, Component::W), ["w1", "w2", "w3"]);
}

#[test]
fn state_scales_are_the_state_rms_values() {
    for kind in RATIONAL {
        for component in Component::ALL {
            let f = filter(kind, component, 2.0, 30.0);
            let scales = f.state_scales();
            assert_eq!(scales.len(), f.state_suffixes.len());
            assert!(rel(scales[0], 2.0) < 1e-12, "{kind:?} {component:?}: {scales:?}");
            assert!(scales.iter().all(|s| s.is_finite() && *s > 0.0), "{scales:?}");
            let zero = filter(kind, component, 0.0, 30.0).state_scales();
            assert!(zero.iter().all(|s| *s == 0.0), "σ = 0: {zero:?}");
        }
    }
}

#[test]
fn von_karman_c_factors_are_the_printed_ones_unrounded() {
    // The spec prints the c = 1 variances to four digits: 0.9687 and 0.9623.
    let unit_u = von_karman_c(Component::U).powi(-2);
    let unit_v = von_karman_c(Component::V).powi(-2);
    assert!((unit_u - 0.9687).abs() < 5e-5, "{unit_u}");
    assert!((unit_v - 0.9623).abs() < 5e-5, "{unit_v}");
    assert_eq!(von_karman_c(Component::V), von_karman_c(Component::W));
    // The closed forms against a first-order case worked by hand: 1/(1 + ŝ) has variance 1/2.
    assert!(rel(white_noise_variance(&[1.0], &[1.0, 1.0]), 0.5) < 1e-15);
    assert!(
        white_noise_variance(&[1.0, 1.0], &[1.0, 1.0]).is_nan(),
        "not strictly proper"
    );
}

/// The von Kármán rational fit's quality, with the c factor taken out: within ±5 % of the
/// exact spectrum for ωτ ≤ 10. Why this bound: MIL-HDBK-1797's forms are fits of the
/// energy-containing band (ωτ ≤ 10 holds 87 % of the u variance, 83 % of v and w), and
/// their coefficients are printed to four or five digits; the fit measures 3.3 % (u) and
/// 4.5 % (v, w) there. Beyond it a rational law falls as ω^−2 against the exact ω^−5/3, so
/// the ratio drifts as (ωτ)^−1/3 without bound: no fixed relative bound can hold there.
const VON_KARMAN_FIT_TOL: f64 = 0.05;

/// `|H(jω)|²/(π Φ(ω))` of the von Kármán filter of `component` at ωτ = `x`.
fn von_karman_ratio(component: Component, x: f64) -> f64 {
    let (sigma, length, speed) = (1.0, 300.0, 10.0);
    let tau = length / speed;
    let f = filter(SpectrumKind::VonKarman, component, sigma, tau);
    let omega = x / tau;
    let h2 = f.transfer(omega).norm_sqr() / std::f64::consts::PI;
    h2 / psd(SpectrumKind::VonKarman, component, sigma, length, speed, omega)
}

#[test]
fn von_karman_filters_approximate_the_exact_spectra() {
    for component in Component::ALL {
        let c2 = von_karman_c(component).powi(2);
        let band: Vec<f64> = (0..=200).map(|k| 1e-3 * 10f64.powf(k as f64 / 50.0)).collect();
        let ratios: Vec<f64> = band.iter().map(|&x| von_karman_ratio(component, x)).collect();
        let with_c = ratios.iter().map(|r| (r - 1.0).abs()).fold(0.0, f64::max);
        let fit = ratios.iter().map(|r| (r / c2 - 1.0).abs()).fold(0.0, f64::max);
        println!("{component:?}: max relative difference for ωτ ≤ 10: {with_c:.4} with c, {fit:.4} without");
        assert!(fit < VON_KARMAN_FIT_TOL, "{component:?}: fit error {fit}");
        // The c factor lifts the fit uniformly: at ωτ → 0 the ratio is c² (the fit is exact there).
        assert!(rel(von_karman_ratio(component, 1e-6), c2) < 1e-9);
        // The tail: the ratio falls as (ωτ)^−1/3 (ω^−2 against ω^−5/3), to 1 %.
        let slope = von_karman_ratio(component, 1e4) / von_karman_ratio(component, 1e3);
        assert!(
            rel(slope, 10f64.powf(-1.0 / 3.0)) < 0.01,
            "{component:?}: tail ratio {slope}"
        );
    }
}

#[test]
fn tau_to_zero_at_fixed_sigma_squared_tau_is_white_noise() {
    let w: f64 = 0.5; // σ²τ [m²/s]
    for tau in [1e-6, 1e-9] {
        let sigma = (w / tau).sqrt();
        let u = filter(SpectrumKind::Dryden, Component::U, sigma, tau);
        for omega in [0.0, 0.3, 1.0, 10.0] {
            assert!(
                rel(u.transfer(omega).norm_sqr(), 2.0 * w) < 1e-10,
                "u, τ = {tau}, ω = {omega}"
            );
        }
        for component in [Component::V, Component::W] {
            let f = filter(SpectrumKind::Dryden, component, sigma, tau);
            for omega in [0.0, 0.3, 1.0, 10.0] {
                let h = f.transfer(omega);
                assert!(
                    rel(h.norm(), sigma * tau.sqrt()) < 1e-10,
                    "{component:?}, τ = {tau}, ω = {omega}: {h}"
                );
            }
        }
    }
}

#[test]
fn kaimal_has_no_shaping_filter() {
    for component in Component::ALL {
        let e = shaping_filter(SpectrumKind::KaimalIec, component, 1.0, 10.0).unwrap_err();
        assert_eq!(
            e,
            TurbulenceError::NoRationalFilter {
                kind: SpectrumKind::KaimalIec
            }
        );
        assert!(e.to_string().contains("kaimal_iec"), "{e}");
    }
}

#[test]
fn bad_inputs_are_errors_naming_the_field() {
    let cases = [
        (Component::U, f64::NAN, 10.0, "sigma_u"),
        (Component::V, -0.1, 10.0, "sigma_v"),
        (Component::W, f64::INFINITY, 10.0, "sigma_w"),
        (Component::U, 1.0, 0.0, "tau_u"),
        (Component::V, 1.0, -3.0, "tau_v"),
        (Component::W, 1.0, f64::NAN, "tau_w"),
        (Component::U, 1.0, f64::INFINITY, "tau_u"),
    ];
    for kind in RATIONAL {
        for (component, sigma, tau, name) in cases {
            let e = shaping_filter(kind, component, sigma, tau).unwrap_err();
            match &e {
                TurbulenceError::Invalid { field, .. } => assert_eq!(*field, name),
                other => panic!("{other:?}"),
            }
            assert!(e.to_string().contains(name), "{e}");
            assert!(e.to_string().contains("must be finite and"), "{e}");
        }
    }
}

#[test]
fn spectrum_kinds_have_their_json_names() {
    for (kind, name) in [
        (SpectrumKind::Dryden, "dryden"),
        (SpectrumKind::VonKarman, "von_karman"),
        (SpectrumKind::KaimalIec, "kaimal_iec"),
    ] {
        assert_eq!(serde_json::to_string(&kind).unwrap(), format!("\"{name}\""));
        assert_eq!(
            serde_json::from_str::<SpectrumKind>(&format!("\"{name}\"")).unwrap(),
            kind
        );
        assert_eq!(kind.as_str(), name);
    }
    assert_eq!(
        serde_json::from_str::<SpectrumKind>("\"kaimal\"").unwrap(),
        SpectrumKind::KaimalIec
    );
    assert!(serde_json::from_str::<SpectrumKind>("\"karman\"").is_err());
    assert_eq!(SpectrumKind::default(), SpectrumKind::Dryden);
    let names: Vec<_> = Component::ALL.iter().map(|c| (c.index(), c.as_str())).collect();
    assert_eq!(names, [(0, "u"), (1, "v"), (2, "w")]);
}
