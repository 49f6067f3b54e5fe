//! The trim at large element counts (issue 10): Newton's Jacobian is banded and so is its
//! LU, so 2000 elements trim like 10 do; and the banded path is the dense one to round-off.

mod common;

use aerostab::trim::conic::ClarabelBackend;
use aerostab::trim::convex_stage::convex_stage;
use aerostab::trim::newton::{self, JacobianMethod, NewtonStatus, Reuse};
use aerostab::trim::residual::{static_residual, unknowns_from_state, ResidualScale, ROUND_OFF_MARGIN};
use aerostab::trim::{trim, TrimStatus};
use common::baseline;
use common::tolerance::LATERAL_RESIDUAL;

/// Banded against dense Newton from the same convex stage, max |Δ| over the unknowns [m]:
/// both end at round-off of the same root, where a residual error ε k L moves a node by
/// ~ε L (1e-13 m), so 1e-9 m is far above it (the reason is the doc of
/// `banded_and_dense_newton_reach_the_same_trim`). Measured exactly 0 (n = 10, 100; U = 0, 10).
const SAME_TRIM: f64 = 1e-9;

/// 2000 elements (4001 unknowns) trim at rest and in wind, with the 3-D residual at the
/// round-off floor of the scaled residual (ε k L / net lift, `ResidualScale::round_off`).
#[test]
fn two_thousand_elements_trim_at_rest_and_in_wind() {
    let (case, model) = baseline(&["tether.elements=2000"]);
    let scale = ResidualScale::of(&model);
    for u in [0.0, 10.0] {
        let t = trim(&model, u, &case.settings.trim).unwrap();
        assert_eq!(t.status, TrimStatus::Converged, "U = {u}: {:?}", t.message);
        assert!(
            t.residual <= ROUND_OFF_MARGIN * scale.round_off,
            "U = {u}: residual {:e} against the round-off floor {:e}",
            t.residual,
            scale.round_off
        );
        assert!(
            t.lateral_residual <= LATERAL_RESIDUAL,
            "U = {u}: lateral {:e}",
            t.lateral_residual
        );
    }
}

/// At n = 10 and 100 (and the tolerance there is the configured 1e-10, above the floor) the
/// trim — banded Jacobian and LU — equals Newton from the same convex stage with the plain
/// dense Jacobian and nalgebra's dense LU to 1e-9 m: the two Jacobians are the same matrix
/// (tests/trim.rs) and the band LU takes the dense one's pivots, so the paths agree but
/// for the order of the round-off; each path ends at round-off of the same root, where a
/// residual error ε k L moves a node by ~ε L (1e-13 m), far below 1e-9 m. (Measured: the
/// states are bit-for-bit equal, the same operations on the same numbers.)
#[test]
fn banded_and_dense_newton_reach_the_same_trim() {
    for n in [10usize, 100] {
        let elements = format!("tether.elements={n}");
        let (case, model) = baseline(&[elements.as_str()]);
        let s = &case.settings.trim;
        let scale = ResidualScale::of(&model);
        assert_eq!(scale.tolerance(s.residual_tolerance), s.residual_tolerance, "n = {n}");
        let layout = model.layout();
        for u in [0.0, 10.0] {
            let banded = trim(&model, u, s).unwrap();
            assert!(banded.converged(), "n = {n} U = {u}: {:?}", banded.message);
            let stage = convex_stage(&model, u, s, &ClarabelBackend).unwrap_or_else(|f| panic!("{}", f.message));
            let r = |x: &[f64]| static_residual(&model, u, &scale, x);
            let reuse = Reuse {
                enabled: s.reuse_jacobian,
                initial: None,
            };
            let dense = newton::solve(
                &r,
                stage.unknowns,
                s.residual_tolerance,
                s.max_newton_iterations,
                reuse,
                JacobianMethod::Plain,
            );
            assert_eq!(dense.status, NewtonStatus::Converged, "n = {n} U = {u}");
            let difference = unknowns_from_state(layout, &banded.state)
                .iter()
                .zip(&dense.u)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(
                difference <= SAME_TRIM,
                "n = {n} U = {u}: states differ by {difference:e} m"
            );
        }
    }
}
