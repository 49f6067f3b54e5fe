//! `simulate` on the tri-tethered system (issue 13): set C's streamlined aerostat on its
//! leash above the payload, symmetric configuration, U = 3 m/s (stable there). From the
//! trim plus a small perturbation of the aerostat, the nonlinear RK4 run and the linear
//! response agree, and their gap scales with the amplitude (a quadratic nonlinearity
//! around a correct linearization). Per body and per line: the payload's and the
//! aerostat's positions, the aerostat's angles, every line's top tension.

mod common;

use aerostab::analysis::analyze;
use aerostab::model::load_case;
use aerostab::simulate::{simulate, Perturbation, SimulateError};
use aerostab::trim::system::model_of;

/// The worst normalized RMS difference (nonlinear − linear over linear) of any excited
/// variable at 0.01 m / 0.001 rad over 30 s. Measured 1.2 % (payload.x; the others
/// 0.2–0.8 %); the bound leaves a factor of about four for another machine's round-off and a changed integrator step.
const SMALL_AMPLITUDE_AGREEMENT: f64 = 0.05;

/// Halving the perturbation must shrink the worst gap to at most this fraction of the
/// full one (quadratic nonlinearity: ½; measured 0.49, every variable 0.49–0.51). A wrong linearization
/// would leave a gap that does not shrink (ratio 1).
const HALVED_GAP: f64 = 0.7;

/// The perturbation: 0.01 m on each translation, 0.001 rad on each rotation.
fn small() -> Perturbation {
    Perturbation {
        x: 0.01,
        y: 0.01,
        z: 0.01,
        phi: 0.001,
        theta: 0.001,
        psi: 0.001,
    }
}

fn worst(agreement: &[Option<f64>]) -> f64 {
    agreement.iter().flatten().fold(0.0_f64, |m, v| m.max(*v))
}

#[test]
fn set_c_nonlinear_agrees_with_linear_and_the_gap_halves_with_the_amplitude() {
    let case = load_case(&common::case_path("lar-c-symmetric.json"), &[]).unwrap();
    let model = model_of(&case).unwrap();
    let a = analyze(&model, 3.0, &case.settings).unwrap();
    let full = simulate(&model, &a, small(), 30.0, 0.1).unwrap();
    let names: Vec<&str> = full.variables.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "payload.x",
            "payload.y",
            "payload.z",
            "aerostat.x",
            "aerostat.y",
            "aerostat.z",
            "aerostat.phi",
            "aerostat.theta",
            "aerostat.psi",
            "tether1.top_tension",
            "tether2.top_tension",
            "tether3.top_tension",
            "leash.top_tension",
        ]
    );
    assert!(full.validity_warnings.is_empty(), "{:?}", full.validity_warnings);
    for (v, a) in full.variables.iter().zip(&full.agreement) {
        assert!(a.is_some(), "{} is excited", v.name);
    }
    let w1 = worst(&full.agreement);
    assert!(w1 < SMALL_AMPLITUDE_AGREEMENT, "worst normalized RMS difference {w1}");
    let half = simulate(&model, &a, small().scaled(0.5), 30.0, 0.1).unwrap();
    let w2 = worst(&half.agreement);
    assert!(w2 < HALVED_GAP * w1, "halving the perturbation: {w1} → {w2}");
    // The step keeps RK4 stable on the stiffest mode (h |λ|max ≤ 1, to round-off).
    assert!(full.step * full.fastest_eigenvalue <= 1.0 + 1e-12);
}

/// Set B's sphere has no rotation: a perturbed angle is bad input naming the variable.
#[test]
fn a_rotation_of_the_sphere_is_refused() {
    let case = load_case(&common::case_path("lar-b-symmetric.json"), &[]).unwrap();
    let model = model_of(&case).unwrap();
    let a = analyze(&model, 3.0, &case.settings).unwrap();
    let p = Perturbation {
        phi: 0.01,
        ..Perturbation::THESIS.scaled(0.0)
    };
    let e = simulate(&model, &a, p, 0.1, 0.1).unwrap_err();
    assert!(matches!(e, SimulateError::NoRotation { variable: "phi" }), "{e}");
    assert!(e.is_limit());
}
