//! A topology that is not the single tether, through the generic layout, trim, Jacobian and
//! eigen-analysis: a buoyant point mass `ring` held by two lines `left` and `right` from
//! anchors at (∓a, 0, 0), at rest in still air (issue 12: the layout is real).
//!
//! Reference (independent of the tool): a point at the end of a taut straight line of
//! tension T, length l and unit direction ê, with axial stiffness k = EA/L₀, has the
//! small-motion stiffness `K = k ê êᵀ + (T/l)(I − ê êᵀ)` (the axial spring plus the
//! geometric stiffness of the tension). With ê = (±a, 0, h)/l the x–z cross terms of the
//! two lines cancel, so K is diagonal and the three frequencies are
//! - `ω_x² = 2 [k a²/l² + (T/l)(1 − a²/l²)] / M` (longitudinal, sway along the anchors),
//! - `ω_z² = 2 [k h²/l² + (T/l)(1 − h²/l²)] / M` (longitudinal, bounce),
//! - `ω_y² = 2 T / (l M)` (lateral, the pendulum across the plane),
//!
//! gravity and buoyancy being constant forces. M is the ring's lumped mass: its own mass
//! plus half of each line's end element (MODEL.md section 4). The equilibrium is built
//! backwards: choose a, h and T; then L₀ = l / (1 + T/EA) and buoyancy B = M g + 2 T h/l.

mod common;

use aerostab::linearize::{self, fd, split::split, BlockKind};
use aerostab::model::params::Tether;
use aerostab::model::topology::{Body, BodyDynamics, End, Line, PointMass};
use aerostab::model::wind::WindProfile;
use aerostab::model::{ElementDamping, Model};
use aerostab::modes::eigen::eigenvalues;
use aerostab::trim::trim_from_state;
use nalgebra::Vector3;

const HALF_SPAN: f64 = 30.0;
const HEIGHT: f64 = 40.0;
const TENSION: f64 = 2000.0;
const RING_MASS: f64 = 100.0;
/// The union of the blocks' eigenvalues against the full matrix's: the nearly massless
/// chains make A badly scaled (|λ| from 10 to 1e5 rad/s, entries up to 1e10), and the
/// eigen-solver's error on the stiffest chain modes differs between the blocks and the
/// full matrix by up to 1e-7 relative (measured); 1e-6 bounds it.
const UNION_TOLERANCE: f64 = 1e-6;

/// Central differences with the default steps (1e-5 m, m/s) on a system whose frequencies
/// are O(10 rad/s): truncation O(h²) and round-off ε|f|/h, measured up to 3e-10 relative on
/// the frequencies; 1e-8 bounds it with room for the eigen-solver.
const FD_TOLERANCE: f64 = 1e-8;

struct Toy {
    model: Model,
    settings: aerostab::settings::Settings,
    /// Lumped mass M of the ring [kg].
    lumped: f64,
    /// Axial stiffness EA/L₀ of one line [N/m].
    k: f64,
    /// Mass of one line [kg].
    line_mass: f64,
}

/// The two-line system with `elements` elements on the left line and `elements − 1` (at
/// least 1) on the right one (different chains: no two tether modes coincide), the
/// baseline tether's material, its density scaled by `density_factor`.
fn toy(elements: usize, density_factor: f64) -> Toy {
    let (case, base) = common::baseline(&[]);
    let l = HALF_SPAN.hypot(HEIGHT);
    let mut spec = case.tether.as_ref().unwrap().clone();
    spec.density *= density_factor;
    spec.damping_ratio = 0.0;
    let ea = Tether::from_spec(&spec).axial_stiffness;
    spec.length = l / (1.0 + TENSION / ea);
    let with_elements = |n: usize| {
        let mut s = spec.clone();
        s.elements = n;
        Tether::from_spec(&s)
    };
    let (left, right) = (with_elements(elements), with_elements((elements - 1).max(1)));
    // Own mass and half of each line's end element.
    let lumped = RING_MASS + left.node_mass / 2.0 + right.node_mass / 2.0;
    let g = base.gravity;
    let ring = Body {
        name: "ring".into(),
        dynamics: BodyDynamics::Point(PointMass {
            mass: RING_MASS,
            lumped_mass: lumped,
            buoyancy: lumped * g + 2.0 * TENSION * HEIGHT / l,
            added_mass: 0.0,
            displaced_mass: 0.0,
            drag: None,
        }),
    };
    let line = |name: &str, tether: &Tether, x: f64| Line {
        name: name.into(),
        tether: tether.clone(),
        bottom: End::Anchor(Vector3::new(x, 0.0, 0.0)),
        top: End::Body {
            body: 0,
            point: Vector3::zeros(),
        },
    };
    let lines = vec![line("left", &left, -HALF_SPAN), line("right", &right, HALF_SPAN)];
    let model = Model::new(base.rho, g, WindProfile::Uniform, vec![ring], lines).expect("a valid topology");
    Toy {
        // EA/L₀, the same for both lines.
        k: left.axial_stiffness / left.length,
        line_mass: left.node_mass * elements as f64,
        model,
        settings: case.settings,
        lumped,
    }
}

/// Straight lines from the anchors to the ring, the ring `lift` above its equilibrium.
fn guess(toy: &Toy, lift: f64) -> Vec<f64> {
    let layout = toy.model.layout();
    let mut x = vec![0.0; layout.len()];
    let top = Vector3::new(0.0, 0.0, HEIGHT + lift);
    for (line, spec) in toy.model.lines().iter().enumerate() {
        let End::Anchor(anchor) = spec.bottom else {
            panic!("lines start at anchors")
        };
        let n = spec.elements();
        for i in 1..n {
            let p = anchor + (top - anchor) * (i as f64 / n as f64);
            let k = layout.line_node(line, i);
            x[k..k + 3].copy_from_slice(p.as_slice());
        }
    }
    let b = layout.body(0);
    x[b..b + 3].copy_from_slice(top.as_slice());
    x
}

/// The analytic (ω_x, ω_z, ω_y) of the massless-line system with ring mass `m`.
fn analytic(k: f64, m: f64) -> (f64, f64, f64) {
    let l = HALF_SPAN.hypot(HEIGHT);
    let (cx, cz) = ((HALF_SPAN / l).powi(2), (HEIGHT / l).powi(2));
    let geometric = TENSION / l;
    (
        (2.0 * (k * cx + geometric * (1.0 - cx)) / m).sqrt(),
        (2.0 * (k * cz + geometric * (1.0 - cz)) / m).sqrt(),
        (2.0 * geometric / m).sqrt(),
    )
}

/// Frequencies |λ| of a block's eigenvalues with Im λ > 0, ascending.
fn frequencies(block: &linearize::Block) -> Vec<f64> {
    let mut w: Vec<f64> = eigenvalues(&block.matrix)
        .expect("eigenvalues")
        .iter()
        .filter(|l| l.im > 0.0)
        .map(|l| l.norm())
        .collect();
    w.sort_by(f64::total_cmp);
    w
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

struct Linearized {
    blocks: Vec<linearize::Block>,
    full: Vec<nalgebra::Complex<f64>>,
}

fn linearize_at_trim(toy: &Toy) -> Linearized {
    let model = &toy.model;
    let trim = trim_from_state(model, 0.0, &toy.settings.trim, &guess(toy, 0.5)).expect("trim starts");
    assert!(trim.converged(), "{:?}: {:?}", trim.status, trim.message);
    let b = model.layout().body(0);
    let ring = Vector3::new(trim.state[b], trim.state[b + 1], trim.state[b + 2]);
    assert!(
        (ring - Vector3::new(0.0, 0.0, HEIGHT)).norm() < 1e-6,
        "ring at {ring:?}, expected (0, 0, {HEIGHT}) within the node-weight sag"
    );
    assert_eq!(
        trim.lateral_residual, 0.0,
        "mirror symmetry: no lateral force at the trim"
    );
    let damping = ElementDamping::none(model.total_elements());
    let sm = linearize::state_matrix(model, &damping, &trim, &toy.settings.linearize).expect("linearizes");
    let steps = fd::steps(model.layout(), &toy.settings.linearize, 1.0);
    let plain = fd::jacobian(model, &damping, 0.0, &trim.state, &steps);
    let coloured = fd::jacobian_coloured(model, &damping, 0.0, &trim.state, &steps);
    assert!(
        plain == coloured,
        "the layout's colouring gives the plain matrix bit for bit"
    );
    let (blocks, coupling) = split(model.layout(), &sm.a, false);
    assert_eq!(coupling.relative, 0.0, "even and odd states decouple exactly");
    Linearized {
        blocks,
        full: eigenvalues(&sm.a).expect("eigenvalues"),
    }
}

#[test]
fn the_layout_is_built_from_the_topology() {
    let toy = toy(4, 1.0);
    let layout = toy.model.layout();
    // (3 + 2) free nodes × 6 states + a point mass's 6.
    assert_eq!(layout.len(), 36);
    assert_eq!(layout.name(layout.line_node(1, 2) + 2), "right.node2.z");
    assert_eq!(layout.name(layout.body(0) + 4), "ring.vy");
    assert!(layout.mirror_symmetric());
    let blocks = layout.blocks();
    assert_eq!(blocks[0].0, BlockKind::Longitudinal);
    assert_eq!((blocks[0].1.len(), blocks[1].1.len()), (24, 12));
    // The ring's derivative depends on the top node of each line and on itself only.
    let pattern = layout.pattern();
    let mut expected: Vec<usize> = vec![];
    for (line, top_node) in [(0, 3), (1, 2)] {
        let top = layout.line_node(line, top_node);
        expected.extend(top..top + 6);
    }
    expected.extend(layout.body(0)..layout.body(0) + 6);
    assert_eq!(pattern[layout.body(0)], expected);
    // A node of the left line never reaches the right line.
    assert!(pattern[layout.line_node(0, 1)]
        .iter()
        .all(|&r| r < layout.line_node(1, 1)));
}

/// One element per line: the ring on two massless springs, exactly the analytic system.
#[test]
fn one_element_lines_give_the_analytic_frequencies() {
    let toy = toy(1, 1.0);
    assert_eq!(toy.model.layout().len(), 6, "no free nodes: the ring only");
    let lin = linearize_at_trim(&toy);
    let (wx, wz, wy) = analytic(toy.k, toy.lumped);
    let long = frequencies(&lin.blocks[0]);
    let lat = frequencies(&lin.blocks[1]);
    assert_eq!((long.len(), lat.len()), (2, 1));
    let mut expected_long = [wx, wz];
    expected_long.sort_by(f64::total_cmp);
    for (got, want) in long.iter().zip(expected_long) {
        assert!(relative(*got, want) < FD_TOLERANCE, "longitudinal {got} vs {want}");
    }
    assert!(relative(lat[0], wy) < FD_TOLERANCE, "lateral {} vs {wy}", lat[0]);
    // No damping, no wind: every eigenvalue is on the imaginary axis.
    assert!(lin.full.iter().all(|l| l.re.abs() < 1e-6 * l.norm()), "{:?}", lin.full);
}

/// Four and three elements per line with a nearly massless tether: the generic chain of nodes adds
/// stiff tether modes far above, and the ring's three modes tend to the massless-line values.
/// Tolerance: the nodes' inertia shifts ω² by O(line mass / M) (here 1.2·10⁻⁶ per line);
/// twice the two lines' sum, 4.7·10⁻⁶, bounds it (measured 3.7·10⁻⁷).
#[test]
fn light_chains_give_the_massless_line_frequencies() {
    let toy = toy(4, 1e-4);
    let lin = linearize_at_trim(&toy);
    let tolerance = 2.0 * 2.0 * toy.line_mass / toy.lumped;
    assert!(tolerance < 1e-4, "the lines are light: {tolerance}");
    let (wx, wz, wy) = analytic(toy.k, toy.lumped);
    let long = frequencies(&lin.blocks[0]);
    let lat = frequencies(&lin.blocks[1]);
    // Lowest longitudinal two are the ring's; then the chains' modes, far above.
    assert_eq!((long.len(), lat.len()), (12, 6));
    let mut expected_long = [wx, wz];
    expected_long.sort_by(f64::total_cmp);
    for (got, want) in long.iter().zip(expected_long) {
        assert!(
            relative(*got, want) < tolerance,
            "longitudinal {got} vs {want} (tolerance {tolerance:e})"
        );
    }
    assert!(relative(lat[0], wy) < tolerance, "lateral {} vs {wy}", lat[0]);
    assert!(
        long[2] > 10.0 * wx.max(wz) && lat[1] > 10.0 * wy,
        "tether modes far above"
    );
    // The union of the blocks' eigenvalues is the full matrix's ([`UNION_TOLERANCE`]).
    let mut union: Vec<f64> = lin
        .blocks
        .iter()
        .flat_map(|b| eigenvalues(&b.matrix).unwrap())
        .map(|l| l.norm())
        .collect();
    let mut full: Vec<f64> = lin.full.iter().map(|l| l.norm()).collect();
    union.sort_by(f64::total_cmp);
    full.sort_by(f64::total_cmp);
    assert_eq!(union.len(), full.len());
    let worst = union
        .iter()
        .zip(&full)
        .map(|(a, b)| relative(*a, *b))
        .fold(0.0, f64::max);
    assert!(
        worst < UNION_TOLERANCE,
        "union of the blocks vs the full matrix: {worst:e}"
    );
}

/// The trim's convex stage builds its cone program from the topology: for the two-line
/// system, one program over both lines' elements puts the ring at (0, h) with tension T in
/// every element (the equilibrium the system was built around).
#[test]
fn the_static_network_of_the_topology_finds_the_equilibrium() {
    use aerostab::trim::conic::ClarabelBackend;
    use aerostab::trim::convex_stage::network_of;
    use aerostab::trim::static_network::solve_network;
    let toy = toy(4, 1e-4);
    let model = &toy.model;
    let network = network_of(model).expect("a plane network");
    assert_eq!(network.points, 3 + 2 + 1);
    assert_eq!(network.elements.len(), 4 + 3);
    let g = model.gravity;
    let mut loads = vec![vec![0.0, 0.0]; network.points];
    for (line, points) in model.lines().iter().zip(&network.node_points) {
        for &p in points {
            loads[p] = vec![0.0, -line.tether.node_mass * g];
        }
    }
    let ring = &model.bodies()[0];
    loads[network.body_points[0]] = vec![0.0, ring.buoyancy() - ring.lumped_mass() * g];
    let s = solve_network(&ClarabelBackend, 2, &loads, &network.elements).expect("solves");
    let top = &s.points[network.body_points[0]];
    // Clarabel's default tolerances (1e-8 relative) on a 50 m geometry and the nodes'
    // weight (1.2e-6 of the ring's pull): measured 7e-8 m and 9e-7 T; 1e-6 m and 1e-5 T.
    assert!(top[0].abs() < 1e-6 && (top[1] - HEIGHT).abs() < 1e-6, "ring at {top:?}");
    for (e, stretch) in s.stretch.iter().enumerate() {
        let tension = network.elements[e].stiffness * stretch;
        assert!((tension - TENSION).abs() < 1e-5 * TENSION, "element {e}: T = {tension}");
    }
}

/// A state that is not mechanics, added as a layout entry: a first-order filter of the
/// ring's height, `ẋ_f = (z − x_f)/τ`. It takes its name, block (mirror-even, like z) and
/// sparsity from the layout; the trim settles it at x_f = z; the state matrix gains the
/// eigenvalue −1/τ and keeps the mechanics' eigenvalues (the mechanics do not read it, so
/// A is block-triangular); the coloured Jacobian still equals the plain one.
#[test]
fn an_auxiliary_state_is_a_layout_entry() {
    use aerostab::model::auxiliary::{AuxiliaryError, AuxiliaryInput, AuxiliaryState, LinearAuxiliary};
    use aerostab::model::state::Parity;
    let tau = 2.0;
    let filter = |reads: &str, parity| LinearAuxiliary {
        name: "ring_filter".into(),
        states: vec![AuxiliaryState {
            suffix: "z".into(),
            unit: "m".into(),
            step: 1e-5,
            parity,
        }],
        dynamics: nalgebra::DMatrix::from_element(1, 1, -1.0 / tau),
        inputs: vec![AuxiliaryInput {
            row: 0,
            state: reads.into(),
            gain: 1.0 / tau,
        }],
    };
    let plain = toy(1, 1.0);
    let mut filtered = toy(1, 1.0);
    filtered.model = filtered
        .model
        .with_auxiliary(filter("ring.z", Parity::Even))
        .expect("adds");
    let layout = filtered.model.layout();
    assert_eq!(layout.len(), 7);
    assert_eq!(layout.name(6), "ring_filter.z");
    assert_eq!(layout.entries()[6].unit, "m");
    assert!(layout.blocks()[0].1.contains(&6), "the filter of z is longitudinal");
    // Its row reads ring.z and itself; the ring's rows do not read it.
    let pattern = layout.pattern();
    assert!(pattern[layout.index_of("ring.z").unwrap()].contains(&6));
    assert_eq!(pattern[6], vec![6]);

    let trim =
        trim_from_state(&filtered.model, 0.0, &filtered.settings.trim, &guess(&filtered, 0.5)).expect("trim starts");
    assert!(trim.converged(), "{:?}", trim.message);
    assert!(
        (trim.state[6] - trim.state[2]).abs() < 1e-12,
        "settled at the ring's height"
    );
    assert!(trim.state_residual < 1e-9, "the filter's row is at rest too");

    let with = linearize_at_trim(&filtered);
    let without = linearize_at_trim(&plain);
    let long_with = eigenvalues(&with.blocks[0].matrix).unwrap();
    assert!(
        long_with.iter().any(|l| (l.re + 1.0 / tau).abs() < 1e-9 && l.im == 0.0),
        "−1/τ among {long_with:?}"
    );
    // The same mechanics' eigenvalues, to the eigen-solver's round-off on a matrix one row
    // larger (measured 3e-14 relative).
    for b in 0..2 {
        let (a, b) = (frequencies(&with.blocks[b]), frequencies(&without.blocks[b]));
        assert_eq!(a.len(), b.len());
        assert!(
            a.iter().zip(&b).all(|(x, y)| relative(*x, *y) < 1e-12),
            "{a:?} vs {b:?}"
        );
    }

    // A mirror-even state cannot read a mirror-odd one: the block split would break.
    let refused = toy(1, 1.0).model.with_auxiliary(filter("ring.y", Parity::Even));
    assert!(matches!(refused, Err(AuxiliaryError::Parity { .. })), "{refused:?}");
    let unknown = toy(1, 1.0).model.with_auxiliary(filter("ring.w", Parity::Even));
    assert!(
        matches!(unknown, Err(AuxiliaryError::NoSuchState { .. })),
        "{unknown:?}"
    );
}

/// Mode names come from the layout's groups (issue 12): the ring held by two lines is a
/// group of its own (`ring.along` = −x, the wind frame's û; `ring.cross`; `ring.vertical`),
/// each line's chain modes carry the line's name, direction and harmonic number, and each
/// harmonic's discretization error is its own line's (4 and 3 elements). The chains are
/// light and the ring heavy, so every chain mode stays on its line (the two lines have
/// different element counts: no two chain modes coincide) and every name is unique.
#[test]
fn modes_are_named_per_line_and_body() {
    use aerostab::modes::{analyze_block, discretization::Harmonic, geometry::TrimGeometry, groups::Groups};
    let toy = toy(4, 1e-4);
    let model = &toy.model;
    let trim = trim_from_state(model, 0.0, &toy.settings.trim, &guess(&toy, 0.5)).expect("trim starts");
    let damping = ElementDamping::none(model.total_elements());
    let sm = linearize::state_matrix(model, &damping, &trim, &toy.settings.linearize).expect("linearizes");
    let (blocks, _) = split(model.layout(), &sm.a, false);
    let (half, _) = split(model.layout(), &sm.a_half_step, false);
    let groups = Groups::of(model);
    assert!(!groups.single_tether);
    let geometry = TrimGeometry::of(model, &trim);
    let (wx, wz, wy) = analytic(toy.k, toy.lumped);
    let mut names = vec![];
    for (block, half) in blocks.iter().zip(&half) {
        let (modes, _) = analyze_block(model, &groups, &geometry, block, &half.matrix, &[], &toy.settings.modes)
            .expect("modal analysis");
        for m in &modes {
            let omega = m.metrics.omega_n;
            let expected_ring = [(wx, "ring.along"), (wz, "ring.vertical"), (wy, "ring.cross")]
                .into_iter()
                .find(|(w, _)| relative(omega, *w) < 1e-3);
            if let Some((_, name)) = expected_ring {
                assert_eq!(m.name, name, "ω = {omega}");
                assert!(m.confidence > 0.99, "{}: {}", m.name, m.confidence);
                assert!(m.discretization_error.is_none());
            } else {
                let (line, n) = if m.name.starts_with("left.") {
                    ("left", 4)
                } else {
                    ("right", 3)
                };
                let k: usize = m.name.rsplit(".h").next().and_then(|k| k.parse().ok()).unwrap_or(0);
                let transverse = !m.name.contains(".axial.");
                let harmonic = if transverse {
                    Harmonic::Transverse(k)
                } else {
                    Harmonic::Axial(k)
                };
                assert!(m.name.starts_with(line) && (1..n).contains(&k), "{}", m.name);
                let lumping = model.lines()[0].tether.drag_lumping;
                assert_eq!(m.discretization_error, Some(harmonic.error(n, lumping)), "{}", m.name);
            }
            names.push((block.kind, m.name.clone()));
        }
    }
    let mut expected: Vec<(BlockKind, String)> = vec![];
    let long = BlockKind::Longitudinal;
    let lat = BlockKind::Lateral;
    expected.push((long, "ring.along".into()));
    expected.push((long, "ring.vertical".into()));
    expected.push((lat, "ring.cross".into()));
    for (line, n) in [("left", 4), ("right", 3)] {
        for k in 1..n {
            expected.push((long, format!("{line}.inplane.h{k}")));
            expected.push((long, format!("{line}.axial.h{k}")));
            expected.push((lat, format!("{line}.outofplane.h{k}")));
        }
    }
    let key = |a: &(BlockKind, String), b: &(BlockKind, String)| a.0.as_str().cmp(b.0.as_str()).then(a.1.cmp(&b.1));
    names.sort_by(key);
    expected.sort_by(key);
    assert_eq!(names, expected);
}
