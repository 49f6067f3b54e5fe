//! A wind-speed sweep: trims by continuation from the lowest speed, the analysis at every
//! speed (a failed point is recorded with its reason and the sweep goes on), mode tracking
//! per block, the least-damped mode per speed and the wind-speed ranges where a mode is
//! unstable, each end bisected to the stability crossing ([`crossing`]).
//!
//! The trims run in speed order (continuation: each is seeded by the last converged one);
//! the analysis at each trim is independent of the others and starts on the rayon pool as
//! soon as its trim is found, while the next trim runs. The crossings run in parallel too;
//! nothing depends on the scheduling, so the sweep is the same for any number of threads.

mod crossing;
mod queries;
pub mod responses;
mod tracks;

use serde::Serialize;

use crate::analysis::{analyze_trim, Analysis, AnalysisError};
use crate::linearize::BlockKind;
use crate::model::Model;
use crate::modes::ModeMetrics;
use crate::settings::Settings;
use crate::trim::{trim, trim_from, Trim};
use crossing::instability_ranges;
pub use queries::{Branch, ModePoint};
use tracks::track_block;

/// Bisection stops when the bracket is narrower than this [m/s] (defined in
/// [`crate::budget`], which prices the bisection with it).
pub use crate::budget::CROSSING_RESOLUTION;

/// What became of one speed. A failed point is an outcome of the sweep, recorded with the
/// analysis layer's typed reason (its text, `error.to_string()`, is what the reports print).
#[derive(Debug, Clone)]
pub enum PointOutcome {
    Analyzed(Box<Analysis>),
    /// No trim, a refused linearization or an eigen failure at this speed.
    Failed {
        error: AnalysisError,
    },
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
    /// Internal index, unique within the sweep; changes with the grid: show `key`.
    pub id: usize,
    /// Stable identifier, `<block>.<name>[.<k>]` (`tracks.rs`): the same for any grid.
    pub key: String,
    pub block: BlockKind,
    /// The classifier's name at every point of the track (a branch whose name changes is
    /// split: see `flags`).
    pub name: String,
    pub points: Vec<TrackedPoint>,
    /// Splits, low-confidence matches and crossings, in words.
    pub flags: Vec<String>,
    /// Key of the track this one continues (the same branch, named otherwise before).
    pub continues: Option<String>,
    /// Key of the track that continues this one (the same branch, named otherwise after).
    pub continued_by: Option<String>,
}

impl TrackedMode {
    /// Median natural frequency (to pick the low modes that matter for plots).
    pub fn median_omega(&self) -> f64 {
        let mut w: Vec<f64> = self.points.iter().map(|p| p.metrics.omega_n).collect();
        w.sort_by(f64::total_cmp);
        w[w.len() / 2]
    }
}

/// An instability range of one tracked mode, with whether each end is a crossing:
/// `open_start` when the mode is already unstable at the first speed of its branch (`from`
/// is that speed), `open_end` when it is still unstable at the branch's last speed (`to` is
/// that speed: the range goes on past the sweep). Both are set where the range is built
/// ([`crossing`]), from the branch's points, not by comparing speeds.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct InstabilityRange {
    pub block: BlockKind,
    pub mode: String,
    /// The track's stable key ([`TrackedMode::key`]).
    pub key: String,
    /// The track's internal index.
    pub id: usize,
    /// [m/s]; bisected to [`CROSSING_RESOLUTION`] where the range starts inside the sweep.
    pub from: f64,
    /// [m/s]; bisected likewise where the range ends inside the sweep.
    pub to: f64,
    /// Unstable from the branch's first speed on: `from` is no crossing.
    pub open_start: bool,
    /// Unstable to the branch's last speed: `to` is no crossing.
    pub open_end: bool,
}

impl InstabilityRange {
    /// "1.37–3.34 m/s", "≥ 1.95 m/s, to the end of the sweep", "≤ 3.10 m/s, from the
    /// start of the sweep", or "over the whole sweep (0.00–20.00 m/s)".
    pub fn describe(&self) -> String {
        match (self.open_start, self.open_end) {
            (false, false) => format!("{:.2}–{:.2} m/s", self.from, self.to),
            (false, true) => format!("≥ {:.2} m/s, to the end of the sweep", self.from),
            (true, false) => format!("≤ {:.2} m/s, from the start of the sweep", self.to),
            (true, true) => format!("over the whole sweep ({:.2}–{:.2} m/s)", self.from, self.to),
        }
    }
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
    crate::model::WindSpeeds::default_sweep().into_vec()
}

/// Every speed's point: trims by continuation, in order (each from the last converged
/// trim, from scratch until there is one), each trim's analysis spawned as soon as it is
/// found.
fn analyze_speeds(model: &Model, speeds: &[f64], settings: &Settings) -> Vec<SweepPoint> {
    let mut outcomes: Vec<Option<PointOutcome>> = vec![None; speeds.len()];
    rayon::scope(|scope| {
        let mut seed: Option<Trim> = None;
        for (&u, slot) in speeds.iter().zip(outcomes.iter_mut()) {
            let t = match &seed {
                Some(s) => trim_from(model, u, &settings.trim, s),
                None => trim(model, u, &settings.trim),
            };
            match t {
                Ok(t) => {
                    if t.converged() {
                        seed = Some(t.clone());
                    }
                    scope.spawn(move |_| {
                        *slot = Some(match analyze_trim(model, t, settings) {
                            Ok(a) => PointOutcome::Analyzed(Box::new(a)),
                            Err(error) => PointOutcome::Failed { error },
                        });
                    });
                }
                Err(e) => *slot = Some(PointOutcome::Failed { error: e.into() }),
            }
        }
    });
    speeds
        .iter()
        .zip(outcomes)
        .map(|(&u, outcome)| SweepPoint {
            wind_speed: u,
            outcome: outcome.expect("every speed's analysis has finished when the scope ends"),
        })
        .collect()
}

pub fn run_sweep(model: &Model, speeds: &[f64], settings: &Settings) -> Sweep {
    let points = analyze_speeds(model, speeds, settings);
    let mut tracks = vec![];
    let mut kinds = queries::block_kinds(&points);
    if kinds.is_empty() {
        kinds = model.layout().blocks().into_iter().map(|(kind, _)| kind).collect();
    }
    for kind in kinds {
        tracks.extend(track_block(&points, kind, settings, tracks.len()));
    }
    let instability_ranges = instability_ranges(model, &points, &tracks, settings);
    let least_damped = points
        .iter()
        .filter_map(|p| p.analysis())
        .filter_map(queries::least_damped_of)
        .collect();
    Sweep {
        points,
        tracks,
        instability_ranges,
        least_damped,
    }
}
