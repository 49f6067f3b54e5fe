//! RESPONSE.md section 10, checks 1 and 2, through every route: the SDOF oscillator under white
//! noise and under a first-order (exponentially correlated) force.

mod lyapunov_support;

use aerostab::response::lyapunov::{
    frequency_covariance, modal_lyapunov, resolvent_transfer, sign_lyapunov, LightPole, ModalProblem,
    QuadratureSettings, SignSettings,
};
use lyapunov_support::{augmented, eigen, sdof};
use nalgebra::{Complex, DMatrix};

/// The Lyapunov routes against a closed form: round-off of a 2- or 3-state problem, with room
/// for the eigenvector condition (≈ 1–10 here); RESPONSE.md check 1 asks 1e-10.
const LYAPUNOV_TOLERANCE: f64 = 1e-10;
/// The frequency route against a closed form: RESPONSE.md check 1 asks 1e-6 (quadrature
/// tolerance 1e-10 and tails bounded to well below it).
const FREQUENCY_TOLERANCE: f64 = 1e-6;

const M: f64 = 2.0;
const C: f64 = 0.3;
const K: f64 = 5.0;
const W: f64 = 0.7;

fn close(what: &str, got: f64, want: f64, tolerance: f64) {
    let error = ((got - want) / want).abs();
    assert!(
        error <= tolerance,
        "{what}: {got:e} against {want:e} (relative {error:e})"
    );
}

fn light_pole(m: f64, c: f64, k: f64) -> LightPole {
    LightPole {
        omega_n: (k / m).sqrt(),
        zeta: c / (2.0 * (k * m).sqrt()),
    }
}

#[test]
fn white_noise_sdof_sign_and_modal_match_the_closed_form() {
    let (a, b) = sdof(M, C, K);
    let q = &b * b.transpose() * W;
    let (sx, sv) = (W / (2.0 * C * K), W / (2.0 * C * M));
    let sign = sign_lyapunov(&a, &q, &SignSettings::default()).unwrap();
    let noise = &b * W.sqrt();
    let (values, vectors) = eigen(&a);
    let modal = modal_lyapunov(&ModalProblem {
        a_aug: &a,
        mechanical: 2,
        filter_blocks: &[],
        eigenvalues: &values,
        eigenvectors: &vectors,
        noise: &noise,
    })
    .unwrap();
    for (route, p, residual) in [("sign", &sign.p, sign.residual), ("modal", &modal.p, modal.residual)] {
        close(&format!("{route} σ_x²"), p[(0, 0)], sx, LYAPUNOV_TOLERANCE);
        close(&format!("{route} σ_ẋ²"), p[(1, 1)], sv, LYAPUNOV_TOLERANCE);
        let correlation = p[(0, 1)] / (sx * sv).sqrt();
        assert!(
            correlation.abs() <= LYAPUNOV_TOLERANCE,
            "{route} E[xẋ]: {correlation:e}"
        );
        assert!(residual <= 1e-14, "{route} residual {residual:e}");
    }
    assert!(
        sign.iterations > 1 && sign.iterations < 30,
        "{} iterations",
        sign.iterations
    );
}

#[test]
fn white_noise_sdof_frequency_route_matches_the_closed_form() {
    let (a, b) = sdof(M, C, K);
    let c = DMatrix::identity(2, 2);
    let result = frequency_covariance(
        |w| resolvent_transfer(&a, &b, &c, w).unwrap(),
        |_| DMatrix::from_element(1, 1, Complex::new(W / std::f64::consts::PI, 0.0)),
        &[light_pole(M, C, K)],
        &QuadratureSettings::default(),
    )
    .unwrap();
    let (sx, sv) = (W / (2.0 * C * K), W / (2.0 * C * M));
    let p = &result.covariance;
    close("σ_x²", p[(0, 0)], sx, FREQUENCY_TOLERANCE);
    close("σ_ẋ²", p[(1, 1)], sv, FREQUENCY_TOLERANCE);
    assert!(
        p[(0, 1)].abs() / (sx * sv).sqrt() <= FREQUENCY_TOLERANCE,
        "E[xẋ] = {:e}",
        p[(0, 1)]
    );
    let exact = DMatrix::from_row_slice(2, 2, &[sx, 0.0, 0.0, sv]);
    let actual = (p - &exact).norm();
    assert!(
        actual <= result.error_estimate,
        "the error {actual:e} exceeds its estimate {:e}",
        result.error_estimate
    );
    assert!(
        result.error_estimate <= FREQUENCY_TOLERANCE * exact.norm(),
        "{result:?}"
    );
    // The low tail is flat (Φ_x → W/(πk²)), the high one Φ_x ∝ ω^−4 but Φ_ẋ ∝ ω^−2 dominates.
    assert!(result.low_tail.exponent.abs() < 1e-3, "{:?}", result.low_tail);
    assert!((result.high_tail.exponent - 2.0).abs() < 1e-3, "{:?}", result.high_tail);
}

/// Check 2: `ḟ = −f/τ + sqrt(2σ_F²/τ) n` (variance σ_F²) drives the SDOF.
fn filtered(
    m: f64,
    c: f64,
    k: f64,
    tau: f64,
    variance: f64,
) -> (DMatrix<f64>, Vec<std::ops::Range<usize>>, DMatrix<f64>) {
    let (a, b) = sdof(m, c, k);
    let filter = DMatrix::from_element(1, 1, -1.0 / tau);
    let (a_aug, blocks) = augmented(&a, &b, &[filter]);
    let noise = DMatrix::from_column_slice(3, 1, &[0.0, 0.0, (2.0 * variance / tau).sqrt()]);
    (a_aug, blocks, noise)
}

#[test]
fn first_order_force_sdof_every_route_matches_the_closed_form() {
    let (tau, variance) = (1.7, 0.9);
    let (a_aug, blocks, noise) = filtered(M, C, K, tau, variance);
    let d = M + C * tau + K * tau * tau;
    let sx = variance * tau * (M + C * tau) / (C * K * d);
    let sv = variance * tau / (C * d);

    let q = &noise * noise.transpose();
    let sign = sign_lyapunov(&a_aug, &q, &SignSettings::default()).unwrap();
    let a = a_aug.view((0, 0), (2, 2)).clone_owned();
    let (values, vectors) = eigen(&a);
    let modal = modal_lyapunov(&ModalProblem {
        a_aug: &a_aug,
        mechanical: 2,
        filter_blocks: &blocks,
        eigenvalues: &values,
        eigenvectors: &vectors,
        noise: &noise,
    })
    .unwrap();
    for (route, p) in [("sign", &sign.p), ("modal", &modal.p)] {
        close(&format!("{route} σ_x²"), p[(0, 0)], sx, LYAPUNOV_TOLERANCE);
        close(&format!("{route} σ_ẋ²"), p[(1, 1)], sv, LYAPUNOV_TOLERANCE);
        close(&format!("{route} σ_F²"), p[(2, 2)], variance, LYAPUNOV_TOLERANCE);
    }

    let c = DMatrix::from_row_slice(2, 3, &[1.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
    let poles = [
        light_pole(M, C, K),
        LightPole {
            omega_n: 1.0 / tau,
            zeta: 1.0,
        },
    ];
    let result = frequency_covariance(
        |w| resolvent_transfer(&a_aug, &noise, &c, w).unwrap(),
        |_| DMatrix::from_element(1, 1, Complex::new(1.0 / std::f64::consts::PI, 0.0)),
        &poles,
        &QuadratureSettings::default(),
    )
    .unwrap();
    close("frequency σ_x²", result.covariance[(0, 0)], sx, FREQUENCY_TOLERANCE);
    close("frequency σ_ẋ²", result.covariance[(1, 1)], sv, FREQUENCY_TOLERANCE);
}

#[test]
fn first_order_force_limits_follow_the_closed_form() {
    // τ → ∞ at fixed σ_F²: σ_x² → σ_F²/k²; τ → 0 at fixed 2σ_F²τ = W: check 1.
    let settings = SignSettings::default();
    let (a_aug, _, noise) = filtered(M, C, K, 1e4, 0.9);
    let p = sign_lyapunov(&a_aug, &(&noise * noise.transpose()), &settings)
        .unwrap()
        .p;
    close("τ → ∞ σ_x²", p[(0, 0)], 0.9 / (K * K), 1e-3);
    let tau = 1e-5;
    let (a_aug, _, noise) = filtered(M, C, K, tau, W / (2.0 * tau));
    let p = sign_lyapunov(&a_aug, &(&noise * noise.transpose()), &settings)
        .unwrap()
        .p;
    close("τ → 0 σ_x²", p[(0, 0)], W / (2.0 * C * K), 1e-3);
}
