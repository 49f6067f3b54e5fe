//! The files of a comparison report: `report.json`, `modes.csv`, `compare-damping.svg`,
//! `compare-period.svg` and `index.html`.
//!
//! `report.json` format:
//!
//! ```text
//! { "tool": {…}, "title": "Comparison: a · b" (+ " (modified: k = v, …)" for common --set),
//!   "provenance": { "cases": [{ "case_file", "case_fnv1a64" }],   each case file once, in order
//!                   "overrides": [{ "key", "value" }],            the --set of every configuration
//!                   "variants": [{ "name", "overrides": [{ "key", "value" }] }] },
//!   "wind_speeds": [U …], "at": [U …], "zeta_resolution": Δζ,
//!   "configurations": [{ "label", "overrides": ["k=v" …], "provenance": {…as in analyze…},
//!                        "case": {…},
//!                        "instability_ranges": [{ "block", "mode", "id", "from", "to",
//!                                                 "open_start", "open_end" }],
//!                        "tracked_modes": [{ id, block, name, flags, points: […] }] }],
//!   "modes": [{ "block", "name",
//!               "compared_speeds": [U …], "dropped_speeds": [U …],
//!               "rows": [{ "label", "branch_name": null | the configuration's branch
//!                          when it is named otherwise (crate::sweep::Sweep::branch),
//!                          "worst_zeta": over compared_speeds | null,
//!                          "unresolved": bool (the branch is an unresolved chain harmonic
//!                                              somewhere: those points are not ranked),
//!                          "at": [{ "wind_speed", "zeta", "period_n", "resolved",
//!                                   "zeta_difference", "period_difference_pct" }] }],
//!               "ranking": { "top": [labels within Δζ of the largest worst ζ],
//!                            "bottom": [labels within Δζ of the smallest],
//!                            "tied": every worst ζ within Δζ of the others,
//!                            "resolution": Δζ } }] }
//! ```
//! Differences are against the first configuration; `tracked_modes` holds the compared
//! modes' branches only. Worst ζ is the smallest damping ratio of a row's rankable points
//! (above zero wind, resolved, not neutral) at `compared_speeds`: the speeds where every
//! configuration with the mode has such a point, the same for all of them;
//! `dropped_speeds` are the other speeds above zero. Δζ is the largest
//! `settings.report.zeta_resolution` of the configurations. `modes.csv` is the sweep's
//! CSV (`crate::report::sweep_json::modes_csv`, units in its header) with a first column
//! `config` (the label).

use serde::{Deserialize, Serialize};

use super::folder::Files;
use super::html::{esc, num, Page};
use super::json::ToolInfo;
use super::plot::{curves, curves::Quantity};
use super::sweep_files::series_of;
use super::sweep_files::unresolved_mark;
use super::sweep_json::{csv_rows, RangeRecord, TrackRecord, CSV_HEADER};
use super::ReportError;
use crate::compare::{common_points, compared_modes, worst_zeta, ConfigurationSweep};
use crate::linearize::BlockKind;
use crate::model::provenance::Override;
use crate::model::{Case, Provenance};
use crate::ranking::{rank, Ranking};
use crate::sweep::{Branch, ModePoint};

/// A case file of the comparison.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseFile {
    pub case_file: Option<String>,
    pub case_fnv1a64: Option<String>,
}

/// A `--set-variant NAME:k=v,…`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VariantRecord {
    pub name: String,
    pub overrides: Vec<Override>,
}

/// Where a comparison's configurations came from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CompareProvenance {
    pub cases: Vec<CaseFile>,
    /// The `--set`s applied to every configuration, in order.
    pub overrides: Vec<Override>,
    pub variants: Vec<VariantRecord>,
}

impl CompareProvenance {
    /// From the configurations (each case file once, in order), the common `--set`s and
    /// the variants as given (NAME, its `k=v`s).
    pub fn new(sweeps: &[ConfigurationSweep], overrides: &[String], variants: &[(String, Vec<String>)]) -> Self {
        let mut cases: Vec<CaseFile> = vec![];
        for s in sweeps {
            let p = &s.configuration.provenance;
            let file = CaseFile {
                case_file: p.case_file.clone(),
                case_fnv1a64: p.case_fnv1a64.clone(),
            };
            if !cases.contains(&file) {
                cases.push(file);
            }
        }
        let sets = |a: &[String]| a.iter().map(|x| Override::from_argument(x)).collect();
        Self {
            cases,
            overrides: sets(overrides),
            variants: variants
                .iter()
                .map(|(name, o)| VariantRecord {
                    name: name.clone(),
                    overrides: sets(o),
                })
                .collect(),
        }
    }

    /// "Comparison: a · b", with " (modified: k = v, …)" when common `--set`s apply.
    pub fn title(&self, labels: &[&str]) -> String {
        let common = Provenance {
            case_file: None,
            case_fnv1a64: None,
            overrides: self.overrides.clone(),
        };
        common.title(&format!("Comparison: {}", labels.join(" · ")))
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConfigurationRecord {
    pub label: String,
    pub overrides: Vec<String>,
    pub provenance: Provenance,
    pub case: Case,
    pub instability_ranges: Vec<RangeRecord>,
    pub tracked_modes: Vec<TrackRecord>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AtSpeed {
    pub wind_speed: f64,
    pub zeta: Option<f64>,
    pub period_n: Option<f64>,
    /// Null where the branch has no point at this speed.
    pub resolved: Option<bool>,
    pub zeta_difference: Option<f64>,
    pub period_difference_pct: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeRow {
    pub label: String,
    /// The configuration's branch when it is not named like the compared mode (see
    /// [`crate::sweep::Sweep::branch`]); null when it is, or when the configuration has no
    /// such mode.
    pub branch_name: Option<String>,
    /// Over the mode's `compared_speeds`.
    pub worst_zeta: Option<f64>,
    /// The branch is an unresolved chain harmonic at some of its speeds (not ranked there).
    pub unresolved: bool,
    pub at: Vec<AtSpeed>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeComparison {
    pub block: BlockKind,
    pub name: String,
    /// The speeds worst ζ is taken over, the same for every configuration.
    pub compared_speeds: Vec<f64>,
    /// Speeds above zero left out because some configuration has no rankable point there.
    pub dropped_speeds: Vec<f64>,
    pub rows: Vec<ModeRow>,
    pub ranking: Ranking,
    /// Labels of the configurations with no rankable point of the mode at any speed
    /// (no branch, or none resolved, damped and above zero wind).
    #[serde(default)]
    pub unrankable: Vec<String>,
}

impl ModeComparison {
    /// The ranking's description; when nothing was ranked, why — true to the data: no
    /// configuration has a rankable point, or some have none (named), or they have them
    /// only at different speeds.
    pub fn ranking_text(&self) -> String {
        if !self.ranking.top.is_empty() || self.unrankable.len() == self.rows.len() {
            return self.ranking.describe();
        }
        if self.unrankable.is_empty() {
            return "– (nothing to rank: no speed at which every configuration has the mode resolved and damped)"
                .into();
        }
        format!(
            "– (nothing to rank: not every configuration has the mode resolved at a common speed: no resolved, damped point in {})",
            self.unrankable.join(", ")
        )
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CompareReport {
    pub tool: ToolInfo,
    pub title: String,
    pub provenance: CompareProvenance,
    pub wind_speeds: Vec<f64>,
    pub at: Vec<f64>,
    pub zeta_resolution: f64,
    pub configurations: Vec<ConfigurationRecord>,
    pub modes: Vec<ModeComparison>,
}

/// ζ, τ_n and whether resolved of a branch at speed index `k` (None without a point there).
fn value_at(b: Option<&Branch>, k: Option<usize>) -> (Option<f64>, Option<f64>, Option<bool>) {
    let p = b.zip(k).and_then(|(b, k)| b.at(k));
    (
        p.and_then(|p| p.zeta),
        p.and_then(|p| p.period_n),
        p.map(|p| p.resolved),
    )
}

impl CompareReport {
    /// The comparison of `sweeps` (swept over the same speeds); `at` are speeds of that
    /// list (the CLI checks: a speed not in it has no values).
    pub fn new(sweeps: &[ConfigurationSweep], at: &[f64], provenance: CompareProvenance) -> Self {
        let names = compared_modes(sweeps);
        let speeds: Vec<f64> = sweeps.first().map(|s| s.sweep.speeds()).unwrap_or_default();
        let at_index: Vec<Option<usize>> = at.iter().map(|u| speeds.iter().position(|s| s == u)).collect();
        let resolution = sweeps
            .iter()
            .map(|s| s.configuration.case.settings.report.zeta_resolution)
            .fold(0.0, f64::max);
        let branches: Vec<Vec<Option<Branch>>> = names
            .iter()
            .map(|(block, name)| sweeps.iter().map(|s| s.sweep.branch(*block, name)).collect())
            .collect();
        let modes: Vec<ModeComparison> = names
            .iter()
            .zip(&branches)
            .map(|((block, name), branches)| {
                let base: Option<&Branch> = branches.first().and_then(Option::as_ref);
                let present: Vec<&[ModePoint]> = branches.iter().flatten().map(|b| b.points.as_slice()).collect();
                let (compared, dropped) = common_points(&speeds, &present);
                let rows: Vec<ModeRow> = sweeps
                    .iter()
                    .zip(branches)
                    .map(|(s, b)| (s, b.as_ref()))
                    .map(|(s, b)| ModeRow {
                        label: s.configuration.label.clone(),
                        branch_name: b.filter(|b| b.track.name != *name).map(|b| b.track.name.clone()),
                        worst_zeta: b.and_then(|b| worst_zeta(&b.points, &compared)),
                        unresolved: b.is_some_and(Branch::unresolved_somewhere),
                        at: at
                            .iter()
                            .zip(&at_index)
                            .map(|(&u, &k)| {
                                let (z, p, resolved) = value_at(b, k);
                                let (bz, bp, _) = value_at(base, k);
                                AtSpeed {
                                    wind_speed: u,
                                    zeta: z,
                                    period_n: p,
                                    resolved,
                                    zeta_difference: z.zip(bz).map(|(a, b)| a - b),
                                    period_difference_pct: p.zip(bp).map(|(a, b)| 100.0 * (a - b) / b),
                                }
                            })
                            .collect(),
                    })
                    .collect();
                let zetas: Vec<(String, f64)> = rows
                    .iter()
                    .filter_map(|r| r.worst_zeta.map(|z| (r.label.clone(), z)))
                    .collect();
                ModeComparison {
                    block: *block,
                    name: name.clone(),
                    compared_speeds: compared.iter().map(|&k| speeds[k]).collect(),
                    dropped_speeds: dropped.iter().map(|&k| speeds[k]).collect(),
                    ranking: rank(&zetas, resolution),
                    unrankable: sweeps
                        .iter()
                        .zip(branches)
                        .filter(|(_, b)| !b.as_ref().is_some_and(Branch::has_rankable_point))
                        .map(|(s, _)| s.configuration.label.clone())
                        .collect(),
                    rows,
                }
            })
            .collect();
        let configurations = sweeps
            .iter()
            .enumerate()
            .map(|(k, s)| ConfigurationRecord {
                label: s.configuration.label.clone(),
                overrides: s.configuration.overrides.clone(),
                provenance: s.configuration.provenance.clone(),
                case: s.configuration.case.clone(),
                instability_ranges: s.sweep.unstable_ranges(),
                tracked_modes: branches
                    .iter()
                    .filter_map(|per_config| per_config[k].as_ref())
                    .map(|b| TrackRecord::of(&b.track, &b.points))
                    .collect(),
            })
            .collect();
        let labels: Vec<&str> = sweeps.iter().map(|s| s.configuration.label.as_str()).collect();
        Self {
            tool: ToolInfo::current(),
            title: provenance.title(&labels),
            provenance,
            wind_speeds: speeds,
            at: at.to_vec(),
            zeta_resolution: resolution,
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
                        .map(|t| series_of(t, k, format!("{label}{}", unresolved_mark(t))))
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
        let svg = curves::draw(&format!("{}: {what} per mode", r.title), q, &panels).map_err(|message| {
            ReportError::Plot {
                plot: file.into(),
                message,
            }
        })?;
        files.push((file.into(), svg.clone().into_bytes()));
        svgs.push(svg);
    }
    files.push(("index.html".into(), html(r, &svgs).into_bytes()));
    Ok(files)
}

/// The page; `svgs` are the contents of [`COMPARE_PLOTS`], inlined.
fn html(r: &CompareReport, svgs: &[String]) -> String {
    let mut page = Page::new(&format!("aerostab — {}", r.title));
    page.h1(&r.title);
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
                .map(|x| format!("{} {} {}", x.block.as_str(), x.mode, x.describe()))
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
    page.p(&format!("Δ against the first configuration; worst ζ is the smallest damping ratio over the speeds above zero where every configuration has the mode resolved and not neutral (the same speeds for all; the speeds dropped are listed). Worst ζ closer than Δζ = {} (settings.report.zeta_resolution) are tied. (unresolved) marks a mode the element count does not resolve (its expected discretization error is above settings.modes.max_discretization_error, or it mixes a harmonic with a body mode): it is not ranked. A configuration whose branch is named otherwise (its classifier names the mode differently at most speeds) shows that branch's name.", crate::format::fmt_num(r.zeta_resolution)));
    for m in &r.modes {
        page.raw(&format!(
            "<h3>{} {}</h3><p class=\"note\">{} · {}</p>",
            esc(m.block.as_str()),
            esc(&m.name),
            esc(&m.ranking_text()),
            esc(&speeds_note(m))
        ));
        let mut header: Vec<String> = vec!["configuration".into(), "worst ζ [-]".into()];
        for u in &r.at {
            header.extend([
                format!("ζ [-] @ U = {u} m/s"),
                format!("Δζ [-] @ U = {u} m/s"),
                format!("τ_n [s] @ U = {u} m/s"),
                format!("Δτ [%] @ U = {u} m/s"),
            ]);
        }
        let rows: Vec<Vec<String>> = m
            .rows
            .iter()
            .map(|row| {
                let mut label = match &row.branch_name {
                    Some(b) => format!("{} (branch `{b}`)", row.label),
                    None => row.label.clone(),
                };
                if row.unresolved {
                    label.push_str(" (unresolved)");
                }
                let mut cells = vec![label, num(row.worst_zeta, 4)];
                for a in &row.at {
                    let flag = if a.resolved == Some(false) { " (unresolved)" } else { "" };
                    cells.extend([
                        format!("{}{flag}", num(a.zeta, 4)),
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

/// "worst ζ over U = 1, 2, … m/s; dropped: 0.5 m/s (…)".
pub fn speeds_note(m: &ModeComparison) -> String {
    let list = |v: &[f64]| {
        v.iter()
            .map(|u| crate::format::fmt_num(*u))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut s = if m.compared_speeds.is_empty() {
        "no speed where every configuration has the mode resolved and not neutral".to_string()
    } else {
        format!("worst ζ over U = {} m/s", list(&m.compared_speeds))
    };
    if !m.dropped_speeds.is_empty() {
        s.push_str(&format!(
            "; dropped (not analysed, unresolved or neutral in some configuration): {} m/s",
            list(&m.dropped_speeds)
        ));
    }
    s
}
