//! The sweep report `report.json`. Format (SI; eigenvalues `[re, im]` in 1/s; `null` where
//! a quantity is undefined, never NaN):
//!
//! ```text
//! {
//!   "tool": { "name", "version" },
//!   "case": { …as run, after --set… }, "settings": { … },
//!   "wind_speeds": [U …],
//!   "instability_ranges": [{ "block", "mode", "key", "id", "from", "to" }], m/s; [] when stable
//!   "least_damped": [{ "wind_speed", "block", "mode", "zeta" }],       one per analysed speed
//!   "points": [{ "wind_speed", "status": "analyzed" | "failed", "reason": null | "…",
//!                "trim": { "status", "residual", "pitch_deg", "aerostat_position",
//!                          "top_tension", "safety_factor", "blow_down_deg",
//!                          "validity_warnings" } | null,
//!                "coupling": relative coupling | null,
//!                "eigenvalues": { "longitudinal": [[re, im] …], "lateral": […] } | null }],
//!   "tracked_modes": [{ "key", "id", "block", "name", "flags": ["…"],
//!                       "points": [{ "wind_speed", "name", "sigma", "omega_d", "omega_n",
//!                                    "zeta", "period_n", "period_d", "confidence", "mac",
//!                                    "stability" }] }]
//! }
//! ```
//!
//! A tracked mode has one name at every speed it covers (a branch whose name changes is
//! split, the pieces linked in `flags`) and a stable `key`, `<block>.<name>[.<k>]`, the
//! same for any wind-speed grid (`src/sweep/tracks.rs`); `id` is an internal index that
//! changes with the grid. The CSV's second column is the key.

use serde::{Deserialize, Serialize};

use super::json::ToolInfo;
use crate::linearize::BlockKind;
use crate::model::Case;
use crate::modes::Stability;
use crate::settings::Settings;
use crate::sweep::{InstabilityRange, LeastDamped, PointOutcome, Sweep};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RangeRecord {
    pub block: BlockKind,
    pub mode: String,
    pub key: String,
    pub id: usize,
    pub from: f64,
    pub to: f64,
}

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

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BlockEigenvalues {
    pub longitudinal: Vec<[f64; 2]>,
    pub lateral: Vec<[f64; 2]>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PointRecord {
    pub wind_speed: f64,
    pub status: String,
    pub reason: Option<String>,
    pub trim: Option<TrimRecord>,
    pub coupling: Option<f64>,
    pub eigenvalues: Option<BlockEigenvalues>,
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
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrackRecord {
    pub key: String,
    pub id: usize,
    pub block: BlockKind,
    pub name: String,
    pub flags: Vec<String>,
    pub points: Vec<TrackPointRecord>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepReport {
    pub tool: ToolInfo,
    pub case: Case,
    pub settings: Settings,
    pub wind_speeds: Vec<f64>,
    pub instability_ranges: Vec<RangeRecord>,
    pub least_damped: Vec<LeastDampedRecord>,
    pub points: Vec<PointRecord>,
    pub tracked_modes: Vec<TrackRecord>,
}

fn eigen(values: &[nalgebra::Complex<f64>]) -> Vec<[f64; 2]> {
    values.iter().map(|c| [c.re, c.im]).collect()
}

impl SweepReport {
    pub fn new(case: &Case, sweep: &Sweep) -> Self {
        let points = sweep
            .points
            .iter()
            .map(|p| match &p.outcome {
                PointOutcome::Analyzed(a) => PointRecord {
                    wind_speed: p.wind_speed,
                    status: "analyzed".into(),
                    reason: None,
                    trim: Some(TrimRecord {
                        status: format!("{:?}", a.trim.status).to_lowercase(),
                        residual: a.trim.residual,
                        pitch_deg: a.summary.pitch_deg,
                        aerostat_position: a.summary.aerostat_position,
                        top_tension: a.summary.top_tension,
                        safety_factor: a.summary.safety_factor,
                        blow_down_deg: a.summary.blow_down_deg,
                        validity_warnings: a.summary.validity_warnings.clone(),
                    }),
                    coupling: Some(a.coupling.relative),
                    eigenvalues: Some(BlockEigenvalues {
                        longitudinal: eigen(&a.blocks[0].eigenvalues),
                        lateral: eigen(&a.blocks[1].eigenvalues),
                    }),
                },
                PointOutcome::Failed { reason } => PointRecord {
                    wind_speed: p.wind_speed,
                    status: "failed".into(),
                    reason: Some(reason.clone()),
                    trim: None,
                    coupling: None,
                    eigenvalues: None,
                },
            })
            .collect();
        let tracked_modes = sweep
            .tracks
            .iter()
            .map(|t| TrackRecord {
                key: t.key.clone(),
                id: t.id,
                block: t.block,
                name: t.name.clone(),
                flags: t.flags.clone(),
                points: t
                    .points
                    .iter()
                    .map(|p| TrackPointRecord {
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
                    })
                    .collect(),
            })
            .collect();
        Self {
            tool: ToolInfo::current(),
            case: case.clone(),
            settings: case.settings.clone(),
            wind_speeds: sweep.points.iter().map(|p| p.wind_speed).collect(),
            instability_ranges: sweep.instability_ranges.iter().map(range_record).collect(),
            least_damped: sweep.least_damped.iter().map(least_record).collect(),
            points,
            tracked_modes,
        }
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("report types serialize")
    }
}

fn range_record(r: &InstabilityRange) -> RangeRecord {
    RangeRecord {
        block: r.block,
        mode: r.mode.clone(),
        key: r.key.clone(),
        id: r.id,
        from: r.from,
        to: r.to,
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

/// `modes.csv`: one row per (speed, tracked mode), header
/// `block,key,name,U,sigma,omega_d,omega_n,zeta,period_n,period_d,stable`; empty cells
/// where a quantity is undefined; `stable` is `true`, `false`, `neutral` or `undetermined`.
pub fn modes_csv(report: &SweepReport) -> String {
    format!("{CSV_HEADER}\n{}", csv_rows(&report.tracked_modes, None))
}

/// The CSV rows of tracked modes, each prefixed with `prefix,` when given.
pub fn csv_rows(tracks: &[TrackRecord], prefix: Option<&str>) -> String {
    let mut s = String::new();
    let opt = |v: Option<f64>| v.map(|x| format!("{x}")).unwrap_or_default();
    for t in tracks {
        for p in &t.points {
            let stable = match p.stability {
                Stability::Stable => "true",
                Stability::Unstable => "false",
                Stability::Neutral => "neutral",
                Stability::Undetermined => "undetermined",
            };
            if let Some(prefix) = prefix {
                s.push_str(prefix);
                s.push(',');
            }
            s.push_str(&format!(
                "{},{},{},{},{},{},{},{},{},{},{}\n",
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
                stable
            ));
        }
    }
    s
}

pub const CSV_HEADER: &str = "block,key,name,U,sigma,omega_d,omega_n,zeta,period_n,period_d,stable";
