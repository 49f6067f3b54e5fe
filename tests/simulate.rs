//! Linear against nonlinear response (MODEL.md section 13; thesis Figure 3.1).

mod common;

use aerostab::linearize::BlockKind::Lateral;
use aerostab::simulate::{simulate, Perturbation};

/// Worst normalized RMS difference, linear against nonlinear, for the thesis perturbation
/// at U = 10 m/s (thesis Figure 3.1 shows the two close): 10 %. Measured 6.2 % (x).
const LINEAR_AGREEMENT: f64 = 0.10;

/// The gap after halving the perturbation, as a fraction of the full one: a quadratic
/// nonlinearity halves it (0.5); 0.6 allows the cubic and the RMS normalization. Measured 0.49.
const HALVED_GAP: f64 = 0.6;

/// h × |λ|max ≤ 1 (RK4's stability on the stiffest mode), h = Δt_out / ceil(Δt_out |λ|max)
/// (src/simulate.rs), up to the round-off of that quotient when Δt_out |λ|max is an integer,
/// a few ε. Measured h |λ|max = 0.9985 (U = 10 m/s, Δt_out = 0.1 s).
const STEP_LIMIT_ROUND_OFF: f64 = 1e-12;

/// Nonlinear growth of the unstable lateral pendulum over 1200 s against exp(σ·1200),
/// relative: the envelope is read from sampled peaks in 200 s windows and the other modes'
/// transient is not quite gone at t = 100 s. Measured 1.1 % (×6.49 against ×6.42, U = 2 m/s).
const GROWTH_RELATIVE: f64 = 0.10;

fn worst(agreement: &[Option<f64>]) -> f64 {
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
    assert!(w1 < LINEAR_AGREEMENT, "worst normalized RMS difference {w1}");
    let half = simulate(&model, &a, Perturbation::THESIS.scaled(0.5), 60.0, 0.1).unwrap();
    let w2 = worst(&half.agreement);
    assert!(w2 < HALVED_GAP * w1, "halving the perturbation: {w1} → {w2}");
    // The step keeps RK4 stable on the stiffest mode.
    assert!(full.step * full.fastest_eigenvalue <= 1.0 + STEP_LIMIT_ROUND_OFF);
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
        common::rel(growth, expected) < GROWTH_RELATIVE,
        "nonlinear growth ×{growth} vs linear ×{expected}"
    );
}
