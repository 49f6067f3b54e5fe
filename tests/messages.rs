//! Messages and input limits, through the binary: a case file is read to at most 4 MiB
//! (a stream such as `/dev/zero` included), `check` takes at most 10 000 files, a failed
//! trim's message stays a few lines, and echoed numbers are short and never `-0`.

const BASELINE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/baseline.json");

mod common;

use common::TempDir;

fn run(args: &[&str]) -> (i32, String, String) {
    common::run_binary(args, None)
}

#[test]
#[cfg(unix)]
fn an_endless_stream_is_refused_at_the_limit() {
    let (code, _, err) = run(&["analyze", "/dev/zero", "--wind", "1"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("/dev/zero") && err.contains("at most 4194304 bytes (4 MiB)"),
        "{err}"
    );
}

#[test]
fn a_file_over_4_mib_is_refused_and_one_at_the_limit_is_read() {
    let dir = TempDir::new("messages-size");
    let baseline = std::fs::read_to_string(BASELINE).unwrap();
    let limit = 4 * 1024 * 1024;
    // The baseline padded with whitespace to exactly the limit: still a valid case.
    let at_limit = dir.0.join("at-limit.json");
    std::fs::write(&at_limit, format!("{baseline}{}", " ".repeat(limit - baseline.len()))).unwrap();
    let over = dir.0.join("over.json");
    std::fs::write(&over, format!("{baseline}{}", " ".repeat(limit + 1 - baseline.len()))).unwrap();
    let (code, _, err) = run(&["check", over.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("over.json") && err.contains("at most 4194304 bytes"),
        "{err}"
    );
    let (code, _, err) = run(&["compare", over.to_str().unwrap(), BASELINE, "--wind", "1"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("at most 4194304 bytes"), "{err}");
    let (code, out, err) = run(&["analyze", at_limit.to_str().unwrap(), "--wind", "1"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("baseline"));
}

#[test]
fn check_takes_at_most_10000_files() {
    let dir = TempDir::new("messages-many");
    for k in 0..10_001 {
        std::fs::write(dir.0.join(format!("c{k:05}.json")), "{}").unwrap();
    }
    let (code, _, err) = run(&["check", dir.0.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("at most 10000 case files"), "{err}");
}

#[test]
fn a_non_finite_load_gives_a_short_trim_message() {
    // Before: 26 KB of "vertical force NaN N" (reference_height 1e-300, now bad input), and
    // the same from an overflowing wind speed.
    // An overflowing wind speed is now refused before any trim (the 100 m/s ceiling).
    let (code, _, err) = run(&["analyze", BASELINE, "--wind", "1e200"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.len() < 400, "{} bytes: {err}", err.len());
    assert!(err.contains("[0, 100] m/s") && err.contains("got 1e200"), "{err}");
    for exponent in ["0.9", "0.5"] {
        let (code, _, err) = run(&[
            "sweep",
            BASELINE,
            "--wind",
            "1,10",
            "--out",
            "/nonexistent-never-written",
            "--set",
            "environment.wind.profile=power_law",
            "--set",
            "environment.wind.reference_height=1e-300",
            "--set",
            &format!("environment.wind.exponent={exponent}"),
        ]);
        assert_eq!(code, 2, "{err}");
        assert!(err.len() < 400 && err.contains("reference_height"), "{err}");
    }
}

#[test]
fn huge_and_negative_zero_numbers_echo_short() {
    let (code, _, err) = run(&["analyze", BASELINE, "--wind", "1", "--set", "tether.length=1e300"]);
    assert_eq!(code, 2);
    assert!(err.len() < 300, "{} bytes: {err}", err.len());
    let (code, _, err) = run(&["analyze", BASELINE, "--wind", "1", "--set", "aerostat.mass=-1e300"]);
    assert_eq!(code, 2);
    assert!(err.contains("aerostat.mass: must be > 0, got -1e300"), "{err}");
    let (code, out, err) = run(&["analyze", BASELINE, "--wind", "-0.0"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("U = 0 m/s") && !out.contains("U = -0"),
        "{}",
        &out[..out.len().min(400)]
    );
}

#[test]
fn five_shape_problems_are_all_reported() {
    let (code, _, err) = run(&[
        "analyze",
        concat!(env!("CARGO_MANIFEST_DIR"), "/tests/bad_cases/five-shape-problems.json"),
        "--wind",
        "1",
        "--set",
        "tether.diameter=\"thick\"",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("(after --set): 6 problem(s) of shape"), "{err}");
    for field in [
        "tether.lenght",
        "aerostat: missing field `mass`",
        "tether.elements",
        "aerostat.hull.i1",
        "aerostat.added_mass.form",
        "tether.diameter",
    ] {
        assert!(err.contains(field), "{field} missing in {err}");
    }
}

#[test]
fn at_most_20_shape_problems_are_listed() {
    let dir = TempDir::new("messages-shape");
    let mut case: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(BASELINE).unwrap()).unwrap();
    for k in 0..30 {
        case["tether"][format!("stray_{k:02}")] = serde_json::json!(k);
    }
    let file = dir.0.join("stray.json");
    std::fs::write(&file, serde_json::to_string(&case).unwrap()).unwrap();
    let (code, _, err) = run(&["analyze", file.to_str().unwrap(), "--wind", "1"]);
    assert_eq!(code, 2);
    assert!(err.contains("20 problem(s) of shape (the first 20)"), "{err}");
    assert_eq!(err.matches("unknown field `stray_").count(), 20, "{err}");
}
