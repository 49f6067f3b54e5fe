//! Mode tracking of one block across the sweep's analysed points, with each branch's
//! majority name and flags (name changes, low-MAC matches, crossings).

use super::{SweepPoint, TrackedMode, TrackedPoint};
use crate::analysis::Analysis;
use crate::linearize::BlockKind;
use crate::modes::track::track;
use crate::settings::Settings;

pub(super) fn track_block(
    points: &[SweepPoint],
    kind: BlockKind,
    settings: &Settings,
    first_id: usize,
) -> Vec<TrackedMode> {
    let analyzed: Vec<(usize, &Analysis)> = points
        .iter()
        .enumerate()
        .filter_map(|(i, p)| p.analysis().map(|a| (i, a)))
        .collect();
    let steps: Vec<&[crate::modes::Mode]> = analyzed.iter().map(|(_, a)| a.block(kind).modes.as_slice()).collect();
    let branches = track(&steps, &settings.tracking);
    let mut out: Vec<TrackedMode> = branches
        .iter()
        .enumerate()
        .map(|(k, b)| {
            let pts: Vec<TrackedPoint> = b
                .points
                .iter()
                .map(|bp| {
                    let (pi, a) = analyzed[bp.step];
                    let m = &a.block(kind).modes[bp.mode];
                    TrackedPoint {
                        point: pi,
                        wind_speed: a.wind_speed,
                        mode: bp.mode,
                        name: m.name.clone(),
                        eigenvalue: m.eigenvalue,
                        metrics: m.metrics,
                        confidence: m.confidence,
                        mac: bp.mac,
                    }
                })
                .collect();
            let name = majority_name(&pts);
            let mut flags = vec![];
            flags.extend(name_changes(&pts, &name));
            for p in &pts {
                if let Some(mac) = p.mac.filter(|m| *m < settings.tracking.low_mac) {
                    flags.push(format!(
                        "low-confidence match at U = {} m/s (MAC {mac:.2})",
                        p.wind_speed
                    ));
                }
            }
            TrackedMode {
                id: first_id + k,
                block: kind,
                name,
                points: pts,
                flags,
            }
        })
        .collect();
    flag_crossings(&mut out);
    out
}

/// Runs of consecutive points named otherwise than the branch: "named `x` at U = a–b m/s".
fn name_changes(points: &[TrackedPoint], name: &str) -> Vec<String> {
    let mut runs: Vec<(String, f64, f64)> = vec![];
    let mut previous_matched = true;
    for p in points {
        if p.name == name {
            previous_matched = true;
            continue;
        }
        match runs.last_mut() {
            Some(run) if !previous_matched && run.0 == p.name => run.2 = p.wind_speed,
            _ => runs.push((p.name.clone(), p.wind_speed, p.wind_speed)),
        }
        previous_matched = false;
    }
    runs.into_iter()
        .map(|(n, a, b)| {
            if a == b {
                format!("named `{n}` at U = {a} m/s")
            } else {
                format!("named `{n}` at U = {a}–{b} m/s")
            }
        })
        .collect()
}

fn majority_name(points: &[TrackedPoint]) -> String {
    let mut counts: Vec<(&str, usize)> = vec![];
    for p in points {
        match counts.iter_mut().find(|(n, _)| *n == p.name) {
            Some(c) => c.1 += 1,
            None => counts.push((&p.name, 1)),
        }
    }
    // Most frequent; ties go to the name met first (the lowest speed).
    let best = counts.iter().map(|c| c.1).max().unwrap_or(0);
    counts
        .iter()
        .find(|c| c.1 == best)
        .map(|c| c.0.to_string())
        .unwrap_or_default()
}

/// Two branches whose frequency order swaps between neighbouring speeds cross (or veer).
fn flag_crossings(tracks: &mut [TrackedMode]) {
    let omega_at =
        |t: &TrackedMode, point: usize| t.points.iter().find(|p| p.point == point).map(|p| p.metrics.omega_n);
    let mut notes: Vec<(usize, String)> = vec![];
    for a in 0..tracks.len() {
        for b in a + 1..tracks.len() {
            let (ta, tb) = (&tracks[a], &tracks[b]);
            for w in ta.points.windows(2) {
                let (p0, p1) = (w[0].point, w[1].point);
                if let (Some(b0), Some(b1)) = (omega_at(tb, p0), omega_at(tb, p1)) {
                    let (a0, a1) = (w[0].metrics.omega_n, w[1].metrics.omega_n);
                    if (a0 - b0).signum() != (a1 - b1).signum() {
                        let (u0, u1) = (w[0].wind_speed, w[1].wind_speed);
                        notes.push((
                            a,
                            format!("crosses mode {} (`{}`) between U = {u0} and {u1} m/s", tb.id, tb.name),
                        ));
                        notes.push((
                            b,
                            format!("crosses mode {} (`{}`) between U = {u0} and {u1} m/s", ta.id, ta.name),
                        ));
                    }
                }
            }
        }
    }
    for (i, n) in notes {
        tracks[i].flags.push(n);
    }
}
