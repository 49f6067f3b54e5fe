//! Issue 11: one name per track, stable track keys, names that follow the motion.

mod common;

use aerostab::linearize::BlockKind::Lateral;
use aerostab::model::Model;
use aerostab::sweep::{run_sweep, Sweep};

/// A track's median ω under two grids, relative: the spans differ (0–20 against 0–25 m/s, or
/// every other speed), so the median moves with the span; 25 % still tells neighbouring
/// modes apart. Measured ≤ 0.133 (lateral.roll.2; 0.12 longitudinal.pendulum), mixed pieces
/// left out.
const SAME_MODE_OMEGA: f64 = 0.25;

/// Median ω [rad/s] below which a track is neutral (the zero-wind yaw: ω is round-off, a
/// relative comparison is meaningless). Measured 5.3e-9 (lateral.yaw.2), 1.8e-6 (a mixed
/// yaw+roll piece); the smallest other median is the lateral pendulum's 0.108.
const NEUTRAL_OMEGA: f64 = 1e-3;

/// −λ [1/s] of the overdamped lateral pendulum's slow root (rotation frozen, U = 5 m/s):
/// this model's value to three significant figures, measured with
/// `cargo test --release --test track_names overdamped -- --nocapture` printing the
/// eigenvalues: −0.029838 (n = 10), −0.029837 (n = 40).
const SLOW_ROOT: f64 = 0.0298;
/// Five units of the last printed digit (1.7 %): the n = 10 and 40 values differ by 6e-7,
/// the two roots by a factor 13, so the bound names the root without pinning digits.
const SLOW_ROOT_TOLERANCE: f64 = 5e-4;
/// −λ [1/s] of the fast root, measured the same way: −0.37889 (n = 10), −0.37891 (n = 40).
const FAST_ROOT: f64 = 0.379;
/// 1.3 %, the same reasoning as [`SLOW_ROOT_TOLERANCE`] (n = 10 against 40: 1.2e-5).
const FAST_ROOT_TOLERANCE: f64 = 5e-3;

fn sweep(speeds: &[f64]) -> Sweep {
    let (case, model) = common::baseline(&[]);
    run_sweep(&model, speeds, &case.settings)
}

fn grid(start: f64, stop: f64, step: f64) -> Vec<f64> {
    let n = ((stop - start) / step).round() as usize;
    (0..=n).map(|i| start + i as f64 * step).collect()
}

/// `analyze --wind 0` names the 56.4 s lateral mode `pendulum`; the sweep's track of that
/// mode must carry that name at U = 0 too, and every track its name at every point.
#[test]
fn every_track_has_one_name_and_the_lateral_pendulum_starts_at_zero_wind() {
    let s = sweep(&grid(0.0, 20.0, 1.0));
    for t in &s.tracks {
        for p in &t.points {
            assert_eq!(p.name, t.name, "{} at U = {}: {:?}", t.key, p.wind_speed, t.flags);
        }
    }
    let a0 = common::analysis(0.0, &[]);
    let pendulum = common::mode(&a0, Lateral, "pendulum");
    let t = s
        .tracks
        .iter()
        .find(|t| t.key == "lateral.pendulum")
        .expect("lateral.pendulum");
    assert_eq!(t.points[0].wind_speed, 0.0);
    assert_eq!(t.points[0].metrics.omega_n, pendulum.metrics.omega_n);
    assert_eq!(t.points.len(), 21);
    assert_eq!(s.instability_ranges.len(), 1);
    assert_eq!(s.instability_ranges[0].key, "lateral.pendulum");
}

/// The keys do not depend on the grid: the same for 0:20:1, 0:25:1 and 0:20:2.
#[test]
fn keys_are_the_same_for_any_grid() {
    let runs = [grid(0.0, 20.0, 1.0), grid(0.0, 25.0, 1.0), grid(0.0, 20.0, 2.0)].map(|g| sweep(&g));
    let keyed = |s: &Sweep| -> Vec<(String, String, f64)> {
        let mut v: Vec<_> = s
            .tracks
            .iter()
            .map(|t| (t.key.clone(), t.name.clone(), t.median_omega()))
            .collect();
        v.sort_by(|a, b| a.0.cmp(&b.0));
        v
    };
    let base = keyed(&runs[0]);
    let named = [
        "lateral.pendulum",
        "lateral.roll",
        "lateral.yaw",
        "longitudinal.pendulum",
        "longitudinal.pitch",
        "longitudinal.axial_spring",
        "longitudinal.tether_harmonic_2",
        "lateral.tether_harmonic_2",
    ];
    // Keys unique within a sweep.
    let mut names: Vec<&String> = base.iter().map(|k| &k.0).collect();
    names.dedup();
    assert_eq!(names.len(), base.len());
    for run in &runs {
        let k = keyed(run);
        for key in named {
            assert!(k.iter().any(|x| x.0 == key), "{key} missing: {k:?}");
        }
    }
    for other in &runs[1..] {
        let other = keyed(other);
        let common_keys = other.iter().filter(|b| base.iter().any(|a| a.0 == b.0)).count();
        // At least all but the few short mixed pieces of the high harmonics at the top speeds.
        assert!(
            common_keys + 3 >= base.len(),
            "{common_keys} of {} keys in common",
            base.len()
        );
        for b in &other {
            let Some(a) = base.iter().find(|a| a.0 == b.0) else {
                continue;
            };
            assert_eq!(a.1, b.1);
            // The same mode: median ω within 25 % (the spans differ: 0–20 against 0–25);
            // the short mixed pieces of the high harmonics are left out.
            assert!(
                a.1.starts_with("mixed:") || common::rel(a.2, b.2) < SAME_MODE_OMEGA || a.2 < NEUTRAL_OMEGA,
                "{}: ω {} vs {}",
                a.0,
                a.2,
                b.2
            );
        }
    }
}

/// Rotation frozen, U = 5 m/s: the overdamped lateral pendulum's two real roots are
/// `pendulum.slow` and `pendulum.fast` at n = 10 and 40 (the same root the same name),
/// and no mode is `yaw` without yaw energy.
#[test]
fn overdamped_pendulum_roots_keep_the_name_at_any_element_count() {
    for n in [10, 40] {
        let elements = format!("tether.elements={n}");
        let (case, _) = common::baseline(&["aerostat.freeze_rotation=true", &elements]);
        let a = aerostab::analysis::analyze(&Model::from_case(&case).unwrap(), 5.0, &case.settings).unwrap();
        let slow = common::mode(&a, Lateral, "pendulum.slow");
        let fast = common::mode(&a, Lateral, "pendulum.fast");
        assert_eq!(slow.eigenvalue[1], 0.0);
        assert!(
            (slow.eigenvalue[0] + SLOW_ROOT).abs() < SLOW_ROOT_TOLERANCE,
            "n = {n}: {:?}",
            slow.eigenvalue
        );
        assert!(
            (fast.eigenvalue[0] + FAST_ROOT).abs() < FAST_ROOT_TOLERANCE,
            "n = {n}: {:?}",
            fast.eigenvalue
        );
        for m in a.blocks.iter().flat_map(|b| b.modes.iter()) {
            if m.name.split(['+', ':']).any(|p| p == "yaw") {
                assert!(
                    m.energy_shares.yaw > 1e-3,
                    "n = {n}: {} with yaw share {}",
                    m.name,
                    m.energy_shares.yaw
                );
            }
        }
    }
    // With the rotation free the weathervane root is still `yaw`, with yaw energy.
    let a = common::analysis(5.0, &[]);
    assert!(common::mode(&a, Lateral, "yaw").energy_shares.yaw > 1e-3);
}
