//! Tether drag lumping (`tether.drag_lumping`, `src/model/tether.rs`) and the expected
//! discretization error of the chain's harmonics (`src/modes/discretization.rs`), against
//! the `converge` study's Richardson limit: baseline at U = 10 m/s, where the transverse
//! harmonics' damping is the tether's drag, n = 10, 20, 40, 80.

mod common;

use aerostab::converge::converge;
use aerostab::linearize::BlockKind::{Lateral, Longitudinal};
use aerostab::model::case::DragLumping::{self, ElementMean, Node};
use aerostab::modes::discretization::Harmonic;

/// Measured ζ error of harmonic 1 against `Harmonic::error` [ζ, absolute]: the issue's
/// 1 point, because harmonic 1's lateral form shares energy with the roll, which the
/// chain-only bound leaves out. Measured ≤ 6.1e-3 (element_mean, lateral).
const ZETA_ERROR_HARMONIC_1: f64 = 1e-2;

/// The same for harmonics 2 and 3: the issue's 0.5 points. Measured ≤ 5.2e-4.
const ZETA_ERROR_HIGHER: f64 = 5e-3;

/// Measured ζ error of harmonics 2 and 3 against the issue's quoted numbers (−8 %, −17 %,
/// +1.7 %, +3.8 %, printed to a point or a tenth): 1 point. Measured ≤ 6.3e-3 (harmonic 3).
const ZETA_ERROR_QUOTED: f64 = 0.01;

/// The period's error against ω_err/(1 − ω_err) from the bound's ω error: the issue's 0.3
/// points. Measured ≤ 1.6e-3 (harmonic 1, lateral, element_mean).
const PERIOD_ERROR: f64 = 3e-3;

/// The two lumpings' Richardson limits of ζ, relative: both converge to the continuum, with
/// the extrapolation's O(1/n⁴) remainder left. Measured ≤ 7.6e-5 (harmonic 1).
const SAME_LIMIT_RELATIVE: f64 = 3e-3;

/// Trim tensions under the two lumpings, relative: the loads at rest in uniform wind are the
/// same (only the linearized drag differs), so the trims are equal to round-off. Measured
/// exactly 0 (top and every element).
const SAME_TRIM_RELATIVE: f64 = 1e-9;

/// The issue's numbers: at n = 10, element_mean under-damps harmonic 2 by ≈ 8 % and 3 by
/// ≈ 17 %, node lumping is within ≈ 2 % and 4 % (over-damped, from ω alone); and the
/// measured ζ error matches the expected one within 0.5 percentage points for harmonics 2
/// and 3 (1 point for harmonic 1, whose lateral form shares energy with the roll), ω within
/// 0.3.
#[test]
fn measured_errors_match_the_expected_bound() {
    let (case, _) = common::baseline(&[]);
    let c = converge(&case, 10.0, &[10, 20, 40, 80], &[ElementMean, Node]);
    let expected_zeta_error = |l: DragLumping, k: usize| match l {
        ElementMean => [0.0, -0.08, -0.17][k - 1],
        Node => [0.0, 0.017, 0.038][k - 1],
    };
    for lumping in [ElementMean, Node] {
        let st = c.study(lumping).unwrap();
        assert!(st.failures.is_empty(), "{:?}", st.failures);
        for block in [Longitudinal, Lateral] {
            for k in 1..=3 {
                let name = format!("tether_harmonic_{k}");
                let row = st.rows.iter().find(|r| r.block == block && r.mode == name).unwrap();
                let measured = row.case_zeta_error.unwrap();
                let bound = Harmonic::Transverse(k).error(10, lumping);
                assert_eq!(row.expected_error, Some(bound));
                let signed = if lumping == ElementMean { -1.0 } else { 1.0 } * bound.zeta.unwrap();
                let tolerance = if k == 1 {
                    ZETA_ERROR_HARMONIC_1
                } else {
                    ZETA_ERROR_HIGHER
                };
                assert!(
                    (measured - signed).abs() < tolerance,
                    "{lumping:?} {block:?} {name}: ζ error {measured} vs expected {signed}"
                );
                if k > 1 {
                    let issue = expected_zeta_error(lumping, k);
                    assert!(
                        (measured - issue).abs() < ZETA_ERROR_QUOTED,
                        "{lumping:?} {name}: {measured} vs {issue}"
                    );
                }
                // τ ∝ 1/ω: the period's error is 1/s − 1 = ω_err/(1 − ω_err).
                let omega = bound.omega;
                let period = row.case_period_error.unwrap();
                assert!(
                    (period - omega / (1.0 - omega)).abs() < PERIOD_ERROR,
                    "{name}: τ {period} vs ω {omega}"
                );
            }
        }
    }
    // Both lumpings converge to the same limit.
    for (a, b) in c.studies[0].rows.iter().zip(&c.studies[1].rows) {
        if a.mode.starts_with("tether_harmonic_") {
            let (za, zb) = (a.zeta_limit.unwrap(), b.zeta_limit.unwrap());
            assert!(common::rel(za, zb) < SAME_LIMIT_RELATIVE, "{}: {za} vs {zb}", a.mode);
        }
    }
}

/// At rest in uniform wind the two lumpings load the tether alike: the trim is the same.
#[test]
fn the_trim_does_not_depend_on_the_lumping() {
    let mean = common::analysis(10.0, &[]);
    let node = common::analysis(10.0, &["tether.drag_lumping=node"]);
    let (a, b) = (&mean.summary, &node.summary);
    assert!(
        common::rel(a.top_tension, b.top_tension) < SAME_TRIM_RELATIVE,
        "{} vs {}",
        a.top_tension,
        b.top_tension
    );
    for (x, y) in a.element_tensions.iter().zip(&b.element_tensions) {
        assert!(common::rel(*x, *y) < SAME_TRIM_RELATIVE);
    }
    // …but the harmonics' damping differs (the node form keeps all of it).
    let zeta = |a: &aerostab::analysis::Analysis| common::mode(a, Lateral, "tether_harmonic_2").metrics.zeta.unwrap();
    assert!(zeta(&node) > 1.05 * zeta(&mean), "{} vs {}", zeta(&node), zeta(&mean));
    // The node form resolves harmonic 2 at n = 10, the element mean does not.
    assert!(common::mode(&node, Lateral, "tether_harmonic_2").resolved);
    assert!(!common::mode(&mean, Lateral, "tether_harmonic_2").resolved);
}

#[test]
fn an_unknown_lumping_is_bad_input_naming_the_field_and_the_values() {
    let path = common::case_path("baseline.json");
    let (code, _, err) = common::run_binary(
        &[
            "analyze",
            path.to_str().unwrap(),
            "--wind",
            "1",
            "--set",
            "tether.drag_lumping=midpoint",
        ],
        None,
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("tether.drag_lumping"), "{err}");
    assert!(err.contains("element_mean") && err.contains("node"), "{err}");
}

#[test]
fn settings_bound_is_validated() {
    let path = common::case_path("baseline.json");
    for bad in ["0", "1.5", "-0.1"] {
        let (code, _, err) = common::run_binary(
            &[
                "analyze",
                path.to_str().unwrap(),
                "--wind",
                "1",
                "--set",
                &format!("settings.modes.max_discretization_error={bad}"),
            ],
            None,
        );
        assert_eq!(code, 2, "{bad}: {err}");
        assert!(err.contains("settings.modes.max_discretization_error"), "{err}");
    }
}

/// `converge` shows both lumpings by default, and its JSON carries both.
#[test]
fn converge_shows_both_lumpings() {
    let dir = common::TempDir::new("drag-lumping-converge");
    let json = dir.path("c.json");
    let path = common::case_path("baseline.json");
    let (code, out, err) = common::run_binary(
        &[
            "converge",
            path.to_str().unwrap(),
            "--wind",
            "10",
            "--elements",
            "10,20,40",
            "--json",
            &json,
        ],
        None,
    );
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("drag_lumping = element_mean") && out.contains("drag_lumping = node"),
        "{out}"
    );
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let lumpings: Vec<&str> = v["studies"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["drag_lumping"].as_str().unwrap())
        .collect();
    assert_eq!(lumpings, ["element_mean", "node"]);
    assert!(v["studies"][1]["rows"][4]["zeta_limit"].is_number());
}
