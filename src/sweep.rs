//! A wind-speed sweep: trims by continuation from the lowest speed, the analysis at every
//! speed (a failed point is recorded with its reason and the sweep goes on), mode tracking
//! per block, the least-damped mode per speed and the wind-speed ranges where a mode is
//! unstable, each end bisected to the stability crossing.

use serde::Serialize;

use crate::analysis::{analyze_trim, Analysis};
use crate::linearize::BlockKind;
use crate::model::Model;
use crate::modes::track::{match_score, track};
use crate::modes::{ModeMetrics, Stability};
use crate::settings::Settings;
use crate::trim::{trim, trim_from, Trim};

/// Bisection stops when the bracket is narrower than this [m/s].
pub const CROSSING_RESOLUTION: f64 = 0.01;

#[derive(Debug, Clone)]
pub enum PointOutcome {
    Analyzed(Box<Analysis>),
    Failed { reason: String },
}

#[derive(Debug, Clone)]
pub struct SweepPoint {
    pub wind_speed: f64,
    pub outcome: PointOutcome,
}

impl SweepPoint {
    pub fn analysis(&self) -> Option<&Analysis> {
        match &self.outcome {
            PointOutcome::Analyzed(a) => Some(a),
            PointOutcome::Failed { .. } => None,
        }
    }
}

/// A mode at one speed of its branch.
#[derive(Debug, Clone, Serialize)]
pub struct TrackedPoint {
    /// Index into the sweep's points.
    pub point: usize,
    pub wind_speed: f64,
    /// Index of the mode in that point's block.
    #[serde(skip)]
    pub mode: usize,
    /// The classifier's name at this speed.
    pub name: String,
    pub eigenvalue: [f64; 2],
    #[serde(flatten)]
    pub metrics: ModeMetrics,
    pub confidence: f64,
    /// MAC with the previous point of the branch.
    pub mac: Option<f64>,
}

/// One mode followed across the sweep.
#[derive(Debug, Clone, Serialize)]
pub struct TrackedMode {
    pub id: usize,
    pub block: BlockKind,
    /// The name given most often along the branch.
    pub name: String,
    pub points: Vec<TrackedPoint>,
    /// Low-confidence matches, name changes and crossings, in words.
    pub flags: Vec<String>,
}

impl TrackedMode {
    /// Median natural frequency (to pick the low modes that matter for plots).
    pub fn median_omega(&self) -> f64 {
        let mut w: Vec<f64> = self.points.iter().map(|p| p.metrics.omega_n).collect();
        w.sort_by(f64::total_cmp);
        w[w.len() / 2]
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct InstabilityRange {
    pub block: BlockKind,
    pub mode: String,
    pub id: usize,
    /// [m/s]; bisected to [`CROSSING_RESOLUTION`] where the range starts inside the sweep.
    pub from: f64,
    pub to: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct LeastDamped {
    pub wind_speed: f64,
    pub block: BlockKind,
    pub mode: String,
    pub zeta: f64,
}

#[derive(Debug, Clone)]
pub struct Sweep {
    pub points: Vec<SweepPoint>,
    pub tracks: Vec<TrackedMode>,
    pub instability_ranges: Vec<InstabilityRange>,
    pub least_damped: Vec<LeastDamped>,
}

/// Default speeds: 0, 1, …, 20 m/s.
pub fn default_speeds() -> Vec<f64> {
    (0..=20).map(f64::from).collect()
}

fn analyze_point(model: &Model, u: f64, settings: &Settings, seed: Option<&Trim>) -> Result<Analysis, String> {
    let t = match seed {
        Some(s) => trim_from(model, u, &settings.trim, s),
        None => trim(model, u, &settings.trim),
    }
    .map_err(|e| e.to_string())?;
    analyze_trim(model, t, settings).map_err(|e| e.to_string())
}

pub fn run_sweep(model: &Model, speeds: &[f64], settings: &Settings) -> Sweep {
    let mut points: Vec<SweepPoint> = Vec::with_capacity(speeds.len());
    let mut seed: Option<Trim> = None;
    for &u in speeds {
        let outcome = match analyze_point(model, u, settings, seed.as_ref()) {
            Ok(a) => {
                seed = Some(a.trim.clone());
                PointOutcome::Analyzed(Box::new(a))
            }
            Err(reason) => PointOutcome::Failed { reason },
        };
        points.push(SweepPoint { wind_speed: u, outcome });
    }
    let mut tracks = vec![];
    for kind in [BlockKind::Longitudinal, BlockKind::Lateral] {
        tracks.extend(track_block(&points, kind, settings, tracks.len()));
    }
    let instability_ranges = instability_ranges(model, &points, &tracks, settings);
    let least_damped = points
        .iter()
        .filter_map(|p| p.analysis())
        .filter_map(|a| {
            a.blocks
                .iter()
                .flat_map(|b| b.modes.iter())
                .filter(|m| m.metrics.stability != Stability::Neutral && m.resolved)
                .filter_map(|m| m.metrics.zeta.map(|z| (m, z)))
                .min_by(|x, y| x.1.total_cmp(&y.1))
                .map(|(m, z)| LeastDamped {
                    wind_speed: a.wind_speed,
                    block: m.block,
                    mode: m.name.clone(),
                    zeta: z,
                })
        })
        .collect();
    Sweep {
        points,
        tracks,
        instability_ranges,
        least_damped,
    }
}

fn track_block(points: &[SweepPoint], kind: BlockKind, settings: &Settings, first_id: usize) -> Vec<TrackedMode> {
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

fn unstable(s: Stability) -> bool {
    s == Stability::Unstable
}

fn instability_ranges(
    model: &Model,
    points: &[SweepPoint],
    tracks: &[TrackedMode],
    settings: &Settings,
) -> Vec<InstabilityRange> {
    let mut ranges = vec![];
    for t in tracks {
        let mut start: Option<f64> = None;
        for (k, p) in t.points.iter().enumerate() {
            let now = unstable(p.metrics.stability);
            let before = k > 0 && unstable(t.points[k - 1].metrics.stability);
            if now && !before {
                start = Some(if k == 0 {
                    p.wind_speed
                } else {
                    crossing(model, points, t, k - 1, settings)
                });
            }
            if !now && before {
                ranges.push(InstabilityRange {
                    block: t.block,
                    mode: t.name.clone(),
                    id: t.id,
                    from: start.take().unwrap_or(t.points[0].wind_speed),
                    to: crossing(model, points, t, k - 1, settings),
                });
            }
        }
        if let Some(from) = start {
            ranges.push(InstabilityRange {
                block: t.block,
                mode: t.name.clone(),
                id: t.id,
                from,
                to: t.points.last().map(|p| p.wind_speed).unwrap_or(from),
            });
        }
    }
    ranges.sort_by(|a, b| a.from.total_cmp(&b.from));
    ranges
}

/// Bisect between branch points k and k+1 (whose stabilities differ) for the speed where
/// the branch's real part changes sign. The branch's mode at a trial speed is the one that
/// best matches it at the bracket's lower end.
fn crossing(model: &Model, points: &[SweepPoint], t: &TrackedMode, k: usize, settings: &Settings) -> f64 {
    let (lo_p, hi_p) = (&t.points[k], &t.points[k + 1]);
    let Some(lo_a) = points[lo_p.point].analysis() else {
        return 0.5 * (lo_p.wind_speed + hi_p.wind_speed);
    };
    let mut lo = (
        lo_p.wind_speed,
        lo_a.trim.clone(),
        lo_a.block(t.block).modes[lo_p.mode].clone(),
    );
    let lo_unstable = unstable(lo_p.metrics.stability);
    let mut hi = hi_p.wind_speed;
    while hi - lo.0 > CROSSING_RESOLUTION {
        let mid = 0.5 * (lo.0 + hi);
        let Ok(a) = analyze_point(model, mid, settings, Some(&lo.1)) else {
            break;
        };
        let Some(m) = a
            .block(t.block)
            .modes
            .iter()
            .max_by(|x, y| {
                match_score(&lo.2, *x, &settings.tracking)
                    .0
                    .total_cmp(&match_score(&lo.2, *y, &settings.tracking).0)
            })
            .cloned()
        else {
            break;
        };
        if unstable(m.metrics.stability) == lo_unstable {
            lo = (mid, a.trim.clone(), m);
        } else {
            hi = mid;
        }
    }
    0.5 * (lo.0 + hi)
}
