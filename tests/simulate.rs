//! Linear against nonlinear response (MODEL.md section 13; thesis Figure 3.1).

mod common;

use aerostab::linearize::BlockKind::Lateral;
use aerostab::simulate::{simulate, Perturbation};

fn worst(agreement: &[Option<f64>; 6]) -> f64 {
    agreement.iter().flatten().fold(0.0_f64, |m, v| m.max(*v))
}

/// L = 300 m, U = 10 m/s, the thesis perturbation: the responses agree to 10 % RMS in
/// every variable (measured 6.2 % in x), and the difference halves when the perturbation
/// halves — the signature of a quadratic nonlinearity around a correct linearization, not
/// a lucky match.
#[test]
fn linear_and_nonlinear_agree_and_the_gap_shrinks_with_the_perturbation() {
    let (case, model) = common::baseline(&[]);
    let a = aerostab::analysis::analyze(&model, 10.0, &case.settings).unwrap();
    let full = simulate(&model, &a, Perturbation::THESIS, 60.0, 0.1).unwrap();
    assert!(full.validity_warnings.is_empty(), "{:?}", full.validity_warnings);
    assert!(full.agreement.iter().all(|v| v.is_some()), "every variable is excited");
    let w1 = worst(&full.agreement);
    assert!(w1 < 0.10, "worst normalized RMS difference {w1}");
    let half = simulate(&model, &a, Perturbation::THESIS.scaled(0.5), 60.0, 0.1).unwrap();
    let w2 = worst(&half.agreement);
    assert!(w2 < 0.6 * w1, "halving the perturbation: {w1} → {w2}");
    // The step keeps RK4 stable on the stiffest mode.
    assert!(full.step * full.fastest_eigenvalue <= 1.0 + 1e-12);
}

/// The baseline's lateral pendulum is unstable at U = 2 m/s in the linear analysis; the
/// nonlinear model must grow at the same rate: amplitude ratio over 1200 s within 10 % of
/// exp(σ·1200) (the transient of the other modes has died out by t = 100 s).
#[test]
fn the_linear_instability_grows_in_the_nonlinear_run_too() {
    let (case, model) = common::baseline(&[]);
    let a = aerostab::analysis::analyze(&model, 2.0, &case.settings).unwrap();
    let pendulum = common::mode(&a, Lateral, "pendulum");
    let sigma = pendulum.metrics.sigma;
    assert!(sigma > 0.0, "the linear analysis finds it unstable");
    let p = Perturbation {
        x: 0.0,
        y: 0.05,
        z: 0.0,
        phi: 0.0,
        theta: 0.0,
        psi: 0.0,
    };
    let s = simulate(&model, &a, p, 1500.0, 0.5).unwrap();
    let envelope = |from: f64, to: f64| {
        s.times
            .iter()
            .zip(&s.nonlinear)
            .filter(|(t, _)| **t >= from && **t < to)
            .map(|(_, x)| x[1].abs())
            .fold(0.0, f64::max)
    };
    let growth = envelope(1300.0, 1500.0) / envelope(100.0, 300.0);
    let expected = (sigma * 1200.0).exp();
    assert!(growth > 1.5, "it grows: ×{growth}");
    assert!(
        common::rel(growth, expected) < 0.10,
        "nonlinear growth ×{growth} vs linear ×{expected}"
    );
}
