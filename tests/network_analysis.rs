//! The tri-tethered sphere system (NETWORK.md, set B, symmetric configuration) through the
//! generic pipeline: the 3-D convex network stage and Newton trim it from scratch (the
//! same equilibrium as Newton from straight tethers), the analysis names its modes per
//! line and body, and at zero wind the configuration has full D3 symmetry (NETWORK.md
//! section 13, check 2): the modes that are not invariant under the 120° rotation form
//! exactly degenerate pairs.

mod common;

use aerostab::analysis::analyze;
use aerostab::linearize::BlockKind;
use aerostab::model::network::sets::set_b;
use aerostab::model::network::{Network, NetworkSpec, Pointing};
use aerostab::settings::Settings;
use aerostab::trim::{trim, trim_from_state};

/// Two trims of one equilibrium by two routes, each to the Newton tolerance on forces
/// (1e-9 of the load scale): positions agree to well below a millimetre. Measured ≤ 1e-8 m.
const SAME_EQUILIBRIUM: f64 = 1e-6;

/// D3 pairs at zero wind: the 120° rotation maps the system onto itself exactly, but the
/// finite-difference steps are along x, y, z, not rotation-invariant, so a pair splits at
/// the FD error (NETWORK.md check 2: about 1e-7 relative).
const DEGENERATE_PAIR: f64 = 1e-6;

#[test]
fn the_network_stage_and_newton_trim_the_system_from_scratch() {
    let network = common::network::set_b_network();
    let settings = Settings::default();
    let p_d = network.spec.desired_position();
    for u in [0.0, 3.0, 6.0] {
        let t = trim(&network.model, u, &settings.trim).expect("starts");
        assert!(t.converged(), "U = {u}: {:?}: {:?}", t.status, t.message);
        let stage = t.convex_stage.as_ref().expect("the network stage ran");
        assert!(stage.alternations >= 1);
        let guess = network.straight_state(&p_d);
        let reference = trim_from_state(&network.model, u, &settings.trim, &guess).expect("starts");
        assert!(reference.converged(), "U = {u}: {:?}", reference.status);
        let worst = t
            .state
            .iter()
            .zip(&reference.state)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(worst < SAME_EQUILIBRIUM, "U = {u}: the two trims differ by {worst} m");
        if u == 0.0 {
            let offset = (network.payload_position(&t.state) - p_d).norm();
            assert!(offset < SAME_EQUILIBRIUM, "passive lengths: P {offset} m from p_d");
        } else {
            // The wind pushes P downwind (toward +x, θ_w = 0).
            assert!(network.payload_position(&t.state).x > p_d.x);
        }
    }
}

#[test]
fn a_network_without_enough_lift_has_no_equilibrium_and_says_why() {
    let set = set_b();
    let pointing = Pointing::zenith();
    let p_d = set.geometry.desired_position(&pointing);
    let chords = set.geometry.chords(&p_d).map(|c| c.length);
    let mut spec = NetworkSpec::of_set(&set, pointing, 0.0, chords).expect("set B has a sphere");
    let aerostab::model::network::builder::AerostatSpec::Sphere { params, .. } = &mut spec.aerostat else {
        panic!("set B has a sphere")
    };
    params.buoyancy = 0.5 * params.mass * 9.81;
    let network = Network::build(&spec).expect("builds");
    let t = trim(&network.model, 0.0, &Settings::default().trim).expect("starts");
    assert_eq!(t.status.as_str(), "no_equilibrium", "{:?}", t.message);
    let message = t.message.unwrap_or_default();
    assert!(message.contains("net lift") || message.contains("slack"), "{message}");
}

#[test]
fn modes_are_named_per_group_and_d3_pairs_are_degenerate_at_zero_wind() {
    let network = common::network::set_b_network();
    let a = analyze(&network.model, 0.0, &Settings::default()).expect("analyses");
    assert_eq!(
        a.blocks.iter().map(|b| b.kind).collect::<Vec<_>>(),
        vec![BlockKind::Symmetric, BlockKind::Antisymmetric],
        "θ_ze = 0, U = 0: the plane φ = 0 (tethers 2 and 3 swapped) splits A"
    );
    // A D3 pair has one member in each block: pool them.
    let modes: Vec<&aerostab::modes::Mode> = a.modes().collect();
    let names: Vec<&str> = modes.iter().map(|m| m.name.as_str()).collect();
    // The lowest modes: the sphere swinging on the leash, then P on its three tethers.
    assert!(
        names.iter().take(4).any(|n| n.starts_with("leash.pendulum")),
        "lowest modes: {:?}",
        &names[..6]
    );
    assert!(names.iter().all(|n| !n.is_empty()));
    for m in &modes {
        assert!(
            [
                "tether1.",
                "tether2.",
                "tether3.",
                // the mirror pair of the split on φ = 0 (NETWORK.md section 11)
                "tethers2+3.",
                "leash.",
                "payload.",
                "aerostat.",
                "mixed:"
            ]
            .iter()
            .any(|p| m.name.starts_with(p)),
            "{}",
            m.name
        );
    }
    // D3: sort the frequencies; every frequency is either a singleton or half of a pair
    // whose partner is within the FD error. Count the pairs: there must be some (the
    // swings of the pendulum and of P in x and y are pairs).
    let mut omega: Vec<f64> = modes.iter().map(|m| m.metrics.omega_n).collect();
    omega.sort_by(f64::total_cmp);
    let pairs = omega
        .windows(2)
        .filter(|w| (w[1] - w[0]).abs() <= DEGENERATE_PAIR * w[1].max(1e-9))
        .count();
    assert!(pairs >= 2, "degenerate pairs: {pairs} among {omega:?}");
    let pendulum: Vec<f64> = modes
        .iter()
        .filter(|m| m.name.starts_with("leash.pendulum"))
        .map(|m| m.metrics.omega_n)
        .collect();
    println!(
        "modes at U = 0: {:?}",
        modes
            .iter()
            .take(12)
            .map(|m| (&m.name, m.metrics.omega_n))
            .collect::<Vec<_>>()
    );
    assert!(!pendulum.is_empty());
}
