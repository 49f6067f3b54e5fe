//! Zero-wind analytic references for the tri-tethered sphere system (set B, symmetric,
//! NETWORK.md sections 12.3 and 13): the payload P on three tether springs with the sphere
//! swinging on the leash above it.
//!
//! **Two-body model.** At U = 0 nothing is aerodynamic to first order (drag ∝ |v|v), the
//! sphere's lift and weight are constant forces, and each straight massless line between
//! two points is a spring–dashpot: stiffness `(T/l)(I − êêᵀ) + (EA/L) êêᵀ` (NETWORK.md check
//! 6; T the tension, l the stretched and L the unstretched length), damping `(b/n) êêᵀ` (n
//! identical Kelvin–Voigt elements in series, each `b l̇`, have the same time constant, so
//! their series is one with b/n). With M = diag(m_P, m_P, m_P, m_S, m_S, m_S) (each body's
//! inertial mass: m_p or the sphere's m + ½ρV, plus the half-elements lumped on it), the
//! 12 eigenvalues of `M ẍ + C ẋ + K x = 0` are the leash pendulum (P nearly still, the
//! sphere swinging at about `√(T_l/(m_S l_l))`), the sphere bouncing on the leash, and P on
//! its three tethers in x, y, z.
//!
//! - **Light tethers and leash** (rope density × 1e-6): the lines are straight and nearly
//!   massless, so the model is the limit, and the mismatch must fall in proportion to the
//!   line mass.
//! - **With weight**: the pendulum (0.55 rad/s) lies below the tethers' first harmonic, so
//!   the tethers act nearly as their static (sagging) stiffness: K_P from Ernst's modulus
//!   (check 6), and the leash pendulum must match the two-body model to the tethers' inertia
//!   (below).

mod common;

use aerostab::analysis::Analysis;
use aerostab::model::network::builder::{AEROSTAT, LEASH, PAYLOAD, TETHERS};
use aerostab::model::network::sets::TetherDamping;
use aerostab::model::network::{Network, NetworkSpec};
use aerostab::model::topology::BodyDynamics;
use aerostab::settings::Settings;
use aerostab::trim::network_lengths::{passive_lengths, weightless_lengths};
use aerostab::trim::trim_from_state;
use nalgebra::{Complex, DMatrix, Matrix3, Vector3};

/// Light lines: each two-body eigenvalue against the network's nearest, relative to |λ|,
/// with the rope density × [`LIGHT_ROPE`] (check 5's weightless option). The residual line
/// mass shifts the modes in proportion to it: measured (the test's output) 2.8e-6 at × 1e-5
/// and 2.8e-7 at × 1e-6, a factor 10.2 for 10 — the massless model is the limit, and the
/// finite-difference error of A is below. (Before the eigen-solver balanced its matrix,
/// faer's real Schur iteration did not return on this matrix: node rates ~1e9 1/s beside
/// 0.5 rad/s; `src/modes/balance.rs`.) 1e-6 is the measured 2.8e-7 with a margin of 3.6.
const LIGHT_RELATIVE: f64 = 1e-6;

/// The density factor of the light lines, and the ten times heavier run that shows the
/// mismatch scales with the line mass.
const LIGHT_ROPE: f64 = 1e-6;

/// The mismatch must fall with the line mass: between × 10 LIGHT_ROPE and × LIGHT_ROPE by a
/// factor in [5, 20] (linear: 10).
const SCALING: (f64, f64) = (5.0, 20.0);

/// With weight: the leash pendulum's ω_n against the two-body model with Ernst's tether
/// stiffness. The model neglects the tethers' inertia (10.9 kg each, against P's 18.5 kg and
/// the sphere's 114 kg) and Ernst's modulus is good to ~1 % (check 6); measured (the test's
/// output) 0.23 %, against 4.9 % for a pendulum on a fixed P (asserted to miss: P's
/// compliance matters). 1 % is the measurement with a margin of four.
const PENDULUM_RELATIVE: f64 = 0.01;

fn inertial_mass(network: &Network, body: usize) -> f64 {
    match &network.model.bodies()[body].dynamics {
        BodyDynamics::Point(p) => p.inertial_mass(),
        BodyDynamics::Rigid(_) => panic!("set B's bodies are point masses"),
    }
}

struct Analysed {
    network: Network,
    analysis: Analysis,
}

fn analysed(spec: &NetworkSpec) -> Analysed {
    let network = Network::build(spec).expect("builds");
    let settings = Settings::default();
    let guess = network.straight_state(&spec.desired_position());
    let trim = trim_from_state(&network.model, 0.0, &settings.trim, &guess).expect("trims");
    assert!(trim.converged(), "{:?}", trim.message);
    let analysis = aerostab::analysis::analyze_trim(&network.model, trim, &settings).expect("analyses");
    Analysed { network, analysis }
}

/// The spring of a straight line from `a` to `b` with tension `t`: (stiffness, axis).
fn line_spring(a: Vector3<f64>, b: Vector3<f64>, t: f64, ea_over_l: f64) -> (Matrix3<f64>, Matrix3<f64>) {
    let chord = b - a;
    let l = chord.norm();
    let e = chord / l;
    let axial = e * e.transpose();
    ((t / l) * (Matrix3::identity() - axial) + ea_over_l * axial, axial)
}

/// The two-body model's 12 eigenvalues, with K_P (the tethers' stiffness at P) given.
fn two_body(x: &Analysed, tethers: &Matrix3<f64>) -> Vec<Complex<f64>> {
    let n = &x.network;
    let state = &x.analysis.trim.state;
    let (p, s) = (n.payload_position(state), n.body_position(AEROSTAT, state));
    let tensions = n.element_tensions(state);
    let leash = &n.model.lines()[LEASH].tether;
    let b = match n.spec.tether.damping {
        TetherDamping::Constant(b) => b,
        TetherDamping::Ratio { .. } => panic!("set B has a constant b"),
    };
    // The leash's bottom element pulls P.
    let t_leash = tensions[LEASH][0];
    let (k_leash, leash_axis) = line_spring(p, s, t_leash, leash.axial_stiffness / leash.length);
    let c_leash = (b / n.model.lines()[LEASH].elements() as f64) * leash_axis;
    let mut c_tethers = Matrix3::zeros();
    for j in TETHERS {
        let e = (p - n.spec.geometry.winch(j)).normalize();
        c_tethers += (b / n.model.lines()[j].elements() as f64) * e * e.transpose();
    }
    let (m_p, m_s) = (inertial_mass(n, PAYLOAD), inertial_mass(n, AEROSTAT));
    let mut k = DMatrix::zeros(6, 6);
    let mut c = DMatrix::zeros(6, 6);
    k.view_mut((0, 0), (3, 3)).copy_from(&(tethers + k_leash));
    k.view_mut((0, 3), (3, 3)).copy_from(&(-k_leash));
    k.view_mut((3, 0), (3, 3)).copy_from(&(-k_leash));
    k.view_mut((3, 3), (3, 3)).copy_from(&k_leash);
    c.view_mut((0, 0), (3, 3)).copy_from(&(c_tethers + c_leash));
    c.view_mut((0, 3), (3, 3)).copy_from(&(-c_leash));
    c.view_mut((3, 0), (3, 3)).copy_from(&(-c_leash));
    c.view_mut((3, 3), (3, 3)).copy_from(&c_leash);
    let mut a = DMatrix::zeros(12, 12);
    a.view_mut((0, 6), (6, 6)).copy_from(&DMatrix::identity(6, 6));
    for i in 0..6 {
        let m = if i < 3 { m_p } else { m_s };
        for j in 0..6 {
            a[(6 + i, j)] = -k[(i, j)] / m;
            a[(6 + i, 6 + j)] = -c[(i, j)] / m;
        }
    }
    a.complex_eigenvalues().iter().copied().collect()
}

fn network_eigenvalues(x: &Analysed) -> Vec<Complex<f64>> {
    x.analysis.blocks.iter().flat_map(|b| b.eigenvalues.clone()).collect()
}

fn nearest(eigenvalues: &[Complex<f64>], l: Complex<f64>) -> Complex<f64> {
    *eigenvalues
        .iter()
        .min_by(|a, b| (*a - l).norm().total_cmp(&(*b - l).norm()))
        .expect("not empty")
}

/// The worst relative mismatch between the two-body eigenvalues and the network's nearest,
/// with the rope density × `factor` (straight lines: weightless lengths).
fn light_line_mismatch(factor: f64) -> f64 {
    let mut spec = common::network::set_b_spec();
    spec.tether.density *= factor;
    spec.tether_lengths = weightless_lengths(&spec).expect("an equilibrium exists");
    let x = analysed(&spec);
    let tethers = common::network::chord_stiffness(&x.network, &x.analysis.trim, false);
    let model = two_body(&x, &tethers);
    let network = network_eigenvalues(&x);
    let worst = model
        .iter()
        .map(|l| (nearest(&network, *l) - l).norm() / l.norm())
        .fold(0.0, f64::max);
    eprintln!("density × {factor:e}: two-body eigenvalues {model:?}\nworst relative mismatch {worst:.2e}");
    worst
}

#[test]
fn light_lines_converge_to_the_two_body_eigenvalues() {
    let light = light_line_mismatch(LIGHT_ROPE);
    assert!(light < LIGHT_RELATIVE, "density × {LIGHT_ROPE:e}: mismatch {light:.2e}");
    let heavier = light_line_mismatch(10.0 * LIGHT_ROPE);
    let ratio = heavier / light;
    assert!(
        (SCALING.0..=SCALING.1).contains(&ratio),
        "the mismatch should scale with the line mass: {heavier:.2e} / {light:.2e} = {ratio:.1}"
    );
}

#[test]
fn the_leash_pendulum_with_weight_matches_the_two_body_model_with_ernst_stiffness() {
    let mut spec = common::network::set_b_spec();
    spec.tether_lengths = passive_lengths(&spec, &Settings::default().trim, 1e-8)
        .expect("lengths")
        .lengths;
    let x = analysed(&spec);
    let tethers = common::network::chord_stiffness(&x.network, &x.analysis.trim, true);
    let model = two_body(&x, &tethers);
    // The slowest oscillatory pair of the model is the pendulum (degenerate in x and y).
    let pendulum = model
        .iter()
        .filter(|l| l.im > 0.0)
        .min_by(|a, b| a.norm().total_cmp(&b.norm()))
        .expect("an oscillation")
        .norm();
    let named: Vec<f64> = x
        .analysis
        .modes()
        .filter(|m| m.name.starts_with("leash.pendulum"))
        .map(|m| m.metrics.omega_n)
        .collect();
    assert_eq!(named.len(), 2, "the pendulum's two directions");
    for omega in &named {
        let err = (omega - pendulum).abs() / pendulum;
        eprintln!("leash pendulum: network ω_n {omega:.6} rad/s, two-body {pendulum:.6} rad/s ({err:.2e})");
        assert!(err < PENDULUM_RELATIVE, "ω_n {omega} vs {pendulum} ({err:.2e})");
    }
    // And the simple pendulum on a fixed P is a few per cent off: P's compliance matters.
    let state = &x.analysis.trim.state;
    let n = &x.network;
    let l = (n.body_position(AEROSTAT, state) - n.payload_position(state)).norm();
    let fixed = (n.element_tensions(state)[LEASH][0] / (inertial_mass(n, AEROSTAT) * l)).sqrt();
    eprintln!("pendulum on a fixed P: {fixed:.6} rad/s");
    assert!(
        (fixed - pendulum).abs() / pendulum > PENDULUM_RELATIVE,
        "the test tells P's compliance apart"
    );
}
