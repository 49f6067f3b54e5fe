//! `aerostab check` as a CI user relies on it (issue 11): deviations in the tolerance's
//! unit, failing checks named in the summary, unknown mode names as bad input, stability
//! checks (with validity warnings disqualifying), `--fail-on-unstable`, aligned columns,
//! and `--set` applied and recorded with the case file's hash.

mod common;

use common::tolerance::BISECTED_SPEED;
use common::{case_path, run_binary, TempDir};

/// The report's relative deviation [%] against (got − 40)/40 × 100 recomputed here from the
/// printed `got`: the same f64 formula on the same numbers. Measured exactly 0.
const DEVIATION_PERCENT: f64 = 1e-9;

/// The baseline's least ζ over [4, 20] m/s against 0.0122, the value quoted in the note of
/// the `min_zeta` check in `cases/baseline.json` ("zeta = 0.0122 at 4 m/s", three significant
/// figures, ±5e-5): 5e-4 is ten printed digits, room for the grid's sampling of the minimum.
/// Measured 0.0121554.
const QUOTED_MIN_ZETA: f64 = 5e-4;

fn check(args: &[&str]) -> (i32, String, String) {
    run_binary(
        &[&["check"], args].concat(),
        Some(std::path::Path::new(env!("CARGO_MANIFEST_DIR"))),
    )
}

fn baseline_json() -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(case_path("baseline.json")).unwrap()).unwrap()
}

fn write(dir: &TempDir, name: &str, doc: &serde_json::Value) -> String {
    let path = dir.path(name);
    std::fs::write(&path, serde_json::to_string_pretty(doc).unwrap()).unwrap();
    path
}

fn read_json(path: &str) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn stability(kind: &str, from: f64, to: f64, step: f64) -> serde_json::Value {
    serde_json::json!({"kind": kind, "wind_range": [from, to], "wind_step": step, "source": "test"})
}

#[test]
fn a_miss_is_shown_in_the_tolerances_unit_and_named_in_the_summary() {
    let dir = TempDir::new("check-units");
    let mut doc = baseline_json();
    // The model gives 45.75 s; 40 s is a 14.4 % miss of a 5 % tolerance.
    doc["checks"][0]["period_s"] = serde_json::json!(40.0);
    // An absolute tolerance: 1.76 s against 1.70 ± 0.01 s.
    doc["checks"][2]["period_s"] = serde_json::json!(1.70);
    doc["checks"][2]["tolerance_pct"] = serde_json::Value::Null;
    doc["checks"][2]["tolerance_abs"] = serde_json::json!(0.01);
    let file = write(&dir, "miss.json", &doc);
    let json = dir.path("r.json");
    let (code, out, err) = check(&[&file, "--json", &json]);
    assert_eq!(code, 1, "{out}{err}");
    let line = out
        .lines()
        .find(|l| l.contains("longitudinal pendulum τ_n [s] at U = 1 m/s"))
        .unwrap();
    assert!(
        line.contains("+14.37 %") && line.contains(" 5 %") && line.contains("FAIL"),
        "{line}"
    );
    let line = out
        .lines()
        .find(|l| l.contains("longitudinal tether_harmonic_1 τ_n [s] at U = 1 m/s"))
        .unwrap();
    assert!(line.contains("+0.0565 s") && line.contains("0.01 s"), "{line}");
    // The summary names both failing checks, by case and name.
    let tail = out
        .split("2 failed\nfailed:\n")
        .nth(1)
        .unwrap_or_else(|| panic!("{out}"));
    assert!(
        tail.contains("  baseline: longitudinal pendulum τ_n [s] at U = 1 m/s\n"),
        "{out}"
    );
    assert!(
        tail.contains("  baseline: longitudinal tether_harmonic_1 τ_n [s] at U = 1 m/s\n"),
        "{out}"
    );

    let doc = read_json(&json);
    let r = &doc["results"][0];
    assert_eq!(r["deviation"]["kind"], "relative");
    assert_eq!(r["deviation"]["unit"], "%");
    let dev = r["deviation"]["value"].as_f64().unwrap();
    let got = r["got"].as_f64().unwrap();
    assert!((dev - (got - 40.0) / 40.0 * 100.0).abs() < DEVIATION_PERCENT, "{r}");
    assert_eq!(
        r["tolerance"],
        serde_json::json!({"value": 5.0, "kind": "relative", "unit": "%"})
    );
    let r = &doc["results"][2];
    assert_eq!(r["deviation"]["kind"], "absolute");
    assert_eq!(r["deviation"]["unit"], "s");
    assert_eq!(
        r["tolerance"],
        serde_json::json!({"value": 0.01, "kind": "absolute", "unit": "s"})
    );
    assert_eq!(doc["summary"]["failed"], 2);
    let failing = doc["summary"]["failing"].as_array().unwrap();
    assert_eq!(failing[0]["case"], "baseline");
    assert_eq!(failing[0]["check"], "longitudinal pendulum τ_n [s] at U = 1 m/s");
    assert_eq!(
        failing[1]["check"],
        "longitudinal tether_harmonic_1 τ_n [s] at U = 1 m/s"
    );
}

#[test]
fn a_mode_name_the_classifier_never_gives_is_bad_input_before_any_analysis() {
    let dir = TempDir::new("check-typo");
    let mut doc = baseline_json();
    doc["checks"][1]["mode"] = serde_json::json!("pendulm");
    let typo = write(&dir, "typo.json", &doc);
    // A good case first: nothing of it may run (no table on stdout) before the typo is found.
    let (code, out, err) = check(&["cases/tether-100m.json", &typo]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(out.is_empty(), "{out}");
    assert!(err.contains("checks.1.mode: unknown mode `pendulm`"), "{err}");
    assert!(
        err.contains("pendulum, pitch, roll, yaw, axial_spring, tether_harmonic_<k>"),
        "{err}"
    );
}

#[test]
fn tether_33m_fails_with_fail_on_unstable_naming_its_range() {
    let (code, out, err) = check(&["cases/tether-33m.json"]);
    assert_eq!(code, 0, "{out}{err}");
    let dir = TempDir::new("check-33m");
    let json = dir.path("r.json");
    let (code, out, err) = check(&["--fail-on-unstable", "cases/tether-33m.json", "--json", &json]);
    assert_eq!(code, 1, "{out}{err}");
    let line = out
        .lines()
        .find(|l| l.contains("no unstable mode over the default sweep U ∈ [0, 20] m/s"))
        .unwrap_or_else(|| panic!("{out}"));
    assert!(line.contains("FAIL: unstable: lateral pendulum from"), "{line}");
    let doc = read_json(&json);
    assert_eq!(doc["fail_on_unstable"], true);
    let failing = doc["summary"]["failing"].as_array().unwrap();
    assert_eq!(failing.len(), 1, "{failing:?}");
    let r = doc["results"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["source"] == "--fail-on-unstable")
        .unwrap();
    let range = &r["unstable_ranges"][0];
    assert_eq!(range["mode"], "pendulum");
    // README: 3.38–17.27 m/s, bisected to 0.01 m/s.
    assert!(
        (range["from"].as_f64().unwrap() - 3.38).abs() < BISECTED_SPEED,
        "{range}"
    );
    assert!(
        (range["to"].as_f64().unwrap() - 17.27).abs() < BISECTED_SPEED,
        "{range}"
    );
}

#[test]
fn a_stability_check_finds_the_bisected_window_and_fails_on_overload() {
    let dir = TempDir::new("check-stability");
    let mut doc = baseline_json();
    doc["checks"] = serde_json::json!([
        // Grid 0, 1, 1.4: only the last point is unstable; the bisected range starts at 1.37.
        stability("no_unstable", 0.0, 1.4, 1.0),
        // Stable from 4 m/s, but the tether is overloaded from 57 m/s (safety factor < 1).
        stability("no_unstable", 4.0, 100.0, 1.0),
        // ζ ≥ 0.01 holds from 4 m/s, not over [3, 20].
        {"kind": "min_zeta", "wind_range": [3.0, 20.0], "zeta_min": 0.01, "source": "test"},
        {"kind": "min_zeta", "wind_range": [4.0, 20.0], "zeta_min": 0.01, "source": "test"},
    ]);
    let file = write(&dir, "stability.json", &doc);
    let json = dir.path("r.json");
    let (code, out, err) = check(&[&file, "--json", &json]);
    assert_eq!(code, 1, "{out}{err}");
    let doc = read_json(&json);
    let r = &doc["results"];
    assert_eq!(r[0]["kind"], "no_unstable");
    assert_eq!(r[0]["passed"], false);
    let from = r[0]["unstable_ranges"][0]["from"].as_f64().unwrap();
    assert!((from - 1.37).abs() < BISECTED_SPEED && from > 1.0, "{}", r[0]);
    assert_eq!(r[1]["passed"], false);
    let reason = r[1]["reason"].as_str().unwrap();
    assert!(reason.starts_with("overload at U = 57"), "{reason}");
    assert!(reason.contains("safety factor"), "{reason}");
    assert!(reason.contains("strain_limit"), "{reason}");
    assert!(!reason.contains("unstable"), "{reason}");
    assert_eq!(r[1]["over"]["speeds"], 97);
    // Each warning has its machine-readable kind, as a validity warning does.
    let warnings = r[1]["warnings"].as_array().unwrap();
    assert_eq!(warnings[0]["kind"], "overload", "{warnings:?}");
    assert!(
        warnings[0]["message"]
            .as_str()
            .unwrap()
            .starts_with("overload at U = 57"),
        "{warnings:?}"
    );
    assert_eq!(warnings[1]["kind"], "strain_limit", "{warnings:?}");
    assert_eq!(r[2]["passed"], false);
    assert!(r[2]["got"].as_f64().unwrap() < 0.0, "{}", r[2]);
    assert_eq!(r[2]["over"]["step"], 0.5, "the default step");
    assert_eq!(r[3]["passed"], true, "{}", r[3]);
    assert!(
        (r[3]["got"].as_f64().unwrap() - 0.0122).abs() < QUOTED_MIN_ZETA,
        "{}",
        r[3]
    );
    assert_eq!(r[3]["deviation"]["kind"], "absolute");
}

#[test]
fn check_cases_passes_every_committed_stability_statement_in_aligned_columns() {
    let (code, out, err) = check(&["cases/"]);
    assert_eq!(code, 0, "{out}{err}");
    for case in [
        "baseline",
        "cross-flow-0.28",
        "pitch-1deg",
        "pitch-7deg",
        "tether-100m",
        "tether-33m",
    ] {
        assert!(
            out.lines().any(|l| l.starts_with(&format!("{case} "))
                && l.contains("no unstable mode over U ∈")
                && l.ends_with("PASS")),
            "{case}: {out}"
        );
    }
    let table: Vec<&str> = out.lines().take_while(|l| *l != "sources:").collect();
    assert!(table.len() > 70);
    // The source column ends at the same character on every row, header included.
    let end = |l: &str| {
        let b = l.find("  [").or_else(|| l.find("  src")).unwrap();
        let cell_end = l[b + 2..].find(' ').unwrap() + b + 2;
        l[..cell_end].chars().count()
    };
    let first = end(table[0]);
    for l in &table {
        assert_eq!(end(l), first, "misaligned row:\n{l}\n{}", table[0]);
    }
}

#[test]
fn set_is_applied_and_recorded_with_the_case_files_hash() {
    let dir = TempDir::new("check-set");
    let json = dir.path("r.json");
    let (code, out, err) = check(&["cases/baseline.json", "--set", "tether.length=100", "--json", &json]);
    // A 100 m tether does not have the 300 m tether's thesis periods: the override ran.
    assert_eq!(code, 1, "{out}{err}");
    let doc = read_json(&json);
    assert!(
        doc.get("overrides").is_none(),
        "overrides are in each input's provenance"
    );
    let bytes = std::fs::read(case_path("baseline.json")).unwrap();
    let input = &doc["inputs"][0];
    assert_eq!(input["case"], "baseline");
    // The same record as every other command's `provenance`.
    let expected = aerostab::model::Provenance::from_file(
        std::path::Path::new("cases/baseline.json"),
        &bytes,
        &["tether.length=100".to_string()],
    );
    assert_eq!(input["provenance"], serde_json::to_value(&expected).unwrap());
    assert_eq!(
        input["provenance"]["overrides"],
        serde_json::json!([{"key": "tether.length", "value": "100"}])
    );
    let (code, _, err) = check(&["cases/baseline.json", "--set", "tether.lenght=100"]);
    assert_eq!(code, 2, "{err}");
}

#[test]
fn a_reference_check_on_a_mode_the_chain_does_not_resolve_says_so() {
    let dir = TempDir::new("check-unresolved");
    let mut doc = baseline_json();
    // At n = 10 the fifth lateral harmonic is far from its continuum value.
    doc["checks"] = serde_json::json!([
        {"block": "lateral", "mode": "tether_harmonic_5", "wind_speed": 1.0, "period_s": 10.0,
         "tolerance_pct": 5.0, "source": "test"},
        {"block": "longitudinal", "mode": "pendulum", "wind_speed": 1.0, "period_s": 45.75,
         "tolerance_pct": 5.0, "source": "test"},
    ]);
    let file = write(&dir, "unresolved.json", &doc);
    let json = dir.path("r.json");
    let (code, out, err) = check(&[&file, "--json", &json]);
    assert_eq!(code, 1, "{out}{err}");
    let line = out
        .lines()
        .find(|l| l.contains("lateral tether_harmonic_5 τ_n [s] at U = 1 m/s"))
        .unwrap_or_else(|| panic!("{out}"));
    assert!(line.contains("(unresolved)"), "{line}");
    assert!(
        line.contains("FAIL: the tether's element count does not resolve"),
        "{line}"
    );
    let doc = read_json(&json);
    let r = &doc["results"];
    assert_eq!(r[0]["resolved"], false, "{}", r[0]);
    assert!(
        r[0]["reason"]
            .as_str()
            .unwrap()
            .contains("expected discretization error"),
        "{}",
        r[0]
    );
    assert_eq!(r[1]["resolved"], true, "{}", r[1]);
    assert_eq!(r[1]["passed"], true, "{}", r[1]);
}
