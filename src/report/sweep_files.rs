//! The files of a sweep report, rendered from the [`SweepReport`] record: `report.json`,
//! `modes.csv`, `root-locus-longitudinal.svg`, `root-locus-lateral.svg`, `damping.svg`,
//! `period.svg` and `index.html`.

use super::folder::Files;
use super::html::{esc, num, Page};
use super::plot::{self, curves, curves::Quantity, root_locus, Series, SeriesPoint};
use super::sweep_json::{modes_csv, SweepReport, TrackRecord};
use super::ReportError;
use crate::linearize::BlockKind;

/// How many of each block's lowest modes the plots show (unless all are asked for).
pub const PLOTTED_MODES: usize = 6;

pub const PLOT_FILES: [&str; 4] = [
    "root-locus-longitudinal.svg",
    "root-locus-lateral.svg",
    "damping.svg",
    "period.svg",
];

/// The tracked modes a plot shows for a block: branches with at least two points and a
/// defined frequency, the [`PLOTTED_MODES`] lowest by median ω_n (or all).
pub fn plotted_tracks(report: &SweepReport, block: BlockKind, all: bool) -> Vec<&TrackRecord> {
    let median = |t: &TrackRecord| {
        let mut w: Vec<f64> = t.points.iter().map(|p| p.omega_n).collect();
        w.sort_by(f64::total_cmp);
        w[w.len() / 2]
    };
    let mut tracks: Vec<&TrackRecord> = report
        .tracked_modes
        .iter()
        .filter(|t| t.block == block && t.points.len() >= 2 && t.points.iter().any(|p| p.zeta.is_some()))
        .collect();
    tracks.sort_by(|a, b| median(a).total_cmp(&median(b)));
    if !all {
        tracks.truncate(PLOTTED_MODES);
    }
    tracks
}

pub fn series_of(track: &TrackRecord, color: usize, label: String) -> Series {
    Series {
        label,
        color: plot::color(color),
        points: track
            .points
            .iter()
            .map(|p| SeriesPoint {
                wind_speed: p.wind_speed,
                sigma: p.sigma,
                omega_d: p.omega_d,
                zeta: p.zeta,
                period: p.period_n,
            })
            .collect(),
    }
}

fn block_series(report: &SweepReport, block: BlockKind, all: bool) -> Vec<Series> {
    plotted_tracks(report, block, all)
        .into_iter()
        .enumerate()
        .map(|(k, t)| series_of(t, k, t.key.clone()))
        .collect()
}

fn plot_error(plot: &str) -> impl Fn(String) -> ReportError + '_ {
    move |message| ReportError::Plot {
        plot: plot.to_string(),
        message,
    }
}

pub fn sweep_files(report: &SweepReport, all_modes: bool) -> Result<Files, ReportError> {
    let long = block_series(report, BlockKind::Longitudinal, all_modes);
    let lat = block_series(report, BlockKind::Lateral, all_modes);
    let name = &report.case.name;
    let mut files: Files = vec![
        ("report.json".into(), report.to_json().into_bytes()),
        ("modes.csv".into(), modes_csv(report).into_bytes()),
    ];
    for (file, block, series) in [(PLOT_FILES[0], "longitudinal", &long), (PLOT_FILES[1], "lateral", &lat)] {
        let svg = root_locus::draw(&format!("{name}: root locus, {block} block"), series).map_err(plot_error(file))?;
        files.push((file.into(), svg.into_bytes()));
    }
    // The bisected instability ranges (to 0.01 m/s), not the grid's zero crossings.
    let bisected = |block: BlockKind| {
        Some(
            report
                .instability_ranges
                .iter()
                .filter(|r| r.block == block)
                .map(|r| (r.from, r.to))
                .collect(),
        )
    };
    let panels = [
        curves::Panel {
            title: "longitudinal".into(),
            series: &long,
            unstable: bisected(BlockKind::Longitudinal),
        },
        curves::Panel {
            title: "lateral".into(),
            series: &lat,
            unstable: bisected(BlockKind::Lateral),
        },
    ];
    for (file, q, what) in [
        (PLOT_FILES[2], Quantity::Damping, "damping ratio"),
        (PLOT_FILES[3], Quantity::Period, "natural period"),
    ] {
        let svg = curves::draw(&format!("{name}: {what} against wind speed"), q, &panels).map_err(plot_error(file))?;
        files.push((file.into(), svg.into_bytes()));
    }
    files.push(("index.html".into(), index_html(report, all_modes).into_bytes()));
    Ok(files)
}

/// One-line verdict on stability over the sweep.
pub fn stability_summary(report: &SweepReport) -> String {
    let analyzed: Vec<f64> = report
        .points
        .iter()
        .filter(|p| p.status == "analyzed")
        .map(|p| p.wind_speed)
        .collect();
    let failed = report.points.len() - analyzed.len();
    let (Some(lo), Some(hi)) = (analyzed.first(), analyzed.last()) else {
        return "No wind speed could be analysed (no trim at any of them).".into();
    };
    let missing = if failed > 0 {
        format!(" ({failed} speed(s) without a trim)")
    } else {
        String::new()
    };
    if report.instability_ranges.is_empty() {
        return format!("No mode is unstable over the analysed U = {lo} … {hi} m/s{missing}.");
    }
    let ranges: Vec<String> = report
        .instability_ranges
        .iter()
        .map(|r| {
            format!(
                "{} {} (`{}`) from {:.2} to {:.2} m/s",
                r.block.as_str(),
                r.mode,
                r.key,
                r.from,
                r.to
            )
        })
        .collect();
    format!("UNSTABLE: {}{missing}.", ranges.join("; "))
}

fn index_html(r: &SweepReport, all_modes: bool) -> String {
    let mut page = Page::new(&format!("aerostab — {}", r.case.name));
    page.h1(&format!("Stability report: {}", r.case.name));
    page.p(&r.case.description);
    let verdict = stability_summary(r);
    let class = if r.instability_ranges.is_empty() { "ok" } else { "bad" };
    page.raw(&format!("<p class=\"{class}\">{}</p>", esc(&verdict)));
    let failed: Vec<String> = r
        .points
        .iter()
        .filter(|p| p.status != "analyzed")
        .map(|p| format!("U = {} m/s: {}", p.wind_speed, p.reason.as_deref().unwrap_or("")))
        .collect();
    if !failed.is_empty() {
        page.raw(&format!(
            "<p class=\"bad\">No trim at {} speed(s): {}</p>",
            failed.len(),
            esc(&failed.join("; "))
        ));
    }
    page.raw(&format!(
        "<p class=\"note\">{} {} · {} wind speeds · data: <a href=\"report.json\">report.json</a>, <a href=\"modes.csv\">modes.csv</a></p>",
        esc(&r.tool.name),
        esc(&r.tool.version),
        r.wind_speeds.len()
    ));
    if !r.instability_ranges.is_empty() {
        page.h2("Instability ranges");
        let rows: Vec<Vec<String>> = r
            .instability_ranges
            .iter()
            .map(|x| {
                vec![
                    x.block.as_str().into(),
                    x.key.clone(),
                    format!("{:.2}", x.from),
                    format!("{:.2}", x.to),
                ]
            })
            .collect();
        page.table(&["block", "mode", "from U [m/s]", "to U [m/s]"], &rows);
    }
    page.h2("Trim");
    let rows: Vec<Vec<String>> = r
        .points
        .iter()
        .map(|p| match &p.trim {
            Some(t) => vec![
                format!("{}", p.wind_speed),
                t.status.clone(),
                format!("{:.2}", t.pitch_deg),
                format!("{:.1}", t.aerostat_position[0]),
                format!("{:.1}", t.aerostat_position[2]),
                format!("{:.0}", t.top_tension),
                format!("{:.1}", t.safety_factor),
                format!("{:.1}", t.blow_down_deg),
                format!("{:.1e}", t.residual),
                t.validity_warnings
                    .iter()
                    .map(|w| w.message.as_str())
                    .collect::<Vec<_>>()
                    .join("; "),
            ],
            None => vec![
                format!("{}", p.wind_speed),
                "failed".into(),
                p.reason.clone().unwrap_or_default(),
            ],
        })
        .collect();
    page.table(
        &[
            "U [m/s]",
            "status",
            "pitch [deg]",
            "c.m. x [m]",
            "c.m. z [m]",
            "top tension [N]",
            "safety factor",
            "blow-down [deg]",
            "residual",
            "warnings",
        ],
        &rows,
    );
    page.h2("Least-damped mode per wind speed");
    let rows: Vec<Vec<String>> = r
        .least_damped
        .iter()
        .map(|l| {
            vec![
                format!("{}", l.wind_speed),
                l.block.as_str().into(),
                l.mode.clone(),
                format!("{:.4}", l.zeta),
            ]
        })
        .collect();
    page.table(&["U [m/s]", "block", "mode", "ζ"], &rows);
    page.p("Chain harmonics above n/4 are left out here: the lumped chain misplaces their frequency and, because element drag sees the mean of the two end velocities, under-damps them by cos²(kπ/2n).");
    page.h2("Root loci");
    page.image(PLOT_FILES[0], "root locus, longitudinal block");
    page.image(PLOT_FILES[1], "root locus, lateral block");
    page.h2("Damping and period against wind speed");
    page.image(PLOT_FILES[2], "damping ratio against wind speed");
    page.image(PLOT_FILES[3], "natural period against wind speed");
    for block in [BlockKind::Longitudinal, BlockKind::Lateral] {
        page.h2(&format!("Modes, {} block", block.as_str()));
        let tracks = plotted_tracks(r, block, all_modes);
        let mut header: Vec<String> = vec!["U [m/s]".into()];
        for t in &tracks {
            header.push(format!("{} ζ", t.key));
            header.push(format!("{} τ_n [s]", t.key));
        }
        let rows: Vec<Vec<String>> = r
            .wind_speeds
            .iter()
            .map(|&u| {
                let mut row = vec![format!("{u}")];
                for t in &tracks {
                    let p = t.points.iter().find(|p| p.wind_speed == u);
                    row.push(num(p.and_then(|p| p.zeta), 4));
                    row.push(num(p.and_then(|p| p.period_n), 3));
                }
                row
            })
            .collect();
        let header: Vec<&str> = header.iter().map(String::as_str).collect();
        page.table(&header, &rows);
        let flags: Vec<String> = tracks
            .iter()
            .flat_map(|t| t.flags.iter().map(move |f| format!("{}: {f}", t.key)))
            .collect();
        if !flags.is_empty() {
            page.raw(&format!(
                "<p class=\"note\">Tracking notes: {}</p>",
                esc(&flags.join("; "))
            ));
        }
    }
    page.finish()
}
