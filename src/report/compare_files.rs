//! The files of a comparison report: `report.json`, `modes.csv`, `compare-damping.svg`,
//! `compare-period.svg` and `index.html`.
//!
//! `report.json` format:
//!
//! ```text
//! { "tool": {…}, "wind_speeds": [U …], "at": [U …],
//!   "configurations": [{ "label", "overrides": ["k=v" …], "case": {…},
//!                        "instability_ranges": [{ "block", "mode", "id", "from", "to" }],
//!                        "tracked_modes": [{ id, block, name, flags, points: […] }] }],
//!   "modes": [{ "block", "name",
//!               "rows": [{ "label", "branch_name": null | the configuration's branch
//!                          when it is named otherwise (crate::compare::branch), "worst_zeta",
//!                          "at": [{ "wind_speed", "zeta", "period_n",
//!                                   "zeta_difference", "period_difference_pct" }] }],
//!               "most_damped": label | null, "least_damped": label | null
//!               (null when the configurations' worst ζ are equal, or none has the mode) }] }
//! ```
//! Differences are against the first configuration; `tracked_modes` holds the compared
//! modes' branches only.

use serde::{Deserialize, Serialize};

use super::folder::Files;
use super::html::{esc, num, Page};
use super::json::ToolInfo;
use super::plot::{curves, curves::Quantity};
use super::sweep_files::series_of;
use super::sweep_json::{csv_rows, RangeRecord, TrackRecord, CSV_HEADER};
use super::ReportError;
use crate::compare::{branch, compared_modes, worst_zeta, ConfigurationSweep};
use crate::linearize::BlockKind;
use crate::model::Case;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConfigurationRecord {
    pub label: String,
    pub overrides: Vec<String>,
    pub case: Case,
    pub instability_ranges: Vec<RangeRecord>,
    pub tracked_modes: Vec<TrackRecord>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AtSpeed {
    pub wind_speed: f64,
    pub zeta: Option<f64>,
    pub period_n: Option<f64>,
    pub zeta_difference: Option<f64>,
    pub period_difference_pct: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeRow {
    pub label: String,
    /// The configuration's branch when it is not named like the compared mode (see
    /// [`branch`]); null when it is, or when the configuration has no such mode.
    pub branch_name: Option<String>,
    pub worst_zeta: Option<f64>,
    pub at: Vec<AtSpeed>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeComparison {
    pub block: BlockKind,
    pub name: String,
    pub rows: Vec<ModeRow>,
    pub most_damped: Option<String>,
    pub least_damped: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CompareReport {
    pub tool: ToolInfo,
    pub wind_speeds: Vec<f64>,
    pub at: Vec<f64>,
    pub configurations: Vec<ConfigurationRecord>,
    pub modes: Vec<ModeComparison>,
}

fn value_at(t: Option<&TrackRecord>, u: f64) -> (Option<f64>, Option<f64>) {
    let p = t.and_then(|t| t.points.iter().find(|p| p.wind_speed == u));
    (p.and_then(|p| p.zeta), p.and_then(|p| p.period_n))
}

impl CompareReport {
    pub fn new(sweeps: &[ConfigurationSweep], at: &[f64]) -> Self {
        let names = compared_modes(sweeps);
        let modes: Vec<ModeComparison> = names
            .iter()
            .map(|(block, name)| {
                let base: Option<&TrackRecord> = sweeps.first().and_then(|s| branch(&s.report, *block, name));
                let rows: Vec<ModeRow> = sweeps
                    .iter()
                    .map(|s| {
                        let t = branch(&s.report, *block, name);
                        ModeRow {
                            label: s.configuration.label.clone(),
                            branch_name: t.filter(|t| t.name != *name).map(|t| t.name.clone()),
                            worst_zeta: t.and_then(worst_zeta),
                            at: at
                                .iter()
                                .map(|&u| {
                                    let (z, p) = value_at(t, u);
                                    let (bz, bp) = value_at(base, u);
                                    AtSpeed {
                                        wind_speed: u,
                                        zeta: z,
                                        period_n: p,
                                        zeta_difference: z.zip(bz).map(|(a, b)| a - b),
                                        period_difference_pct: p.zip(bp).map(|(a, b)| 100.0 * (a - b) / b),
                                    }
                                })
                                .collect(),
                        }
                    })
                    .collect();
                let zetas: Vec<(&ModeRow, f64)> = rows.iter().filter_map(|r| r.worst_zeta.map(|z| (r, z))).collect();
                // A tie (the worst ζ of every configuration equal, e.g. all at U = 0 where the
                // setting compared does not act) has no most or least damped configuration.
                let tied = zetas.windows(2).all(|w| w[0].1 == w[1].1);
                let ranked = |best: bool| {
                    zetas
                        .iter()
                        .filter(|_| zetas.len() < 2 || !tied)
                        .max_by(|a, b| if best { a.1.total_cmp(&b.1) } else { b.1.total_cmp(&a.1) })
                        .map(|(r, _)| r.label.clone())
                };
                ModeComparison {
                    block: *block,
                    name: name.clone(),
                    most_damped: ranked(true),
                    least_damped: ranked(false),
                    rows,
                }
            })
            .collect();
        let configurations = sweeps
            .iter()
            .map(|s| ConfigurationRecord {
                label: s.configuration.label.clone(),
                overrides: s.configuration.overrides.clone(),
                case: s.configuration.case.clone(),
                instability_ranges: s.report.instability_ranges.clone(),
                tracked_modes: names
                    .iter()
                    .filter_map(|(b, n)| branch(&s.report, *b, n).cloned())
                    .collect(),
            })
            .collect();
        Self {
            tool: ToolInfo::current(),
            wind_speeds: sweeps.first().map(|s| s.report.wind_speeds.clone()).unwrap_or_default(),
            at: at.to_vec(),
            configurations,
            modes,
        }
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("report types serialize")
    }
}

fn csv(r: &CompareReport) -> String {
    let mut s = format!("config,{CSV_HEADER}\n");
    for c in &r.configurations {
        s.push_str(&csv_rows(&c.tracked_modes, Some(&c.label.replace(',', ";"))));
    }
    s
}

pub const COMPARE_PLOTS: [&str; 2] = ["compare-damping.svg", "compare-period.svg"];

pub fn compare_files(r: &CompareReport) -> Result<Files, ReportError> {
    // One panel per compared mode, one series (colour) per configuration.
    let per_mode: Vec<(String, Vec<super::plot::Series>)> = r
        .modes
        .iter()
        .map(|m| {
            let series = r
                .configurations
                .iter()
                .enumerate()
                .filter_map(|(k, c)| {
                    let substitute = m.rows.get(k).and_then(|r| r.branch_name.as_deref());
                    let wanted = substitute.unwrap_or(&m.name);
                    let label = match substitute {
                        Some(b) => format!("{} ({b})", c.label),
                        None => c.label.clone(),
                    };
                    c.tracked_modes
                        .iter()
                        .find(|t| t.block == m.block && t.name == wanted)
                        .map(|t| series_of(t, k, label))
                })
                .collect();
            (format!("{} {}", m.block.as_str(), m.name), series)
        })
        .collect();
    let panels: Vec<curves::Panel> = per_mode
        .iter()
        .map(|(title, series)| curves::Panel {
            title: title.clone(),
            series,
            unstable: None,
        })
        .collect();
    let mut files: Files = vec![
        ("report.json".into(), r.to_json().into_bytes()),
        ("modes.csv".into(), csv(r).into_bytes()),
    ];
    let mut svgs: Vec<String> = vec![];
    for (file, q, what) in [
        (COMPARE_PLOTS[0], Quantity::Damping, "damping ratio"),
        (COMPARE_PLOTS[1], Quantity::Period, "natural period"),
    ] {
        let svg =
            curves::draw(&format!("comparison: {what} per mode"), q, &panels).map_err(|message| ReportError::Plot {
                plot: file.into(),
                message,
            })?;
        files.push((file.into(), svg.clone().into_bytes()));
        svgs.push(svg);
    }
    files.push(("index.html".into(), html(r, &svgs).into_bytes()));
    Ok(files)
}

/// The page; `svgs` are the contents of [`COMPARE_PLOTS`], inlined.
fn html(r: &CompareReport, svgs: &[String]) -> String {
    let labels: Vec<&str> = r.configurations.iter().map(|c| c.label.as_str()).collect();
    let mut page = Page::new(&format!("aerostab comparison — {}", labels.join(", ")));
    page.h1(&format!("Comparison: {}", labels.join(" · ")));
    page.raw(&format!(
        "<p class=\"note\">{} {} · data: <a href=\"report.json\">report.json</a>, <a href=\"modes.csv\">modes.csv</a></p>",
        esc(&r.tool.name),
        esc(&r.tool.version)
    ));
    page.h2("Configurations");
    let rows: Vec<Vec<String>> = r
        .configurations
        .iter()
        .map(|c| {
            let ranges: Vec<String> = c
                .instability_ranges
                .iter()
                .map(|x| format!("{} {} {:.2}–{:.2} m/s", x.block.as_str(), x.mode, x.from, x.to))
                .collect();
            vec![
                c.label.clone(),
                c.case.name.clone(),
                c.overrides.join(", "),
                if ranges.is_empty() {
                    "stable".into()
                } else {
                    format!("UNSTABLE: {}", ranges.join("; "))
                },
            ]
        })
        .collect();
    page.table(&["label", "case", "overrides", "stability"], &rows);
    page.h2("Damping and period per mode");
    page.svg(
        COMPARE_PLOTS[0],
        &svgs[0],
        "Damping ratio ζ [–] of each compared mode against wind speed U [m/s], one panel per mode, one curve per configuration; ζ < 0 shaded.",
    );
    page.svg(
        COMPARE_PLOTS[1],
        &svgs[1],
        "Natural period τ_n [s] (log scale) of each compared mode against wind speed U [m/s], one panel per mode, one curve per configuration.",
    );
    page.h2("At selected wind speeds");
    page.p("Δ against the first configuration; worst ζ is the smallest damping ratio over the sweep's speeds above zero (as in a scan). A configuration whose branch is named otherwise (its classifier names the mode differently at most speeds) shows that branch's name.");
    for m in &r.modes {
        page.raw(&format!(
            "<h3>{} {}</h3><p class=\"note\">most damped: {} · least damped: {}</p>",
            esc(m.block.as_str()),
            esc(&m.name),
            esc(m.most_damped.as_deref().unwrap_or("– (equal)")),
            esc(m.least_damped.as_deref().unwrap_or("– (equal)"))
        ));
        let mut header: Vec<String> = vec!["configuration".into(), "worst ζ".into()];
        for u in &r.at {
            header.extend([
                format!("ζ @ {u}"),
                format!("Δζ @ {u}"),
                format!("τ_n @ {u} [s]"),
                format!("Δτ @ {u} [%]"),
            ]);
        }
        let rows: Vec<Vec<String>> = m
            .rows
            .iter()
            .map(|row| {
                let label = match &row.branch_name {
                    Some(b) => format!("{} (branch `{b}`)", row.label),
                    None => row.label.clone(),
                };
                let mut cells = vec![label, num(row.worst_zeta, 4)];
                for a in &row.at {
                    cells.extend([
                        num(a.zeta, 4),
                        num(a.zeta_difference, 4),
                        num(a.period_n, 3),
                        num(a.period_difference_pct, 1),
                    ]);
                }
                cells
            })
            .collect();
        let header: Vec<&str> = header.iter().map(String::as_str).collect();
        page.table(&header, &rows);
    }
    page.finish()
}
