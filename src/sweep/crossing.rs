//! Wind-speed ranges where a tracked mode is unstable, each end inside the sweep bisected
//! to the speed where the branch's real part crosses its neutral band.
//!
//! A trial speed costs a trim by continuation from the bracket's stable-side end and a
//! probe of the one mode ([`probe_mode`]: inverse iteration from the predicted eigenvalue
//! — linear between the bracket's ends — and the mode's last eigenvector). When the probe
//! is not sure (no convergence, MAC below `low_mac`) the trial falls back to the whole
//! analysis and takes the mode that best matches the bracket's end. The crossings are
//! independent and run in parallel; each is computed the same way on any thread.

use nalgebra::Complex;
use rayon::prelude::*;

use super::{InstabilityRange, SweepPoint, TrackedMode, CROSSING_RESOLUTION};
use crate::analysis::analyze_trim;
use crate::analysis::probe::{probe_mode, ProbedMode};
use crate::linearize::BlockKind;
use crate::model::Model;
use crate::modes::track::match_score;
use crate::modes::Stability;
use crate::settings::Settings;
use crate::trim::{trim_from, Trim};

fn unstable(s: Stability) -> bool {
    s == Stability::Unstable
}

/// Where branch `t` changes stability between its points k and k + 1.
struct Transition {
    track: usize,
    k: usize,
    /// True where the branch becomes unstable.
    onset: bool,
}

pub(super) fn instability_ranges(
    model: &Model,
    points: &[SweepPoint],
    tracks: &[TrackedMode],
    settings: &Settings,
) -> Vec<InstabilityRange> {
    let transitions: Vec<Transition> = tracks
        .iter()
        .enumerate()
        .flat_map(|(ti, t)| {
            t.points.windows(2).enumerate().filter_map(move |(k, w)| {
                let (before, now) = (unstable(w[0].metrics.stability), unstable(w[1].metrics.stability));
                (before != now).then_some(Transition {
                    track: ti,
                    k,
                    onset: now,
                })
            })
        })
        .collect();
    let speeds: Vec<f64> = transitions
        .par_iter()
        .map(|tr| crossing(model, points, &tracks[tr.track], tr.k, settings))
        .collect();
    let mut ranges = vec![];
    for (ti, t) in tracks.iter().enumerate() {
        // (speed, is the branch's first point) of the open range's start.
        let mut start = t
            .points
            .first()
            .filter(|p| unstable(p.metrics.stability))
            .map(|p| (p.wind_speed, true));
        let range = |(from, open_start): (f64, bool), to: f64, open_end: bool| InstabilityRange {
            block: t.block,
            mode: t.name.clone(),
            key: t.key.clone(),
            id: t.id,
            from,
            to,
            open_start,
            open_end,
        };
        for (tr, &speed) in transitions.iter().zip(&speeds).filter(|(tr, _)| tr.track == ti) {
            if tr.onset {
                start = Some((speed, false));
            } else {
                let from = start.take().unwrap_or((t.points[0].wind_speed, true));
                ranges.push(range(from, speed, false));
            }
        }
        if let Some(from) = start {
            let to = t.points.last().map(|p| p.wind_speed).unwrap_or(from.0);
            ranges.push(range(from, to, true));
        }
    }
    ranges.sort_by(|a, b| a.from.total_cmp(&b.from));
    ranges
}

/// The bracket's end on the side of the sweep point k (where the bisection continues from).
struct Anchor {
    speed: f64,
    trim: Trim,
    mode: ProbedMode,
}

/// Bisect between branch points k and k+1 (whose stabilities differ) for the speed where
/// the branch changes stability.
fn crossing(model: &Model, points: &[SweepPoint], t: &TrackedMode, k: usize, settings: &Settings) -> f64 {
    let (lo_p, hi_p) = (&t.points[k], &t.points[k + 1]);
    let Some(lo_a) = points[lo_p.point].analysis() else {
        return 0.5 * (lo_p.wind_speed + hi_p.wind_speed);
    };
    let m = &lo_a.block(t.block).modes[lo_p.mode];
    let mut lo = Anchor {
        speed: lo_p.wind_speed,
        trim: lo_a.trim.clone(),
        mode: ProbedMode::of_mode(m, 1.0),
    };
    let lo_unstable = unstable(lo_p.metrics.stability);
    let mut hi = (hi_p.wind_speed, Complex::new(hi_p.eigenvalue[0], hi_p.eigenvalue[1]));
    while hi.0 - lo.speed > CROSSING_RESOLUTION {
        let mid = 0.5 * (lo.speed + hi.0);
        let w = (mid - lo.speed) / (hi.0 - lo.speed);
        let predicted = lo.mode.eigenvalue + (hi.1 - lo.mode.eigenvalue) * w;
        let Some((trim, mode)) = trial(model, mid, settings, t.block, &lo, predicted) else {
            break;
        };
        if unstable(mode.metrics.stability) == lo_unstable {
            lo = Anchor { speed: mid, trim, mode };
        } else {
            hi = (mid, mode.eigenvalue);
        }
    }
    0.5 * (lo.speed + hi.0)
}

/// The branch's mode at trial speed `u`: a probe, or the whole analysis when the probe is
/// not sure. `None` when there is no trim or no analysis at `u`.
fn trial(
    model: &Model,
    u: f64,
    settings: &Settings,
    kind: BlockKind,
    lo: &Anchor,
    predicted: Complex<f64>,
) -> Option<(Trim, ProbedMode)> {
    let trim = trim_from(model, u, &settings.trim, &lo.trim).ok()?;
    if !trim.converged() {
        return None;
    }
    match probe_mode(model, &trim, settings, kind, predicted, &lo.mode.vector) {
        Ok(Some(mode)) => return Some((trim, mode)),
        Ok(None) => {}
        Err(_) => return None,
    }
    let a = analyze_trim(model, trim, settings).ok()?;
    let best = a
        .find_block(kind)?
        .modes
        .iter()
        .map(|m| (match_score(&lo.mode, m, &settings.tracking), m))
        .max_by(|x, y| x.0 .0.total_cmp(&y.0 .0))?;
    let mode = ProbedMode::of_mode(best.1, best.0 .1);
    Some((a.trim, mode))
}
