//! Discretization convergence (MODEL.md section 12: the lumped chain's harmonics are low by
//! sin(kπ/2n)/(kπ/2n), an O(1/n²) error) and the FD step plateau.

mod common;

use aerostab::converge::{converge, fd_study};
use aerostab::linearize::BlockKind::{Lateral, Longitudinal};

/// Observed Richardson order of the harmonics' periods against 2: the lumped chain's
/// sin(x)/x error is O(1/n²), and its O(1/n⁴) next term moves the observed order slightly
/// above 2 (more for k = 2). Measured 2.0010 (k = 1) and 2.0039 (k = 2), both blocks.
const ORDER_TWO: f64 = 0.1;

/// τ_limit / τ_continuum against sqrt(T_top/T_mean), relative: the uniform-tension continuum
/// leaves out the tether's own inertia distribution beyond the mean-tension estimate (the
/// test's doc). Measured 1.298e-3 … 1.303e-3 (k = 1, 2, both blocks): the margin is small on
/// purpose, the bound is the size of the physics left out.
const CONTINUUM_RELATIVE: f64 = 1.5e-3;

/// Relative change of the low modes' λ when every FD step is scaled by ½ … 2: central
/// differences on their plateau (truncation ~h², round-off ~ε/h). Measured ≤ 2.2e-9 at
/// U = 1 m/s (8 modes); 1e-7 is well above that and below any step-dependence worth seeing.
const FD_PLATEAU_RELATIVE: f64 = 1e-7;

/// σ_k / cos²(kπ/2n) against its mean over k = 3 … 9, relative: the cos² law holds for the
/// chain alone, the rest is the harmonics' small coupling with the aerostat; measured "the
/// same to 3 %" when the law was found (the test's doc).
const COS_SQUARED_SPREAD: f64 = 0.03;

/// Rotation frozen, zero wind: the harmonics converge at order 2, and the extrapolated
/// limit is the continuum string — up to the tension falling down the tether, which the
/// uniform-tension continuum formula leaves out: τ_limit / τ_continuum ≈ sqrt(T_top/T_mean)
/// (0.64 % here). 0.15 %: the remaining effects are the tether's own inertia distribution
/// beyond the mean-tension estimate.
#[test]
fn harmonics_converge_at_order_two_to_the_continuum() {
    let (case, model) = common::baseline(&["aerostat.freeze_rotation=true"]);
    let c = converge(
        &case,
        0.0,
        &[10, 20, 40, 80],
        &[case.tether.as_ref().unwrap().drag_lumping],
    );
    let c = &c.studies[0];
    assert!(c.failures.is_empty(), "{:?}", c.failures);
    let a = aerostab::analysis::analyze(&model, 0.0, &case.settings).unwrap();
    let t = &a.summary.element_tensions;
    let mean = t.iter().sum::<f64>() / t.len() as f64;
    let tension_factor = (a.summary.top_tension / mean).sqrt();
    for block in [Longitudinal, Lateral] {
        for k in 1..=2 {
            let name = format!("tether_harmonic_{k}");
            let row = c.rows.iter().find(|r| r.block == block && r.mode == name).unwrap();
            let order = row.observed_order.expect("three counts");
            assert!((order - 2.0).abs() < ORDER_TWO, "{block:?} {name}: order {order}");
            let continuum = common::mode(&a, block, &name).reference.as_ref().unwrap().continuum;
            let limit = row.period_limit.unwrap();
            assert!(
                common::rel(limit / continuum, tension_factor) < CONTINUUM_RELATIVE,
                "{block:?} {name}: {limit} vs {continuum} × {tension_factor}"
            );
        }
    }
    // Flagging from the expected error (5 % by default): with element_mean drag at n = 10,
    // harmonic 1 is resolved (2.0 %), 2 is not (8.0 %).
    for (mode, unresolved) in [("tether_harmonic_1", false), ("tether_harmonic_2", true)] {
        assert!(c
            .rows
            .iter()
            .filter(|r| r.mode == mode)
            .all(|r| r.unresolved == unresolved));
    }
}

#[test]
fn finite_difference_steps_sit_on_a_plateau() {
    let (case, model) = common::baseline(&[]);
    let rows = fd_study(&model, &case, 1.0).unwrap();
    assert_eq!(rows.len(), 8);
    for r in rows {
        for (s, change) in aerostab::converge::FD_SCALES.iter().zip(&r.relative_change) {
            if (0.5..=2.0).contains(s) {
                assert!(
                    *change < FD_PLATEAU_RELATIVE,
                    "{:?} {}: step ×{s} changes λ by {change:e}",
                    r.block,
                    r.mode
                );
            }
        }
    }
}

/// The lumped chain's drag law (MODEL.md section 4: drag from the element's midpoint
/// velocity, the mean of its two ends) filters short waves: harmonic k keeps only
/// cos²(kπ/2n) of the aerodynamic damping a continuous string would have (σ constant over
/// k for uniform drag). Measured at U = 10 m/s, lateral block, k = 3 … 9 (k = 1, 2 couple
/// with roll): σ_k / cos²(kπ/2n) is the same to 3 %. This is why the reports pick the
/// least-damped mode among the harmonics up to n/4 only.
#[test]
fn chain_harmonics_lose_damping_as_cos_squared() {
    let a = common::analysis(10.0, &[]);
    let n = 10.0;
    let ratios: Vec<f64> = (3..=9)
        .map(|k| {
            let name = format!("tether_harmonic_{k}");
            let m = common::mode(&a, Lateral, &name);
            -m.metrics.sigma / (k as f64 * std::f64::consts::PI / (2.0 * n)).cos().powi(2)
        })
        .collect();
    let mean = ratios.iter().sum::<f64>() / ratios.len() as f64;
    for (k, r) in (3..).zip(&ratios) {
        assert!(
            common::rel(*r, mean) < COS_SQUARED_SPREAD,
            "k = {k}: σ/cos² = {r} vs mean {mean}"
        );
    }
    // And the reports' least-damped mode is never an unresolved harmonic.
    for b in &a.blocks {
        if let Some(m) = b.least_damped() {
            assert!(m.resolved, "{}", m.name);
        }
    }
}
