//! Validation at the library boundary: a case handed straight to `Model::from_case`, or
//! settings to `Settings::validated`, is checked by the same rules a case file is, and bad
//! data is an `Err` naming the field and the rule — never a panic later. The library
//! entries that take a `Case` (`compare::sweep_all`, `check::run_checks`,
//! `converge::converge`, `bench::bench`) propagate it.

use std::path::Path;

use aerostab::model::case::DragLumping;
use aerostab::model::{load_case, parse_case, Case, CaseError, Model, Problem};
use aerostab::settings::{SettingProblem, Settings, SettingsError};

fn baseline_path() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/baseline.json")
}

fn baseline() -> Case {
    load_case(&baseline_path(), &[]).expect("baseline case loads")
}

/// The problems of an `Invalid` error, else a failure naming what came instead.
fn problems(result: Result<Model, CaseError>) -> Vec<Problem> {
    match result {
        Err(CaseError::Invalid { path, problems }) => {
            assert_eq!(path, "case \"baseline\"", "the error names the case");
            problems
        }
        Err(other) => panic!("expected CaseError::Invalid, got {other}"),
        Ok(_) => panic!("an invalid case built a model"),
    }
}

#[test]
fn a_valid_case_builds_the_model_the_loader_gives() {
    let case = baseline();
    let model = Model::from_case(&case).expect("the baseline is valid");
    assert_eq!(model.tether().elements, case.tether.as_ref().unwrap().elements);
    assert_eq!(model.tether().length, case.tether.as_ref().unwrap().length);
    assert!(model.aerostat().inertia_inverse.iter().all(|v| v.is_finite()));
}

#[test]
fn negative_tether_length_is_an_error_naming_the_field() {
    let mut case = baseline();
    case.tether.as_mut().unwrap().length = -5.0;
    let p = problems(Model::from_case(&case));
    assert!(
        p.iter()
            .any(|p| p.field == "tether.length" && p.rule == "must be > 0, got -5"),
        "{p:?}"
    );
}

#[test]
fn neither_attachment_x_nor_pitch_is_an_error_naming_the_field() {
    let mut case = baseline();
    case.aerostat.as_mut().unwrap().attachment.x = None;
    case.aerostat.as_mut().unwrap().attachment.pitch_deg = None;
    let p = problems(Model::from_case(&case));
    assert_eq!(p.len(), 1, "{p:?}");
    assert_eq!(p[0].field, "aerostat.attachment");
    assert!(p[0].rule.contains("exactly one of `x`"), "{}", p[0].rule);
}

#[test]
fn a_singular_inertia_tensor_is_an_error_not_a_panic() {
    let mut case = baseline();
    let i = case.aerostat.as_ref().unwrap().inertia.clone();
    case.aerostat.as_mut().unwrap().inertia.ixz = (i.ixx * i.izz).sqrt();
    let p = problems(Model::from_case(&case));
    assert!(p.iter().any(|p| p.field == "aerostat.inertia.ixz"), "{p:?}");
}

#[test]
fn model_from_case_gives_the_problems_a_case_file_gets() {
    // The same rules, in the same order, as `parse_case` with the same `--set`.
    let text = std::fs::read_to_string(baseline_path()).unwrap();
    let sets = [
        "tether.length=-5".to_string(),
        "settings.trim.max_newton_iterations=0".to_string(),
    ];
    let from_file = match parse_case(&text, "baseline", &sets) {
        Err(CaseError::Invalid { problems, .. }) => problems,
        other => panic!("expected CaseError::Invalid, got {other:?}"),
    };
    let mut case = baseline();
    case.tether.as_mut().unwrap().length = -5.0;
    case.settings.trim.max_newton_iterations = 0;
    assert_eq!(problems(Model::from_case(&case)), from_file);
}

#[test]
fn default_settings_are_valid() {
    assert_eq!(Settings::default().problems(), vec![]);
    assert_eq!(Settings::default().validated(), Ok(Settings::default()));
}

#[test]
fn invalid_settings_are_an_error_naming_each_field() {
    let mut s = Settings::default();
    s.linearize.step_angle = 1e-16;
    s.trim.max_newton_iterations = 0;
    s.modes.dominance = f64::NAN;
    let e: SettingsError = s.validated().expect_err("three rules are broken");
    let fields: Vec<&str> = e.problems.iter().map(|p| p.field.as_str()).collect();
    assert_eq!(
        fields,
        [
            "settings.trim.max_newton_iterations",
            "settings.linearize.step_angle",
            "settings.modes.dominance",
        ]
    );
    assert_eq!(
        e.problems[0],
        SettingProblem {
            field: "settings.trim.max_newton_iterations".into(),
            rule: "must be at least 1".into(),
        }
    );
    let text = e.to_string();
    assert!(
        text.starts_with("settings: 3 problem(s):\n  - settings.trim.max_newton_iterations: must be at least 1"),
        "{text}"
    );
    assert!(
        text.contains("settings.modes.dominance: must be a finite number"),
        "{text}"
    );
}

#[test]
fn case_validation_reports_the_settings_problems() {
    let mut case = baseline();
    case.settings.report.zeta_resolution = 0.5;
    let p = problems(Model::from_case(&case));
    let from_settings = case.settings.problems();
    assert_eq!(from_settings.len(), 1);
    assert_eq!(p.len(), 1, "{p:?}");
    assert_eq!(
        (p[0].field.as_str(), p[0].rule.as_str()),
        (from_settings[0].field.as_str(), from_settings[0].rule.as_str())
    );
    assert_eq!(p[0].field, "settings.report.zeta_resolution");
}

#[test]
fn compare_refuses_an_invalid_configuration_before_any_sweep() {
    let mut c = aerostab::compare::configuration(&baseline_path(), "bad".into(), vec![]).unwrap();
    c.case.tether.as_mut().unwrap().length = -5.0;
    use aerostab::compare::CompareError;
    use aerostab::trim::system::SystemError;
    match aerostab::compare::sweep_all(vec![c], &[0.0]) {
        Err(CompareError::System(SystemError::Case(e))) if matches!(*e, CaseError::Invalid { .. }) => {
            let CaseError::Invalid { problems, .. } = &*e else {
                unreachable!()
            };
            assert!(problems.iter().any(|p| p.field == "tether.length"), "{problems:?}")
        }
        Err(other) => panic!("expected CaseError::Invalid, got {other}"),
        Ok(_) => panic!("an invalid configuration was swept"),
    }
}

#[test]
fn run_checks_reports_an_invalid_case_as_one_invalid_result() {
    let mut case = baseline();
    case.tether.as_mut().unwrap().length = -5.0;
    let results = aerostab::check::run_checks(&case, true);
    assert_eq!(results.len(), 1);
    assert_eq!(results[0].kind, "invalid");
    assert!(!results[0].passed);
    let reason = results[0].reason.as_deref().unwrap_or_default();
    assert!(reason.contains("tether.length: must be > 0"), "{reason}");
}

#[test]
fn converge_lists_an_invalid_case_as_a_failure_per_count() {
    let mut case = baseline();
    case.tether.as_mut().unwrap().length = -5.0;
    let c = aerostab::converge::converge(&case, 5.0, &[5, 10], &[DragLumping::Node]);
    let failures = &c.studies[0].failures;
    assert_eq!(failures.len(), 2, "{failures:?}");
    for (n, e) in failures {
        match e {
            aerostab::converge::ConvergeError::Case { elements, source, .. } => {
                assert_eq!(elements, n);
                assert!(source.to_string().contains("tether.length"), "{source}");
            }
            other => panic!("expected ConvergeError::Case, got {other}"),
        }
    }
}

#[test]
fn bench_refuses_an_invalid_case() {
    let mut case = baseline();
    case.tether.as_mut().unwrap().length = -5.0;
    match aerostab::bench::bench(&case, &[5], 0) {
        Err(aerostab::bench::BenchError::Case { elements: 5, source }) => {
            assert!(source.to_string().contains("tether.length"), "{source}")
        }
        Err(other) => panic!("expected BenchError::Case, got {other}"),
        Ok(_) => panic!("an invalid case was timed"),
    }
}
