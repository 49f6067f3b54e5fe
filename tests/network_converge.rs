//! `converge` on the tri-tethered system (issue 13): set C symmetric at U = 3 m/s, the
//! ground tethers at n_t = 5, 10, 20 elements (the leash scaled with them: 2, 3, 5), the
//! modes named per body and per line in the symmetric and antisymmetric blocks.

mod common;

use aerostab::converge::{converge, leash_elements};
use aerostab::linearize::BlockKind;
use aerostab::model::case::DragLumping;
use aerostab::model::load_case;

/// The leash pendulum (the aerostat swinging on its leash, a body mode) hardly depends on
/// the chains' discretization: its period changes by less than this, relative, from
/// n_t = 10 to 20. Measured 3.5e-5 (along wind) and 3.6e-5 (cross wind): the bound is
/// thirty times that, far below the 1 % a report resolves.
const PENDULUM_CHANGE: f64 = 1e-3;

/// A tether's harmonic converges as 1/n² (the lumped chain's `(kπ/2n)²/6`): the order
/// observed from n_t = 5, 10, 20 lies within this of 2. Measured 2.02 (tether1.outofplane.h1)
/// and 2.06 (tether1.inplane.h2); the margin allows for the sag and the payload's
/// compliance, which the string formula lacks.
const ORDER_MARGIN: f64 = 0.3;

#[test]
fn set_c_pendulum_is_converged_and_a_tether_harmonic_converges_as_one_over_n_squared() {
    let case = load_case(&common::case_path("lar-c-symmetric.json"), &[]).unwrap();
    let c = converge(&case, 3.0, &[5, 10, 20], &[DragLumping::ElementMean, DragLumping::Node]);
    assert_eq!(c.studies.len(), 1, "a network lumps drag one way");
    assert_eq!(c.case_elements, 20);
    assert_eq!(c.leash_elements, [(5, 2), (10, 3), (20, 5)]);
    let st = &c.studies[0];
    assert!(st.failures.is_empty(), "{:?}", st.failures);
    let row = |block: BlockKind, mode: &str| {
        st.rows
            .iter()
            .find(|r| r.block == block && r.mode == mode)
            .unwrap_or_else(|| panic!("no row {} {mode}", block.as_str()))
    };
    let period = |block, mode, n: usize| {
        row(block, mode)
            .points
            .iter()
            .find(|p| p.elements == n)
            .and_then(|p| p.period_n)
            .unwrap_or_else(|| panic!("{mode} at n = {n}"))
    };
    for (block, mode) in [
        (BlockKind::Symmetric, "leash.pendulum.along"),
        (BlockKind::Antisymmetric, "leash.pendulum.cross"),
    ] {
        let (t10, t20) = (period(block, mode, 10), period(block, mode, 20));
        assert!(common::rel(t10, t20) < PENDULUM_CHANGE, "{mode}: {t10} → {t20} s");
    }
    for (block, mode) in [
        (BlockKind::Antisymmetric, "tether1.outofplane.h1"),
        (BlockKind::Symmetric, "tether1.inplane.h2"),
    ] {
        let r = row(block, mode);
        let order = r.observed_order.unwrap_or_else(|| panic!("{mode}: no order"));
        assert!((order - 2.0).abs() < ORDER_MARGIN, "{mode}: order {order}");
        // The coarse chain is the longer period (the lumped chain is too soft), and the
        // Richardson limit lies beyond the finest count, on the same side.
        let (t5, t20) = (period(block, mode, 5), period(block, mode, 20));
        assert!(t5 > t20, "{mode}: {t5} vs {t20}");
        assert!(r.period_limit.unwrap() < t20, "{mode}");
    }
}

#[test]
fn the_leash_scales_with_the_tethers_and_keeps_two_elements() {
    assert_eq!(leash_elements(5, 20, 40), 10);
    assert_eq!(leash_elements(5, 20, 20), 5);
    assert_eq!(leash_elements(5, 20, 1), 2);
}
