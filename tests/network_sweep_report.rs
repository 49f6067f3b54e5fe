//! The sweep report of a network (issue 13): per wind speed the payload's position and
//! focal-plane errors and every line's tensions, their plots and the network's trim shape,
//! and, for the streamlined aerostat, both added-mass forms with the light-wind lateral
//! instability named where it appears in one form only. Through the binary, in a temporary
//! folder.

use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::Value;

/// Where the inertial form's leash cross pendulum turns unstable on lar-c-symmetric [m/s]:
/// bisected to 0.01 m/s at 3.35 m/s (measured); the window admits a small model change, not
/// the loss of the instability or its move out of light wind.
const ONSET: (f64, f64) = (3.2, 3.5);

fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("aerostab-network-sweep-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// Runs the sweep into a fresh folder; (stdout, report.json, folder).
fn sweep(case: &str, tag: &str) -> (String, Value, PathBuf) {
    let dir = temp_dir(tag);
    let out = Command::new(env!("CARGO_BIN_EXE_aerostab"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["sweep", case, "--wind", "0:6:0.5", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let report = std::fs::read_to_string(dir.join("report.json")).unwrap();
    assert!(!report.contains("NaN"));
    (
        String::from_utf8(out.stdout).unwrap(),
        serde_json::from_str(&report).unwrap(),
        dir,
    )
}

fn points_and_files(report: &Value, dir: &Path) {
    let points = report["points"].as_array().unwrap();
    assert_eq!(points.len(), 13);
    for p in points {
        assert_eq!(p["status"], "analyzed");
        let e = &p["payload"]["offset"];
        let (e_in, e_out, norm) = (
            e["in_plane"].as_f64().unwrap(),
            e["out_of_plane"].as_f64().unwrap(),
            e["norm"].as_f64().unwrap(),
        );
        assert!((e_in.hypot(e_out) - norm).abs() <= 1e-12 * norm.max(1.0));
        let lines = p["lines"].as_array().unwrap();
        assert_eq!(lines.len(), 4);
        for l in lines {
            for key in ["top_tension", "bottom_tension", "safety_factor"] {
                assert!(l[key].as_f64().unwrap() > 0.0, "{key}");
            }
        }
    }
    // The offset grows with the wind.
    let norm = |i: usize| points[i]["payload"]["offset"]["norm"].as_f64().unwrap();
    assert!(norm(12) > norm(6) && norm(6) > norm(0));
    for file in ["focal-error.svg", "line-tensions.svg", "network-shape.svg"] {
        let svg = std::fs::read_to_string(dir.join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert!(svg.starts_with("<svg") || svg.contains("<svg"), "{file}");
    }
    assert!(
        !dir.join("tether-shapes.svg").exists(),
        "a network's shape replaces the tether's"
    );
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    for text in [
        "focal-error.svg",
        "line-tensions.svg",
        "network-shape.svg",
        "Line tensions",
        "e_out [m]",
    ] {
        assert!(html.contains(text), "index.html lacks {text}");
    }
}

#[test]
fn streamlined_both_added_mass_forms() {
    let (stdout, report, dir) = sweep("cases/lar-c-symmetric.json", "c");
    points_and_files(&report, &dir);
    let forms = &report["added_mass_forms"];
    let list = forms["forms"].as_array().unwrap();
    assert_eq!(list.len(), 2);
    assert_eq!(
        (list[0]["form"].as_str(), list[0]["as_run"].as_bool()),
        (Some("inertial"), Some(true))
    );
    assert_eq!(list[1]["form"], "relative");
    let inertial = list[0]["light_wind_lateral"].as_array().unwrap();
    assert_eq!(inertial.len(), 1, "{inertial:?}");
    assert_eq!(inertial[0]["block"], "antisymmetric");
    assert_eq!(inertial[0]["mode"], "leash.pendulum.cross");
    let from = inertial[0]["from"].as_f64().unwrap();
    assert!(ONSET.0 < from && from < ONSET.1, "onset {from}");
    assert!(
        list[1]["instability_ranges"].as_array().unwrap().is_empty(),
        "relative form stable"
    );
    assert_eq!(list[1]["least_damped"].as_array().unwrap().len(), 13);
    assert_eq!(forms["differs"], true);
    let statement = forms["statement"].as_str().unwrap();
    assert!(statement.contains("inertial added-mass form") && statement.contains("not in the relative"));
    assert!(stdout.contains(statement), "{stdout}");
    assert!(stdout.contains("relative: no mode unstable"), "{stdout}");
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(html.contains("Added-mass forms") && html.contains("relative: least-damped mode"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn sphere_has_one_form() {
    let (stdout, report, dir) = sweep("cases/lar-b-symmetric.json", "b");
    points_and_files(&report, &dir);
    assert!(
        report.get("added_mass_forms").is_none(),
        "a sphere has no added-mass form"
    );
    assert!(!stdout.contains("added-mass forms"));
    std::fs::remove_dir_all(&dir).unwrap();
}
