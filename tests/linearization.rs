//! State matrix and eigen-analysis checks (MODEL.md sections 8–10): analytic entries at
//! zero wind, decoupling, block/full eigenvalue agreement, eigenpair residuals, conjugate
//! pairs and the finite-difference step study.

mod common;

use aerostab::linearize::BlockKind;
use aerostab::modes::eigen::{eigen_decomposition, eigenvalues};
use common::analysis;
use nalgebra::Complex;

/// Relative agreement of a finite-difference entry (or the h-vs-h/2 step change) with its
/// closed form: central differences are at their plateau with ~1e-8 relative error
/// (truncation ~h², round-off ~ε/h; `finite_difference_step_study`), so 1e-6 is a clear
/// margin above it and far below any physics error.
const FD_RELATIVE: f64 = 1e-6;

/// The coupling left between the blocks of a mirror-symmetric trim, relative to max|A|:
/// finite-difference round-off of entries that are exactly zero (the same ~1e-8 plateau as
/// [`FD_RELATIVE`]; `block_eigenvalues_are_the_full_matrix_eigenvalues` sees ~1e-15).
const COUPLING_RELATIVE: f64 = 1e-6;

/// Block versus full-matrix eigenvalues, relative to the largest |λ|: the coupling entries
/// are ~1e-15 of max|A|, so the eigenvalues move by that order times the conditioning;
/// 1e-9 leaves room for κ up to ~1e6.
const BLOCK_SPLIT_RELATIVE: f64 = 1e-9;

/// ‖Av − λv‖ relative to ‖A‖ (Frobenius) for a computed eigenpair: faer's solver is
/// backward stable, ~ε‖A‖ times the block size (≤ 42) and a small constant.
const EIGENPAIR_RESIDUAL: f64 = 1e-10;

/// |‖v‖ − 1| of a returned eigenvector: it is normalized in f64 (a few ε).
const UNIT_NORM: f64 = 1e-12;

/// Distance of a complex eigenvalue's conjugate partner, relative to |λ|: the block is
/// real, so the solver returns exact conjugates up to its backward error (~ε‖A‖κ).
const CONJUGATE_RELATIVE: f64 = 1e-9;

/// The relative part of the agreement of two estimates of the same FD uncertainty (first
/// order versus a second eigenvalue solve; probe versus whole analysis): the first-order
/// remainder is ~κ²‖ΔA‖²/gap, seen ≤ 1 % for uncertainties well above round-off.
const FD_UNCERTAINTY_RELATIVE: f64 = 0.05;

/// The absolute floor [1/s] of the probe's FD-uncertainty agreement, for an uncertainty so
/// small that 5 % of it is below the round-off of two eigen-solves of the same block
/// (~ε|λ|, ~1e-15 1/s for these modes' |λ| of order 1 1/s); not measured separately.
const FD_UNCERTAINTY_FLOOR: f64 = 1e-12;

/// The probe's eigenvalue against the whole analysis', relative to |λ|: inverse iteration
/// converges to the solver's eigenvalue up to round-off (~ε κ), 1e-10 with margin.
const PROBE_RELATIVE: f64 = 1e-10;

/// Vertical tether at U = 0: the node stiffnesses are known in closed form.
/// Axial: dF_z/dz_i = −2k; transverse: dF_x/dx_i = −(T_i/l_i + T_(i+1)/l_(i+1));
/// damping: dF_z/dvz_i = −(b_i + b_(i+1)). The FD error is ~1e-8 relative (the step study
/// below), so 1e-6 relative is a clear margin.
#[test]
fn zero_wind_tether_entries_match_the_closed_form() {
    let a = analysis(0.0, &[]);
    let (_, model) = common::baseline(&[]);
    let layout = model.layout();
    let m = model.tether().node_mass;
    let k = model.tether().element_stiffness;
    let t = &a.summary.element_tensions;
    let l0 = model.tether().element_length;
    let length = |e: usize| l0 + t[e] / k;
    let am = &a.state_matrix.a;
    for i in 1..model.tether().elements {
        let n = layout.node(i);
        let axial = -2.0 * k / m;
        assert!(
            common::rel(am[(n + 5, n + 2)], axial) < FD_RELATIVE,
            "node {i} axial {}",
            am[(n + 5, n + 2)]
        );
        let transverse = -(t[i - 1] / length(i - 1) + t[i] / length(i)) / m;
        assert!(
            common::rel(am[(n + 3, n)], transverse) < FD_RELATIVE,
            "node {i} transverse"
        );
        assert!(
            common::rel(am[(n + 4, n + 1)], transverse) < FD_RELATIVE,
            "node {i} lateral"
        );
        let damping = -(a.damping.0[i - 1] + a.damping.0[i]) / m;
        assert!(
            common::rel(am[(n + 5, n + 5)], damping) < FD_RELATIVE,
            "node {i} damping"
        );
    }
}

#[test]
fn symmetric_trim_decouples_longitudinal_and_lateral() {
    for u in [0.0, 1.0, 10.0, 20.0] {
        let a = analysis(u, &[]);
        assert!(
            a.coupling.relative < COUPLING_RELATIVE,
            "U = {u}: coupling {:?}",
            a.coupling
        );
        assert_eq!(a.blocks[0].states.len(), 4 * 10 + 2);
        assert_eq!(a.blocks[1].states.len(), 2 * 10 + 4);
    }
}

/// Match two eigenvalue sets one to one (nearest unused), returning the worst distance.
fn worst_match(a: &[Complex<f64>], b: &[Complex<f64>]) -> f64 {
    assert_eq!(a.len(), b.len());
    let mut used = vec![false; b.len()];
    let mut worst = 0.0_f64;
    for x in a {
        let (j, d) = b
            .iter()
            .enumerate()
            .filter(|(j, _)| !used[*j])
            .map(|(j, y)| (j, (x - y).norm()))
            .min_by(|p, q| p.1.total_cmp(&q.1))
            .unwrap();
        used[j] = true;
        worst = worst.max(d);
    }
    worst
}

#[test]
fn block_eigenvalues_are_the_full_matrix_eigenvalues() {
    // U = 5 m/s: away from the defective neutral yaw pair of U = 0.
    let a = analysis(5.0, &[]);
    let full = eigenvalues(&a.state_matrix.a).unwrap();
    let mut union: Vec<Complex<f64>> = a.blocks[0].eigenvalues.clone();
    union.extend(a.blocks[1].eigenvalues.iter().copied());
    let scale = full.iter().map(|l| l.norm()).fold(0.0, f64::max);
    let worst = worst_match(&full, &union);
    // Coupling entries are ~1e-15 of max|A|; eigenvalue perturbation of that order.
    assert!(
        worst < BLOCK_SPLIT_RELATIVE * scale,
        "worst eigenvalue mismatch {worst:e} (scale {scale:e})"
    );
}

#[test]
fn eigenpairs_satisfy_av_equals_lambda_v_and_come_in_conjugate_pairs() {
    let a = analysis(10.0, &[]);
    for b in &a.blocks {
        let m = &b.indices;
        let block = nalgebra::DMatrix::from_fn(m.len(), m.len(), |i, j| a.state_matrix.a[(m[i], m[j])]);
        let norm = block.norm();
        let cblock = block.map(|x| Complex::new(x, 0.0));
        for p in eigen_decomposition(&block).unwrap() {
            let r = (&cblock * &p.vector - &p.vector * p.value).norm();
            assert!(
                r < EIGENPAIR_RESIDUAL * norm,
                "{:?}: ‖Av − λv‖ = {r:e} for λ = {}",
                b.kind,
                p.value
            );
            assert!((p.vector.norm() - 1.0).abs() < UNIT_NORM);
        }
        for l in b.eigenvalues.iter().filter(|l| l.im != 0.0) {
            let partner = b
                .eigenvalues
                .iter()
                .map(|o| (o - l.conj()).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(
                partner < CONJUGATE_RELATIVE * l.norm(),
                "{:?}: no conjugate for {l}",
                b.kind
            );
        }
        // One mode per conjugate pair / real eigenvalue.
        let reals = b.eigenvalues.iter().filter(|l| l.im == 0.0).count();
        assert_eq!(b.modes.len(), reals + (b.eigenvalues.len() - reals) / 2);
    }
}

/// Halving every FD step moves the low modes' eigenvalues by less than 1e-6 relative:
/// central differences are at their plateau (truncation ~h², round-off ~ε/h).
#[test]
fn finite_difference_step_study() {
    for u in [1.0, 10.0] {
        let a = analysis(u, &[]);
        assert!(
            a.state_matrix.step_error.relative < FD_RELATIVE,
            "U = {u}: {:?}",
            a.state_matrix.step_error
        );
        for kind in [BlockKind::Longitudinal, BlockKind::Lateral] {
            for m in a.block(kind).modes.iter().take(4) {
                let lambda = m.metrics.omega_n;
                assert!(
                    m.fd_uncertainty < FD_RELATIVE * lambda,
                    "U = {u} {kind:?} {}: |Δλ| = {:e} vs |λ| = {lambda}",
                    m.name,
                    m.fd_uncertainty
                );
            }
        }
    }
}

/// Column colouring (MODEL.md section 8) gives the plain central-difference matrix bit for
/// bit: every row is computed from the same arithmetic, for any n.
#[test]
fn coloured_state_matrix_equals_the_plain_one() {
    use aerostab::linearize::fd::{jacobian, jacobian_coloured, steps};
    for (n, u) in [(2, 5.0), (3, 0.0), (10, 1.0), (10, 12.0), (23, 7.0)] {
        let (case, model) = common::baseline(&[&format!("tether.elements={n}")]);
        let t = aerostab::trim::trim(&model, u, &case.settings.trim).unwrap();
        let layout = model.layout();
        let damping = aerostab::model::ElementDamping::at_trim(model.tether(), model.gravity, &vec![3000.0; n]);
        let h = steps(layout, &case.settings.linearize, 1.0);
        let plain = jacobian(&model, &damping, u, &t.state, &h);
        let coloured = jacobian_coloured(&model, &damping, u, &t.state, &h);
        assert!(
            plain == coloured,
            "n = {n}, U = {u}: max difference {:e}",
            (&plain - &coloured).abs().max()
        );
        assert!(layout.colouring().groups.len() <= 30, "n = {n}");
    }
}

/// The per-mode FD uncertainty from first-order perturbation (left eigenvectors,
/// `modes::sensitivity`) against its definition: the distance to the nearest eigenvalue of
/// the h/2 block from a second eigenvalue solve. The two agree to 5 % of the uncertainty
/// plus the eigen-solvers' round-off (4 κε max|A|): the first-order remainder is
/// ~κ²‖ΔA‖²/gap, negligible at ‖ΔA‖ ~ 1e-9 ‖A‖. (Seen: ≤ 1 % for uncertainties well above
/// round-off; the U = 0 defective yaw pair, κ ~ 1e6, takes the eigenvalue-solve path.)
#[test]
fn first_order_fd_uncertainty_matches_the_half_step_eigenvalues() {
    // Not n = 100: there max |A| ~ 1e7 (short stiff elements) puts the round-off allowance
    // above every uncertainty, so the check could not fail (seen: median 0.3 %, max 9 %).
    let cases: [(f64, &[&str]); 6] = [
        (0.0, &[]),
        (1.0, &[]),
        (10.0, &[]),
        (20.0, &[]),
        (10.0, &["tether.elements=23"]),
        (0.0, &["aerostat.freeze_rotation=true"]),
    ];
    for (u, set) in cases {
        let a = analysis(u, set);
        for b in &a.blocks {
            let m = &b.indices;
            let half = nalgebra::DMatrix::from_fn(m.len(), m.len(), |i, j| a.state_matrix.a_half_step[(m[i], m[j])]);
            let norm = a.state_matrix.a.amax();
            let half_values = eigenvalues(&half).unwrap();
            for mode in &b.modes {
                let lambda = Complex::new(mode.eigenvalue[0], mode.eigenvalue[1]);
                let exact = aerostab::modes::sensitivity::nearest_distance(&half_values, lambda);
                // Each eigenvalue solve is backward stable: ~ε‖A‖ backward error, κε‖A‖ in λ.
                let roundoff = 4.0 * f64::EPSILON * norm * mode.condition;
                assert!(
                    (mode.fd_uncertainty - exact).abs() <= FD_UNCERTAINTY_RELATIVE * exact + roundoff,
                    "U = {u} {set:?} {:?} {} (κ {:.3e}): first order {:e}, h/2 eigenvalues {:e}",
                    b.kind,
                    mode.name,
                    mode.condition,
                    mode.fd_uncertainty,
                    exact
                );
            }
        }
    }
}

/// The crossing bisection's probe (inverse iteration on one block) finds the mode the
/// whole analysis finds: the same eigenvalue to 1e-10 relative, the same stability and FD
/// uncertainty, from a predicted eigenvalue 1 % off and the mode's eigenvector at a
/// neighbouring speed (U − 0.5 m/s).
#[test]
fn probe_finds_the_whole_analysis_mode() {
    use aerostab::analysis::probe::probe_mode;
    let (case, model) = common::baseline(&[]);
    for (u, kind, name) in [
        (2.0, BlockKind::Lateral, "pendulum"),
        (10.0, BlockKind::Lateral, "roll"),
        (10.0, BlockKind::Longitudinal, "pitch"),
    ] {
        let here = analysis(u, &[]);
        let before = analysis(u - 0.5, &[]);
        let (m, prev) = (common::mode(&here, kind, name), common::mode(&before, kind, name));
        let predicted = Complex::new(m.eigenvalue[0], m.eigenvalue[1]) * 1.01;
        let p = probe_mode(&model, &here.trim, &case.settings, kind, predicted, &prev.vector)
            .unwrap()
            .expect("the probe is sure");
        let lambda = Complex::new(m.eigenvalue[0], m.eigenvalue[1]);
        assert!(
            (p.eigenvalue - lambda).norm() < PROBE_RELATIVE * lambda.norm(),
            "U = {u} {name}: {} vs {lambda}",
            p.eigenvalue
        );
        assert_eq!(p.metrics.stability, m.metrics.stability, "U = {u} {name}");
        assert!(
            (p.fd_uncertainty - m.fd_uncertainty).abs()
                <= FD_UNCERTAINTY_RELATIVE * m.fd_uncertainty + FD_UNCERTAINTY_FLOOR,
            "U = {u} {name}: {:e} vs {:e}",
            p.fd_uncertainty,
            m.fd_uncertainty
        );
        assert!(p.mac > 0.99, "U = {u} {name}: MAC {}", p.mac);
    }
}
