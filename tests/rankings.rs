//! Issue 11: rankings decided by noise are ties, worst ζ is taken over the same speeds for
//! every configuration, unresolved modes are marked and never ranked, and instability
//! ranges that run into an end of the sweep say so.

mod common;

use aerostab::compare::{common_points, configuration, sweep_all, worst_zeta};
use aerostab::model::Provenance;
use aerostab::modes::Stability;
use aerostab::report::compare_files::{CompareProvenance, CompareReport};
use aerostab::report::sweep_json::{modes_csv, SweepReport, CSV_HEADER};
use aerostab::scan::{run_scan, ScanParameter};
use aerostab::sweep::{run_sweep, ModePoint};
use common::tolerance::BISECTED_SPEED;

/// Worst ζ of the baseline against a 1e-4 mass nudge: the compare's default
/// `settings.report.zeta_resolution` (asserted = 1e-3 in the test), so that the two are tied
/// by the report's own rule. Measured ≤ 2.7e-5 (the nudge moves ζ by that much).
const ZETA_RESOLUTION: f64 = 1e-3;

fn sweep_report(speeds: &[f64]) -> SweepReport {
    let (case, model) = common::baseline(&[]);
    SweepReport::new(&case, &run_sweep(&model, speeds, &case.settings))
}

/// A hair's change of the aerostat mass moves every worst ζ by far less than 1e-3: the
/// configurations are tied (before: one was named most damped, another least damped).
#[test]
fn differences_below_the_resolution_are_ties_in_compare() {
    let path = common::case_path("baseline.json");
    let (case, _) = common::baseline(&[]);
    let nudged = format!("aerostat.mass={}", case.aerostat.as_ref().unwrap().mass * 1.0001);
    let configs = vec![
        configuration(&path, "baseline".into(), vec![]).unwrap(),
        configuration(&path, "nudged".into(), vec![nudged.clone()]).unwrap(),
    ];
    let sweeps = sweep_all(configs, &[0.0, 1.0, 2.0, 4.0, 8.0]).unwrap();
    let provenance = CompareProvenance::new(&sweeps, &[], &[("nudged".into(), vec![nudged])]);
    let r = CompareReport::new(&sweeps, &[4.0], provenance);
    assert_eq!(r.zeta_resolution, 1e-3);
    let mut differing = 0;
    for m in r.modes.iter().filter(|m| !m.ranking.top.is_empty()) {
        let (a, b) = (m.rows[0].worst_zeta.unwrap(), m.rows[1].worst_zeta.unwrap());
        assert!(
            (a - b).abs() < ZETA_RESOLUTION,
            "{} {}: {a} vs {b}",
            m.block.as_str(),
            m.name
        );
        differing += usize::from(a != b);
        assert!(m.ranking.tied, "{} {}: {:?}", m.block.as_str(), m.name, m.ranking);
        assert!(
            m.ranking.describe().starts_with("tied within Δζ = 0.001: "),
            "{}",
            m.ranking.describe()
        );
    }
    assert!(
        differing > 0,
        "the nudge changes some worst ζ (else this tests nothing)"
    );
}

/// Worst ζ is compared over the speeds where every configuration has the mode: a speed one
/// configuration lacks is dropped for all, and said to be.
#[test]
fn worst_zeta_uses_the_same_speeds_for_every_configuration() {
    let speeds = [0.0, 1.0, 2.0, 3.0];
    let point = |k: usize, zeta: f64| ModePoint {
        point: k,
        wind_speed: speeds[k],
        name: "pendulum".into(),
        zeta: Some(zeta),
        period_n: Some(6.0),
        stability: Stability::Stable,
        resolved: true,
    };
    // A has its weakest damping at 2 m/s, where B has no analysis.
    let a = vec![point(0, 0.0), point(1, 0.05), point(2, 0.01), point(3, 0.04)];
    let b = vec![point(0, 0.0), point(1, 0.045), point(3, 0.035)];
    let (compared, dropped) = common_points(&speeds, &[&a, &b]);
    assert_eq!(
        (compared.as_slice(), dropped.as_slice()),
        ([1, 3].as_slice(), [2].as_slice())
    );
    assert_eq!(worst_zeta(&a, &compared), Some(0.04));
    assert_eq!(worst_zeta(&b, &compared), Some(0.035));
    // An unresolved point is not ranked, and its speed is dropped for all.
    let mut c = a.clone();
    c[3].resolved = false;
    let (compared, dropped) = common_points(&speeds, &[&c, &b]);
    assert_eq!(
        (compared.as_slice(), dropped.as_slice()),
        ([1].as_slice(), [2, 3].as_slice())
    );
    // A neutral point and one at zero wind are never ranked.
    let mut d = b.clone();
    d[2].stability = Stability::Neutral;
    assert_eq!(worst_zeta(&d, &[0, 1, 3]), Some(0.045));
}

/// The break strength does not enter the dynamics: every design has the same worst ζ, so
/// there is no best design (before: the scan picked one).
#[test]
fn a_scan_without_a_difference_has_no_single_best_design() {
    let (case, _) = common::baseline(&[]);
    let parameters = vec![ScanParameter::numbers(
        "tether.break_strength",
        &[30000.0, 35000.0, 40000.0],
    )];
    let scan = run_scan(&case, Provenance::in_memory(), &parameters, &[1.0, 4.0], &|| {}).unwrap();
    assert_eq!(scan.best, None);
    assert_eq!(scan.best_tied, [0, 1, 2]);
    let summary = scan.best_summary();
    assert!(
        summary.starts_with("no single best design: tied within Δζ = 0.001: tether.break_strength = 30000; "),
        "{summary}"
    );
}

/// Every tracked point says whether the chain resolves it, in the JSON record and the CSV;
/// the least-damped list never names an unresolved mode. Expected here independently of
/// `modes/discretization.rs`: a transverse harmonic k of the element-mean lumping at n
/// elements, x = kπ/2n, s = sin x / x, errs by 1 − s in ω and |cos²x / s − 1| in ζ; it is
/// resolved when both are within settings.modes.max_discretization_error; a body mode is
/// always resolved; a mix of a harmonic with a body mode never.
#[test]
fn unresolved_modes_are_marked_in_json_and_csv_and_never_least_damped() {
    let r = sweep_report(&[1.0, 5.0]);
    let n = r.case.tether.as_ref().unwrap().elements as f64;
    let max_error = r.settings.modes.max_discretization_error;
    let harmonic = |name: &str| name.strip_prefix("tether_harmonic_").map(|k| k.parse::<f64>().unwrap());
    let mut unresolved = 0;
    for t in &r.tracked_modes {
        for p in &t.points {
            let expected = if let Some(k) = harmonic(&p.name) {
                let x = k * std::f64::consts::PI / (2.0 * n);
                let s = x.sin() / x;
                (1.0 - s).max((x.cos().powi(2) / s - 1.0).abs()) <= max_error
            } else if p.name.starts_with("axial_harmonic_") {
                p.resolved
            } else if let Some(parts) = p.name.strip_prefix("mixed:") {
                let body = parts
                    .split('+')
                    .any(|m| harmonic(m).is_none() && !m.starts_with("axial_harmonic_"));
                let chain = parts
                    .split('+')
                    .any(|m| harmonic(m).is_some() || m.starts_with("axial_harmonic_"));
                if body && chain {
                    false
                } else {
                    p.resolved
                }
            } else {
                true
            };
            assert_eq!(p.resolved, expected, "{} at {}", p.name, p.wind_speed);
            unresolved += usize::from(!p.resolved);
        }
    }
    assert!(unresolved > 0, "the baseline (n = {n}) has unresolved harmonics");
    let json: serde_json::Value = serde_json::from_str(&r.to_json()).unwrap();
    assert!(json["tracked_modes"][0]["points"][0]["resolved"].is_boolean());
    let csv = modes_csv(&r);
    assert_eq!(
        CSV_HEADER,
        "block,key,name,wind_speed [m/s],sigma [1/s],omega_d [rad/s],omega_n [rad/s],zeta [-],period_n [s],period_d [s],stability,resolved"
    );
    assert_eq!(csv.lines().filter(|l| l.ends_with(",false")).count(), unresolved);
    for line in csv.lines().skip(1) {
        let cells: Vec<&str> = line.split(',').collect();
        assert!(
            ["stable", "neutral", "unstable", "undetermined"].contains(&cells[10]),
            "{line}"
        );
    }
    for l in &r.least_damped {
        let t = r
            .tracked_modes
            .iter()
            .flat_map(|t| t.points.iter())
            .find(|p| p.wind_speed == l.wind_speed && p.name == l.mode)
            .unwrap();
        assert!(t.resolved, "{l:?}");
    }
}

/// The baseline's lateral pendulum is unstable over 1.37–3.34 m/s: swept over 1…3 m/s the
/// range runs to the end of the sweep, over 2…4 m/s it starts with it, and neither end is
/// worded as a crossing.
#[test]
fn ranges_that_reach_an_end_of_the_sweep_are_open() {
    let r = sweep_report(&[1.0, 2.0, 3.0]);
    let [range] = r.instability_ranges.as_slice() else {
        panic!("{:?}", r.instability_ranges)
    };
    assert!(
        (range.from - 1.37).abs() < BISECTED_SPEED && range.to == 3.0,
        "{range:?}"
    );
    assert!(!range.open_start && range.open_end);
    assert_eq!(
        range.describe(),
        format!("≥ {:.2} m/s, to the end of the sweep", range.from)
    );
    let json: serde_json::Value = serde_json::from_str(&r.to_json()).unwrap();
    assert_eq!(json["instability_ranges"][0]["open_end"], true);
    let summary = aerostab::report::sweep_files::stability_summary(&r);
    assert!(summary.contains("to the end of the sweep"), "{summary}");

    let r = sweep_report(&[2.0, 3.0, 4.0]);
    let [range] = r.instability_ranges.as_slice() else {
        panic!("{:?}", r.instability_ranges)
    };
    assert!(
        range.from == 2.0 && (range.to - 3.34).abs() < BISECTED_SPEED,
        "{range:?}"
    );
    assert!(range.open_start && !range.open_end);
    assert_eq!(
        range.describe(),
        format!("≤ {:.2} m/s, from the start of the sweep", range.to)
    );

    let r = sweep_report(&[1.0, 2.0, 4.0]);
    let [range] = r.instability_ranges.as_slice() else {
        panic!("{:?}", r.instability_ranges)
    };
    assert!(!range.open_start && !range.open_end, "{range:?}");
    assert_eq!(range.describe(), format!("{:.2}–{:.2} m/s", range.from, range.to));
}
