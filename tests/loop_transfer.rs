//! The loop transfer L(jω) of the winch loop (issue 15, RESPONSE.md sections 8 and 10),
//! set B symmetric (`cases/lar-b-symmetric.json`) at U = 6 m/s with the stable gain set
//! k_p 0.5, k_i 0.1, k_d 0 (Padé(2), τ_L 0.1 s; the bisection measured κ_up = 1.349 and the
//! Padé delay margin τ_L = 0.1849 s, tests/margins.rs):
//! (a) the eigenloci's κ_up agrees with the eigenvalue verdicts: fresh analyses at
//!     κ_up·(1 ∓ 1e-3) (the bisection's relative tolerance) are stable and unstable, and it
//!     is the measured 1.349 within 1e-3;
//! (b) at ω = 1e-3 the structure is stiff: G ≈ −I, so |L_jj| / |k| ≈ 1 (within 3 %), and
//!     the mirror tethers 2 and 3 have the same diagonal;
//! (c) the closed-loop error response to an acceleration on P from the closed-loop
//!     analysis' A_cl equals (I + L)⁻¹ times the passive one (same Padé delay) to 1e-8
//!     relative, at several ω (§10 check 7);
//! (d) loop at a time: tethers 2 and 3 (mirror images) have the same l_j(jω) and margins;
//! (e) the quasi-static loop gain formula below the modes, and the ω/k_i limit;
//! and C_e analytic = the controller's error by differences; the exact-delay margin is
//! near the Padé one, at the crossing mode's frequency.

use std::sync::OnceLock;

use aerostab::analysis::{analyze, Analysis};
use aerostab::margins::loop_transfer::{self, gain, loop_at_a_time, Bisection, Delay, LoopTransfer};
use aerostab::margins::plant::Plant;
use aerostab::margins::resolvent::{Resolvent, C64};
use aerostab::model::{parse_case, Case, Model};
use aerostab::trim::system::model_of;
use nalgebra::{DMatrix, Matrix3};

const WIND: f64 = 6.0;

fn case(overrides: &[String]) -> Case {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/lar-b-symmetric.json");
    let text = std::fs::read_to_string(path).expect("case file");
    parse_case(&text, "lar-b-symmetric.json", overrides).expect("valid case")
}

fn gains(kappa: f64) -> Vec<String> {
    vec![
        format!("control.kp={}", 0.5 * kappa),
        format!("control.ki={}", 0.1 * kappa),
        "control.kd=0".into(),
    ]
}

struct Setup {
    case: Case,
    model: Model,
    analysis: Analysis,
    plant: Plant,
}

fn setup() -> &'static Setup {
    static S: OnceLock<Setup> = OnceLock::new();
    S.get_or_init(|| {
        let case = case(&gains(1.0));
        let model = model_of(&case).expect("model");
        let analysis = analyze(&model, WIND, &case.settings).expect("analysis");
        assert!(analysis.stable(), "the nominal loop is stable");
        let plant = Plant::at(&model, &analysis, &case.settings).expect("plant");
        Setup {
            case,
            model,
            analysis,
            plant,
        }
    })
}

fn lt(s: &Setup) -> LoopTransfer<'_> {
    LoopTransfer::new(&s.plant, s.model.control().expect("controller"))
}

fn stable(kappa: f64) -> bool {
    let c = case(&gains(kappa));
    let model = model_of(&c).expect("model");
    analyze(&model, WIND, &c.settings).expect("analysis").stable()
}

#[test]
fn the_eigenloci_gain_margin_is_the_eigenvalue_boundary() {
    let s = setup();
    let none = Bisection {
        kappa_upper: None,
        delay_margin: None,
    };
    let r = loop_transfer::report(&lt(s), true, none).expect("report");
    let k = r.kappa_upper.expect("an upper κ");
    assert!((k / 1.349 - 1.0).abs() < 1e-3, "κ_up = {k}");
    assert!(r.kappa_lower.is_none(), "{:?}", r.kappa_lower);
    assert!(stable(k * (1.0 - 1e-3)), "κ_up·(1 − 1e-3) is stable");
    assert!(!stable(k * (1.0 + 1e-3)), "κ_up·(1 + 1e-3) is unstable");

    // The exact delay: near the Padé bisection's 0.1849 s, at the crossing mode's ω ≈ 5.1.
    let d = r.delay_margin_exact.expect("an exact delay margin");
    let w = r.delay_crossover.expect("its crossover");
    assert!((d - 0.1849).abs() < 0.005 && d > 0.1, "τ_L exact = {d}");
    assert!((w - 5.13).abs() < 0.1, "ω = {w}");

    // (d) loop at a time: the mirror tethers 2 and 3 alike, and a margin each.
    let (l2, l3) = (&r.per_loop[1], &r.per_loop[2]);
    let (u2, u3) = (l2.upper.expect("loop 2's κ"), l3.upper.expect("loop 3's κ"));
    assert!((u2 / u3 - 1.0).abs() < 1e-6, "{u2} vs {u3}");
    assert!(r.per_loop[0].upper.is_some_and(|u| u > 1.0));
}

#[test]
fn at_low_frequency_the_loop_is_the_controller() {
    let s = setup();
    let lt = lt(s);
    let c = s.model.control().unwrap();
    let w = 1e-3;
    let l = lt.at(w, Delay::Model).expect("L");
    let k = gain(c, w).norm();
    for j in 0..3 {
        let ratio = l[(j, j)].norm() / k;
        assert!((ratio - 1.0).abs() < 0.03, "|L_{j}{j}|/|k| = {ratio}");
    }
    // The mirror: tethers 2 and 3 have the same diagonal.
    assert!((l[(1, 1)] - l[(2, 2)]).norm() <= 1e-6 * l[(1, 1)].norm());
}

#[test]
fn the_closed_loop_is_the_passive_response_through_one_plus_l() {
    let s = setup();
    let lt = lt(s);
    let a_cl = &s.analysis.state_matrix.a;
    let (n, n_cl) = (s.plant.a.nrows(), a_cl.nrows());
    assert!(n_cl > n);
    let mut b_cl = DMatrix::zeros(n_cl, 3);
    b_cl.view_mut((0, 0), (n, 3)).copy_from(&s.plant.b_p);
    let mut c_cl = DMatrix::zeros(3, n_cl);
    c_cl.view_mut((0, 0), (3, n)).copy_from(&s.plant.c_e);
    let closed = Resolvent::new(a_cl);
    for w in [0.05, 0.5, 2.0, 5.13, 20.0] {
        let e_cl = c_cl.map(C64::from) * closed.solve(w, &b_cl).expect("closed loop");
        let e_p = lt.passive_error(w, &s.plant.b_p).expect("passive");
        let l = lt.at(w, Delay::Model).expect("L");
        let one_plus = Matrix3::<C64>::identity() + l;
        let inv = one_plus.try_inverse().expect("I + L regular");
        let inv = DMatrix::from_fn(3, 3, |i, j| inv[(i, j)]);
        let predicted = inv * &e_p;
        let rel = (&predicted - &e_cl).norm() / e_cl.norm();
        assert!(rel < 1e-8, "ω = {w}: relative difference {rel}");
    }
}

#[test]
fn the_error_rows_and_the_mirror_loops_agree() {
    let s = setup();
    let c = s.model.control().unwrap();
    let fd = Plant::c_e_by_differences(&s.model, &s.analysis.trim.state, 1e-4).expect("controller");
    let diff = (&fd - &s.plant.c_e).abs().max();
    assert!(diff < 1e-8, "C_e analytic vs differences: {diff}");
    assert_eq!(c.mechanical, s.plant.a.nrows());
    let lt = lt(s);
    for w in [0.01, 0.3, 4.0, 5.6] {
        let l = lt.at(w, Delay::Model).expect("L");
        let (l2, l3) = (loop_at_a_time(&l, 1).unwrap(), loop_at_a_time(&l, 2).unwrap());
        assert!((l2 - l3).norm() <= 1e-6 * l2.norm(), "ω {w}: {l2} vs {l3}");
        // Schur complement: 1 + l_j = det(I + L)/det(I + L_oo).
        let one = Matrix3::<C64>::identity();
        let m = one + l;
        let oo = nalgebra::Matrix2::new(m[(0, 0)], m[(0, 2)], m[(2, 0)], m[(2, 2)]);
        let lhs = C64::new(1.0, 0.0) + l2;
        let rhs = m.determinant() / oo.determinant();
        assert!((lhs - rhs).norm() <= 1e-10 * lhs.norm(), "ω {w}: {lhs} vs {rhs}");
    }
    let _ = &s.case;
}

/// (e) The quasi-static limit (issue 15 "Correctness"; RESPONSE.md §10 checks 6–7): below
/// the system's modes the loop is the controller on the static plant,
/// `L ≈ −G(0) k(jω)` with `G(0) = −C_e A_p⁻¹ B_u`, so the controlled error to a slow force
/// on P is `(I − G(0) k(jω))⁻¹` times the passive one, and with integral control it vanishes
/// like ω/k_i. The closed loop comes from the analysis' A_cl (its own finite differences,
/// Padé states included); the prediction from the plant's static gain alone. The
/// prediction's only neglect is G's change since ω = 0 (structure and delay), so the
/// tolerance is 3 × the measured `‖G(jω) − G(0)‖/‖G(0)‖` at that ω (first order in it).
#[test]
fn below_the_modes_the_loop_gain_formula_holds_and_the_error_vanishes_like_omega_over_ki() {
    let s = setup();
    let lt = lt(s);
    let c = s.model.control().unwrap();
    let a_cl = &s.analysis.state_matrix.a;
    let (n, n_cl) = (s.plant.a.nrows(), a_cl.nrows());
    let a_inv_b = s.plant.a.clone().lu().solve(&s.plant.b_u).expect("A_p regular");
    let g0_real = -(&s.plant.c_e * a_inv_b);
    let g0 = Matrix3::<C64>::from_fn(|i, j| C64::from(g0_real[(i, j)]));
    let mut b_cl = DMatrix::zeros(n_cl, 3);
    b_cl.view_mut((0, 0), (n, 3)).copy_from(&s.plant.b_p);
    let mut c_cl = DMatrix::zeros(3, n_cl);
    c_cl.view_mut((0, 0), (3, n)).copy_from(&s.plant.c_e);
    let closed = Resolvent::new(a_cl).transfer(&b_cl, &c_cl);
    let one = Matrix3::<C64>::identity();
    for w in [1e-3, 3e-3, 1e-2] {
        let e_cl = closed.at(w).expect("closed loop");
        let e_p = lt.passive_error(w, &s.plant.b_p).expect("passive");
        let k = gain(c, w);
        let inv = (one - g0 * k).try_inverse().expect("I − G(0)k regular");
        let predicted = DMatrix::from_fn(3, 3, |i, j| inv[(i, j)]) * &e_p;
        let g = lt.plant_transfer(w, Delay::Model).expect("G");
        let drift = (g - g0).norm() / g0.norm();
        let rel = (&predicted - &e_cl).norm() / e_cl.norm();
        assert!(
            rel <= 3.0 * drift + 1e-9,
            "ω {w}: formula off by {rel}, G drift {drift}"
        );
        // ω/k_i: G(0) ≈ −I (within ~3 %, test (b)) and |k_p jω| ≪ k_i at these ω.
        let ratio = e_cl.norm() / e_p.norm();
        let expected = w / c.gains.ki;
        assert!(
            (ratio / expected - 1.0).abs() < 0.1,
            "ω {w}: ‖e_cl‖/‖e_p‖ = {ratio} vs ω/k_i = {expected}"
        );
    }
}
