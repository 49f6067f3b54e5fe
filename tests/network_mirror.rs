//! Mirror-plane blocks of the tri-tethered sphere system (NETWORK.md section 10; section 13,
//! checks 2 and 3): set B in the symmetric configuration (θ_ze = 0), wind toward θ_w = 0,
//! so the plane φ = 0 (the x–z plane, swapping tethers 2 and 3) holds the system at U = 0
//! and U = 6 m/s. The mirror map commutes with f, the symmetric and antisymmetric blocks
//! carry every eigenvalue of A, the coupling between them is finite-difference noise, and a
//! load normal to the plane moves no symmetric output.

mod common;

use aerostab::analysis::{analyze, Analysis};
use aerostab::linearize::plane::{choose, PlaneChoice, Whole};
use aerostab::linearize::{BlockKind, Symmetry};
use aerostab::model::network::builder::{AEROSTAT, LEASH, PAYLOAD};
use aerostab::model::network::sets::set_b;
use aerostab::model::network::symmetry::mirror_planes;
use aerostab::model::network::{Network, NetworkSpec, Pointing};
use aerostab::model::state::VELOCITY;
use aerostab::model::state_derivative;
use aerostab::modes::eigen::eigenvalues;
use aerostab::settings::Settings;
use nalgebra::{Complex, DMatrix, DVector};

/// Π is orthogonal and Q_s, Q_a orthonormal, complementary and invariant (±1) to
/// round-off: entries are 0, ±1, ±1/√2 and S's cos/sin of 0. Measured: exact (0).
const ORTHOGONALITY: f64 = 1e-14;

/// f(ΠX) against Πf(X) at a perturbed state, relative to max |f|: the same arithmetic on
/// mirrored operands, so round-off of the force sums. Measured 1e-13 at U = 6 m/s.
const COMMUTES: f64 = 1e-11;

/// The trim's antisymmetric coordinates (relative, as the split measures them): Newton
/// converges to a symmetric equilibrium. Measured ≤ 5e-16 (U = 0 and 6 m/s).
const TRIM_ASYMMETRY: f64 = 1e-12;

/// Coupling blocks Q_aᵀAQ_s and Q_sᵀAQ_a against max |A|: A is a central difference of a
/// mirror-equivariant f at a symmetric trim, but the steps are along x, y, z, not along
/// the plane's combined coordinates, so the coupling is finite-difference noise (MODEL.md
/// section 9: ≈ 1e-8 relative, from the h-versus-h/2 change of A). Measured 7e-12 (U = 0)
/// and 5e-12 (U = 6 m/s).
const COUPLING: f64 = 1e-9;

/// Each block eigenvalue matched to the nearest unused eigenvalue of the full A, relative
/// to max |λ|: the blocks are an orthogonal similarity of A with the coupling (noise)
/// dropped; D3 pairs at U = 0 are split by FD noise in A but not in the blocks (one member
/// per block), so they match to the FD error. Measured 8e-14 (U = 0) and 2e-15 (U = 6 m/s).
const SAME_EIGENVALUES: f64 = 1e-10;

/// A force normal to the plane at the aerostat: the symmetric outputs' first-order change
/// against the antisymmetric ones'. Measured 3e-11 for the coordinates and 0 for the
/// tensions (FD noise of A and of the tension differences).
const NO_SYMMETRIC_RESPONSE: f64 = 1e-8;

/// The same for the tensions at P, by central differences of the element tensions along
/// δx: their round-off over the step (T = EA (l − L)/L, ε·l·EA/L ~ 1e-9 N over 2h ~ 6e-4)
/// is ~1e-8 of the response. Measured 0 with passive lengths from a Newton on forward
/// differences (a bitwise-symmetric cancellation) and 1.1e-8 with Broyden's, 1e-9 m away.
const NO_SYMMETRIC_TENSION_RESPONSE: f64 = 1e-7;

fn max_abs(m: &DMatrix<f64>) -> f64 {
    m.iter().fold(0.0, |a, v| a.max(v.abs()))
}

/// The largest distance from a block eigenvalue to the nearest unused full one.
fn unmatched(blocks: &[Complex<f64>], full: &[Complex<f64>]) -> f64 {
    assert_eq!(blocks.len(), full.len(), "the blocks carry every eigenvalue");
    let mut used = vec![false; full.len()];
    let mut worst: f64 = 0.0;
    for b in blocks {
        let (k, d) = full
            .iter()
            .enumerate()
            .filter(|(k, _)| !used[*k])
            .map(|(k, f)| (k, (f - b).norm()))
            .min_by(|x, y| x.1.total_cmp(&y.1).then(x.0.cmp(&y.0)))
            .expect("one unused");
        used[k] = true;
        worst = worst.max(d);
    }
    worst
}

#[test]
fn the_layout_finds_the_three_planes_and_the_map_is_orthogonal() {
    let network = common::network::set_b_network();
    let layout = network.model.layout();
    let planes = layout.mirror_planes();
    let azimuths: Vec<f64> = planes.iter().map(|p| p.azimuth.to_degrees().round()).collect();
    assert_eq!(azimuths, vec![0.0, 60.0, 120.0]);
    // σ: tethers (2, 3), (1, 2), (1, 3) swap; the leash is its own image.
    assert_eq!(planes[0].line_image, vec![0, 2, 1, LEASH]);
    assert_eq!(planes[1].line_image, vec![1, 0, 2, LEASH]);
    assert_eq!(planes[2].line_image, vec![2, 1, 0, LEASH]);
    let n = layout.len();
    for plane in planes {
        let map = layout.mirror_map(plane).expect("no auxiliary states");
        let (pi, qs, qa) = (&map.matrix, &map.symmetric, &map.antisymmetric);
        assert_eq!(qs.ncols() + qa.ncols(), n);
        let identity = |k: usize| DMatrix::<f64>::identity(k, k);
        let worst = [
            max_abs(&(pi * pi - identity(n))),
            max_abs(&(qs.transpose() * qs - identity(qs.ncols()))),
            max_abs(&(qa.transpose() * qa - identity(qa.ncols()))),
            max_abs(&(qs.transpose() * qa)),
            max_abs(&(pi * qs - qs)),
            max_abs(&(pi * qa + qa)),
        ]
        .into_iter()
        .fold(0.0, f64::max);
        assert!(worst <= ORTHOGONALITY, "plane {}: {worst}", plane.azimuth);
    }
    // Names: swapped pairs by inertial component, self-mapped points along l̂, z, m̂.
    let map = layout.mirror_map(&planes[0]).unwrap();
    for name in [
        "tethers2+3.node7.y.sym",
        "tethers2+3.node7.vz.sym",
        "tether1.node3.l.sym",
        "payload.vz.sym",
    ] {
        assert!(map.symmetric_names.iter().any(|s| s == name), "{name}");
    }
    for name in [
        "tethers2+3.node7.y.anti",
        "tether1.node3.m.anti",
        "aerostat.vm.anti",
        "leash.node2.m.anti",
    ] {
        assert!(map.antisymmetric_names.iter().any(|s| s == name), "{name}");
    }
}

#[test]
fn the_mirror_map_commutes_with_the_state_derivative() {
    let network = common::network::set_b_network();
    let model = &network.model;
    let settings = Settings::default();
    let u = 6.0;
    let t = aerostab::trim::trim(model, u, &settings.trim).expect("starts");
    assert!(t.converged());
    let map = model.layout().mirror_map(&model.layout().mirror_planes()[0]).unwrap();
    let damping = network.element_damping(&network.element_tensions(&t.state));
    // A perturbation of every state (positions by centimetres, velocities by cm/s).
    let x = DVector::from_iterator(
        t.state.len(),
        t.state
            .iter()
            .enumerate()
            .map(|(i, v)| v + 0.01 * ((i * 7919 % 13) as f64 - 6.0) / 6.0),
    );
    let mirrored = &map.matrix * &x;
    let f = DVector::from_vec(state_derivative(model, &damping, u, x.as_slice()));
    let f_mirrored = DVector::from_vec(state_derivative(model, &damping, u, mirrored.as_slice()));
    let scale = f.amax();
    let worst = (&f_mirrored - &map.matrix * &f).amax() / scale;
    println!("f(ΠX) − Πf(X): {worst:e} of max |f| = {scale:e}");
    assert!(worst <= COMMUTES, "{worst}");
}

fn check_blocks(a: &Analysis, label: &str) {
    let Symmetry::Plane { azimuth, asymmetry } = a.symmetry else {
        panic!("{label}: not split: {:?}", a.symmetry);
    };
    assert_eq!(azimuth, 0.0, "{label}");
    assert!(asymmetry <= TRIM_ASYMMETRY, "{label}: trim asymmetry {asymmetry}");
    let kinds: Vec<BlockKind> = a.blocks.iter().map(|b| b.kind).collect();
    assert_eq!(kinds, vec![BlockKind::Symmetric, BlockKind::Antisymmetric], "{label}");
    assert_eq!(BlockKind::Symmetric.as_str(), "symmetric");
    assert_eq!(BlockKind::Antisymmetric.as_str(), "antisymmetric");
    let (sym, anti) = (&a.blocks[0], &a.blocks[1]);
    assert!(sym.states.iter().all(|s| s.ends_with(".sym")), "{label}");
    assert!(anti.states.iter().all(|s| s.ends_with(".anti")), "{label}");
    assert!(sym.states.iter().any(|s| s == "tethers2+3.node7.y.sym"));
    assert!(anti.states.iter().any(|s| s == "tethers2+3.node7.y.anti"));
    // 3 tethers × 19 nodes + 4 leash nodes + P + sphere = 63 points, 378 states: per
    // self-mapped point 4 sym and 2 anti, per swapped pair of points 6 and 6.
    assert_eq!(
        (sym.states.len(), anti.states.len()),
        (19 * 6 + 25 * 4, 19 * 6 + 25 * 2)
    );
    assert!(sym.indices.is_empty() && anti.indices.is_empty());
    let relative = a.coupling.relative;
    println!("{label}: coupling {relative:e}, trim asymmetry {asymmetry:e}");
    assert!(relative <= COUPLING, "{label}: coupling {relative}");
    let full = eigenvalues(&a.state_matrix.a).expect("eigenvalues");
    let blocks: Vec<Complex<f64>> = a.blocks.iter().flat_map(|b| b.eigenvalues.iter().copied()).collect();
    let scale = full.iter().map(|l| l.norm()).fold(0.0, f64::max);
    let worst = unmatched(&blocks, &full) / scale;
    println!("{label}: eigenvalues matched to {worst:e} of max |λ| = {scale:e}");
    assert!(worst <= SAME_EIGENVALUES, "{label}: {worst}");
    // The modes' full-state vectors are Qv: the swing of the sphere across the plane is
    // antisymmetric, so it is named in the antisymmetric block.
    assert!(
        anti.modes.iter().any(|m| m.name.starts_with("leash.pendulum")),
        "{label}: {:?}",
        anti.modes.iter().take(4).map(|m| &m.name).collect::<Vec<_>>()
    );
}

#[test]
fn symmetric_and_antisymmetric_blocks_carry_every_eigenvalue_at_zero_and_six_metres_per_second() {
    let network = common::network::set_b_network();
    for u in [0.0, 6.0] {
        let a = analyze(&network.model, u, &Settings::default()).expect("analyses");
        check_blocks(&a, &format!("U = {u}"));
    }
}

/// NETWORK.md section 11: on the plane φ = 0 tethers 2 and 3 are swapped, so a mode of
/// either block moves them with exactly equal energy; they are one group, named
/// `tethers2+3.<dir>.h<k>` with the block's parity, and neither tether is named alone
/// (which of two equal shares is larger is round-off).
#[test]
fn swapped_tethers_are_named_as_a_pair_with_the_blocks_parity() {
    let network = common::network::set_b_network();
    let a = analyze(&network.model, 6.0, &Settings::default()).expect("analyses");
    for block in &a.blocks {
        let parity = match block.kind {
            BlockKind::Symmetric => ".sym",
            BlockKind::Antisymmetric => ".anti",
            other => panic!("unexpected block {other:?}"),
        };
        let mut pairs = 0;
        for m in &block.modes {
            for part in aerostab::modes::groups::split_mixed(m.name.trim_start_matches("mixed:")) {
                assert!(
                    !part.starts_with("tether2.") && !part.starts_with("tether3."),
                    "{}",
                    m.name
                );
                if part.starts_with("tethers2+3.") {
                    pairs += 1;
                    let base = part.trim_end_matches(" (unresolved)");
                    assert!(
                        base.ends_with(parity) || !base.contains(".h"),
                        "{}: {part}",
                        block.kind.as_str()
                    );
                }
            }
        }
        // Both parities of each transverse and axial harmonic exist: a pair in each block.
        assert!(pairs >= 10, "{}: {pairs} pair names", block.kind.as_str());
    }
}

/// NETWORK.md check 3: a static force along v̂ = ŷ (θ_w = 0) at the aerostat, first order:
/// `A δx = −b`. No symmetric coordinate moves, tether 1's and the leash's tensions do not
/// change, and tethers 2 and 3 change by equal and opposite amounts.
#[test]
fn a_load_normal_to_the_plane_moves_no_symmetric_output() {
    let network = common::network::set_b_network();
    let model = &network.model;
    let a = analyze(model, 6.0, &Settings::default()).expect("analyses");
    let layout = model.layout();
    let n = layout.len();
    let mut b = DVector::zeros(n);
    b[layout.body(AEROSTAT) + VELOCITY + 1] = 1.0;
    let dx = a.state_matrix.a.clone().lu().solve(&(-b)).expect("A is invertible");
    let map = layout.mirror_map(&layout.mirror_planes()[0]).unwrap();
    let (qs, qa) = (map.symmetric.transpose() * &dx, map.antisymmetric.transpose() * &dx);
    let symmetric = qs.amax() / qa.amax();
    println!("symmetric response {symmetric:e} of the antisymmetric {:e}", qa.amax());
    assert!(symmetric <= NO_SYMMETRIC_RESPONSE, "{symmetric}");
    // Tensions at P to first order, by a central difference along δx.
    let h = 1e-3 / dx.amax();
    let at = |s: f64| {
        let x: Vec<f64> = a.trim.state.iter().zip(dx.iter()).map(|(x, d)| x + s * h * d).collect();
        let t = network.element_tensions(&x);
        [0, 1, 2, LEASH].map(|l| *t[l].last().unwrap())
    };
    let (plus, minus) = (at(1.0), at(-1.0));
    let dt: Vec<f64> = (0..4).map(|k| (plus[k] - minus[k]) / (2.0 * h)).collect();
    let scale = dt[1].abs();
    assert!(scale > 0.0, "tethers 2 and 3 take the load");
    let worst = [dt[0].abs(), dt[3].abs(), (dt[1] + dt[2]).abs()]
        .into_iter()
        .fold(0.0, f64::max)
        / scale;
    println!("dT/dF: {dt:?}, symmetric part {worst:e}");
    assert!(worst <= NO_SYMMETRIC_TENSION_RESPONSE, "{dt:?}");
}

/// A network of set B pointing at (θ_ze, θ_az) [deg] with the wind toward θ_w [deg], its
/// tethers cut to the chords (the topology only: no trim).
fn pointed(zenith: f64, azimuth: f64, wind: f64) -> Network {
    let set = set_b();
    let pointing = Pointing::from_degrees(zenith, azimuth);
    let p_d = set.geometry.desired_position(&pointing);
    let chords = set.geometry.chords(&p_d).map(|c| c.length);
    let spec = NetworkSpec::of_set(&set, pointing, wind.to_radians(), chords).expect("set B has a sphere");
    Network::build(&spec).expect("builds")
}

/// The planes the layout derives from its anchors and rope lengths are those NETWORK.md
/// section 3.2 gives from the pointing alone (U = 0: the wind plays no part).
#[test]
fn the_layout_planes_are_the_spec_planes_of_the_pointing() {
    for (zenith, azimuth) in [
        (0.0, 0.0),
        (60.0, 0.0),
        (60.0, 30.0),
        (60.0, 60.0),
        (60.0, 300.0),
        (30.0, 180.0),
    ] {
        let network = pointed(zenith, azimuth, 0.0);
        let derived: Vec<f64> = network
            .model
            .layout()
            .mirror_planes()
            .iter()
            .map(|p| p.azimuth.to_degrees().round())
            .collect();
        let spec: Vec<f64> = mirror_planes(&network.spec.pointing, 0.0, 0.0)
            .iter()
            .map(|p| p.azimuth.to_degrees().round())
            .collect();
        assert_eq!(derived, spec, "θ_ze = {zenith}°, θ_az = {azimuth}°");
    }
}

/// Off the planes A is kept whole, with the reason: wind across every plane, or a trim
/// that is not symmetric.
#[test]
fn a_configuration_off_the_planes_is_kept_whole_and_says_why() {
    let network = pointed(0.0, 0.0, 30.0);
    let x = network.straight_state(&network.spec.desired_position());
    match choose(&network.model, &x, 6.0) {
        PlaneChoice::Whole(Whole::WindOffPlanes { wind_azimuth, planes }) => {
            assert!((wind_azimuth.to_degrees() - 30.0).abs() < 1e-9);
            assert_eq!(planes.len(), 3);
        }
        other => panic!("{other:?}"),
    }
    // At U = 0 the same state is symmetric about φ = 0 (straight tethers, P on the axis).
    assert!(matches!(choose(&network.model, &x, 0.0), PlaneChoice::Plane { .. }));
    // Push P across every plane: no plane holds the state.
    let mut pushed = x.clone();
    let k = network.model.layout().body(PAYLOAD);
    pushed[k] += 0.3;
    pushed[k + 1] += 0.2;
    match choose(&network.model, &pushed, 0.0) {
        PlaneChoice::Whole(Whole::AsymmetricTrim {
            asymmetry, tolerance, ..
        }) => assert!(asymmetry > 1e3 * tolerance, "{asymmetry}"),
        other => panic!("{other:?}"),
    }
}
