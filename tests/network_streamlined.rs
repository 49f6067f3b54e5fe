//! Set C (NETWORK.md sections 2, 5.4): the tri-tethered network with MODEL.md's
//! streamlined aerostat on the leash, at r₁ = (x_l, 0, −11 m) with x_l for θ₀ = −4°.
//! Trims from scratch (the 3-D network stage with the body's attitude balance, then
//! Newton) in the symmetric configuration and at (θ_ze, θ_az) = (60°, 30°); passive
//! lengths put P at p_d; the modes are named per body and line; at zero wind the hull's
//! neutral yaw is reported, not failed (check 9), and the payload compliance takes its
//! singular, min-norm path.

mod common;

use aerostab::analysis::compliance::payload_compliance;
use aerostab::analysis::{analyze, Analysis};
use aerostab::model::network::builder::{AEROSTAT, PAYLOAD};
use aerostab::model::network::sets::set_c;
use aerostab::model::network::streamlined::{set_c_aerostat, ZERO_WIND_PITCH_DEG};
use aerostab::model::network::{Network, NetworkSpec, Pointing};
use aerostab::model::state::EULER;
use aerostab::modes::metrics::Stability;
use aerostab::settings::Settings;
use aerostab::trim::network_lengths::passive_lengths;
use aerostab::trim::{trim, Trim};
use nalgebra::Vector3;

/// Passive lengths to this offset ‖p* − p_d‖ [m] (the solver's tolerance; measured 4e-9 m).
const OFFSET_TOLERANCE: f64 = 1e-8;

/// Newton iterations after the network stage at most. With the attitude balanced in the
/// stage the shape and attitude are already at the alternation tolerance and Newton needs
/// 1–2 (measured); from the level attitude it took 17. The bound tells the two apart.
const NEWTON_AFTER_STAGE: usize = 4;

/// Pitch at zero wind against θ₀ [rad]: the trim's moment residual is 1e-10 of net lift ×
/// arm, the pitch stiffness F_b-sized, so the pitch is exact far below this (measured 1e-16).
const PITCH_TOLERANCE: f64 = 1e-9;

/// |λ| of the neutral yaw at zero wind [1/s]: the yaw has no restoring moment, so its
/// eigenvalue pair is zero up to the finite-difference error of A (measured 1e-7 and 2e-6;
/// the slowest physical mode, the pendulum, is at 0.3 rad/s).
const NEUTRAL_YAW: f64 = 1e-4;

/// K_xx = K_yy at the zenith by the D3 symmetry, to the FD and SVD error (measured 1e-10).
const D3_STIFFNESS: f64 = 1e-6;

/// K_P against check 6's chord formula with Ernst's modulus: 3 % (NETWORK.md check 6, a
/// choice: a small-sag model of the chain; measured here 0.16 %, on set B 1.2 %).
const ERNST_TOLERANCE: f64 = 0.03;

fn spec_c(pointing: Pointing) -> NetworkSpec {
    let set = set_c();
    let p_d = set.geometry.desired_position(&pointing);
    let chords = set.geometry.chords(&p_d).map(|c| c.length);
    NetworkSpec::streamlined(&set, set_c_aerostat(), pointing, 0.0, chords)
}

/// Set C at `pointing` with its passive lengths, and P's offset from p_d at their trim.
fn passive(pointing: Pointing) -> (Network, f64) {
    let mut spec = spec_c(pointing);
    let lengths = passive_lengths(&spec, &Settings::default().trim, OFFSET_TOLERANCE).expect("passive lengths");
    spec.tether_lengths = lengths.lengths;
    (Network::build(&spec).expect("builds"), lengths.offset)
}

fn euler(network: &Network, trim: &Trim) -> Vector3<f64> {
    let k = network.model.layout().body(AEROSTAT) + EULER;
    Vector3::new(trim.state[k], trim.state[k + 1], trim.state[k + 2])
}

#[test]
fn set_c_trims_from_scratch_with_p_at_p_d_and_the_zero_wind_pitch() {
    let settings = Settings::default();
    for pointing in [Pointing::zenith(), Pointing::from_degrees(60.0, 30.0)] {
        let (network, offset) = passive(pointing);
        assert!(offset <= OFFSET_TOLERANCE, "passive offset {offset} m");
        let p_d = network.spec.desired_position();
        for u in [0.0, 1.0, 3.0, 6.0] {
            let t = trim(&network.model, u, &settings.trim).expect("starts");
            assert_eq!(t.status.as_str(), "converged", "U = {u}: {:?}", t.message);
            let stage = t.convex_stage.as_ref().expect("the network stage ran");
            assert!(stage.alternations >= 1);
            assert!(
                t.newton_iterations <= NEWTON_AFTER_STAGE,
                "U = {u}: {} Newton iterations after the stage",
                t.newton_iterations
            );
            let e = euler(&network, &t);
            // Wings level; in wind the heading is θ_w + π (θ_w = 0), the wind in the hull's
            // plane. At U = 0 every heading balances (the neutral yaw): Newton's step along
            // that null direction leaves it where it lands (measured 5e-5 rad from π).
            assert!(e.x.abs() < 1e-9, "φ = {}", e.x);
            if u > 0.0 {
                assert!((e.z.abs() - std::f64::consts::PI).abs() < 1e-9, "ψ = {}", e.z);
            }
            let p = network.payload_position(&t.state);
            if u == 0.0 {
                assert!(
                    (p - p_d).norm() <= OFFSET_TOLERANCE,
                    "P {} m from p_d",
                    (p - p_d).norm()
                );
                let theta0 = ZERO_WIND_PITCH_DEG.to_radians();
                assert!((e.y - theta0).abs() < PITCH_TOLERANCE, "θ = {} rad", e.y);
            } else {
                assert!(p.x > p_d.x, "U = {u}: the wind (toward +x) pushes P downwind");
                // The hull's nose-up moment in wind: the pitch moves away from θ₀.
                assert!(e.y < ZERO_WIND_PITCH_DEG.to_radians(), "U = {u}: θ = {}", e.y);
            }
        }
    }
}

fn names(a: &Analysis) -> Vec<&str> {
    a.blocks
        .iter()
        .flat_map(|b| b.modes.iter().map(|m| m.name.as_str()))
        .collect()
}

#[test]
fn modes_are_named_and_the_zero_wind_yaw_is_neutral() {
    let (network, _) = passive(Pointing::zenith());
    let settings = Settings::default();
    let calm = analyze(&network.model, 0.0, &settings).expect("zero wind analyses (check 9)");
    let list = names(&calm);
    for want in ["aerostat.pitch", "aerostat.roll", "aerostat.yaw"] {
        assert!(list.contains(&want), "{want} among {list:?}");
    }
    assert!(list.iter().any(|n| n.starts_with("leash.pendulum")), "{list:?}");
    for n in &list {
        assert!(
            [
                "tether1.",
                "tether2.",
                "tether3.",
                "leash.",
                "payload.",
                "aerostat.",
                "mixed:"
            ]
            .iter()
            .any(|p| n.starts_with(p)),
            "{n}"
        );
    }
    let modes: Vec<_> = calm.blocks.iter().flat_map(|b| &b.modes).collect();
    let yaw = modes.iter().find(|m| m.name == "aerostat.yaw").expect("named");
    assert_eq!(yaw.metrics.stability, Stability::Neutral, "{:?}", yaw.eigenvalue);
    assert!(yaw.metrics.omega_n < NEUTRAL_YAW, "yaw λ = {:?}", yaw.eigenvalue);
    // Nothing else is near zero: the neutral direction is the yaw alone (its pair).
    let near_zero = modes.iter().filter(|m| m.metrics.omega_n < NEUTRAL_YAW).count();
    assert!(near_zero <= 2, "{near_zero} modes near zero");
    // In wind the hull weathervanes: the yaw is restored and damped.
    let windy = analyze(&network.model, 6.0, &settings).expect("analyses");
    let modes: Vec<_> = windy.blocks.iter().flat_map(|b| &b.modes).collect();
    let yaw = modes.iter().find(|m| m.name == "aerostat.yaw").expect("named at 6 m/s");
    assert_eq!(yaw.metrics.stability, Stability::Stable, "{:?}", yaw.eigenvalue);
    assert!(yaw.metrics.omega_n > 100.0 * NEUTRAL_YAW);
}

/// At zero wind A's static rows are singular (the neutral yaw): the compliance drops the one
/// null direction, which does not move P, and the leash adds nothing (check 6).
#[test]
fn zero_wind_payload_compliance_takes_the_neutral_yaw_path() {
    let (network, _) = passive(Pointing::zenith());
    let settings = Settings::default();
    let t = trim(&network.model, 0.0, &settings.trim).expect("starts");
    assert!(t.converged(), "{:?}", t.message);
    let damping = network.element_damping(&network.element_tensions(&t.state));
    let c = payload_compliance(&network.model, &t, &damping, &settings.linearize, PAYLOAD).expect("C_P");
    println!(
        "C_P = {} K_P = {} null {} σ_min {} null motion {} asymmetry {}",
        c.inertial, c.stiffness, c.null_directions, c.smallest_singular_value, c.null_motion, c.asymmetry
    );
    assert_eq!(c.null_directions, 1, "the yaw is the one neutral direction");
    let k = &c.stiffness;
    assert!((k[(0, 0)] - k[(1, 1)]).abs() <= D3_STIFFNESS * k[(0, 0)], "K = {k}");
    let formula = common::network::chord_stiffness(&network, &t, true);
    let miss = (k - formula).norm() / formula.norm();
    println!("K_P against Ernst's chords: {miss}");
    assert!(
        miss < ERNST_TOLERANCE,
        "K_P {k} against Ernst's chords {formula}: {miss}"
    );
}
