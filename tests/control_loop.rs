//! The winch controller as part of the model (RESPONSE.md sections 6–8): set B in the
//! symmetric configuration (`cases/lar-b-symmetric.json`) with a `control` section given by
//! overrides, at U = 6 m/s.
//!
//! - all gains zero: the closed loop is the passive system plus decoupled controller
//!   states (A_cl's mechanical block is the passive A bit for bit, its control columns are
//!   zero);
//! - the controlled trim: P at p_d, z* = ΔL*/k_i, a small closed-loop residual, equal
//!   pay-outs on the mirrored tethers 2 and 3;
//! - the error rows: ∂e/∂p = −ĉᵀ and ∂ė/∂ṗ = −ĉᵀ;
//! - the static bottom pay-out: 0 is bit-identical, ΔL gives EA/(ℓ₀+ΔL)·(l − ℓ₀ − ΔL);
//! - the mirror split of the closed loop is exact (the blocks carry every eigenvalue).

use aerostab::analysis::analyze;
use aerostab::linearize::{state_matrix, Symmetry};
use aerostab::model::network::builder::PAYLOAD;
use aerostab::model::{parse_case, state_derivative, ElementDamping, Model};
use aerostab::modes::eigen::eigenvalues;
use aerostab::settings::Settings;
use aerostab::trim::system::model_of;
use aerostab::trim::{controlled, trim};
use nalgebra::{Complex, Vector3};

const WIND: f64 = 6.0;

fn case(overrides: &[&str]) -> aerostab::model::Case {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/lar-b-symmetric.json");
    let text = std::fs::read_to_string(path).expect("case file");
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    parse_case(&text, "lar-b-symmetric.json", &o).expect("valid case")
}

fn model(overrides: &[&str]) -> (Model, Settings) {
    let c = case(overrides);
    (model_of(&c).expect("model"), c.settings)
}

fn payload(model: &Model, x: &[f64]) -> Vector3<f64> {
    let k = model.layout().body(PAYLOAD);
    Vector3::new(x[k], x[k + 1], x[k + 2])
}

/// Gains zero: A_cl = [[A, 0], [·, A_c]] with A the passive matrix, bit for bit.
#[test]
fn with_all_gains_zero_the_closed_loop_is_the_passive_system() {
    let (passive, settings) = model(&[]);
    let (closed, _) = model(&[
        "control.kp=0",
        "control.ki=0",
        "control.kd=0",
        "control.derivative_filter=0.2",
    ]);
    assert!(passive.control().is_none() && closed.control().is_some());
    let n = passive.layout().len();
    assert!(closed.layout().len() > n);
    let t0 = trim(&passive, WIND, &settings.trim).expect("trim");
    let t1 = trim(&closed, WIND, &settings.trim).expect("trim");
    assert!(t0.converged() && t1.converged(), "{:?} {:?}", t1.status, t1.message);
    assert_eq!(&t1.state[..n], &t0.state[..], "the same trim");
    let d0 = aerostab::analysis::analyze(&passive, WIND, &settings)
        .expect("passive")
        .damping;
    let a0 = state_matrix(&passive, &d0, &t0, &settings.linearize).expect("A").a;
    let a1 = state_matrix(&closed, &d0, &t1, &settings.linearize).expect("A_cl").a;
    for i in 0..n {
        for j in 0..n {
            assert_eq!(a1[(i, j)].to_bits(), a0[(i, j)].to_bits(), "A[{i},{j}]");
        }
        for j in n..a1.ncols() {
            assert_eq!(a1[(i, j)], 0.0, "mechanical row {i} reads control column {j}");
        }
    }
    // The controller rows are not empty (the delay reads e).
    assert!((n..a1.nrows()).any(|i| (0..n).any(|j| a1[(i, j)] != 0.0)));
}

/// The closed-loop trim with integral action (g_base, Padé (2,2), τ_L = 0.1 s).
#[test]
fn the_controlled_trim_holds_p_at_p_d() {
    let (m, settings) = model(&["control.gains=g_base"]);
    let c = m.control().expect("controller");
    let t = trim(&m, WIND, &settings.trim).expect("trim");
    assert!(t.converged(), "{:?} {:?}", t.status, t.message);
    let offset = (payload(&m, &t.state) - c.desired).norm();
    assert!(offset <= 1e-8, "‖p − p_d‖ = {offset}");
    let payouts = controlled::payouts(&m, &t.state).expect("payouts");
    println!("ΔL* = {payouts:?}, residual {}, ‖f‖∞ {}", t.residual, t.state_residual);
    for (w, winch) in c.winches.iter().enumerate() {
        let z = t.state[winch.first + c.slots.integrator.expect("k_i ≠ 0")];
        // z* = (ΔL* − k_p e)/k_i with |e| ≤ 1e-8 m.
        assert!(
            (z - payouts[w] / c.gains.ki).abs() <= 1e-7,
            "z*_{w}: {z} vs {}",
            payouts[w] / c.gains.ki
        );
        assert!(c.signals(w, &t.state).error.abs() <= 1e-8);
    }
    assert!(payouts[0].abs() > 1e-3, "the wind needs a pay-out: {payouts:?}");
    assert!((payouts[1] - payouts[2]).abs() <= 1e-8, "mirror pair {payouts:?}");
    assert!(t.residual <= 1e-9, "closed-loop static residual {}", t.residual);
    // Every row of f (the controller's included) at rest.
    let xdot = state_derivative(&m, &ElementDamping::none(m.total_elements()), WIND, &t.state);
    let control_rows = xdot[c.mechanical..].iter().fold(0.0f64, |a, v| a.max(v.abs()));
    assert!(control_rows <= 1e-9, "controller rows {control_rows}");
    // Continuation from this trim lands on the same pay-outs.
    let again = aerostab::trim::trim_from(&m, WIND, &settings.trim, &t).expect("trim_from");
    let p2 = controlled::payouts(&m, &again.state).expect("payouts");
    assert!(again.converged() && (p2[0] - payouts[0]).abs() <= 1e-8);
}

/// ∂e_j/∂p = −ĉ_jᵀ and ∂ė_j/∂ṗ = −ĉ_jᵀ at the trim, by central differences.
#[test]
fn the_error_rows_are_the_chord_directions() {
    let (m, settings) = model(&["control.gains=g_base"]);
    let c = m.control().expect("controller");
    let t = trim(&m, WIND, &settings.trim).expect("trim");
    let h = 1e-4;
    for (w, winch) in c.winches.iter().enumerate() {
        let chat = (payload(&m, &t.state) - winch.position).normalize();
        for k in 0..3 {
            for (offset, rate) in [(0usize, false), (3, true)] {
                let i = c.payload + offset + k;
                let (mut plus, mut minus) = (t.state.clone(), t.state.clone());
                plus[i] += h;
                minus[i] -= h;
                let pick = |x: &[f64]| {
                    let (e, ed) = c.error(w, x);
                    if rate {
                        ed
                    } else {
                        e
                    }
                };
                let d = (pick(&plus) - pick(&minus)) / (2.0 * h);
                assert!(
                    (d + chat[k]).abs() <= 1e-8,
                    "winch {w}, component {k}, rate {rate}: {d} vs {}",
                    -chat[k]
                );
            }
        }
    }
}

/// The static bottom pay-out: 0 is the passive line bit for bit; ΔL lengthens element 1.
#[test]
fn the_static_bottom_payout_changes_only_element_one() {
    let (m, settings) = model(&[]);
    let t = trim(&m, WIND, &settings.trim).expect("trim");
    let none = ElementDamping::none(m.total_elements());
    let same = m.passive(&[0.0; 4]);
    let (a, b) = (
        state_derivative(&m, &none, WIND, &t.state),
        state_derivative(&same, &none, WIND, &t.state),
    );
    assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()));
    let base = aerostab::model::loads::loads(&m, &none, WIND, &t.state);
    let tether = &m.lines()[0].tether;
    // Half of element 1's stretch: it stays taut.
    let payout = 0.5 * (base.lines[0].elements[0].length - tether.element_length);
    let paid = m.passive(&[payout, 0.0, 0.0, 0.0]);
    let loads = aerostab::model::loads::loads(&paid, &none, WIND, &t.state);
    let e1 = &loads.lines[0].elements[0];
    let (l0, ea) = (tether.element_length, tether.axial_stiffness);
    let expected = ea / (l0 + payout) * (e1.length - l0 - payout);
    assert!(
        (e1.tension - expected).abs() <= 1e-9 * expected.abs(),
        "{} vs {expected}",
        e1.tension
    );
    assert_eq!(loads.lines[0].elements[1].tension, base.lines[0].elements[1].tension);
    assert_eq!(loads.lines[1].elements[0].tension, base.lines[1].elements[0].tension);
}

/// The closed loop on the mirror plane φ = 0 splits exactly: the control states follow
/// their winch (tethers 2 and 3 swap), and the blocks carry every eigenvalue of A_cl.
#[test]
fn the_closed_loop_splits_on_the_mirror_plane() {
    let (m, settings) = model(&["control.gains=g_base"]);
    let a = analyze(&m, WIND, &settings).expect("analysis");
    let Symmetry::Plane { asymmetry, .. } = a.symmetry else {
        panic!("not split: {:?}", a.symmetry);
    };
    assert!(asymmetry <= 1e-9, "trim asymmetry {asymmetry}");
    assert!(a.blocks[0].states.iter().any(|s| s == "control.int2+3.sym"));
    assert!(a.blocks[1].states.iter().any(|s| s == "control.delay2+3.s1.anti"));
    assert!(a.blocks[0].states.iter().any(|s| s == "control.int1.sym"));
    // FD noise of the coupling (MODEL.md section 9: ≈ 1e-8 relative); measured 1.7e-9.
    assert!(a.coupling.relative <= 1e-8, "coupling {}", a.coupling.relative);
    let full = eigenvalues(&a.state_matrix.a).expect("eigenvalues");
    let blocks: Vec<Complex<f64>> = a.blocks.iter().flat_map(|b| b.eigenvalues.iter().copied()).collect();
    assert_eq!(blocks.len(), full.len());
    let scale = full.iter().map(|l| l.norm()).fold(0.0, f64::max);
    let mut used = vec![false; full.len()];
    for b in &blocks {
        let (k, d) = full
            .iter()
            .enumerate()
            .filter(|(k, _)| !used[*k])
            .map(|(k, f)| (k, (f - b).norm()))
            .min_by(|x, y| x.1.total_cmp(&y.1).then(x.0.cmp(&y.0)))
            .expect("one unused");
        used[k] = true;
        assert!(d <= 1e-9 * scale, "block eigenvalue {b} unmatched by {d}");
    }
    assert!(a.modes().all(|m| m.control_share.is_some()));
}

/// A controller needs a network case, and the sampled model's length command is refused for now.
#[test]
fn refusals() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/lar-b-symmetric.json");
    let text = std::fs::read_to_string(path).expect("case file");
    let bad = parse_case(
        &text,
        "lar-b-symmetric.json",
        &[
            "control.gains=g_base".into(),
            "control.delay_model=sampled".into(),
            "control.command=length".into(),
        ],
    )
    .expect_err("the length command is refused");
    assert!(bad.to_string().contains("control.command"), "{bad}");
    let base = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/cases/baseline.json")).expect("case");
    let bad = parse_case(&base, "baseline.json", &["control.gains=g_base".into()]).expect_err("single tether");
    assert!(bad.to_string().contains("control"), "{bad}");
}

/// NETWORK.md §5.1: a result that hinges on the chain's high harmonics must be shown again
/// with node-velocity drag lumping before it is believed. The thesis' g_base loses
/// stability with the ideal winch in the tethers' FIRST axial modes (measured: tether 1
/// ζ −0.483 at ω_n 12.9 rad/s, element-mean drag, 20 elements; −0.483 with node drag; −0.534
/// with node drag and 40 elements), not in an unresolved harmonic, and without any delay
/// (delay_model none) still (ζ −0.017): the instability is the ideal winch's k_d·s on the
/// axial spring, not a discretization or delay artefact.
#[test]
fn g_base_fails_in_the_first_axial_modes_whatever_the_drag_lumping_and_without_delay() {
    for variant in [
        ["control.gains=g_base", "network.rope.drag_lumping=node"],
        ["control.gains=g_base", "control.delay_model=none"],
    ] {
        let (model, settings) = model(&variant);
        let a = analyze(&model, WIND, &settings).expect("analysis");
        assert!(!a.stable(), "{variant:?}: unstable");
        let failing: Vec<&str> = a
            .modes()
            .filter(|m| m.metrics.sigma > 0.0 && m.resolved)
            .map(|m| m.name.as_str())
            .collect();
        assert!(
            failing.iter().any(|n| n.contains("axial.h1")),
            "{variant:?}: the first axial modes fail: {failing:?}"
        );
        assert!(
            failing.iter().all(|n| n.contains("axial.h1")),
            "{variant:?}: nothing else fails: {failing:?}"
        );
    }
}
