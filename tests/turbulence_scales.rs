//! Scale lengths, intensities and the IEC coherence (RESPONSE.md sections 3.1–3.2, 4): the
//! spec's printed numbers and the height clamp.

use aerostab::model::turbulence::scales::{iec_lambda, METRES_PER_FOOT};
use aerostab::model::turbulence::{
    iec_coherence, iec_coherence_scale, iec_scale_lengths, iec_sigmas, mil_scale_lengths, mil_sigmas,
};

/// The spec prints the MIL scale lengths to the metre: ±0.5 m is its rounding.
const PRINTED_METRE: f64 = 0.5;
/// The spec prints σ_u/σ_w to three decimals: ±0.0005, half a unit of the last digit.
const PRINTED_RATIO: f64 = 0.0005;
/// The spec prints the IEC coherence example as 0.04 (one digit): ±0.005.
const PRINTED_COHERENCE: f64 = 0.005;
/// Identities computed through the same few floating-point operations.
const ROUND_OFF: f64 = 1e-12;

#[test]
fn mil_scale_lengths_are_the_printed_ones() {
    for (height, printed) in [(166.7, 292.0), (83.3, 249.0), (200.0, 298.0)] {
        let [l_u, l_v, l_w] = mil_scale_lengths(height);
        assert!(
            (l_u - printed).abs() <= PRINTED_METRE,
            "h = {height}: L_u = {l_u}, printed {printed}"
        );
        assert_eq!(l_u, l_v);
        assert!((l_w - height).abs() < ROUND_OFF * height, "L_w = h: {l_w}");
    }
}

#[test]
fn mil_sigma_ratio_is_the_printed_one() {
    let [s_u, s_v, s_w] = mil_sigmas(0.08, 10.0, 166.7);
    assert!((s_u - 0.8).abs() < ROUND_OFF);
    assert_eq!(s_u, s_v);
    assert!((s_u / s_w - 1.205).abs() <= PRINTED_RATIO, "σ_u/σ_w = {}", s_u / s_w);
}

#[test]
fn the_height_is_clamped_to_10_and_1000_feet() {
    let top = 1000.0 * METRES_PER_FOOT;
    assert!((top - 304.8).abs() < ROUND_OFF);
    // Above 1000 ft: every scale 304.8 m and σ_w = σ_u (the baseline's c.m. at about 311 m).
    for height in [top, 311.0, 500.0, 1e4] {
        let scales = mil_scale_lengths(height);
        for l in scales {
            assert!((l - 304.8).abs() < ROUND_OFF * 304.8, "h = {height}: {scales:?}");
        }
        let [s_u, _, s_w] = mil_sigmas(0.08, 12.0, height);
        assert!((s_w - s_u).abs() < ROUND_OFF, "h = {height}: σ_w = {s_w}, σ_u = {s_u}");
    }
    // Below 10 ft: the values at 10 ft (3.048 m): L_w = 3.048 m, L_u = 10/0.18523^1.2 ft.
    let bottom = mil_scale_lengths(10.0 * METRES_PER_FOOT);
    let l_u = 10.0 / (0.177 + 0.00823_f64).powf(1.2) * METRES_PER_FOOT;
    assert!((bottom[0] - l_u).abs() < ROUND_OFF * l_u, "{bottom:?} against {l_u}");
    assert!((bottom[2] - 3.048).abs() < ROUND_OFF);
    for height in [2.0, 0.0, -5.0] {
        assert_eq!(mil_scale_lengths(height), bottom, "h = {height}");
        assert_eq!(
            mil_sigmas(0.1, 5.0, height),
            mil_sigmas(0.1, 5.0, 10.0 * METRES_PER_FOOT)
        );
    }
    // Inside the range the lengths grow with height (not clamped there).
    assert!(mil_scale_lengths(4.0)[0] > bottom[0]);
    assert!(mil_scale_lengths(300.0)[0] < 304.8);
}

#[test]
fn iec_scales_and_intensities() {
    // Λ₁ = 0.7z up to 60 m, 42 m above.
    assert!((iec_lambda(30.0) - 21.0).abs() < ROUND_OFF);
    assert!((iec_lambda(60.0) - 42.0).abs() < ROUND_OFF);
    assert_eq!(iec_lambda(166.7), iec_lambda(60.0));
    let [l_u, l_v, l_w] = iec_scale_lengths(166.7);
    for (l, expected) in [(l_u, 340.2), (l_v, 113.4), (l_w, 27.72)] {
        assert!((l - expected).abs() < ROUND_OFF * expected, "{l} against {expected}");
    }
    let [s_u, s_v, s_w] = iec_sigmas(0.1, 6.0);
    for (s, expected) in [(s_u, 0.6), (s_v, 0.48), (s_w, 0.3)] {
        assert!((s - expected).abs() < ROUND_OFF, "{s} against {expected}");
    }
}

#[test]
fn iec_coherence_is_the_printed_value() {
    // Coh = 0.04 at r = 33 m, U = 6 m/s, f = 0.05 Hz (L_c = 8.1 × 42 m at the stations' heights).
    let l_c = iec_coherence_scale(166.7);
    assert!((l_c - 340.2).abs() < ROUND_OFF * 340.2);
    let coh = iec_coherence(0.05, 33.0, 6.0, l_c);
    assert!((coh - 0.04).abs() <= PRINTED_COHERENCE, "Coh = {coh}");
    // The law itself: exp(−12 sqrt(0.275² + (0.12 × 33/340.2)²)).
    let expected = (-12.0 * (0.275f64.powi(2) + (0.12 * 33.0 / 340.2f64).powi(2)).sqrt()).exp();
    assert!((coh - expected).abs() < ROUND_OFF);
    // Full coherence at zero separation (also at zero wind), decreasing in f and in r.
    assert_eq!(iec_coherence(0.05, 0.0, 6.0, l_c), 1.0);
    assert_eq!(iec_coherence(0.05, 0.0, 0.0, l_c), 1.0);
    assert!(iec_coherence(0.1, 33.0, 6.0, l_c) < coh);
    assert!(iec_coherence(0.05, 66.0, 6.0, l_c) < coh);
    // At f = 0 only the spatial term remains.
    let static_coh = iec_coherence(0.0, 33.0, 6.0, l_c);
    assert!((static_coh - (-12.0 * 0.12 * 33.0 / l_c).exp()).abs() < ROUND_OFF);
}
