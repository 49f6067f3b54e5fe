//! Issue 10 reproducers, through the binary: items 1 (panics on valid cases), 6 (NaN with
//! exit 0), 7 (a positive σ called neutral), 8 (unphysical results without a warning),
//! 10 (simulate's unbounded work) and 13 (duplicate variant and parameter names). The other
//! items are covered elsewhere: 2–5 and 11 in tests/output_integrity.rs, 12 in
//! tests/messages.rs and tests/bad_cases/, 9 in tests/energy_shares.rs, item 1's sort in
//! tests/classifier_order.rs.
//!
//! Contract: every run writes only inside a unique temp folder (its working directory,
//! removed on drop), is killed after [`LIMIT`], and no stdout holds a non-finite number
//! (`NaN`, `nan`, `inf`, `-inf`, `Infinity` as a word).
//!
//! The binary is `AEROSTAB_BIN` if set, else this crate's `aerostab`, so that the tests can
//! be run against an old build:
//! `AEROSTAB_BIN=/work/attack-bin/aerostab cargo test --release --test reliability`.
//!
//! Results (15 reproducers, plus one test of the non-finite word detector itself):
//! - old binary (main at `ccb8e67`, `/work/attack-bin/aerostab`): the 15 reproducers fail,
//!   the detector test passes (1 passed, 15 failed, 15.7 s). Item 1: exit 101 (the
//!   total-order panic) twice; item 6: `NaN %` in the simulate stdout, exit 0 for the ixz
//!   and i1 = 1e300 cases; item 7: no UNDETERMINED block (σ = +10 1/s "neutral"), step_angle
//!   1e-16 accepted, `check` without a failed stability check; item 8: no `overload` /
//!   `strain_limit` warning, `--wind 1000` exit 0; item 10: both simulations killed at the
//!   15 s limit; item 13: exit 0 twice.
//! - this crate's binary: 16 passed (0.2 s).
//!
//! Not reproduced: the `sweep cases/tether-33m.json --wind 0:9999:1` panic of the campaign.
//! Speeds above 100 m/s are bad input now, and the old binary does not panic on
//! tether-33m over 0:100:1, 0:100:0.5 or 0:100:0.1, so no grid inside the ceiling shows it.

use std::fs::File;
use std::path::Path;
use std::process::Stdio;
use std::time::{Duration, Instant};

mod common;

use common::TempDir;

/// Wall-clock limit of one run; the reproducers take well under a second.
const LIMIT: Duration = Duration::from_secs(15);

fn case(name: &str) -> String {
    format!("{}/cases/{name}", env!("CARGO_MANIFEST_DIR"))
}

struct Run {
    /// `None` when the run was killed at [`LIMIT`] (or by a signal).
    code: Option<i32>,
    timed_out: bool,
    stdout: String,
    stderr: String,
}

/// Runs the binary in `dir` (stdout and stderr to files there), killed after [`LIMIT`].
/// Asserts that stdout holds no non-finite number.
fn run(dir: &TempDir, args: &[&str]) -> Run {
    let out_path = dir.0.join(".stdout");
    let err_path = dir.0.join(".stderr");
    let mut child = common::binary_command(args, Some(&dir.0))
        .stdin(Stdio::null())
        .stdout(File::create(&out_path).unwrap())
        .stderr(File::create(&err_path).unwrap())
        .spawn()
        .unwrap();
    let start = Instant::now();
    let mut timed_out = false;
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > LIMIT {
            timed_out = true;
            let _ = child.kill();
            break child.wait().unwrap();
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let read = |p: &Path| String::from_utf8_lossy(&std::fs::read(p).unwrap()).into_owned();
    let run = Run {
        code: if timed_out { None } else { status.code() },
        timed_out,
        stdout: read(&out_path),
        stderr: read(&err_path),
    };
    if let Some(word) = nonfinite_word(&run.stdout) {
        panic!("`{word}` in the stdout of {args:?}:\n{}", run.stdout);
    }
    run
}

/// The first word of `text` that is a non-finite number (`NaN`, `inf`, `Infinity`, any
/// case; a leading `-` is not part of a word).
fn nonfinite_word(text: &str) -> Option<&str> {
    text.split(|c: char| !c.is_alphanumeric())
        .find(|w| ["nan", "inf", "infinity"].contains(&w.to_ascii_lowercase().as_str()))
}

fn expect_code(r: &Run, code: i32, what: &str) {
    assert!(
        !r.timed_out,
        "{what}: still running after {LIMIT:?}\nstderr: {}",
        r.stderr
    );
    assert_eq!(r.code, Some(code), "{what}\nstdout: {}\nstderr: {}", r.stdout, r.stderr);
}

fn read_json(path: &str) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn the_word_detector_finds_non_finite_numbers_only() {
    assert_eq!(nonfinite_word("x      NaN %"), Some("NaN"));
    assert_eq!(nonfinite_word("conf nan"), Some("nan"));
    assert_eq!(nonfinite_word("σ = -inf 1/s"), Some("inf"));
    assert_eq!(nonfinite_word("max Infinity"), Some("Infinity"));
    assert_eq!(nonfinite_word("infinite information, confidence 0.9"), None);
}

// ---- item 1: panics on physically valid cases -------------------------------------------

#[test]
fn item1_relative_added_mass_with_20_elements_is_analyzed() {
    let dir = TempDir::new("reliability-i1a");
    let r = run(
        &dir,
        &[
            "analyze",
            &case("pitch-1deg.json"),
            "--wind",
            "2",
            "--set",
            "tether.elements=20",
            "--set",
            "aerostat.added_mass.form=relative",
        ],
    );
    expect_code(&r, 0, "pitch-1deg, 20 elements, relative added mass, U = 2");
    assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
}

#[test]
fn item1_a_thin_tether_is_analyzed() {
    let dir = TempDir::new("reliability-i1b");
    let r = run(
        &dir,
        &[
            "analyze",
            &case("baseline.json"),
            "--wind",
            "5",
            "--set",
            "tether.diameter=1e-5",
        ],
    );
    expect_code(&r, 0, "baseline, tether diameter 1e-5 m, U = 5");
    assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
}

// ---- item 6: NaN with exit 0 ------------------------------------------------------------

#[test]
fn item6_a_diverging_simulation_stops_with_exit_1() {
    let dir = TempDir::new("reliability-i6a");
    let out = dir.path("sim");
    let r = run(
        &dir,
        &[
            "simulate",
            &case("baseline.json"),
            "--wind",
            "5",
            "--perturb",
            "x=1000",
            "--duration",
            "2",
            "--out",
            &out,
        ],
    );
    expect_code(&r, 1, "simulate --perturb x=1000");
    assert!(r.stderr.contains("diverged"), "{}", r.stderr);
    // Whatever the run left behind holds no non-finite number either.
    if let Ok(entries) = std::fs::read_dir(&out) {
        for e in entries {
            let text = String::from_utf8_lossy(&std::fs::read(e.unwrap().path()).unwrap()).into_owned();
            assert_eq!(nonfinite_word(&text), None, "{text}");
        }
    }
}

#[test]
fn item6_an_inertia_breaking_the_triangle_inequality_is_bad_input() {
    let dir = TempDir::new("reliability-i6b");
    let r = run(
        &dir,
        &[
            "analyze",
            &case("baseline.json"),
            "--wind",
            "0",
            "--set",
            "aerostat.inertia.ixz=5588.261983831605",
        ],
    );
    expect_code(&r, 2, "ixz = 5588.26 (principal moment ≈ 0)");
    assert!(r.stderr.contains("aerostat.inertia"), "{}", r.stderr);
    assert!(r.stderr.contains("triangle inequality"), "{}", r.stderr);
}

#[test]
fn item6_a_hull_factor_of_1e300_is_bad_input() {
    let dir = TempDir::new("reliability-i6c");
    let r = run(
        &dir,
        &[
            "analyze",
            &case("baseline.json"),
            "--wind",
            "0",
            "--set",
            "aerostat.hull.i1=1e300",
        ],
    );
    expect_code(&r, 2, "aerostat.hull.i1 = 1e300");
    assert!(r.stderr.contains("aerostat.hull.i1"), "{}", r.stderr);
}

// ---- item 7: a positive σ is never neutral ----------------------------------------------

#[test]
fn item7_an_undecidable_sign_is_undetermined_not_stable() {
    let dir = TempDir::new("reliability-i7a");
    let json = dir.path("a.json");
    let r = run(
        &dir,
        &[
            "analyze",
            &case("baseline.json"),
            "--wind",
            "0",
            "--set",
            "aerostat.hull.i1=1e10",
            "--json",
            &json,
        ],
    );
    expect_code(&r, 0, "analyze, hull i1 = 1e10 (an outcome, not an error)");
    assert!(r.stdout.contains("block (42 states): UNDETERMINED"), "{}", r.stdout);
    let doc = read_json(&json);
    assert_eq!(doc["verdict"], "undetermined", "{}", doc["verdict"]);
    assert_ne!(doc["stable"], true);
    // A |σ| within `neutral_rate` (1e-6 1/s) is neutral by definition (the U = 0 yaw mode,
    // σ = 5e-9 ± 9e-9); above it a positive σ is unstable or undetermined, never neutral.
    let neutral_rate = doc["settings"]["modes"]["neutral_rate"]
        .as_f64()
        .expect("settings.modes.neutral_rate");
    let modes = doc["modes"].as_array().expect("a `modes` list");
    let mut positive = 0;
    for m in modes {
        let sigma = m["sigma"].as_f64().expect("a numeric sigma");
        if sigma > neutral_rate {
            positive += 1;
            assert_ne!(m["stability"], "neutral", "σ = {sigma} called neutral: {m}");
            assert_ne!(m["stability"], "stable", "σ = {sigma} called stable: {m}");
        }
    }
    assert!(positive > 0, "the reproducer has modes with σ > 0 (up to +10 1/s)");
}

#[test]
fn item7_an_unusable_angle_step_is_bad_input() {
    let dir = TempDir::new("reliability-i7b");
    let r = run(
        &dir,
        &[
            "analyze",
            &case("baseline.json"),
            "--wind",
            "1",
            "--set",
            "settings.linearize.step_angle=1e-16",
        ],
    );
    expect_code(&r, 2, "step_angle = 1e-16");
    assert!(r.stderr.contains("settings.linearize.step_angle"), "{}", r.stderr);
}

#[test]
fn item7_check_fails_an_undetermined_analysis() {
    let dir = TempDir::new("reliability-i7c");
    // The baseline with hull i1 = 1e10. Its own checks fail on the old binary too (no trim
    // at U = 1), so the test asks for the failed stability check by name.
    let mut doc = read_json(&case("baseline.json"));
    doc["aerostat"]["hull"]["i1"] = serde_json::json!(1e10);
    let file = dir.path("undetermined.json");
    std::fs::write(&file, serde_json::to_string_pretty(&doc).unwrap()).unwrap();
    let r = run(&dir, &["check", &file]);
    expect_code(&r, 1, "check on an undetermined case");
    let line = r
        .stdout
        .lines()
        .find(|l| l.contains("stability decided at U = 0 m/s"))
        .unwrap_or_else(|| panic!("no stability check line:\n{}", r.stdout));
    assert!(line.contains("FAIL: undetermined"), "{line}");
}

// ---- item 8: unphysical results carry a machine-readable warning ------------------------

/// The `kind`s of the trim's validity warnings in an `analyze --json` output.
fn warning_kinds(doc: &serde_json::Value) -> Vec<String> {
    doc["trim"]["validity_warnings"]
        .as_array()
        .unwrap_or_else(|| panic!("no trim.validity_warnings list: {}", doc["trim"]))
        .iter()
        .map(|w| w["kind"].as_str().expect("a string kind").to_string())
        .collect()
}

#[test]
fn item8_tension_above_break_strength_is_an_overload_warning() {
    let dir = TempDir::new("reliability-i8a");
    let json = dir.path("a.json");
    let r = run(
        &dir,
        &["analyze", &case("baseline.json"), "--wind", "60", "--json", &json],
    );
    expect_code(&r, 0, "baseline at 60 m/s");
    assert!(
        r.stdout.contains("outside the model's validity (overload)"),
        "{}",
        r.stdout
    );
    let kinds = warning_kinds(&read_json(&json));
    assert!(kinds.iter().any(|k| k == "overload"), "{kinds:?}");
}

#[test]
fn item8_strain_beyond_the_material_limit_is_a_warning() {
    let dir = TempDir::new("reliability-i8b");
    let json = dir.path("a.json");
    let r = run(
        &dir,
        &[
            "analyze",
            &case("baseline.json"),
            "--wind",
            "20",
            "--set",
            "tether.elastic_modulus=1e6",
            "--json",
            &json,
        ],
    );
    expect_code(&r, 0, "E = 1e6 Pa at 20 m/s");
    assert!(
        r.stdout.contains("outside the model's validity (strain_limit)"),
        "{}",
        r.stdout
    );
    let kinds = warning_kinds(&read_json(&json));
    assert!(kinds.iter().any(|k| k == "strain_limit"), "{kinds:?}");
}

#[test]
fn item8_a_wind_above_100_m_s_is_bad_input() {
    let dir = TempDir::new("reliability-i8c");
    let r = run(&dir, &["analyze", &case("baseline.json"), "--wind", "1000"]);
    expect_code(&r, 2, "--wind 1000");
    assert!(
        r.stderr.contains("--wind") && r.stderr.contains("[0, 100] m/s"),
        "{}",
        r.stderr
    );
}

// ---- item 10: simulate's work is bounded ------------------------------------------------

fn simulate_limited(tag: &str, extra: &[&str]) -> Run {
    let dir = TempDir::new(tag);
    let out = dir.path("sim");
    let mut args = vec!["simulate", &case("baseline.json"), "--wind", "5"]
        .into_iter()
        .map(str::to_string)
        .collect::<Vec<_>>();
    args.extend(extra.iter().map(|s| s.to_string()));
    args.extend(["--out".to_string(), out]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let start = Instant::now();
    let r = run(&dir, &args);
    expect_code(&r, 2, &format!("simulate {extra:?}"));
    assert!(
        start.elapsed() < Duration::from_secs(5),
        "refused only after {:?}",
        start.elapsed()
    );
    assert!(r.stderr.contains("at most"), "{}", r.stderr);
    r
}

#[test]
fn item10_a_duration_of_1e9_s_is_refused_at_the_limit() {
    let r = simulate_limited("i10a", &["--duration", "1e9"]);
    assert!(r.stderr.contains("duration 1e9 s"), "{}", r.stderr);
}

#[test]
fn item10_an_interval_of_1e_9_s_is_refused_at_the_limit() {
    let r = simulate_limited("i10b", &["--interval", "1e-9"]);
    assert!(r.stderr.contains("interval 1e-9 s"), "{}", r.stderr);
}

// ---- item 13: names given twice ---------------------------------------------------------

#[test]
fn item13_two_variants_with_one_name_are_bad_input() {
    let dir = TempDir::new("reliability-i13a");
    let out = dir.path("cmp");
    let r = run(
        &dir,
        &[
            "compare",
            &case("baseline.json"),
            "--set-variant",
            "a:tether.length=250",
            "--set-variant",
            "a:tether.length=350",
            "--wind",
            "0:2:1",
            "--out",
            &out,
        ],
    );
    expect_code(&r, 2, "two variants named `a`");
    assert!(r.stderr.contains("--set-variant"), "{}", r.stderr);
    assert!(!Path::new(&out).exists(), "no report for bad input");
}

#[test]
fn item13_one_scan_parameter_given_twice_is_bad_input() {
    let dir = TempDir::new("reliability-i13b");
    let out = dir.path("scan");
    let r = run(
        &dir,
        &[
            "scan",
            &case("baseline.json"),
            "--param",
            "tether.length=250:300:50",
            "--param",
            "tether.length=250:300:50",
            "--wind",
            "0,1",
            "--out",
            &out,
        ],
    );
    expect_code(&r, 2, "--param tether.length twice");
    assert!(
        r.stderr.contains("--param") && r.stderr.contains("tether.length"),
        "{}",
        r.stderr
    );
    assert!(!Path::new(&out).exists(), "no report for bad input");
}

/// Second attack (attack/README.md): B4, limit messages printed `inf` for overflowing
/// counts; B6, a huge settings value was accepted and the message contradicted itself;
/// B7, 20 000 fins were accepted (a sweep did not finish).
#[test]
fn second_attack_limits_are_bad_input_with_finite_messages() {
    let dir = TempDir::new("reliability-second-attack");
    let r = run(
        &dir,
        &[
            "simulate",
            &case("baseline.json"),
            "--wind",
            "1",
            "--duration",
            "10",
            "--interval",
            "5e-324",
            "--out",
            "o",
        ],
    );
    expect_code(&r, 2, "B4 simulate interval 5e-324");
    assert!(nonfinite_word(&r.stderr).is_none(), "{}", r.stderr);
    let r = run(
        &dir,
        &[
            "analyze",
            &case("cross-flow-0.28.json"),
            "--wind",
            "0",
            "--set",
            "settings.trim.residual_tolerance=1.7976931348623157e308",
        ],
    );
    expect_code(&r, 2, "B6 residual_tolerance 1.8e308");
    assert!(
        r.stderr.contains("settings.trim.residual_tolerance: must be at most"),
        "{}",
        r.stderr
    );
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(case("baseline.json")).unwrap()).unwrap();
    let fin = v["aerostat"]["fins"]["list"][0].clone();
    let fins: Vec<serde_json::Value> = (0..20_000)
        .map(|k| {
            let mut f = fin.clone();
            f["name"] = serde_json::Value::String(format!("f{k}"));
            f
        })
        .collect();
    v["aerostat"]["fins"]["list"] = serde_json::Value::Array(fins);
    let many = dir.path("many-fins.json");
    std::fs::write(&many, serde_json::to_string(&v).unwrap()).unwrap();
    let r = run(&dir, &["analyze", &many, "--wind", "0"]);
    expect_code(&r, 2, "B7 20 000 fins");
    assert!(
        r.stderr.contains("aerostat.fins.list: holds 20000 fins; at most 16"),
        "{}",
        r.stderr
    );
    assert!(r.stderr.len() < 2000, "{} bytes", r.stderr.len());
}
