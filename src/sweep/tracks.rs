//! Mode tracking of one block across the sweep's analysed points, split so that a track
//! has one name, with stable keys and flags (splits, low-MAC matches, crossings).
//!
//! Contract:
//! - **One name per track.** The tracker ([`crate::modes::track`]) follows eigenvectors and
//!   prefers a neighbour of the same name; where a branch still changes its name (a mode
//!   that mixes with another over some speeds, a root that turns from pendulum to
//!   weathervane), it is split there into tracks of one name each, and each piece's flags
//!   say which track it continues or is continued by, at which speeds, and with what MAC.
//!   A track's `name` is its classifier name at every speed it covers.
//! - **Stable keys**: `<block>.<name>` (e.g. `lateral.pendulum`,
//!   `longitudinal.tether_harmonic_2`). Tracks of one block and name are ordered by the
//!   wind-speed span they cover (widest first), then by median ω_n, then by their first
//!   speed; the first has the bare key, the others `.2`, `.3`, … So the key names the
//!   physical mode, not its position in the sweep: it does not change with the grid
//!   (`--wind 0:20:1`, `0:25:1`, `0:20:2`) for the tracks present in both.
//! - `id` stays an internal index (unique over the sweep, in tracking order).

use super::{SweepPoint, TrackedMode, TrackedPoint};
use crate::analysis::Analysis;
use crate::linearize::BlockKind;
use crate::modes::track::track;
use crate::settings::Settings;

/// A piece of a branch, before keys are given.
struct Piece {
    name: String,
    points: Vec<TrackedPoint>,
    /// Index (among the block's pieces) of the piece this one continues.
    previous: Option<usize>,
}

pub(super) fn track_block(
    points: &[SweepPoint],
    kind: BlockKind,
    settings: &Settings,
    first_id: usize,
) -> Vec<TrackedMode> {
    let analyzed: Vec<(usize, &Analysis)> = points
        .iter()
        .enumerate()
        // The points whose analysis has this block (a network's split can depend on the
        // trim: a zero-wind yaw drift keeps the matrix whole).
        .filter_map(|(i, p)| p.analysis().filter(|a| a.find_block(kind).is_some()).map(|a| (i, a)))
        .collect();
    let steps: Vec<&[crate::modes::Mode]> = analyzed.iter().map(|(_, a)| a.block(kind).modes.as_slice()).collect();
    let branches = track(&steps, &settings.tracking);
    let mut pieces: Vec<Piece> = vec![];
    for b in &branches {
        let mut previous = None;
        for bp in &b.points {
            let (pi, a) = analyzed[bp.step];
            let m = &a.block(kind).modes[bp.mode];
            let p = TrackedPoint {
                point: pi,
                wind_speed: a.wind_speed,
                mode: bp.mode,
                name: m.name.clone(),
                eigenvalue: m.eigenvalue,
                metrics: m.metrics,
                confidence: m.confidence,
                mac: bp.mac,
            };
            match (previous, pieces.last_mut()) {
                (Some(_), Some(last)) if last.name == p.name => last.points.push(p),
                _ => {
                    pieces.push(Piece {
                        name: p.name.clone(),
                        points: vec![p],
                        previous,
                    });
                }
            }
            previous = Some(pieces.len() - 1);
        }
    }
    let keys = keys(kind, &pieces);
    let mut out: Vec<TrackedMode> = pieces
        .iter()
        .enumerate()
        .map(|(k, piece)| {
            let mut flags = vec![];
            if let Some(prev) = piece.previous {
                let before = &pieces[prev];
                let last = before.points.last().expect("a piece has points");
                let first = &piece.points[0];
                flags.push(format!(
                    "split: continues `{}` (named `{}` up to U = {} m/s) from U = {} m/s, MAC {:.2}",
                    keys[prev],
                    before.name,
                    last.wind_speed,
                    first.wind_speed,
                    first.mac.unwrap_or(0.0)
                ));
            }
            if let Some(next) = pieces.iter().position(|p| p.previous == Some(k)) {
                let after = &pieces[next];
                let first = &after.points[0];
                flags.push(format!(
                    "split: continued by `{}` (named `{}` from U = {} m/s), MAC {:.2}",
                    keys[next],
                    after.name,
                    first.wind_speed,
                    first.mac.unwrap_or(0.0)
                ));
            }
            for p in &piece.points[1..] {
                if let Some(mac) = p.mac.filter(|m| *m < settings.tracking.low_mac) {
                    flags.push(format!(
                        "low-confidence match at U = {} m/s (MAC {mac:.2})",
                        p.wind_speed
                    ));
                }
            }
            TrackedMode {
                id: first_id + k,
                key: keys[k].clone(),
                block: kind,
                name: piece.name.clone(),
                points: piece.points.clone(),
                flags,
                continues: piece.previous.map(|prev| keys[prev].clone()),
                continued_by: pieces
                    .iter()
                    .position(|p| p.previous == Some(k))
                    .map(|next| keys[next].clone()),
            }
        })
        .collect();
    flag_crossings(&mut out);
    out
}

fn median_omega(points: &[TrackedPoint]) -> f64 {
    let mut w: Vec<f64> = points.iter().map(|p| p.metrics.omega_n).collect();
    w.sort_by(f64::total_cmp);
    w[w.len() / 2]
}

/// `<block>.<name>`, with `.2`, `.3`, … for further tracks of the same name, ordered by
/// (span descending, median ω_n, first speed, then the piece index).
fn keys(kind: BlockKind, pieces: &[Piece]) -> Vec<String> {
    let span = |p: &Piece| p.points.last().expect("points").wind_speed - p.points[0].wind_speed;
    let mut order: Vec<usize> = (0..pieces.len()).collect();
    order.sort_by(|&a, &b| {
        let (pa, pb) = (&pieces[a], &pieces[b]);
        pa.name
            .cmp(&pb.name)
            .then(span(pb).total_cmp(&span(pa)))
            .then(median_omega(&pa.points).total_cmp(&median_omega(&pb.points)))
            .then(pa.points[0].wind_speed.total_cmp(&pb.points[0].wind_speed))
            .then(a.cmp(&b))
    });
    let mut keys = vec![String::new(); pieces.len()];
    let mut rank = 0;
    for (j, &i) in order.iter().enumerate() {
        rank = if j > 0 && pieces[order[j - 1]].name == pieces[i].name {
            rank + 1
        } else {
            1
        };
        keys[i] = if rank == 1 {
            format!("{}.{}", kind.as_str(), pieces[i].name)
        } else {
            format!("{}.{}.{rank}", kind.as_str(), pieces[i].name)
        };
    }
    keys
}

/// Two tracks whose frequency order swaps between neighbouring speeds cross (or veer).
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
                        notes.push((a, format!("crosses `{}` between U = {u0} and {u1} m/s", tb.key)));
                        notes.push((b, format!("crosses `{}` between U = {u0} and {u1} m/s", ta.key)));
                    }
                }
            }
        }
    }
    for (i, n) in notes {
        tracks[i].flags.push(n);
    }
}
