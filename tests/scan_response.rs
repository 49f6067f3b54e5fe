//! Gain scans with the gust response (issue 15, `scan --response`, src/scan/response.rs) on
//! set B in the symmetric configuration (`cases/lar-b-symmetric.json`) at 6 m/s:
//! - a 2 × 2 scan over k_p × k_i (k_d 0): at every point the analysis' stable flag agrees
//!   with the sign of the smallest ζ, a stable point has a stationary response with numbers
//!   and an unstable one none (recorded as such, with its reason), and the CSV and the maps
//!   carry them;
//! - at zero gains the payload error rms is the passive case's (`response` of the case
//!   without a controller) and the winch power rms is 0;
//! - a one-parameter scan draws the rms lines (`response-rms.svg`).

mod common;

use common::{run_binary, TempDir};
use serde_json::Value;

const CASE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/lar-b-symmetric.json");

fn read_json(path: &str) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn scan(dir: &TempDir, name: &str, params: &[&str], sets: &[&str]) -> String {
    let out = dir.path(name);
    let mut args = vec![
        "scan",
        CASE,
        "--wind",
        "6",
        "--response",
        "--out",
        &out,
        "--set",
        "control.gains=g_base",
        "--set",
        "control.kd=0",
    ];
    for p in params {
        args.extend(["--param", p]);
    }
    for k in sets {
        args.extend(["--set", k]);
    }
    let (code, stdout, err) = run_binary(&args, None);
    assert_eq!(code, 0, "{stdout}\n{err}");
    out
}

#[test]
fn a_gain_scan_with_the_response_agrees_with_the_damping_and_the_passive_case() {
    let dir = TempDir::new("scan-response");
    let passive_json = dir.path("passive.json");
    let (folder, passive) = std::thread::scope(|s| {
        let passive = s.spawn(|| run_binary(&["response", CASE, "--wind", "6", "--json", &passive_json], None));
        let folder = scan(&dir, "scan", &["control.kp=0,1", "control.ki=0,0.3"], &[]);
        (folder, passive.join().unwrap())
    });
    assert_eq!(passive.0, 0, "{}\n{}", passive.1, passive.2);
    let report = read_json(&format!("{folder}/report.json"));
    let points = report["points"].as_array().unwrap();
    assert_eq!(points.len(), 4);
    let (mut stable, mut unstable) = (0, 0);
    for p in points {
        let r = &p["responses"].as_array().unwrap()[0];
        assert_eq!(r["wind_speed"].as_f64().unwrap(), 6.0);
        match (r["stable"].as_bool(), p["min_zeta"][0].as_f64()) {
            (Some(true), Some(z)) => {
                assert!(z > 0.0, "{p}");
                assert_eq!(r["status"], "stationary", "{p}");
                assert!(r["reason"].is_null());
                assert!(r["payload"]["in_plane"].as_f64().unwrap() > 0.0, "{p}");
                assert!(r["winch_power"]["sum_of_rms"].as_f64().is_some(), "{p}");
                stable += 1;
            }
            (Some(false), Some(z)) => {
                assert!(z <= 0.0, "{p}");
                assert_eq!(r["status"], "not_stationary", "{p}");
                assert!(r["reason"].as_str().unwrap().contains("no stationary response"), "{p}");
                assert!(r["payload"].is_null() && r["winch_power"].is_null(), "no numbers: {p}");
                unstable += 1;
            }
            (None, None) => {
                assert_eq!(r["status"], "failed", "{p}");
                assert!(r["reason"].as_str().unwrap().contains("no trim"), "{p}");
            }
            other => panic!("the stable flag disagrees with the smallest ζ: {other:?} in {p}"),
        }
    }
    assert!(
        stable >= 1 && unstable >= 1,
        "{stable} stable, {unstable} unstable points"
    );
    // Zero gains: the passive response.
    let zero = points
        .iter()
        .find(|p| p["design"] == serde_json::json!([0.0, 0.0]))
        .unwrap();
    let r = &zero["responses"][0];
    let passive = read_json(&passive_json);
    let passive_rms = |name: &str| -> f64 {
        let outputs = passive["response"]["outputs"].as_array().unwrap();
        outputs.iter().find(|o| o["name"] == name).unwrap()["rms"]
            .as_f64()
            .unwrap()
    };
    for (field, name) in [
        ("out_of_plane", "payload.out_of_plane"),
        ("in_plane_azimuthal", "payload.in_plane.azimuthal"),
        ("in_plane_zenithal", "payload.in_plane.zenithal"),
    ] {
        let (scanned, reference) = (r["payload"][field].as_f64().unwrap(), passive_rms(name));
        assert!(
            (scanned - reference).abs() <= 1e-6 * reference,
            "{name}: {scanned} at zero gains, {reference} passive"
        );
    }
    let (az, ze) = (
        passive_rms("payload.in_plane.azimuthal"),
        passive_rms("payload.in_plane.zenithal"),
    );
    let rss = r["payload"]["in_plane"].as_f64().unwrap();
    assert!((rss - az.hypot(ze)).abs() <= 1e-6 * rss, "the in-plane rss {rss}");
    assert!(r["winch_power"]["sum_of_rms"].as_f64().unwrap().abs() < 1e-9, "{r}");
    // The CSV's columns and the maps.
    let csv = std::fs::read_to_string(format!("{folder}/scan.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    for column in [
        "stable",
        "response",
        "payload.in_plane rms [m]",
        "tether1.winch_power rms [W]",
        "winch_power sum_of_rms [W]",
    ] {
        assert!(header.split(',').any(|h| h == column), "{column} in {header}");
    }
    assert_eq!(csv.lines().count(), 5, "{csv}");
    for map in [
        "stable-region.svg",
        "payload-rms.svg",
        "defocus-rms.svg",
        "winch-power-rms.svg",
    ] {
        let svg = std::fs::read_to_string(format!("{folder}/{map}")).unwrap();
        assert!(svg.contains("boundary of the stable region"), "{map}");
    }
}

#[test]
fn a_one_parameter_scan_draws_the_rms_lines() {
    let dir = TempDir::new("scan-response-1");
    let folder = scan(&dir, "scan", &["control.kp=0.25,1"], &["control.ki=0.1"]);
    let svg = std::fs::read_to_string(format!("{folder}/response-rms.svg")).unwrap();
    assert!(svg.contains("payload focal-plane error rms") && svg.contains("winch power rms"));
    let report = read_json(&format!("{folder}/report.json"));
    let statuses: Vec<&str> = report["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["responses"][0]["status"].as_str().unwrap())
        .collect();
    assert_eq!(statuses, ["stationary", "not_stationary"]);
    assert!(svg.contains("unstable at a speed"), "the unstable design is shaded");
}
