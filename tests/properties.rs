//! Property tests: random valid cases within physical ranges never panic and never put a
//! NaN into a result; random byte mutations of a valid case file never panic (they parse
//! and validate, or are rejected with an error).

mod common;

use aerostab::model::{parse_case, Model};
use aerostab::report::json::AnalyzeReport;
use proptest::prelude::*;

fn baseline_text() -> String {
    std::fs::read_to_string(common::case_path("baseline.json")).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, .. ProptestConfig::default() })]

    #[test]
    fn valid_cases_never_panic_or_produce_nan(
        mass in 250.0f64..450.0,
        length in 30.0f64..600.0,
        elements in 2usize..16,
        pitch in -10.0f64..0.0,
        cross_flow in 0.2f64..1.0,
        lift_slope in 1.0f64..3.0,
        relative in any::<bool>(),
        rule in 0usize..4,
        wind in 0.0f64..25.0,
    ) {
        let rules = ["trim_tension", "element_mass", "moordyn", "kelvin_voigt"];
        let overrides = vec![
            format!("aerostat.mass={mass}"),
            format!("tether.length={length}"),
            format!("tether.elements={elements}"),
            format!("aerostat.attachment.pitch_deg={pitch}"),
            format!("aerostat.hull.cross_flow_drag={cross_flow}"),
            format!("aerostat.fins.lift_slope={lift_slope}"),
            format!("aerostat.added_mass.form={}", if relative { "relative" } else { "inertial" }),
            format!("tether.damping_rule={}", rules[rule]),
        ];
        let case = parse_case(&baseline_text(), "baseline", &overrides).expect("inside the physical ranges");
        let model = Model::from_case(&case).expect("a parsed case builds");
        match aerostab::analysis::analyze(&model, wind, &case.settings) {
            Ok(a) => {
                for m in a.modes() {
                    prop_assert!(m.eigenvalue.iter().all(|v| v.is_finite()), "{}: {:?}", m.name, m.eigenvalue);
                    for v in [m.metrics.zeta, m.metrics.period_n, m.metrics.period_d].into_iter().flatten() {
                        prop_assert!(v.is_finite());
                    }
                    prop_assert!(m.confidence.is_finite());
                }
                let json = AnalyzeReport::new(&case, &a).to_json();
                prop_assert!(!json.contains("NaN"));
            }
            // No trim is an outcome with a reason (weak fins diverge in pitch at high U);
            // a failure anywhere after the trim would be a bug.
            Err(e @ aerostab::analysis::AnalysisError::NoTrim { .. }) => {
                prop_assert!(e.to_string().contains(" m/s"), "{e}");
            }
            Err(e) => prop_assert!(false, "analysis failed after the trim for {overrides:?} at U = {wind}: {e}"),
        }
    }

    #[test]
    fn mutated_case_files_never_panic(
        edits in proptest::collection::vec((0usize..4000, any::<u8>()), 1..8),
        cut in proptest::option::of(0usize..4000),
    ) {
        let mut bytes = baseline_text().into_bytes();
        for (pos, byte) in edits {
            let i = pos % bytes.len();
            bytes[i] = byte;
        }
        if let Some(c) = cut {
            bytes.truncate(c % bytes.len());
        }
        let text = String::from_utf8_lossy(&bytes);
        // Either a valid case or an error naming what is wrong; nothing else.
        match parse_case(&text, "mutated", &[]) {
            Ok(case) => {
                prop_assert!(Model::from_case(&case).is_ok());
            }
            Err(e) => prop_assert!(!e.to_string().is_empty()),
        }
    }
}
