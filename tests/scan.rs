//! Design scans (issue 6): results independent of the number of jobs, the best design and
//! the stability boundary consistent with single sweeps.

mod common;

use aerostab::scan::{run_scan, ScanParameter};
use common::tolerance::BISECTED_SPEED;

fn pitch_scan(jobs: usize) -> aerostab::scan::Scan {
    let (case, _) = common::baseline(&[]);
    let parameters = vec![ScanParameter::numbers(
        "aerostat.attachment.pitch_deg",
        &[-10.0, -7.0, -4.0, -1.0],
    )];
    let pool = rayon::ThreadPoolBuilder::new().num_threads(jobs).build().unwrap();
    pool.install(|| {
        run_scan(
            &case,
            aerostab::model::Provenance::in_memory(),
            &parameters,
            &[0.0, 1.0, 2.0, 3.0, 4.0, 6.0, 10.0],
            &|| {},
        )
    })
    .unwrap()
}

#[test]
fn scan_results_do_not_depend_on_the_number_of_jobs() {
    let one = serde_json::to_string(&pitch_scan(1)).unwrap();
    let two = serde_json::to_string(&pitch_scan(2)).unwrap();
    assert_eq!(one, two);
}

#[test]
fn the_best_design_maximizes_the_worst_case_damping() {
    let scan = pitch_scan(2);
    let best = scan
        .best
        .expect("a complete design, ahead of the others by more than Δζ");
    assert_eq!(scan.best_tied, [best]);
    // Some design is stable throughout (−10°, below), so the best is one of those.
    assert!(scan.points[best].instability_ranges.is_empty());
    let z = scan.points[best].worst_zeta.unwrap();
    for (k, p) in scan.points.iter().enumerate() {
        assert!(p.worst_zeta.is_none_or(|w| w <= z) || !p.instability_ranges.is_empty());
        if k != best {
            assert!(p.worst_zeta.is_none_or(|w| z - w >= scan.zeta_resolution));
        }
    }
    // The baseline pitch (−4°) has the light-wind lateral-pendulum range of its own sweep.
    let baseline = scan.points.iter().find(|p| p.design == [-4.0]).unwrap();
    let r = &baseline.instability_ranges;
    assert!(
        r.len() == 1
            && r[0].mode == "pendulum"
            && (r[0].from - 1.37).abs() < BISECTED_SPEED
            && (r[0].to - 3.34).abs() < BISECTED_SPEED,
        "{r:?}"
    );
    assert!(baseline.worst_zeta.unwrap() < 0.0);
    // −10° is free of it (the map in reports/scan-pitch-baseline shows the boundary closing).
    assert!(scan
        .points
        .iter()
        .find(|p| p.design == [-10.0])
        .unwrap()
        .instability_ranges
        .is_empty());
}

#[test]
fn scan_command_writes_a_stability_map() {
    let dir = std::env::temp_dir().join(format!("aerostab-scan-{}", std::process::id()));
    let out = common::run_binary_output(
        [
            "scan",
            "cases/baseline.json",
            "--param",
            "aerostat.attachment.pitch_deg=-8:-2:3",
            "--param",
            "tether.length=100:300:200",
            "--wind",
            "0:4:2",
            "--jobs",
            "2",
            "--out",
            dir.to_str().unwrap(),
        ],
        Some(common::manifest_dir()),
    );
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stdout).contains("best design"));
    let svg = std::fs::read_to_string(dir.join("stability-map.svg")).unwrap();
    roxmltree::Document::parse(&svg).unwrap();
    let csv = std::fs::read_to_string(dir.join("scan.csv")).unwrap();
    assert!(csv.starts_with("aerostat.attachment.pitch_deg,tether.length,wind_speed [m/s],min_zeta [-],least_damped\n"));
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(dir.join("report.json")).unwrap()).unwrap();
    assert_eq!(report["provenance"]["case_file"], "cases/baseline.json");
    assert_eq!(report["provenance"]["overrides"], serde_json::json!([]));
    assert_eq!(csv.lines().count(), 1 + 3 * 2 * 3);
    for bad in [
        ["--param", "aerostat.attachment.pitch_deg"],
        ["--param", "tether.lenght=1:2:1"],
    ] {
        let out = common::run_binary_output(
            [
                "scan",
                "cases/baseline.json",
                bad[0],
                bad[1],
                "--out",
                dir.to_str().unwrap(),
            ],
            Some(common::manifest_dir()),
        );
        assert_eq!(
            out.status.code(),
            Some(2),
            "{bad:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}
