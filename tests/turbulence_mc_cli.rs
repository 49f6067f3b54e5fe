//! `aerostab simulate … --turbulence` through the binary: the report folder, and the
//! refusals (no stationary response: exit 1 with the response's sentence; bad options and
//! a job past its budget: exit 2 naming the option).

mod common;

use common::{case_path, run_binary, TempDir};

fn baseline() -> String {
    case_path("baseline.json").to_string_lossy().into_owned()
}

#[test]
fn writes_the_report_folder_and_prints_the_table() {
    let tmp = TempDir::new("turbulence-mc-cli");
    let out = tmp.path("mc");
    let case = baseline();
    let (code, stdout, stderr) = run_binary(
        &[
            "simulate",
            &case,
            "--wind",
            "10",
            "--turbulence",
            "--set",
            "tether.elements=5",
            "--records",
            "2",
            "--duration",
            "2",
            "--intensities",
            "0.01,0.02",
            "--out",
            &out,
        ],
        None,
    );
    assert_eq!(code, 0, "{stderr}");
    assert!(
        stdout.contains("burn-in 477.8 s per record: 5 × τ = 95.54 s (lateral.pendulum)"),
        "{stdout}"
    );
    assert!(stdout.contains("I_u = 0.02000"), "{stdout}");
    let dir = std::path::Path::new(&out);
    let text = std::fs::read_to_string(dir.join("turbulence.txt")).unwrap();
    assert!(stdout.starts_with(&text), "the printed table is turbulence.txt");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("turbulence.json")).unwrap()).unwrap();
    let mc = &json["monte_carlo"];
    assert_eq!(mc["settings"]["records"], 2);
    assert_eq!(mc["runs"].as_array().unwrap().len(), 2);
    assert!(mc["runs"][0]["outputs"][0]["paired_difference"]["ci95"].is_number());
    let csv = std::fs::read_to_string(dir.join("turbulence.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "intensity [-]");
    assert_eq!(lines.clone().count(), 2 * 14, "2 intensities × 14 outputs");
    assert!(lines.all(|l| l.split(',').count() == header.len()));
}

#[test]
fn an_unstable_point_has_no_stationary_response() {
    let case = case_path("tether-100m.json").to_string_lossy().into_owned();
    let (code, _, stderr) = run_binary(&["simulate", &case, "--wind", "6", "--turbulence"], None);
    assert_eq!(code, 1, "{stderr}");
    assert!(stderr.contains("no stationary response at U = 6 m/s: mode"), "{stderr}");
    assert!(stderr.contains("unstable"), "{stderr}");
}

/// Exit 2 with the option named.
fn refused(extra: &[&str], expect: &str) {
    let case = baseline();
    let mut args = vec!["simulate", &case, "--wind", "10", "--set", "tether.elements=5"];
    args.extend_from_slice(extra);
    let (code, _, stderr) = run_binary(&args, None);
    assert_eq!(code, 2, "{extra:?}: {stderr}");
    assert!(stderr.contains(expect), "{extra:?}: `{expect}` not in {stderr}");
}

#[test]
fn bad_options_and_a_job_past_its_budget_are_refused() {
    refused(&["--turbulence", "--records", "1"], "--records: must be 2");
    refused(&["--turbulence", "--records", "many"], "--records");
    refused(
        &["--turbulence", "--intensities", "0.01,x"],
        "--intensities 0.01,x: `x` is not a number",
    );
    refused(
        &["--turbulence", "--intensities", "0.08,0.01"],
        "--intensities: must increase",
    );
    refused(
        &["--turbulence", "--intensities", "0"],
        "--intensities: each must be in (0, 0.5]",
    );
    refused(
        &["--turbulence", "--intensities", "0.6"],
        "--intensities: each must be in (0, 0.5]",
    );
    refused(
        &["--turbulence", "--duration", "-1"],
        "--duration: must be a finite number > 0 s",
    );
    refused(&["--records", "4"], "--turbulence");
    refused(&["--turbulence", "--perturb", "x=1"], "--perturb");
    refused(&["--turbulence", "--records", "100000"], "state-steps");
}
