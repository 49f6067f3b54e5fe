//! The `aerostab` binary as a user runs it: output, files, exit codes.

mod common;

/// The binary run from the repository root (`common::run_binary`).
fn aerostab(args: &[&str]) -> (i32, String, String) {
    common::run_binary(args, Some(std::path::Path::new(env!("CARGO_MANIFEST_DIR"))))
}

/// The reported coupling between the blocks, relative to max|A|: finite-difference round-off
/// of entries that are exactly zero at a mirror-symmetric trim (the ~1e-8 plateau of
/// `COUPLING_RELATIVE` in tests/linearization.rs, same value, same reason). Measured
/// 2.7e-15 (`analyze cases/baseline.json` at U = 5 m/s).
const COUPLING_RELATIVE: f64 = 1e-6;

fn temp_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("aerostab-test-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn analyze_prints_the_named_modes_of_both_blocks() {
    let (code, out, err) = aerostab(&["analyze", "cases/baseline.json", "--wind", "1"]);
    assert_eq!(code, 0, "{err}");
    for needle in [
        "Trim: Converged",
        "Longitudinal block",
        "Lateral block",
        "pendulum",
        "pitch",
        "roll",
        "axial_spring",
        "tether_harmonic_1",
        "tether_harmonic_2",
        "safety factor",
    ] {
        assert!(out.contains(needle), "missing `{needle}` in:\n{out}");
    }
    assert!(!out.contains("NaN") && !out.contains("inf"), "{out}");
}

#[test]
fn json_report_has_the_documented_fields() {
    let dir = temp_dir("json");
    let path = dir.join("report.json");
    let (code, _, err) = aerostab(&[
        "analyze",
        "cases/baseline.json",
        "--wind",
        "5",
        "--json",
        path.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(!text.contains("NaN"));
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["wind_speed"], 5.0);
    for key in ["status", "residual", "pitch_deg", "aerostat_position", "top_tension"] {
        assert!(!v["trim"][key].is_null(), "trim.{key}");
    }
    assert_eq!(v["trim"]["status"], "converged");
    assert!(v["coupling"]["relative"].as_f64().unwrap() < COUPLING_RELATIVE);
    // `blocks` is a list with names, in block order.
    assert_eq!(v["blocks"][0]["name"], "longitudinal");
    assert_eq!(v["blocks"][1]["name"], "lateral");
    assert_eq!(v["blocks"].as_array().unwrap().len(), 2);
    assert!(
        v.get("payload").is_none() && v.get("lines").is_none(),
        "single tether: no payload"
    );
    let long = v["blocks"][0]["eigenvalues"].as_array().unwrap();
    let lat = v["blocks"][1]["eigenvalues"].as_array().unwrap();
    assert_eq!(long.len() + lat.len(), 66);
    let modes = v["modes"].as_array().unwrap();
    for m in modes {
        for key in [
            "block",
            "name",
            "omega_n",
            "zeta",
            "period_n",
            "period_d",
            "eigenvalue",
            "energy_shares",
            "confidence",
        ] {
            assert!(m.get(key).is_some(), "mode field {key}");
        }
    }
    assert!(modes.iter().any(|m| m["name"] == "pendulum" && m["block"] == "lateral"));
    assert_eq!(v["case"]["name"], "baseline");
    assert!(v["settings"]["trim"]["residual_tolerance"].is_number());
    assert!(!v["references"].as_array().unwrap().is_empty());
}

#[test]
fn matrix_export_reads_back_with_its_state_names() {
    let dir = temp_dir("npy");
    let path = dir.join("a.npy");
    let (code, _, err) = aerostab(&[
        "analyze",
        "cases/baseline.json",
        "--wind",
        "2",
        "--export-matrix",
        path.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let bytes = std::fs::read(&path).unwrap();
    let npy = npyz::NpyFile::new(&bytes[..]).unwrap();
    assert_eq!(npy.shape(), &[66, 66]);
    let data: Vec<f64> = npy.into_vec().unwrap();
    assert!(data.iter().all(|x| x.is_finite()) && data.iter().any(|x| *x != 0.0));
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("a.states.json")).unwrap()).unwrap();
    assert_eq!(meta["states"].as_array().unwrap().len(), 66);
    assert_eq!(meta["states"][0], "node1.x");
    assert_eq!(meta["longitudinal"].as_array().unwrap().len(), 42);
    // Row node1.vz, column node1.z: −2k/m at U = 0 is close to it here (C order).
    let k = meta["states"]
        .as_array()
        .unwrap()
        .iter()
        .position(|s| s == "node1.vz")
        .unwrap();
    assert!(data[k * 66 + 2] < -1e4, "d(node1.vz)/d(node1.z) = {}", data[k * 66 + 2]);
}

#[test]
fn bad_input_exits_2_naming_the_field() {
    let dir = temp_dir("bad");
    let broken = dir.join("broken.json");
    std::fs::write(&broken, "{ \"name\": \"x\",\n  \"environment\": }").unwrap();
    let cases: Vec<(Vec<String>, &str)> = vec![
        (vec!["--set".into(), "tether.lenght=100".into()], "lenght"),
        (vec!["--set".into(), "tether.length=-5".into()], "tether.length"),
        (vec!["--set".into(), "tether.length".into()], "key=value"),
        (vec!["--set".into(), "tether.elements=abc".into()], "elements"),
        (vec!["--set".into(), "aerostat.mass=700".into()], "lighter than air"),
        (
            vec!["--set".into(), "aerostat.fins.stall_angle_deg=95".into()],
            "stall_angle_deg",
        ),
        (vec!["--set".into(), "aerostat.attachment.x=1.0".into()], "exactly one"),
    ];
    for (extra, needle) in cases {
        let mut args = vec!["analyze", "cases/baseline.json", "--wind", "1"];
        args.extend(extra.iter().map(String::as_str));
        let (code, _, err) = aerostab(&args);
        assert_eq!(code, 2, "{extra:?}: {err}");
        assert!(err.contains(needle), "{extra:?}: `{needle}` not in {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
    let (code, _, err) = aerostab(&["analyze", broken.to_str().unwrap(), "--wind", "1"]);
    assert_eq!(code, 2);
    assert!(err.contains(":2:"), "line number expected: {err}");
    let (code, _, err) = aerostab(&["analyze", "cases/baseline.json", "--wind", "-3"]);
    assert_eq!(code, 2, "{err}");
    let (code, _, _) = aerostab(&["analyze", "cases/none.json", "--wind", "1"]);
    assert_eq!(code, 2);
    // A thread count that is a typo is refused before any thread is made.
    for args in [
        &["sweep", "cases/baseline.json", "--jobs", "100000000"][..],
        &[
            "compare",
            "cases/baseline.json",
            "cases/pitch-7deg.json",
            "--jobs",
            "100000000",
        ][..],
    ] {
        let (code, _, err) = aerostab(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains("--jobs"), "{args:?}: {err}");
    }
}

/// An analysis that cannot be completed (here no trim: an asymmetric centre of buoyancy has
/// no x-z plane equilibrium) exits 1 from every command that needs it, naming the status;
/// it is not bad input (2).
#[test]
fn an_analysis_that_cannot_complete_exits_1() {
    let asymmetric = "aerostat.centre_of_buoyancy.1=0.05";
    for args in [
        &["analyze", "cases/baseline.json", "--wind", "1", "--set", asymmetric][..],
        &[
            "bench",
            "cases/baseline.json",
            "--elements",
            "10",
            "--sweep-up-to",
            "0",
            "--set",
            asymmetric,
        ][..],
    ] {
        let (code, _, err) = aerostab(args);
        assert_eq!(code, 1, "{args:?}: {err}");
        assert!(err.contains("no trim at U = "), "{args:?}: {err}");
        assert!(err.contains(": not_symmetric: "), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

#[test]
fn every_shipped_case_analyzes() {
    for entry in std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/cases")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().and_then(|e| e.to_str()) != Some("json") {
            continue;
        }
        let (code, out, err) = aerostab(&["analyze", path.to_str().unwrap(), "--wind", "10"]);
        assert_eq!(code, 0, "{}: {err}", path.display());
        assert!(out.contains("Trim: Converged"), "{}", path.display());
    }
}

#[test]
fn compare_with_two_cases_produces_both_series() {
    let dir = temp_dir("compare").join("out");
    let (code, out, err) = aerostab(&[
        "compare",
        "cases/baseline.json",
        "cases/tether-100m.json",
        "--wind",
        "0:10:2",
        "--at",
        "2,10",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("baseline") && out.contains("tether-100m"), "{out}");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("report.json")).unwrap()).unwrap();
    assert_eq!(v["configurations"].as_array().unwrap().len(), 2);
    let modes = v["modes"].as_array().unwrap();
    assert!(modes.iter().any(|m| m["name"] == "pendulum" && m["block"] == "lateral"));
    for m in modes {
        assert_eq!(m["rows"].as_array().unwrap().len(), 2, "{}", m["name"]);
    }
    let svg = std::fs::read_to_string(dir.join("compare-damping.svg")).unwrap();
    roxmltree::Document::parse(&svg).unwrap();
    for k in 0..2 {
        let stroke = format!(
            "stroke=\"{}\"",
            aerostab::report::plot::hex(&aerostab::report::plot::color(k))
        );
        assert!(svg.contains(&stroke), "configuration {k} has no series");
    }
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(html.contains("compare-damping.svg") && html.contains("compare-period.svg"));
    let csv = std::fs::read_to_string(dir.join("modes.csv")).unwrap();
    assert!(csv.lines().any(|l| l.starts_with("tether-100m,lateral,")));
}

#[test]
fn sweep_writes_a_report_and_protects_other_folders() {
    let base = temp_dir("sweep");
    let out = base.join("report");
    let (code, text, err) = aerostab(&[
        "sweep",
        "cases/baseline.json",
        "--wind",
        "0,1,2,3,4",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(text.contains("UNSTABLE: lateral pendulum"), "{text}");
    for f in [
        "report.json",
        "modes.csv",
        "index.html",
        "damping.svg",
        "period.svg",
        "root-locus-lateral.svg",
        "root-locus-longitudinal.svg",
    ] {
        assert!(out.join(f).is_file(), "{f}");
    }
    // Replacing an aerostab report is fine; a foreign folder is refused.
    let (code, _, err) = aerostab(&[
        "sweep",
        "cases/baseline.json",
        "--wind",
        "0,1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let foreign = base.join("foreign");
    std::fs::create_dir_all(&foreign).unwrap();
    std::fs::write(foreign.join("thesis.tex"), "keep me").unwrap();
    let (code, _, err) = aerostab(&[
        "sweep",
        "cases/baseline.json",
        "--wind",
        "0,1",
        "--out",
        foreign.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("does not look like an aerostab report"), "{err}");
    assert_eq!(std::fs::read_to_string(foreign.join("thesis.tex")).unwrap(), "keep me");
    for bad in ["0:20:0", "5,1", "a"] {
        let (code, _, err) = aerostab(&[
            "sweep",
            "cases/baseline.json",
            "--wind",
            bad,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(code, 2, "--wind {bad}: {err}");
    }
}

#[test]
fn check_fails_on_a_wrong_expectation_and_on_a_missing_mode() {
    let (code, out, err) = aerostab(&["check", "cases/baseline.json"]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("Lambert") || out.contains("pendulum"));
    let dir = temp_dir("check");
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/cases/baseline.json")).unwrap();
    let mut case: serde_json::Value = serde_json::from_str(&text).unwrap();
    // A deliberately wrong thesis value: 30 s for the 44.4 s longitudinal pendulum.
    case["checks"][0]["period_s"] = serde_json::json!(30.0);
    let wrong = dir.join("wrong.json");
    std::fs::write(&wrong, serde_json::to_string(&case).unwrap()).unwrap();
    let (code, out, _) = aerostab(&["check", wrong.to_str().unwrap()]);
    assert_eq!(code, 1, "{out}");
    assert!(
        out.lines().any(|l| l.contains("pendulum") && l.contains("FAIL")),
        "{out}"
    );
    assert!(out.contains("1 failed"), "{out}");
    // A mode that does not exist fails with its reason, never passes silently.
    case["checks"][0]["period_s"] = serde_json::json!(44.4);
    case["checks"][0]["mode"] = serde_json::json!("tether_harmonic_42");
    let missing = dir.join("missing.json");
    std::fs::write(&missing, serde_json::to_string(&case).unwrap()).unwrap();
    let (code, out, _) = aerostab(&[
        "check",
        missing.to_str().unwrap(),
        "--json",
        dir.join("r.json").to_str().unwrap(),
    ]);
    assert_eq!(code, 1);
    assert!(out.contains("no longitudinal mode named `tether_harmonic_42`"), "{out}");
    let results: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("r.json")).unwrap()).unwrap();
    assert!(results["results"]
        .as_array()
        .unwrap()
        .iter()
        .any(|r| r["passed"] == false));
    // A check without a tolerance is bad input.
    case["checks"][0]["tolerance_pct"] = serde_json::Value::Null;
    let bad = dir.join("bad.json");
    std::fs::write(&bad, serde_json::to_string(&case).unwrap()).unwrap();
    let (code, _, err) = aerostab(&["check", bad.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("checks.0"), "{err}");
}

#[test]
fn simulate_converge_and_fd_study_run_from_the_command_line() {
    let dir = temp_dir("sim").join("out");
    let (code, out, err) = aerostab(&[
        "simulate",
        "cases/baseline.json",
        "--wind",
        "10",
        "--duration",
        "20",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("agreement") && out.contains("RK4"), "{out}");
    for f in ["report.json", "response.csv", "response.svg"] {
        assert!(dir.join(f).is_file(), "{f}");
    }
    let svg = std::fs::read_to_string(dir.join("response.svg")).unwrap();
    roxmltree::Document::parse(&svg).unwrap();
    let csv = std::fs::read_to_string(dir.join("response.csv")).unwrap();
    assert!(csv.starts_with("t [s],x_linear [m],x_nonlinear [m],y_linear [m]"));
    assert_eq!(csv.lines().count(), 202);
    let (code, _, err) = aerostab(&[
        "simulate",
        "cases/baseline.json",
        "--wind",
        "10",
        "--perturb",
        "q=1",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    let (code, out, err) = aerostab(&[
        "converge",
        "cases/baseline.json",
        "--wind",
        "1",
        "--elements",
        "5,10,20",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("tether_harmonic_1") && out.contains("limit"), "{out}");
    let (code, _, _) = aerostab(&["converge", "cases/baseline.json", "--wind", "1", "--elements", "10"]);
    assert_eq!(code, 2);
    let (code, out, err) = aerostab(&["analyze", "cases/baseline.json", "--wind", "1", "--fd-study"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("FD step study"), "{out}");
}
