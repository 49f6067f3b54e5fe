//! The tri-tethered network (NETWORK.md) built from the parameter sets: its layout, the
//! point masses' loads and inertia, and the first static checks of NETWORK.md section 13
//! (check 5, weightless statics; check 8, the passive nominal lengths).

use aerostab::model::loads::loads;
use aerostab::model::network::builder::{AEROSTAT, LEASH, PAYLOAD, TETHERS};
use aerostab::model::network::sets::{set_b, set_c};
use aerostab::model::network::{Network, NetworkError, NetworkSpec, Pointing};
use aerostab::model::state::VELOCITY;
use aerostab::model::topology::BodyDynamics;
use aerostab::model::{state_derivative, ElementDamping};
use aerostab::settings::TrimSettings;
use aerostab::trim::network_lengths::{passive_lengths, weightless_lengths};
use aerostab::trim::trim_from_state;
use nalgebra::Vector3;

/// Set B with the sphere at `pointing`, wind toward `theta_w_deg`, tether lengths the
/// chords (replaced where a test needs other lengths).
fn spec_b(pointing: Pointing, theta_w_deg: f64) -> NetworkSpec {
    let set = set_b();
    let p_d = set.geometry.desired_position(&pointing);
    let chords = set.geometry.chords(&p_d).map(|c| c.length);
    NetworkSpec::of_set(&set, pointing, theta_w_deg.to_radians(), chords).expect("set B has a sphere")
}

#[test]
fn the_layout_and_the_lumped_masses() {
    let network = Network::build(&spec_b(Pointing::zenith(), 0.0)).expect("builds");
    let layout = network.model.layout();
    // 6 [3 (n_t − 1) + (n_l − 1) + 1] + 6 with n_t = 20, n_l = 5 (NETWORK.md section 2).
    assert_eq!(layout.len(), 378);
    assert_eq!(layout.name(layout.line_node(1, 7) + 1), "tether2.node7.y");
    assert_eq!(layout.name(layout.line_node(LEASH, 3) + 2), "leash.node3.z");
    assert_eq!(layout.name(layout.body(PAYLOAD)), "payload.x");
    assert_eq!(layout.name(layout.body(AEROSTAT) + 5), "aerostat.vz");
    assert!(!layout.mirror_symmetric(), "the winches are off the y = 0 plane");
    let lines = network.model.lines();
    let half = |l: usize| lines[l].tether.node_mass / 2.0;
    let point = |b: usize| match &network.model.bodies()[b].dynamics {
        BodyDynamics::Point(p) => p.clone(),
        BodyDynamics::Rigid(_) => panic!("point masses"),
    };
    let (p, s) = (point(PAYLOAD), point(AEROSTAT));
    let expected = 18.5 + half(0) + half(1) + half(2) + half(LEASH);
    assert!((p.lumped_mass - expected).abs() < 1e-12, "{}", p.lumped_mass);
    assert_eq!((p.added_mass, p.buoyancy), (0.0, 0.0), "off by default (section 5.2)");
    assert!((s.lumped_mass - (22.6 + half(LEASH))).abs() < 1e-12);
    // m_e = 113.85 kg (section 5.3) plus the lumped half-element.
    assert!(
        (s.inertial_mass() - s.lumped_mass - 91.2466).abs() < 1e-3,
        "{}",
        s.inertial_mass()
    );
    // Set C's aerostat is streamlined: not a sphere spec.
    let refused = NetworkSpec::of_set(&set_c(), Pointing::zenith(), 0.0, [300.0; 3]);
    assert_eq!(refused.unwrap_err(), NetworkError::NoSphere { set: "C" });
    let mut bad = spec_b(Pointing::zenith(), 0.0);
    bad.tether_lengths[1] = f64::NAN;
    assert!(matches!(
        Network::build(&bad),
        Err(NetworkError::Invalid {
            field: "tether_lengths[1]",
            ..
        })
    ));
}

/// The sphere at rest in a 6 m/s wind toward θ_w = 30°: its own load is the lift net of its
/// weight plus the drag ½ρ C_D A U² û (0.6145 · 0.15 · 33.9016 · 36 = 112.496 N by hand),
/// and its acceleration divides the net force by m_lumped + 0.5ρV.
#[test]
fn the_sphere_is_loaded_by_its_drag_and_moves_with_its_added_mass() {
    let network = Network::build(&spec_b(Pointing::zenith(), 30.0)).expect("builds");
    let model = &network.model;
    let x = network.straight_state(&network.spec.desired_position());
    let l = loads(model, &ElementDamping::none(model.total_elements()), 6.0, &x);
    let BodyDynamics::Point(s) = &model.bodies()[AEROSTAT].dynamics else {
        panic!("a sphere")
    };
    let u_hat = Vector3::new(30f64.to_radians().cos(), 30f64.to_radians().sin(), 0.0);
    let expected = Vector3::new(0.0, 0.0, 1514.0 - s.lumped_mass * 9.81) + 112.496 * u_hat;
    let own = l.bodies[AEROSTAT].own.force;
    assert!((own - expected).norm() < 1e-3, "{own:?} vs {expected:?}");
    let xdot = state_derivative(model, &ElementDamping::none(model.total_elements()), 6.0, &x);
    let k = model.layout().body(AEROSTAT) + VELOCITY;
    let acc = Vector3::new(xdot[k], xdot[k + 1], xdot[k + 2]);
    let m_e = s.lumped_mass + 0.5 * 1.229 * std::f64::consts::PI * 6.57f64.powi(3) / 6.0;
    assert!((acc - l.bodies[AEROSTAT].force / m_e).norm() < 1e-12, "{acc:?}");
}

/// NETWORK.md section 13, check 5: tether density × 1e-6, zero wind, the sphere, the
/// symmetric configuration. The trim's tensions at P solve
/// `Σ_j T_j (p_wj − p)/‖p_wj − p‖ + (F_L − m_P g) ẑ = 0`, so `T = (F_L − m_P g)/(3 sin ε)`,
/// with ε the trimmed tethers' elevation, F_L the leash pull (the sphere's net lift less the
/// leash's free-node weight) and m_P P's lumped mass.
///
/// Tolerance: the straight-line balance neglects the tethers' own (scaled) weight, at most
/// μ L g ≈ 1.1e-4 N per tether against T ≈ 960 N, 1.1e-7 relative; the trim's residual
/// tolerance (1e-10 of the net lift, ~1e-7 N) adds 1e-10. 1e-6 bounds both with room
/// (measured 1.16e-7, the neglected weight).
#[test]
fn weightless_statics_match_the_symmetric_tension() {
    let mut spec = spec_b(Pointing::zenith(), 0.0);
    spec.tether.density *= 1e-6;
    spec.tether_lengths = weightless_lengths(&spec).expect("an equilibrium exists");
    let network = Network::build(&spec).expect("builds");
    let model = &network.model;
    let guess = network.straight_state(&spec.desired_position());
    let trim = trim_from_state(model, 0.0, &TrimSettings::default(), &guess).expect("trims");
    assert!(trim.converged(), "{:?}: {:?}", trim.status, trim.message);
    let p = network.payload_position(&trim.state);
    let g = model.gravity;
    let leash = &model.lines()[LEASH].tether;
    let BodyDynamics::Point(sphere) = &model.bodies()[AEROSTAT].dynamics else {
        panic!("a sphere")
    };
    let f_l = sphere.buoyancy - sphere.lumped_mass * g - (leash.elements - 1) as f64 * leash.node_mass * g;
    let m_p = model.bodies()[PAYLOAD].lumped_mass();
    let tensions = network.element_tensions(&trim.state);
    for j in TETHERS {
        let winch = spec.geometry.winch(j);
        let sin_eps = p.z / (p - winch).norm();
        let expected = (f_l - m_p * g) / (3.0 * sin_eps);
        let got = network.tension_at_payload(&tensions, j);
        assert!(
            (got - expected).abs() < 1e-6 * expected,
            "tether {}: T = {got} N, expected {expected} N",
            j + 1
        );
    }
    // The weightless start already puts P at p_d, to the neglected weight's sag.
    assert!((p - spec.desired_position()).norm() < 1e-5, "P at {p:?}");
}

/// NETWORK.md section 13, check 8: with the passive nominal lengths L_j⁰ the free zero-wind
/// trim, started afresh from straight lines, puts P at p_d. Tolerance 1e-6 m: the lengths
/// are solved to 1e-8 m of offset, and a trim to the residual tolerance 1e-10 of the net
/// lift (~1e-7 N) moves P by that over P's stiffness (≥ 100 N/m), 1e-9 m.
#[test]
fn passive_nominal_lengths_put_the_payload_at_the_desired_position() {
    let settings = TrimSettings::default();
    for (pointing, label) in [
        (Pointing::zenith(), "symmetric"),
        (Pointing::from_degrees(60.0, 30.0), "(60°, 30°)"),
    ] {
        let spec = spec_b(pointing, 0.0);
        let nominal = passive_lengths(&spec, &settings, 1e-8).expect("lengths converge");
        assert!(nominal.offset <= 1e-8, "{label}: {}", nominal.offset);
        // Sag: each L⁰ differs from the weightless start (the tethers' weight is real).
        for j in 0..3 {
            assert!(
                (nominal.lengths[j] - nominal.weightless[j]).abs() > 1e-3,
                "{label}: tether {} moved only {} m from the weightless start",
                j + 1,
                nominal.lengths[j] - nominal.weightless[j]
            );
        }
        let mut check = spec.clone();
        check.tether_lengths = nominal.lengths;
        let network = Network::build(&check).expect("builds");
        let guess = network.straight_state(&spec.desired_position());
        let trim = trim_from_state(&network.model, 0.0, &settings, &guess).expect("trims");
        assert!(trim.converged(), "{label}: {:?}: {:?}", trim.status, trim.message);
        let p = network.payload_position(&trim.state);
        let offset = (p - spec.desired_position()).norm();
        assert!(offset < 1e-6, "{label}: P is {offset} m from p_d");
        // Every element taut at the trim (no slack, section 8's diagnostics).
        let tensions = network.element_tensions(&trim.state);
        assert!(tensions.iter().flatten().all(|&t| t > 0.0), "{label}: a slack element");
        println!(
            "{label}: L⁰ = {:?} m (weightless {:?}), {} iterations, T at P = {:?} N",
            nominal.lengths,
            nominal.weightless,
            nominal.iterations,
            TETHERS.map(|j| network.tension_at_payload(&tensions, j))
        );
    }
}
