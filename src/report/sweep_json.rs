//! The sweep report `report.json`. Format (SI; eigenvalues `[re, im]` in 1/s; `null` where
//! a quantity is undefined, never NaN):
//!
//! ```text
//! {
//!   "tool": { "name", "version" },
//!   "provenance": { "case_file", "case_fnv1a64", "overrides": [{ "key", "value" }] },
//!   "title": "baseline" | "baseline (modified: k = v, …)",
//!   "case": { …as run, after --set… }, "settings": { … },
//!   "wind_speeds": [U …],
//!   "instability_ranges": [{ "block", "mode", "key", "id", "from", "to", m/s; [] when stable
//!                            "open_start", "open_end" }],
//!   "least_damped": [{ "wind_speed", "block", "mode", "zeta" }],       one per analysed speed,
//!                                                                      resolved modes only
//!   "points": [{ "wind_speed", "status": "analyzed" | "failed", "reason": null | "…",
//!                "trim": { "status", "residual", "pitch_deg", "aerostat_position",
//!                          "top_tension", "safety_factor", "blow_down_deg",
//!                          "validity_warnings" } | null,
//!                "coupling": relative coupling | null,
//!                "eigenvalues": { "longitudinal": [[re, im] …], "lateral": […] } | null,  one key per block
//!                "payload": { "position", "desired_position", "focal_line", "offset": { "vector",
//!                             "in_plane", "out_of_plane", "azimuthal", "zenithal", "norm",
//!                             "basis" } },          network cases only (as in analyze's JSON)
//!                "lines": [{ "name", "top_tension", "bottom_tension", "max_tension",
//!                            "safety_factor", "lowest_z" }] }],     network cases only
//!   "tracked_modes": [{ "key", "id", "block", "name", "flags": ["…"],
//!                       "points": [{ "wind_speed", "name", "sigma", "omega_d", "omega_n",
//!                                    "zeta", "period_n", "period_d", "confidence", "mac",
//!                                    "stability", "resolved" }] }],
//!   "added_mass_forms": { "forms": [{ "form": "inertial" | "relative", "as_run": bool,
//!                                     "instability_ranges": […], "least_damped": […],
//!                                     "light_wind_lateral": […] }],   the case's form first
//!                         "differs": bool, "statement": "…" }
//!                       network cases with a streamlined aerostat only ([`super::added_mass_forms`])
//! }
//! ```
//!
//! `open_start`: the mode is already unstable at the first speed of its branch, so `from`
//! is that speed, not a crossing; `open_end`: still unstable at the branch's last speed
//! (`to` is that speed: the range goes on past the sweep). `resolved` is false for a mode
//! the chain does not resolve ([`crate::modes::Mode::resolved`]): such a point is never
//! ranked as least damped.
//!
//! A tracked mode has one name at every speed it covers (a branch whose name changes is
//! split, the pieces linked in `flags`) and a stable `key`, `<block>.<name>[.<k>]`, the
//! same for any wind-speed grid (`src/sweep/tracks.rs`); `id` is an internal index that
//! changes with the grid. The CSV's second column is the key.

use serde::{Deserialize, Serialize};

use super::added_mass_forms::AddedMassForms;
use super::block_map::BlockMap;
use super::json::ToolInfo;
use crate::analysis::payload::{payload_state, PayloadState};
use crate::linearize::BlockKind;
use crate::model::{Case, Provenance};
use crate::modes::Stability;
use crate::settings::Settings;
use crate::sweep::{InstabilityRange, LeastDamped, ModePoint, PointOutcome, Sweep, TrackedMode};

/// An instability range as recorded: the sweep's [`InstabilityRange`] (its ends bisected,
/// `open_start`/`open_end` where it runs into an end of its branch), serialized as it is.
pub type RangeRecord = InstabilityRange;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LeastDampedRecord {
    pub wind_speed: f64,
    pub block: BlockKind,
    pub mode: String,
    pub zeta: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrimRecord {
    pub status: String,
    pub residual: f64,
    pub pitch_deg: f64,
    pub aerostat_position: [f64; 3],
    pub top_tension: f64,
    pub safety_factor: f64,
    pub blow_down_deg: f64,
    pub validity_warnings: Vec<crate::trim::ValidityWarning>,
}

/// Each block's eigenvalues `[re, im]` [1/s], keyed by block name in the analysis' order.
pub type BlockEigenvalues = BlockMap<Vec<[f64; 2]>>;

/// A point's outcome as recorded: `"analyzed"` or `"failed"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PointStatus {
    Analyzed,
    Failed,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PointRecord {
    pub wind_speed: f64,
    pub status: PointStatus,
    pub reason: Option<String>,
    pub trim: Option<TrimRecord>,
    pub coupling: Option<f64>,
    pub eigenvalues: Option<BlockEigenvalues>,
    /// P's position and focal-plane errors (network cases).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub payload: Option<PayloadState>,
    /// Every line's tensions (network cases).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lines: Option<Vec<LineRecord>>,
}

/// One line at a trim (a network's [`crate::trim::summary::LineSummary`]) [N, m].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LineRecord {
    pub name: String,
    pub top_tension: f64,
    pub bottom_tension: f64,
    pub max_tension: f64,
    /// Break strength / largest tension [-].
    pub safety_factor: f64,
    /// Height of the lowest point [m].
    pub lowest_z: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrackPointRecord {
    pub wind_speed: f64,
    pub name: String,
    pub sigma: f64,
    pub omega_d: f64,
    pub omega_n: f64,
    pub zeta: Option<f64>,
    pub period_n: Option<f64>,
    pub period_d: Option<f64>,
    pub confidence: f64,
    pub mac: Option<f64>,
    pub stability: Stability,
    /// False for a chain harmonic the element count does not resolve.
    pub resolved: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrackRecord {
    pub key: String,
    pub id: usize,
    pub block: BlockKind,
    pub name: String,
    pub flags: Vec<String>,
    /// Key of the track this one continues (the same branch, named otherwise before it).
    #[serde(default)]
    pub continues: Option<String>,
    /// Key of the track that continues this one.
    #[serde(default)]
    pub continued_by: Option<String>,
    pub points: Vec<TrackPointRecord>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepReport {
    pub tool: ToolInfo,
    pub provenance: Provenance,
    /// The case name, with the overrides when there are any ([`Provenance::title`]).
    pub title: String,
    pub case: Case,
    pub settings: Settings,
    pub wind_speeds: Vec<f64>,
    pub instability_ranges: Vec<RangeRecord>,
    pub least_damped: Vec<LeastDampedRecord>,
    pub points: Vec<PointRecord>,
    pub tracked_modes: Vec<TrackRecord>,
    /// Both added-mass forms' results (network cases with a streamlined aerostat;
    /// [`SweepReport::with_added_mass_forms`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub added_mass_forms: Option<AddedMassForms>,
}

/// The blocks of the single-tether topology every [`Case`] describes (its x–z mirror plane):
/// the blocks of a record with no analysed point.
const CASE_BLOCKS: [BlockKind; 2] = [BlockKind::Longitudinal, BlockKind::Lateral];

impl SweepReport {
    /// The blocks the analyses carry, in their order: the keys of the first analysed
    /// point's eigenvalues; [`CASE_BLOCKS`] when no point was analysed.
    pub fn blocks(&self) -> Vec<BlockKind> {
        // Every point's blocks, in order of first appearance (a network's split can differ
        // between speeds: whole at a zero-wind yaw drift, symmetric/antisymmetric in wind).
        let mut kinds = vec![];
        for e in self.points.iter().filter_map(|p| p.eigenvalues.as_ref()) {
            for k in e.kinds() {
                if !kinds.contains(&k) {
                    kinds.push(k);
                }
            }
        }
        if kinds.is_empty() {
            CASE_BLOCKS.to_vec()
        } else {
            kinds
        }
    }
}

impl PointRecord {
    /// The point has an analysis.
    pub fn is_analyzed(&self) -> bool {
        self.status == PointStatus::Analyzed
    }
}

impl TrackRecord {
    /// The record of track `t`, whose points the sweep reads as `points`
    /// ([`Sweep::track_points`]: the same points, in the same order).
    pub fn of(t: &TrackedMode, points: &[ModePoint]) -> Self {
        assert_eq!(t.points.len(), points.len(), "one reading per point of the track");
        Self {
            key: t.key.clone(),
            id: t.id,
            block: t.block,
            name: t.name.clone(),
            flags: t.flags.clone(),
            continues: t.continues.clone(),
            continued_by: t.continued_by.clone(),
            points: t
                .points
                .iter()
                .zip(points)
                .map(|(p, q)| TrackPointRecord {
                    wind_speed: p.wind_speed,
                    name: p.name.clone(),
                    sigma: p.metrics.sigma,
                    omega_d: p.metrics.omega_d,
                    omega_n: p.metrics.omega_n,
                    zeta: p.metrics.zeta,
                    period_n: p.metrics.period_n,
                    period_d: p.metrics.period_d,
                    confidence: p.confidence,
                    mac: p.mac,
                    stability: p.metrics.stability,
                    resolved: q.resolved,
                })
                .collect(),
        }
    }
}

fn eigen(values: &[nalgebra::Complex<f64>]) -> Vec<[f64; 2]> {
    values.iter().map(|c| [c.re, c.im]).collect()
}

impl SweepReport {
    /// The report of a case built in memory ([`Provenance::in_memory`]); a case read from
    /// a file: [`SweepReport::recorded`].
    pub fn new(case: &Case, sweep: &Sweep) -> Self {
        Self::recorded(case, sweep, Provenance::in_memory())
    }

    /// The report of `case`, whose origin is `provenance`.
    pub fn recorded(case: &Case, sweep: &Sweep, provenance: Provenance) -> Self {
        let points = sweep
            .points
            .iter()
            .map(|p| match &p.outcome {
                PointOutcome::Analyzed(a) => PointRecord {
                    wind_speed: p.wind_speed,
                    status: PointStatus::Analyzed,
                    reason: None,
                    trim: Some(TrimRecord {
                        status: a.trim.status.as_str().into(),
                        residual: a.trim.residual,
                        pitch_deg: a.summary.pitch_deg,
                        aerostat_position: a.summary.aerostat_position,
                        top_tension: a.summary.top_tension,
                        safety_factor: a.summary.safety_factor,
                        blow_down_deg: a.summary.blow_down_deg,
                        validity_warnings: a.summary.validity_warnings.clone(),
                    }),
                    coupling: Some(a.coupling.relative),
                    eigenvalues: Some(BlockMap::of(&a.blocks, |b| b.kind, |b| eigen(&b.eigenvalues))),
                    payload: payload_state(case, a),
                    lines: case.network.as_ref().map(|_| {
                        a.summary
                            .lines
                            .iter()
                            .map(|l| LineRecord {
                                name: l.name.clone(),
                                top_tension: l.top_tension,
                                bottom_tension: l.bottom_tension,
                                max_tension: l.max_tension,
                                safety_factor: l.safety_factor,
                                lowest_z: l.lowest_z,
                            })
                            .collect()
                    }),
                },
                PointOutcome::Failed { .. } => PointRecord {
                    wind_speed: p.wind_speed,
                    status: PointStatus::Failed,
                    reason: p.failure(),
                    trim: None,
                    coupling: None,
                    eigenvalues: None,
                    payload: None,
                    lines: None,
                },
            })
            .collect();
        let tracked_modes = sweep
            .tracks
            .iter()
            .map(|t| TrackRecord::of(t, &sweep.track_points(t)))
            .collect();
        Self {
            tool: ToolInfo::current(),
            title: provenance.title(&case.name),
            provenance,
            case: case.clone(),
            settings: case.settings.clone(),
            wind_speeds: sweep.points.iter().map(|p| p.wind_speed).collect(),
            instability_ranges: sweep.unstable_ranges(),
            least_damped: sweep.least_damped.iter().map(least_record).collect(),
            points,
            tracked_modes,
            added_mass_forms: None,
        }
    }

    /// The report with both added-mass forms' results: this report's (the case's form) and
    /// `other`'s, the same sweep with the other `aerostat.added_mass.form`.
    pub fn with_added_mass_forms(mut self, other: &SweepReport) -> Self {
        self.added_mass_forms = AddedMassForms::of(&self, other);
        self
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("report types serialize")
    }
}

fn least_record(l: &LeastDamped) -> LeastDampedRecord {
    LeastDampedRecord {
        wind_speed: l.wind_speed,
        block: l.block,
        mode: l.mode.clone(),
        zeta: l.zeta,
    }
}

/// `modes.csv`: one row per (tracked mode, speed), header [`CSV_HEADER`]:
/// `block` (longitudinal | lateral), `key` (the branch's stable key), `name` (the branch's
/// name), `wind_speed [m/s]`, `sigma [1/s]` (Re λ), `omega_d [rad/s]` (Im λ), `omega_n [rad/s]`,
/// `zeta [-]`, `period_n [s]`, `period_d [s]`, `stability` (`stable`, `neutral`,
/// `unstable` or `undetermined`, as `stability` in the JSON) and `resolved` (`true`, or
/// `false` for a mode the chain does not resolve); empty cells where a quantity is undefined.
pub fn modes_csv(report: &SweepReport) -> String {
    format!("{CSV_HEADER}\n{}", csv_rows(&report.tracked_modes, None))
}

/// The CSV rows of tracked modes, each prefixed with `prefix,` when given.
pub fn csv_rows(tracks: &[TrackRecord], prefix: Option<&str>) -> String {
    let mut s = String::new();
    let opt = |v: Option<f64>| v.map(|x| format!("{x}")).unwrap_or_default();
    for t in tracks {
        for p in &t.points {
            let stability = match p.stability {
                Stability::Stable => "stable",
                Stability::Unstable => "unstable",
                Stability::Neutral => "neutral",
                Stability::Undetermined => "undetermined",
            };
            if let Some(prefix) = prefix {
                s.push_str(prefix);
                s.push(',');
            }
            s.push_str(&format!(
                "{},{},{},{},{},{},{},{},{},{},{},{}\n",
                t.block.as_str(),
                t.key,
                t.name,
                p.wind_speed,
                p.sigma,
                p.omega_d,
                p.omega_n,
                opt(p.zeta),
                opt(p.period_n),
                opt(p.period_d),
                stability,
                p.resolved
            ));
        }
    }
    s
}

pub const CSV_HEADER: &str = "block,key,name,wind_speed [m/s],sigma [1/s],omega_d [rad/s],omega_n [rad/s],zeta [-],period_n [s],period_d [s],stability,resolved";
