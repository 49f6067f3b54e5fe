//! Margins against wind speed (issue 15, `margins --wind LIST`, src/margins/series.rs), set B
//! in the symmetric configuration (`cases/lar-b-symmetric.json`):
//! - two speeds: the series JSON `{case, title, points}` holds two points whose margins
//!   are, field for field, the single runs' JSON at each speed (without its `case` and
//!   `title`), and the folder has its four files with one CSV row per point;
//! - a failing point does not stop the run: with k_p 1.5, k_i 0, k_d 0 the trim at 30 m/s
//!   fails (the passive trim under the blown-down sphere does not converge: recorded with
//!   its reason, margins null, exit 0) while the 2 m/s point
//!   is reported with an unstable nominal loop (no κ_up, κ_low nor delay margin: nulls).

mod common;

use common::{run_binary, TempDir};
use serde_json::Value;

const CASE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/lar-b-symmetric.json");
const STABLE_GAINS: [&str; 3] = ["control.kp=0.5", "control.ki=0.1", "control.kd=0"];

fn with_gains<'a>(mut args: Vec<&'a str>, gains: &[&'a str]) -> Vec<&'a str> {
    for g in gains {
        args.extend(["--set", g]);
    }
    args
}

fn read_json(path: &str) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn two_speeds_give_the_two_single_runs_margins() {
    let dir = TempDir::new("margins-series");
    let (series_json, folder) = (dir.path("series.json"), dir.path("report"));
    let singles: Vec<(&str, String)> = [("4", dir.path("u4.json")), ("6", dir.path("u6.json"))].into();
    // The three runs at once (the machine's cores shared).
    std::thread::scope(|s| {
        let series = s.spawn(|| {
            let args = vec![
                "margins",
                CASE,
                "--wind",
                "4,6",
                "--json",
                &series_json,
                "--out",
                &folder,
            ];
            run_binary(&with_gains(args, &STABLE_GAINS), None)
        });
        let runs: Vec<_> = singles
            .iter()
            .map(|(u, path)| {
                s.spawn(move || {
                    let args = vec!["margins", CASE, "--wind", u, "--json", path.as_str()];
                    run_binary(&with_gains(args, &STABLE_GAINS), None)
                })
            })
            .collect();
        for r in runs.into_iter().chain([series]) {
            let (code, out, err) = r.join().unwrap();
            assert_eq!(code, 0, "{out}\n{err}");
        }
    });
    let series = read_json(&series_json);
    assert_eq!(series["case"], "lar-b-symmetric");
    assert!(
        series["title"].as_str().unwrap().contains("control.kp = 0.5"),
        "{}",
        series["title"]
    );
    let points = series["points"].as_array().unwrap();
    assert_eq!(points.len(), 2);
    for (point, (u, path)) in points.iter().zip(&singles) {
        assert_eq!(point["wind_speed"].as_f64().unwrap(), u.parse::<f64>().unwrap());
        assert_eq!(point["latency"].as_f64().unwrap(), 0.1, "the case's latency");
        assert!(point["reason"].is_null());
        let mut single = read_json(path);
        let object = single.as_object_mut().unwrap();
        assert_eq!(object.remove("case").unwrap(), "lar-b-symmetric");
        object.remove("title").unwrap();
        assert_eq!(
            point["margins"], single,
            "U = {u} m/s: the series' margins are the single run's"
        );
        assert!(point["margins"]["gain_margin"]["upper"]["value"].as_f64().unwrap() > 1.0);
    }
    let files: Vec<String> = std::fs::read_dir(&folder)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| !n.starts_with('.'))
        .collect();
    for f in ["index.html", "margins.json", "margins.csv", "margins.svg"] {
        assert!(files.contains(&f.to_string()), "{f} in {files:?}");
    }
    let csv = std::fs::read_to_string(format!("{folder}/margins.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows.len(), 3, "{csv}");
    assert!(
        rows[0].starts_with("wind_speed [m/s],latency [s],status,kappa_upper [-]"),
        "{csv}"
    );
    assert!(
        rows[1].starts_with("4,0.1,stable,") && rows[2].starts_with("6,0.1,stable,"),
        "{csv}"
    );
    let kappa = |k: usize| points[k]["margins"]["gain_margin"]["upper"]["value"].as_f64().unwrap();
    let csv_kappa = |row: &str| row.split(',').nth(3).unwrap().parse::<f64>().unwrap();
    assert_eq!(csv_kappa(rows[1]), kappa(0));
    assert_eq!(csv_kappa(rows[2]), kappa(1));
}

#[test]
fn a_failing_point_is_recorded_and_the_run_goes_on() {
    let dir = TempDir::new("margins-series-fail");
    let json = dir.path("series.json");
    let args = vec!["margins", CASE, "--wind", "2,30", "--json", &json];
    let (code, out, err) = run_binary(
        &with_gains(args, &["control.kp=1.5", "control.ki=0", "control.kd=0"]),
        None,
    );
    assert_eq!(code, 0, "a failed point is an outcome: {out}\n{err}");
    assert!(out.contains("failed at U = 30 m/s"), "{out}");
    let series = read_json(&json);
    let points = series["points"].as_array().unwrap();
    assert_eq!(points.len(), 2);
    let (unstable, failed) = (&points[0], &points[1]);
    assert_eq!(failed["wind_speed"].as_f64().unwrap(), 30.0);
    assert!(failed["margins"].is_null());
    let reason = failed["reason"].as_str().unwrap();
    assert!(reason.contains("no trim at U = 30 m/s"), "{reason}");
    assert_eq!(unstable["wind_speed"].as_f64().unwrap(), 2.0);
    assert!(unstable["reason"].is_null());
    let m = &unstable["margins"];
    assert_eq!(m["nominal"]["stable"], false);
    assert!(!m["nominal"]["failing"].as_array().unwrap().is_empty());
    for null in [
        &m["gain_margin"]["upper"],
        &m["gain_margin"]["lower"],
        &m["delay_margin"],
    ] {
        assert!(null.is_null(), "an unstable nominal loop has no margin: {null}");
    }
    assert!(out.contains("unstable"), "{out}");
}
