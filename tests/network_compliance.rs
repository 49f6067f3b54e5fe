//! The payload's static compliance `C_P = ∂p*/∂F_P` (NETWORK.md section 12.3) on set B's
//! sphere network, symmetric configuration, zero wind, and check 6 of section 13: `K_P =
//! C_P⁻¹` against the sum of the tethers' chord stiffnesses.

mod common;

use aerostab::analysis::compliance::{payload_compliance, Compliance, ComplianceError};
use aerostab::model::network::builder::PAYLOAD;
use aerostab::model::network::{Network, NetworkSpec};
use aerostab::settings::Settings;
use aerostab::trim::network_lengths::{passive_lengths, weightless_lengths};
use aerostab::trim::{trim_from_state, Trim};
use nalgebra::Matrix3;

/// The zero-wind trim from straight lines to P at p_d, and C_P there.
fn compliance_of(spec: &NetworkSpec) -> (Network, Trim, Compliance) {
    let network = Network::build(spec).expect("builds");
    let settings = Settings::default();
    let guess = network.straight_state(&spec.desired_position());
    let trim = trim_from_state(&network.model, 0.0, &settings.trim, &guess).expect("trims");
    assert!(trim.converged(), "{:?}: {:?}", trim.status, trim.message);
    let damping = network.element_damping(&network.element_tensions(&trim.state));
    let c = payload_compliance(&network.model, &trim, &damping, &settings.linearize, PAYLOAD).expect("C_P");
    (network, trim, c)
}

fn relative(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    (a - b).norm() / b.norm()
}

/// With the tethers' weight, Ernst's modulus stands in for the sagging chain. Tolerance 3 %
/// (NETWORK.md check 6, a choice): Ernst's parabolic-sag modulus is a small-sag model, exact
/// neither for the catenary's finite sag nor for the 20-element chain, and takes the tension
/// at P as the tension of the whole span; the check asks the model and the formula to agree
/// within that. Measured 1.2 % (Frobenius norm of K). The correction itself is large (the
/// spec's ≈ 23 % on the axial term; plain E misses K by 19.6 % here), so the plain-E formula
/// must miss by more than the tolerance: the test can tell the two apart.
#[test]
fn zero_wind_stiffness_matches_the_chords_with_ernst_modulus() {
    let mut spec = common::network::set_b_spec();
    spec.tether_lengths = passive_lengths(&spec, &Settings::default().trim, 1e-8)
        .expect("lengths")
        .lengths;
    let (network, trim, c) = compliance_of(&spec);
    let ernst = common::network::chord_stiffness(&network, &trim, true);
    let plain = common::network::chord_stiffness(&network, &trim, false);
    let (with_ernst, with_e) = (relative(&c.stiffness, &ernst), relative(&c.stiffness, &plain));
    println!(
        "K_P = {:.6e}\nErnst formula = {:.6e}\nrelative error: Ernst {with_ernst:.3e}, plain E {with_e:.3e}",
        c.stiffness, ernst
    );
    assert!(with_ernst < 0.03, "K_P against Ernst's formula: {with_ernst}");
    assert!(with_e > 0.03, "plain E should miss the sag: {with_e}");
    for k in 0..3 {
        let err = (c.stiffness[(k, k)] - ernst[(k, k)]).abs() / ernst[(k, k)];
        assert!(
            err < 0.03,
            "K[{k}][{k}]: {} vs {} N/m",
            c.stiffness[(k, k)],
            ernst[(k, k)]
        );
    }
    assert_eq!(c.null_directions, 0, "the sphere network has no neutral direction");
    println!(
        "smallest singular value of A_vq: {:.3e} of the largest",
        c.smallest_singular_value
    );
}

/// The weightless limit (check 5's option: density × 1e-6): the tethers are straight, so
/// the formula with plain E is exact to the finite differences of the state matrix.
/// Tolerance 1e-8 relative: measured 1.8e-10 (the state matrix's central differences and
/// the SVD's round-off on a row-equilibrated A_vq of condition 3e4); the neglected tether
/// weight changes the tensions by ~1e-7 relative (check 5) but the formula takes the
/// trimmed tensions, so only its effect on the chord directions, far smaller, remains.
#[test]
fn weightless_stiffness_is_the_chord_formula_exactly() {
    let mut spec = common::network::set_b_spec();
    spec.tether.density *= 1e-6;
    spec.tether_lengths = weightless_lengths(&spec).expect("an equilibrium exists");
    let (network, trim, c) = compliance_of(&spec);
    let formula = common::network::chord_stiffness(&network, &trim, false);
    let err = relative(&c.stiffness, &formula);
    println!(
        "weightless: K_P = {:.9e}\nformula = {:.9e}\nrelative error {err:.3e}, smallest singular value {:.3e}",
        c.stiffness, formula, c.smallest_singular_value
    );
    assert_eq!(c.null_directions, 0);
    assert!(err < 1e-8, "weightless K_P against the chord formula: {err}");
}

/// At zero wind every load is conservative, so C_P is the inverse of a Hessian and
/// symmetric: the asymmetry is the state matrix's FD error and round-off (measured 8.7e-11);
/// limit 1e-6. By D3 (the 120° rotation about z) C_P is diagonal in x, y, z with equal x and
/// y values: the principal axes are z and a degenerate horizontal pair.
#[test]
fn zero_wind_compliance_is_symmetric_with_principal_axes_x_y_z() {
    let mut spec = common::network::set_b_spec();
    spec.tether_lengths = passive_lengths(&spec, &Settings::default().trim, 1e-8)
        .expect("lengths")
        .lengths;
    let (_, _, c) = compliance_of(&spec);
    println!(
        "C_P = {:.6e} m/N\nprincipal {:?}, axes {:.6}\nsingular {:?}, asymmetry {:.3e}",
        c.inertial, c.principal_values, c.principal_axes, c.singular_values, c.asymmetry
    );
    assert!(c.asymmetry < 1e-6, "asymmetry {}", c.asymmetry);
    let scale = c.inertial.norm();
    for (r, k) in [(0, 1), (0, 2), (1, 2)] {
        assert!(
            c.inertial[(r, k)].abs() < 1e-6 * scale,
            "C[{r}][{k}] = {}",
            c.inertial[(r, k)]
        );
    }
    let (cx, cy) = (c.inertial[(0, 0)], c.inertial[(1, 1)]);
    assert!((cx - cy).abs() < 1e-6 * cx, "D3 pair: C_xx {cx}, C_yy {cy}");
    // Which principal axis is vertical: exactly one, and the other two carry C_xx.
    let vertical: Vec<usize> = (0..3)
        .filter(|&i| c.principal_axes[(2, i)].abs() > 1.0 - 1e-9)
        .collect();
    assert_eq!(vertical.len(), 1, "axes {}", c.principal_axes);
    let z = vertical[0];
    assert!((c.principal_values[z] - c.inertial[(2, 2)]).abs() < 1e-9 * scale);
    for i in (0..3).filter(|&i| i != z) {
        assert!(c.principal_axes[(2, i)].abs() < 1e-6, "axis {i} not horizontal");
        assert!(
            (c.principal_values[i] - cx).abs() < 1e-6 * cx,
            "{:?}",
            c.principal_values
        );
    }
    // Symmetric and positive definite: the singular values are the principal values.
    let mut principal = c.principal_values;
    principal.sort_by(|a, b| b.total_cmp(a));
    for (s, p) in c.singular_values.iter().zip(principal) {
        assert!(p > 0.0 && (s - p).abs() < 1e-6 * s, "{s} vs {p}");
    }
}

/// A body the model does not have is refused before any linearisation.
#[test]
fn an_unknown_body_is_refused() {
    let spec = common::network::set_b_spec();
    let network = Network::build(&spec).expect("builds");
    let settings = Settings::default();
    let guess = network.straight_state(&spec.desired_position());
    let trim = trim_from_state(&network.model, 0.0, &settings.trim, &guess).expect("trims");
    let damping = network.element_damping(&network.element_tensions(&trim.state));
    let err = payload_compliance(&network.model, &trim, &damping, &settings.linearize, 7).unwrap_err();
    assert!(matches!(err, ComplianceError::NoBody { body: 7, bodies: 2 }), "{err}");
}
