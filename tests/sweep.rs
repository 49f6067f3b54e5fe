//! Sweeps, mode tracking and the report files (issue 3).

mod common;

use aerostab::linearize::BlockKind::{self, Lateral, Longitudinal};
use aerostab::report::plot::{color, hex};
use aerostab::report::sweep_files::{plotted_tracks, sweep_files, PLOT_FILES};
use aerostab::report::sweep_json::{SweepReport, CSV_HEADER};
use aerostab::sweep::{default_speeds, run_sweep, Sweep};

fn baseline_sweep() -> (aerostab::model::Case, Sweep) {
    let (case, model) = common::baseline(&[]);
    let sweep = run_sweep(&model, &default_speeds(), &case.settings);
    (case, sweep)
}

/// The largest relative change of a named track's |λ| over one 1 m/s step: a branch that
/// jumps by more than a quarter has switched modes. Measured ≤ 0.050 over 1–20 m/s.
const CONTINUITY: f64 = 0.25;

/// The named modes of MODEL.md section 11: each must be one branch over 1–20 m/s.
const NAMED: [(BlockKind, &str); 8] = [
    (Longitudinal, "pendulum"),
    (Longitudinal, "pitch"),
    (Longitudinal, "axial_spring"),
    (Longitudinal, "tether_harmonic_1"),
    (Lateral, "pendulum"),
    (Lateral, "roll"),
    (Lateral, "tether_harmonic_1"),
    (Lateral, "tether_harmonic_2"),
];

#[test]
fn named_modes_are_tracked_over_the_whole_sweep() {
    let (_, sweep) = baseline_sweep();
    assert!(
        sweep.points.iter().all(|p| p.analysis().is_some()),
        "every baseline speed trims"
    );
    for (block, name) in NAMED {
        // The track keyed `<block>.<name>`, and the pieces it is split into where the
        // classifier's name changes (linked by their `split: continued by` flags).
        let key = format!("{}.{name}", block.as_str());
        let mut piece = sweep
            .tracks
            .iter()
            .find(|t| t.key == key)
            .unwrap_or_else(|| panic!("no `{key}` track"));
        let mut speeds: Vec<f64> = vec![];
        loop {
            // One name per track.
            for p in &piece.points {
                assert_eq!(
                    p.name, piece.name,
                    "{}: `{}` at U = {}",
                    piece.key, p.name, p.wind_speed
                );
            }
            // Eigenvalue continuity: a 1 m/s step moves |λ| by less than a quarter.
            for w in piece.points.windows(2).filter(|w| w[0].wind_speed >= 1.0) {
                let (a, b) = (w[0].metrics.omega_n, w[1].metrics.omega_n);
                assert!(
                    (a - b).abs() < CONTINUITY * a.max(b),
                    "{block:?} {name}: |λ| {a} → {b} at U = {}",
                    w[1].wind_speed
                );
            }
            speeds.extend(piece.points.iter().map(|p| p.wind_speed));
            let next = piece
                .flags
                .iter()
                .find_map(|f| f.strip_prefix("split: continued by `"))
                .and_then(|f| f.split('`').next());
            match next {
                Some(k) => piece = sweep.tracks.iter().find(|t| t.key == k).expect("linked track"),
                None => break,
            }
        }
        for u in 1..=20 {
            assert!(
                speeds.contains(&(u as f64)),
                "{block:?} {name}: missing U = {u} in {speeds:?}"
            );
        }
    }
}

/// The baseline's lateral pendulum is unstable in light wind (MODEL.md section 13 warns
/// of this small, sensitive margin): the range is reported, bisected to 0.01 m/s.
#[test]
fn instability_ranges_are_found_and_bisected() {
    let (_, sweep) = baseline_sweep();
    let r = &sweep.instability_ranges;
    assert_eq!(r.len(), 1, "{r:?}");
    assert_eq!((r[0].block, r[0].mode.as_str()), (Lateral, "pendulum"));
    // Bracketed by the sweep points (1 stable, 2 and 3 unstable, 4 stable) and resolved.
    assert!(
        r[0].from > 1.0 && r[0].from < 2.0 && r[0].to > 3.0 && r[0].to < 4.0,
        "{r:?}"
    );
    let (case, model) = common::baseline(&[]);
    for (u, unstable) in [
        (r[0].from - 0.02, false),
        (r[0].from + 0.02, true),
        (r[0].to - 0.02, true),
        (r[0].to + 0.02, false),
    ] {
        let a = aerostab::analysis::analyze(&model, u, &case.settings).unwrap();
        let m = common::mode(&a, Lateral, "pendulum");
        assert_eq!(
            m.metrics.stability == aerostab::modes::Stability::Unstable,
            unstable,
            "U = {u}: ζ = {:?}",
            m.metrics.zeta
        );
    }
}

#[test]
fn report_files_are_complete_and_consistent() {
    let (case, sweep) = baseline_sweep();
    let report = SweepReport::new(&case, &sweep);
    // JSON round-trips through serde.
    let back: SweepReport = serde_json::from_str(&report.to_json()).unwrap();
    assert_eq!(back, report);
    let files = sweep_files(&report, false).unwrap();
    let file = |name: &str| -> String {
        String::from_utf8(
            files
                .iter()
                .find(|(n, _)| n == name)
                .unwrap_or_else(|| panic!("{name}"))
                .1
                .clone(),
        )
        .unwrap()
    };
    // CSV: the documented header, one row per (speed, tracked mode).
    let csv = file("modes.csv");
    let rows: usize = report.tracked_modes.iter().map(|t| t.points.len()).sum();
    assert_eq!(csv.lines().next(), Some(CSV_HEADER));
    assert_eq!(csv.lines().count(), rows + 1);
    assert!(!csv.contains("NaN"));
    // SVGs parse as XML and hold one coloured series per plotted mode.
    for (name, block) in [
        (PLOT_FILES[0], Some(Longitudinal)),
        (PLOT_FILES[1], Some(Lateral)),
        (PLOT_FILES[2], None),
        (PLOT_FILES[3], None),
    ] {
        let svg = file(name);
        let doc = roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{name}: {e}"));
        let blocks = match block {
            Some(b) => vec![b],
            None => vec![Longitudinal, Lateral],
        };
        for b in blocks {
            let tracks = plotted_tracks(&report, b, false);
            assert!(tracks.len() >= 4, "{name}: {} modes plotted", tracks.len());
            for (k, t) in tracks.iter().enumerate() {
                let stroke = hex(&color(k));
                let series = doc
                    .descendants()
                    .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some(stroke.as_str()))
                    .count();
                assert!(series >= 1, "{name}: no series for {}", t.key);
                // The legend names the key, marked where the chain does not resolve it.
                let label = format!("{}{}", t.key, aerostab::report::sweep_files::unresolved_mark(t));
                assert!(
                    doc.descendants().any(|n| n.text().is_some_and(|x| x.trim() == label)),
                    "{name}: no legend `{label}`"
                );
            }
        }
    }
    // The page references every plot and the data, and holds the tables.
    let html = file("index.html");
    for f in PLOT_FILES.iter().chain(["report.json", "modes.csv"].iter()) {
        assert!(html.contains(&format!("\"{f}\"")), "index.html does not reference {f}");
    }
    assert!(html.matches("<table>").count() >= 5);
    assert!(html.contains("UNSTABLE") && html.contains("lateral pendulum"));
    assert!(!html.contains("<script") && !html.contains("http://") && !html.contains("https://"));
}

#[test]
fn a_failed_speed_is_recorded_and_the_sweep_goes_on() {
    let (case, mut model) = common::baseline(&[]);
    // An asymmetric centre of buoyancy: no x-z plane trim exists at any speed.
    model.aerostat_mut().centre_of_buoyancy.y = 0.05;
    let sweep = run_sweep(&model, &[0.0, 1.0, 2.0], &case.settings);
    assert_eq!(sweep.points.len(), 3);
    for p in &sweep.points {
        assert!(p.analysis().is_none());
        let aerostab::sweep::PointOutcome::Failed { error } = &p.outcome else {
            unreachable!()
        };
        // The reason is typed: the trim that did not converge, with its status.
        let aerostab::analysis::AnalysisError::NoTrim { trim } = error else {
            panic!("expected no trim, got {error:?}")
        };
        assert_eq!(trim.status, aerostab::trim::TrimStatus::NotSymmetric);
        let reason = error.to_string();
        assert!(reason.contains("mirror-symmetric"), "{reason}");
        assert!(reason.contains(": not_symmetric: "), "{reason}");
    }
    let report = SweepReport::new(&case, &sweep);
    assert!(
        sweep_files(&report, false).is_ok(),
        "a report is written even when every point fails"
    );
}

/// The same case and settings give byte-identical JSON and CSV (no timestamps, no
/// unordered maps, no parallelism in the numbers).
#[test]
fn reports_are_deterministic() {
    let render = || {
        let (case, sweep) = baseline_sweep();
        let report = SweepReport::new(&case, &sweep);
        sweep_files(&report, false).unwrap()
    };
    let (a, b) = (render(), render());
    for ((name, x), (_, y)) in a.iter().zip(&b) {
        assert!(x == y, "{name} differs between two identical runs");
    }
}

/// A failure between two files leaves the previous report intact and no partial files.
#[test]
fn an_interrupted_write_leaves_the_previous_report() {
    use aerostab::report::folder::write_folder;
    let base = std::env::temp_dir().join(format!("aerostab-interrupted-{}", std::process::id()));
    let dir = base.join("report");
    let good: Vec<(String, Vec<u8>)> = vec![
        ("report.json".into(), b"{\"old\": true}".to_vec()),
        ("modes.csv".into(), b"old".to_vec()),
    ];
    write_folder(&dir, &good, false).unwrap();
    // The second file cannot be written (its name points into a missing folder).
    let bad: Vec<(String, Vec<u8>)> = vec![
        ("report.json".into(), b"{\"new\": true}".to_vec()),
        ("missing/modes.csv".into(), b"new".to_vec()),
    ];
    assert!(write_folder(&dir, &bad, false).is_err());
    assert_eq!(std::fs::read(dir.join("report.json")).unwrap(), b"{\"old\": true}");
    assert_eq!(std::fs::read(dir.join("modes.csv")).unwrap(), b"old");
    let leftovers: Vec<String> = std::fs::read_dir(&base)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n != "report")
        .collect();
    assert!(leftovers.is_empty(), "partial files left: {leftovers:?}");
}

/// Parallel analyses and crossings: the sweep is the same, byte for byte in every report
/// file, on one thread and on two.
#[test]
fn sweep_is_the_same_on_one_thread_and_on_two() {
    let render = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            let (case, sweep) = baseline_sweep();
            sweep_files(&SweepReport::new(&case, &sweep), false).unwrap()
        })
    };
    let (one, two) = (render(1), render(2));
    for ((name, x), (_, y)) in one.iter().zip(&two) {
        assert!(x == y, "{name} differs between one and two threads");
    }
}

/// The bisection's probes (inverse iteration on one mode) decide every trial speed as the
/// whole analysis would: with `low_mac = 1` no probe is ever sure, every trial falls back
/// to the whole analysis, and the crossings come out identical. Both for the inertial
/// form's lateral-pendulum range and a shorter tether's.
#[test]
fn probed_crossings_equal_those_of_whole_analyses() {
    for set in [&[][..], &["tether.length=100"][..]] {
        let ranges = |extra: &[&str]| {
            let all: Vec<&str> = set.iter().chain(extra).copied().collect();
            let (case, model) = common::baseline(&all);
            run_sweep(&model, &default_speeds(), &case.settings).instability_ranges
        };
        let (probed, whole) = (ranges(&[]), ranges(&["settings.tracking.low_mac=1"]));
        assert!(!probed.is_empty(), "{set:?}: expected an instability range");
        assert_eq!(probed.len(), whole.len(), "{set:?}: {probed:?} vs {whole:?}");
        for (p, w) in probed.iter().zip(&whole) {
            assert_eq!((p.from, p.to, &p.mode), (w.from, w.to, &w.mode), "{set:?}");
        }
    }
}
