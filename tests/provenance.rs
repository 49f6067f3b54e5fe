//! Issue 11: every report records where its case came from (file, hash of its bytes, every
//! `--set` in order, variants for compare), titles say "(modified: …)", and a modified
//! case's default folder is not the unmodified case's. The CLI runs with its working
//! directory in a temporary folder, so the default `reports/…` folders land there.

mod common;

use std::path::{Path, PathBuf};

use aerostab::model::provenance::fnv1a64;
use common::TempDir;
use serde_json::{json, Value};

fn baseline_file() -> PathBuf {
    common::case_path("baseline.json")
}

fn run_in(dir: &Path, args: &[&str]) -> String {
    let out = common::run_binary_output(args, Some(dir));
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn json_file(path: &Path) -> Value {
    serde_json::from_slice(&std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))).unwrap()
}

fn expected_provenance(overrides: Value) -> Value {
    let bytes = std::fs::read(baseline_file()).unwrap();
    json!({
        "case_file": baseline_file().display().to_string(),
        "case_fnv1a64": format!("{:016x}", fnv1a64(&bytes)),
        "overrides": overrides,
    })
}

#[test]
fn a_modified_sweep_gets_its_own_folder_title_and_provenance() {
    let tmp = TempDir::new("provenance-sweep");
    let case = baseline_file();
    let case = case.to_str().unwrap();
    let stdout = run_in(
        &tmp.0,
        &[
            "sweep",
            case,
            "--wind",
            "1,2",
            "--set",
            "aerostat.fins.area=20",
            "--set",
            "tether.elements=8",
        ],
    );
    let folder = tmp.0.join("reports/baseline+aerostat.fins.area=20+tether.elements=8");
    assert!(folder.join("index.html").is_file(), "{stdout}");
    assert!(
        !tmp.0.join("reports/baseline").exists(),
        "the unmodified folder is untouched"
    );
    let title = "baseline (modified: aerostat.fins.area = 20, tether.elements = 8)";
    assert!(stdout.starts_with(&format!("case {title}:")), "{stdout}");
    let report = json_file(&folder.join("report.json"));
    assert_eq!(
        report["provenance"],
        expected_provenance(json!([
            {"key": "aerostat.fins.area", "value": "20"},
            {"key": "tether.elements", "value": "8"}
        ]))
    );
    assert_eq!(report["title"], title);
    let html = std::fs::read_to_string(folder.join("index.html")).unwrap();
    assert!(
        html.contains(&format!("<title>aerostab — {title}</title>")),
        "HTML title"
    );
    // The unmodified sweep still goes to reports/baseline.
    run_in(&tmp.0, &["sweep", case, "--wind", "1"]);
    let plain = json_file(&tmp.0.join("reports/baseline/report.json"));
    assert_eq!(plain["provenance"], expected_provenance(json!([])));
    assert_eq!(plain["title"], "baseline");
}

#[test]
fn analyze_json_the_matrix_sidecar_simulate_and_converge_record_the_overrides() {
    let tmp = TempDir::new("provenance-analyze");
    let case = baseline_file();
    let case = case.to_str().unwrap();
    let report = tmp.0.join("a.json");
    let npy = tmp.0.join("a.npy");
    let stdout = run_in(
        &tmp.0,
        &[
            "analyze",
            case,
            "--wind",
            "5",
            "--set",
            "tether.length=100",
            "--json",
            report.to_str().unwrap(),
            "--export-matrix",
            npy.to_str().unwrap(),
        ],
    );
    let title = "baseline (modified: tether.length = 100)";
    assert!(stdout.contains(&format!("case {title}, U = 5 m/s")), "{stdout}");
    let provenance = expected_provenance(json!([{"key": "tether.length", "value": "100"}]));
    let a = json_file(&report);
    assert_eq!(a["provenance"], provenance);
    assert_eq!(a["title"], title);
    // The sidecar: units of every state, the frames and the trim state.
    let meta = json_file(&tmp.0.join("a.states.json"));
    assert_eq!(meta["provenance"], provenance);
    let states = meta["states"].as_array().unwrap();
    let units = meta["units"].as_array().unwrap();
    let trim = meta["trim_state"].as_array().unwrap();
    assert_eq!((units.len(), trim.len()), (states.len(), states.len()));
    for (name, unit) in [
        ("node1.x", "m"),
        ("node1.vz", "m/s"),
        ("aerostat.theta", "rad"),
        ("aerostat.q", "rad/s"),
    ] {
        let k = states.iter().position(|s| s == name).unwrap();
        assert_eq!(units[k], unit, "{name}");
    }
    let z = states.iter().position(|s| s == "aerostat.z").unwrap();
    assert!(trim[z].as_f64().unwrap() > 50.0, "the aerostat flies above the anchor");
    for frame in ["inertial", "body", "euler"] {
        assert!(meta["frames"][frame].is_string(), "{frame}");
    }

    let sim = tmp.0.join("sim");
    let stdout = run_in(
        &tmp.0,
        &[
            "simulate",
            case,
            "--wind",
            "5",
            "--duration",
            "1",
            "--set",
            "tether.length=100",
            "--out",
            sim.to_str().unwrap(),
        ],
    );
    assert!(stdout.starts_with(&format!("case {title}, U = 5 m/s")), "{stdout}");
    assert_eq!(json_file(&sim.join("report.json"))["provenance"], provenance);
    let csv = std::fs::read_to_string(sim.join("response.csv")).unwrap();
    assert!(
        csv.starts_with("t [s],x_linear [m],x_nonlinear [m],y_linear [m]"),
        "{csv:.80}"
    );
    assert!(csv
        .lines()
        .next()
        .unwrap()
        .ends_with("psi_linear [rad],psi_nonlinear [rad]"));

    let conv = tmp.0.join("c.json");
    let stdout = run_in(
        &tmp.0,
        &[
            "converge",
            case,
            "--wind",
            "5",
            "--elements",
            "5,10",
            "--set",
            "tether.length=100",
            "--json",
            conv.to_str().unwrap(),
        ],
    );
    assert!(stdout.starts_with(&format!("case {title}, U = 5 m/s")), "{stdout}");
    let c = json_file(&conv);
    assert_eq!(c["provenance"], provenance);
    let studies = c["studies"].as_array().expect("one study per drag lumping");
    assert!(
        studies.iter().all(|st| st["rows"].is_array()),
        "the tables are still there"
    );
}

#[test]
fn compare_records_cases_overrides_and_variants_and_writes_its_own_folder() {
    let tmp = TempDir::new("provenance-compare");
    let case = baseline_file();
    let case = case.to_str().unwrap();
    let stdout = run_in(
        &tmp.0,
        &[
            "compare",
            case,
            "--set-variant",
            "short:tether.length=100",
            "--set",
            "tether.elements=6",
            "--wind",
            "2,6",
            "--at",
            "6",
        ],
    );
    let folder = tmp.0.join("reports/compare-baseline+short+tether.elements=6");
    assert!(folder.join("index.html").is_file(), "{stdout}");
    let r = json_file(&folder.join("report.json"));
    let bytes = std::fs::read(baseline_file()).unwrap();
    assert_eq!(
        r["provenance"],
        json!({
            "cases": [{"case_file": case, "case_fnv1a64": format!("{:016x}", fnv1a64(&bytes))}],
            "overrides": [{"key": "tether.elements", "value": "6"}],
            "variants": [{"name": "short", "overrides": [{"key": "tether.length", "value": "100"}]}],
        })
    );
    let title = "Comparison: baseline · short (modified: tether.elements = 6)";
    assert_eq!(r["title"], title);
    assert!(stdout.starts_with(title), "{stdout}");
    let variant = &r["configurations"][1]["provenance"]["overrides"];
    assert_eq!(
        variant,
        &json!([
            {"key": "tether.elements", "value": "6"},
            {"key": "tether.length", "value": "100"}
        ])
    );
}

#[test]
fn the_reports_readme_gives_each_comparison_its_own_folder() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = std::fs::read_to_string(root.join("reports/README.md")).unwrap();
    let script = std::fs::read_to_string(root.join("reports/regenerate.sh")).unwrap();
    let mut outs = vec![];
    for line in readme.lines().filter(|l| l.contains("`aerostab compare ")) {
        let out = line
            .split("--out ")
            .nth(1)
            .and_then(|rest| rest.split([' ', '`']).next())
            .unwrap_or_else(|| panic!("a compare command without --out: {line}"));
        assert!(
            line.starts_with(&format!("| `{}/`", out.trim_start_matches("reports/"))),
            "the row's folder is the one its command writes: {line}"
        );
        assert!(
            script.contains(&format!("--out {out} ")),
            "regenerate.sh writes {out} too"
        );
        outs.push(out.to_string());
    }
    let count = outs.len();
    outs.sort();
    outs.dedup();
    assert!(count >= 4 && outs.len() == count, "{outs:?}");
}
