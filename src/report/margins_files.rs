//! The reports of a margins series ([`MarginSeries`], `margins --wind LIST [--latency LIST]`):
//! the terminal table ([`series_text`]), the JSON `{case, title, points}` ([`series_json`],
//! each point with its full margins or its failure's reason) and the folder of
//! `margins --out DIR` ([`margins_files`]):
//! - `margins.json`: the JSON with the tool;
//! - `margins.csv`: one row per point, `wind_speed [m/s]`, `latency [s]`, `status`
//!   (stable | unstable | failed), `kappa_upper [-]`, `kappa_lower [-]`,
//!   `delay_margin [s]` (the largest stable total τ_L), `crossing_mode`,
//!   `crossing_omega [rad/s]`, `reason`; empty cells where a value does not exist;
//! - `margins.svg`: κ_up, κ_low and the delay margin against U, one line per τ_L (against
//!   τ_L when there is one wind speed and several latencies), the speeds where a point
//!   failed or its nominal loop is unstable shaded, the lines broken across them (as
//!   `rms.svg` of `sweep --response`; left out when no point has a margin);
//! - `index.html`: the table and the plot inlined.

use serde_json::{json, Value};

use super::folder::Files;
use super::html::{esc, num, Page};
use super::json::ToolInfo;
use super::plot::color;
use super::plot::flag_bands::flag_bands;
use super::plot::lines::{draw_with_bands, Line, LinePanel};
use super::plot::style::Dash;
use super::ReportError;
use crate::format::fmt_num;
use crate::margins::series::{MarginSeries, PointStatus, SeriesPoint};
use crate::margins::Failing;

/// The plot's file.
pub const PLOT_FILE: &str = "margins.svg";

fn crossing_text(f: &Failing) -> String {
    format!("{} (ω = {} rad/s)", f.name, fmt_num(f.omega_d))
}

fn opt(v: Option<f64>) -> String {
    v.map_or("–".into(), fmt_num)
}

/// The counts of stable, unstable and failed points, in words.
fn counts(series: &MarginSeries) -> String {
    let n = |s: PointStatus| series.points.iter().filter(|p| p.status() == s).count();
    format!(
        "{} points: {} with a stable nominal loop, {} unstable, {} failed",
        series.points.len(),
        n(PointStatus::Stable),
        n(PointStatus::Unstable),
        n(PointStatus::Failed)
    )
}

/// The terminal table: one line per point, then each failed point's reason.
pub fn series_text(title: &str, series: &MarginSeries) -> String {
    let mut t = format!(
        "{title}: winch-loop margins against wind speed and latency ({}; each point a full margins run)\n",
        counts(series)
    );
    if let Some(m) = series.points.iter().find_map(|p| p.margins.as_ref()) {
        t.push_str(&format!(
            "loop: k_p {} k_i {} 1/s k_d {} s, delay {}; κ in [{}, {}], τ_L up to {} s\n",
            fmt_num(m.kp),
            fmt_num(m.ki),
            fmt_num(m.kd),
            m.delay_model,
            fmt_num(m.gain_floor),
            fmt_num(m.gain_cap),
            fmt_num(m.delay_cap)
        ));
    }
    t.push_str(&format!(
        "\n{:>9} {:>9}  {:<9} {:>10} {:>10} {:>14}  crossing mode\n",
        "U [m/s]", "τ_L [s]", "nominal", "κ_up", "κ_low", "delay m. [s]"
    ));
    for p in &series.points {
        let crossing = p.crossing().map_or("–".into(), crossing_text);
        t.push_str(&format!(
            "{:>9} {:>9}  {:<9} {:>10} {:>10} {:>14}  {}\n",
            fmt_num(p.wind_speed),
            fmt_num(p.latency),
            p.status().as_str(),
            opt(p.kappa_upper()),
            opt(p.kappa_lower()),
            opt(p.delay_margin()),
            crossing
        ));
    }
    for p in series.points.iter().filter(|p| p.reason.is_some()) {
        t.push_str(&format!(
            "failed at U = {} m/s, τ_L = {} s: {}\n",
            fmt_num(p.wind_speed),
            fmt_num(p.latency),
            p.reason.as_deref().unwrap_or_default()
        ));
    }
    t.push_str("(–: none; an unstable nominal loop has no margin, see --json for its failing modes and the κ below which it is stable)\n");
    t
}

/// `{case, title, points}`: each point's U, τ_L, full margins (null when failed) and reason.
pub fn series_json(case: &str, title: &str, series: &MarginSeries) -> Value {
    json!({
        "case": case,
        "title": title,
        "points": serde_json::to_value(&series.points).expect("the points serialize"),
    })
}

/// A CSV field: quoted when it holds a comma or a quote.
fn field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

pub fn series_csv(series: &MarginSeries) -> String {
    let mut csv = String::from(
        "wind_speed [m/s],latency [s],status,kappa_upper [-],kappa_lower [-],delay_margin [s],crossing_mode,crossing_omega [rad/s],reason\n",
    );
    let cell = |v: Option<f64>| v.map(|v| v.to_string()).unwrap_or_default();
    for p in &series.points {
        let crossing = p.crossing();
        csv.push_str(&format!(
            "{},{},{},{},{},{},{},{},{}\n",
            p.wind_speed,
            p.latency,
            p.status().as_str(),
            cell(p.kappa_upper()),
            cell(p.kappa_lower()),
            cell(p.delay_margin()),
            field(crossing.map_or("", |f| f.name.as_str())),
            cell(crossing.map(|f| f.omega_d)),
            field(p.reason.as_deref().unwrap_or_default())
        ));
    }
    csv
}

/// Whether the plot's x is U (else τ_L: one wind speed, several latencies).
fn against_wind(series: &MarginSeries) -> bool {
    series.wind_speeds.len() > 1 || series.latencies.len() == 1
}

/// `margins.svg` (see the module doc; `title`: the case's name); empty when no point has a
/// margin.
pub fn series_plot(title: &str, series: &MarginSeries) -> Result<String, ReportError> {
    let by_wind = against_wind(series);
    let x_of = move |p: &SeriesPoint| if by_wind { p.wind_speed } else { p.latency };
    let group_of = move |p: &SeriesPoint| if by_wind { p.latency } else { p.wind_speed };
    let groups: &[f64] = if by_wind {
        &series.latencies
    } else {
        &series.wind_speeds
    };
    let label = |g: f64| {
        if by_wind {
            format!("τ_L = {} s", fmt_num(g))
        } else {
            format!("U = {} m/s", fmt_num(g))
        }
    };
    let panel = |name: &str, y_label: &str, value: fn(&SeriesPoint) -> Option<f64>| LinePanel {
        title: name.to_string(),
        y_label: y_label.to_string(),
        lines: groups
            .iter()
            .enumerate()
            .map(|(k, &g)| Line {
                label: label(g),
                color: color(k),
                dash: if k < 10 { Dash::Solid } else { Dash::Dashed },
                points: series
                    .points
                    .iter()
                    .filter(|p| group_of(p) == g)
                    .filter_map(|p| value(p).map(|v| (x_of(p), v)))
                    .collect(),
            })
            .collect(),
        floor: None,
        marks: vec![],
    };
    let panels: Vec<LinePanel> = [
        panel(
            "upper gain margin κ_up (all gains × κ)",
            "κ_up [–]",
            SeriesPoint::kappa_upper,
        ),
        panel(
            "lower gain margin κ_low (all gains × κ)",
            "κ_low [–]",
            SeriesPoint::kappa_lower,
        ),
        panel(
            "delay margin: the largest stable total latency",
            "τ_L [s]",
            SeriesPoint::delay_margin,
        ),
    ]
    .into_iter()
    .filter(|p| p.lines.iter().any(|l| !l.points.is_empty()))
    .collect();
    if panels.is_empty() {
        return Ok(String::new());
    }
    let flagged: Vec<(f64, bool)> = series
        .points
        .iter()
        .map(|p| (x_of(p), p.status() != PointStatus::Stable))
        .collect();
    let bands = flag_bands(&flagged, "no margin: nominal loop unstable or point failed");
    let x_label = if by_wind {
        "wind speed U [m/s]"
    } else {
        "latency τ_L [s]"
    };
    draw_with_bands(
        &format!("winch-loop margins: {title}"),
        x_label,
        &panels,
        1,
        bands.as_ref(),
    )
    .map_err(|message| ReportError::Plot {
        plot: PLOT_FILE.into(),
        message,
    })
}

/// The folder's files (see the module doc).
pub fn margins_files(case: &str, title: &str, series: &MarginSeries) -> Result<Files, ReportError> {
    let mut value = series_json(case, title, series);
    value["tool"] = serde_json::to_value(ToolInfo::current()).expect("serializes");
    let svg = series_plot(case, series)?;
    let mut page = Page::new(&format!("aerostab margins — {title}"));
    page.h1(&format!("Winch-loop margins: {title}"));
    page.p(&counts(series));
    page.raw("<p class=\"note\">data: <a href=\"margins.json\">margins.json</a> (every point's full margins), <a href=\"margins.csv\">margins.csv</a></p>");
    let x = if against_wind(series) {
        "wind speed U [m/s], one line per latency τ_L"
    } else {
        "latency τ_L [s]"
    };
    let mut files: Files = vec![];
    if svg.is_empty() {
        page.p("No point has a margin: no plot.");
    } else {
        page.svg(
        PLOT_FILE,
        &svg,
        &format!("Upper and lower gain margins κ_up, κ_low [–] (all gains scaled by κ) and the delay margin (the largest total latency τ_L [s] at which the loop is still stable) against {x}. Where a point failed or its nominal loop is unstable there is no margin: shaded, the lines broken across it. A margin beyond the cap (κ ≤ 1000, κ ≥ 0.001, τ_L ≤ 10 s) has no point; a panel without any point is left out."),
        );
        files.push((PLOT_FILE.into(), svg.into_bytes()));
    }
    let header = [
        "U [m/s]",
        "τ_L [s]",
        "nominal loop",
        "κ_up [–]",
        "κ_low [–]",
        "delay margin [s]",
        "crossing mode",
        "reason",
    ];
    let rows: Vec<Vec<String>> = series
        .points
        .iter()
        .map(|p| {
            vec![
                fmt_num(p.wind_speed),
                fmt_num(p.latency),
                p.status().as_str().to_string(),
                num(p.kappa_upper(), 4),
                num(p.kappa_lower(), 4),
                num(p.delay_margin(), 4),
                p.crossing().map_or(String::new(), crossing_text),
                p.reason.clone().unwrap_or_default(),
            ]
        })
        .collect();
    page.table(&header, &rows);
    page.raw(&format!(
        "<p class=\"note\">{}</p>",
        esc("crossing mode: the most unstable mode at the upper gain margin's unstable end (of the lower margin's when there is no upper one); for an unstable nominal loop, its most unstable mode.")
    ));
    files.splice(
        0..0,
        [
            (
                "margins.json".to_string(),
                serde_json::to_string_pretty(&value).expect("serializes").into_bytes(),
            ),
            ("margins.csv".to_string(), series_csv(series).into_bytes()),
        ],
    );
    files.push(("index.html".into(), page.finish().into_bytes()));
    Ok(files)
}
