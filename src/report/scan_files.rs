//! The files of a design scan: `report.json` (the [`Scan`] record with the case and tool),
//! `scan.csv` (one row per design point and wind speed: the parameters in the case file's
//! units, `wind_speed [m/s]`, `min_zeta [-]` (the smallest ζ over the resolved, non-neutral
//! modes at that speed) and `least_damped` (`block mode`)), `stability-map.svg` and
//! `index.html` (the SVGs inlined).
//!
//! One parameter: the map is parameter × wind speed, coloured by the smallest ζ, with each
//! design's instability ranges drawn as black segments and × on the best design at the
//! speed of its worst ζ; and `worst-zeta.svg`, the worst-case ζ over U > 0 against the
//! parameter with the best design marked. Two parameters: parameter × parameter coloured
//! by the worst-case ζ over the wind range, × on the best design. Axis labels carry the
//! field's unit from the case reference ([`units::label`]). A parameter of words
//! (`network.aerostat` = `streamlined`, `sphere`) is a categorical axis: its values sit at
//! 0, 1, … and the axis label spells them out ("network.aerostat (0 = streamlined,
//! 1 = sphere)"); the CSV and the table give the words. An instability range that
//! reaches the end (or the start) of the sweep is open-ended and said so
//! ([`RangeRecord::describe`](super::sweep_json::RangeRecord::describe)).
//!
//! With the response (`scan --response`, [`crate::scan::response`]): `scan.csv` adds, per
//! design point and speed, `stable` (the analysis' verdict), `response` (its status) and
//! the rms of the payload's focal-plane errors [m] and of each winch's power and their sum
//! [W] (empty without a stationary response), then `response_reason`; the table adds each
//! design's worst (largest) in-plane error rms and winch power sum over U > 0 (none when a
//! speed above zero has no stationary response). Plots of the worst over U > 0: one
//! parameter, `response-rms.svg` (the payload errors' and the winch powers' rms against the
//! parameter, the designs unstable at a speed shaded); two parameters, `stable-region.svg`
//! (the worst-case ζ with the unstable designs hatched and the stable region's boundary;
//! the hatching is the analysis' verdict over every mode, the colour the resolved modes'
//! smallest ζ, so a hatched cell can be blue),
//! `payload-rms.svg` (the in-plane error rms), `defocus-rms.svg` (the out-of-plane error
//! rms) and `winch-power-rms.svg` (the sum of the winches' power rms) on the same grid
//! ([`region_map`]).

use serde::Serialize;

use super::folder::Files;
use super::html::{esc, num, Page};
use super::json::ToolInfo;
use super::plot::flag_bands::flag_bands;
use super::plot::heatmap::{draw, Map};
use super::plot::lines::{self, Floor, Line, LinePanel, Mark};
use super::plot::region_map::{self, Colours, RegionMap};
use super::plot::style::Dash;
use super::plot::units;
use super::ReportError;
use crate::model::Case;
use crate::scan::response::{stable_over_speeds, worst_over_speeds, PointResponse};
use crate::scan::{Scan, ScanParameter};

/// The axis label of a parameter: its unit, or a categorical axis' legend.
fn axis_label(par: &ScanParameter) -> String {
    match par.categories() {
        Some(legend) => format!("{} ({legend})", par.path),
        None => units::label(&par.path),
    }
}

#[derive(Serialize)]
struct ScanReport<'a> {
    tool: ToolInfo,
    case: &'a Case,
    #[serde(flatten)]
    scan: &'a Scan,
}

/// The best design in words ([`Scan::best_summary`]).
pub fn best_summary(scan: &Scan) -> String {
    scan.best_summary()
}

/// The speed above zero where a design's smallest ζ is smallest (its worst-case speed).
fn worst_speed(scan: &Scan, k: usize) -> Option<f64> {
    scan.wind_speeds
        .iter()
        .zip(&scan.points[k].min_zeta)
        .filter(|(u, _)| **u > 0.0)
        .filter_map(|(u, z)| z.map(|z| (*u, z)))
        .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.total_cmp(&b.0)))
        .map(|(u, _)| u)
}

/// `worst-zeta.svg` of a one-parameter scan: worst-case ζ over U > 0 against the parameter.
fn worst_zeta_plot(scan: &Scan) -> Result<String, String> {
    let par = &scan.parameters[0];
    let points: Vec<(f64, f64)> = scan
        .points
        .iter()
        .filter_map(|p| p.worst_zeta.map(|z| (par.position_of(&p.design[0]), z)))
        .collect();
    let marks = scan
        .best
        .and_then(|k| {
            scan.points[k]
                .worst_zeta
                .map(|z| (par.position_of(&scan.points[k].design[0]), z))
        })
        .map(|at| Mark {
            at,
            label: "best design".into(),
        })
        .into_iter()
        .collect();
    lines::draw(
        &format!("{}: worst-case damping ratio over U > 0", scan.title),
        &axis_label(par),
        &[LinePanel {
            title: "worst-case ζ per design".into(),
            y_label: "worst-case ζ [–]".into(),
            lines: vec![Line {
                label: "worst-case ζ".into(),
                color: super::plot::color(0),
                dash: Dash::Solid,
                points,
            }],
            floor: Some(Floor {
                value: 0.0,
                label: "ζ = 0".into(),
            }),
            marks,
        }],
        1,
    )
}

/// The winches of the scan's responses (`tether<j>`), in order of first appearance.
fn winches(scan: &Scan) -> Vec<String> {
    let mut names: Vec<String> = vec![];
    let all = scan.points.iter().flat_map(|p| p.responses.iter().flatten());
    for w in all.flat_map(|r| r.winch_power.iter().flat_map(|w| &w.winches)) {
        if !names.contains(&w.tether) {
            names.push(w.tether.clone());
        }
    }
    names
}

/// A CSV field: quoted when it holds a comma or a quote.
fn field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The payload rms columns' names and values.
const PAYLOAD_COLUMNS: [&str; 5] = [
    "payload.out_of_plane",
    "payload.in_plane.azimuthal",
    "payload.in_plane.zenithal",
    "payload.in_plane",
    "payload.offset",
];

fn payload_values(r: &PointResponse) -> [Option<f64>; 5] {
    match &r.payload {
        Some(p) => [
            p.out_of_plane,
            p.in_plane_azimuthal,
            p.in_plane_zenithal,
            p.in_plane,
            p.offset,
        ],
        None => [None; 5],
    }
}

fn winch_value(r: &PointResponse, tether: &str) -> Option<f64> {
    r.winch_power.as_ref()?.winches.iter().find(|w| w.tether == tether)?.rms
}

fn sum_value(r: &PointResponse) -> Option<f64> {
    r.winch_power.as_ref()?.sum_of_rms
}

fn cell(v: Option<f64>) -> String {
    v.map(|v| v.to_string()).unwrap_or_default()
}

/// The response columns' header (after `least_damped`).
fn response_header(winches: &[String]) -> String {
    let mut h = String::from(",stable,response");
    for c in PAYLOAD_COLUMNS {
        h.push_str(&format!(",{c} rms [m]"));
    }
    for w in winches {
        h.push_str(&format!(",{w}.winch_power rms [W]"));
    }
    h.push_str(",winch_power sum_of_rms [W],response_reason");
    h
}

fn response_cells(r: &PointResponse, winches: &[String]) -> String {
    let mut t = format!(
        ",{},{}",
        r.stable.map(|s| s.to_string()).unwrap_or_default(),
        r.status.as_str()
    );
    for v in payload_values(r) {
        t.push_str(&format!(",{}", cell(v)));
    }
    for w in winches {
        t.push_str(&format!(",{}", cell(winch_value(r, w))));
    }
    t.push_str(&format!(
        ",{},{}",
        cell(sum_value(r)),
        field(r.reason.as_deref().unwrap_or_default())
    ));
    t
}

/// The worst (largest) in-plane error rms over U > 0 of design `k`.
fn worst_in_plane(scan: &Scan, k: usize) -> Option<f64> {
    worst_over_speeds(scan.points[k].responses.as_deref()?, |r| r.payload.as_ref()?.in_plane)
}

/// The worst (largest) sum of the winches' power rms over U > 0 of design `k`.
fn worst_power(scan: &Scan, k: usize) -> Option<f64> {
    worst_over_speeds(scan.points[k].responses.as_deref()?, sum_value)
}

/// `response-rms.svg` of a one-parameter scan (see the module doc).
fn response_lines(scan: &Scan, winches: &[String]) -> Result<String, ReportError> {
    let par = &scan.parameters[0];
    let x = |k: usize| par.position_of(&scan.points[k].design[0]);
    let series = |value: &dyn Fn(&PointResponse) -> Option<f64>| -> Vec<(f64, f64)> {
        (0..scan.points.len())
            .filter_map(|k| {
                let r = scan.points[k].responses.as_deref()?;
                worst_over_speeds(r, value).map(|v| (x(k), v))
            })
            .collect()
    };
    let payload_lines: Vec<Line> = PAYLOAD_COLUMNS
        .iter()
        .enumerate()
        .map(|(j, name)| Line {
            label: if j == 3 {
                "payload.in_plane (rss)".into()
            } else {
                name.to_string()
            },
            color: super::plot::color(j),
            dash: Dash::Solid,
            points: series(&|r| payload_values(r)[j]),
        })
        .collect();
    let mut power_lines: Vec<Line> = winches
        .iter()
        .enumerate()
        .map(|(j, w)| Line {
            label: format!("{w}.winch_power"),
            color: super::plot::color(j),
            dash: Dash::Solid,
            points: series(&|r| winch_value(r, w)),
        })
        .collect();
    power_lines.push(Line {
        label: "sum of the winches' rms".into(),
        color: super::plot::color(winches.len()),
        dash: Dash::Dashed,
        points: series(&sum_value),
    });
    let flagged: Vec<(f64, bool)> = (0..scan.points.len())
        .map(|k| {
            let stable = scan.points[k].responses.as_deref().and_then(stable_over_speeds);
            (x(k), stable != Some(true))
        })
        .collect();
    let bands = flag_bands(&flagged, "unstable at a speed (no stationary response), or no trim");
    lines::draw_with_bands(
        "gust response rms per design (worst over U > 0)",
        &axis_label(par),
        &[
            LinePanel {
                title: "payload focal-plane error rms".into(),
                y_label: "rms [m]".into(),
                lines: payload_lines,
                floor: None,
                marks: vec![],
            },
            LinePanel {
                title: "winch power rms".into(),
                y_label: "rms [W]".into(),
                lines: power_lines,
                floor: None,
                marks: vec![],
            },
        ],
        1,
        bands.as_ref(),
    )
    .map_err(|message| ReportError::Plot {
        plot: "response-rms.svg".into(),
        message,
    })
}

/// One map of [`response_maps`].
struct MapSpec {
    file: &'static str,
    /// The plot's title.
    what: &'static str,
    colour_label: &'static str,
    colours: Colours,
    cells: Vec<Vec<Option<f64>>>,
    caption: String,
}

/// The maps of a two-parameter scan with the response: (file, svg, caption).
fn response_maps(scan: &Scan) -> Result<Vec<(String, String, String)>, ReportError> {
    let positions: Vec<Vec<f64>> = scan.parameters.iter().map(ScanParameter::positions).collect();
    let (xs, ys) = (&positions[0], &positions[1]);
    let at = |j: usize, k: usize| scan.parameters[j].position_of(&scan.points[k].design[j]);
    let grid = |f: &dyn Fn(usize) -> Option<f64>| -> Vec<Vec<Option<f64>>> {
        (0..xs.len())
            .map(|i| (0..ys.len()).map(|j| f(i * ys.len() + j)).collect())
            .collect()
    };
    let stable: Vec<Vec<Option<bool>>> = (0..xs.len())
        .map(|i| {
            (0..ys.len())
                .map(|j| {
                    scan.points[i * ys.len() + j]
                        .responses
                        .as_deref()
                        .and_then(stable_over_speeds)
                })
                .collect()
        })
        .collect();
    let best = scan.best.map(|k| (at(0, k), at(1, k)));
    let grid_words = format!(
        "per design ({} × {})",
        axis_label(&scan.parameters[0]),
        axis_label(&scan.parameters[1])
    );
    let maps = [
        MapSpec {
            file: "stable-region.svg",
            what: "worst-case damping ratio over U > 0 and the stable region",
            colour_label: "worst-case ζ over U > 0 [–]",
            colours: Colours::Zeta,
            cells: grid(&|k| scan.points[k].worst_zeta),
            caption: format!("Worst-case damping ratio ζ [–] over U > 0 {grid_words}, the designs unstable at a speed above zero hatched and the boundary of the stable region (every speed stable) in black; ×: the best design; grey: a speed without a trim. The hatching is the analysis' verdict over every mode, the colour the smallest ζ over the resolved modes only: a hatched cell can be blue when the unstable mode is not resolved (see report.json's instability ranges)."),
        },
        MapSpec {
            file: "payload-rms.svg",
            what: "payload in-plane error rms (worst over U > 0)",
            colour_label: "in-plane error rms [m]",
            colours: Colours::Magnitude,
            cells: grid(&|k| worst_in_plane(scan, k)),
            caption: format!("The payload's in-plane focal-plane error rms sqrt(σ_az² + σ_ze²) [m], the largest over U > 0, {grid_words}; an unstable design has no stationary response (hatched, no value); black: the stable region's boundary."),
        },
        MapSpec {
            file: "defocus-rms.svg",
            what: "payload out-of-plane error rms (worst over U > 0)",
            colour_label: "out-of-plane error rms [m]",
            colours: Colours::Magnitude,
            cells: grid(&|k| worst_over_speeds(scan.points[k].responses.as_deref()?, |r| r.payload.as_ref()?.out_of_plane)),
            caption: format!("The payload's out-of-plane (defocus) error rms [m], the largest over U > 0, {grid_words}; hatched: unstable (no stationary response); black: the stable region's boundary."),
        },
        MapSpec {
            file: "winch-power-rms.svg",
            what: "winch power rms, sum over the winches (worst over U > 0)",
            colour_label: "Σ_j rms(P_j) [W]",
            colours: Colours::Magnitude,
            cells: grid(&|k| worst_power(scan, k)),
            caption: format!("The sum of the winches' power rms Σ_j rms(T̄_j L̇_j) [W] (an upper bound on the rms of the total power), the largest over U > 0, {grid_words}; hatched: unstable (no stationary response); black: the stable region's boundary."),
        },
    ];
    maps.into_iter()
        .map(|m| {
            let MapSpec {
                file,
                what,
                colour_label,
                colours,
                cells,
                caption,
            } = m;
            let svg = region_map::draw(&RegionMap {
                title: what.to_string(),
                x_label: axis_label(&scan.parameters[0]),
                y_label: axis_label(&scan.parameters[1]),
                colour_label: colour_label.to_string(),
                xs,
                ys,
                cells,
                stable: stable.clone(),
                colours,
                best,
            })
            .map_err(|message| ReportError::Plot {
                plot: file.into(),
                message,
            })?;
            Ok((file.to_string(), svg, caption))
        })
        .collect()
}

pub fn scan_files(case: &Case, scan: &Scan) -> Result<Files, ReportError> {
    let with_response = scan.points.iter().any(|p| p.responses.is_some());
    let winches = winches(scan);
    let mut csv = String::new();
    for p in &scan.parameters {
        csv.push_str(&p.path);
        csv.push(',');
    }
    csv.push_str("wind_speed [m/s],min_zeta [-],least_damped");
    if with_response {
        csv.push_str(&response_header(&winches));
    }
    csv.push('\n');
    for point in &scan.points {
        for (k, u) in scan.wind_speeds.iter().enumerate() {
            for v in &point.design {
                csv.push_str(&format!("{v},"));
            }
            csv.push_str(&format!(
                "{u},{},{}",
                point.min_zeta[k].map(|z| z.to_string()).unwrap_or_default(),
                point.least_damped[k].clone().unwrap_or_default()
            ));
            if with_response {
                match point.responses.as_ref().and_then(|r| r.get(k)) {
                    Some(r) => csv.push_str(&response_cells(r, &winches)),
                    None => csv.push_str(&",".repeat(4 + PAYLOAD_COLUMNS.len() + winches.len())),
                }
            }
            csv.push('\n');
        }
    }
    let positions: Vec<Vec<f64>> = scan.parameters.iter().map(ScanParameter::positions).collect();
    let at = |j: usize, k: usize| scan.parameters[j].position_of(&scan.points[k].design[j]);
    let map = if scan.parameters.len() == 1 {
        let xs = &positions[0];
        let par = &scan.parameters[0];
        Map {
            title: format!("{}: smallest damping ratio", scan.title),
            x_label: axis_label(par),
            y_label: "wind speed U [m/s]".into(),
            colour_label: "smallest ζ [–]".into(),
            xs,
            ys: &scan.wind_speeds,
            cells: scan.points.iter().map(|p| p.min_zeta.clone()).collect(),
            boundary: scan
                .points
                .iter()
                .flat_map(|p| {
                    let x = par.position_of(&p.design[0]);
                    p.instability_ranges.iter().map(move |r| (x, r.from, r.to))
                })
                .collect(),
            best: scan.best.and_then(|k| worst_speed(scan, k).map(|u| (at(0, k), u))),
        }
    } else {
        let (xs, ys) = (&positions[0], &positions[1]);
        Map {
            title: format!("{}: worst-case damping ratio over U > 0", scan.title),
            x_label: axis_label(&scan.parameters[0]),
            y_label: axis_label(&scan.parameters[1]),
            colour_label: "worst-case ζ over U > 0 [–]".into(),
            xs,
            ys,
            cells: (0..xs.len())
                .map(|i| {
                    (0..ys.len())
                        .map(|j| scan.points[i * ys.len() + j].worst_zeta)
                        .collect()
                })
                .collect(),
            boundary: vec![],
            best: scan.best.map(|k| (at(0, k), at(1, k))),
        }
    };
    let svg = draw(&map).map_err(|message| ReportError::Plot {
        plot: "stability-map.svg".into(),
        message,
    })?;
    let report = ScanReport {
        tool: ToolInfo::current(),
        case,
        scan,
    };
    let mut page = Page::new(&format!("aerostab scan — {}", scan.title));
    page.h1(&format!("Design scan: {}", scan.title));
    page.raw(&format!("<p><b>{}</b></p>", esc(&best_summary(scan))));
    page.raw("<p class=\"note\">data: <a href=\"report.json\">report.json</a>, <a href=\"scan.csv\">scan.csv</a></p>");
    let one = scan.parameters.len() == 1;
    let map_caption = if one {
        format!("Smallest damping ratio ζ [–] over the resolved modes, per design ({}) and wind speed U [m/s]; the colour scale is clipped at the 5th and 95th percentiles of the cells (cells beyond marked ≤/≥); black segments: each design's instability ranges (bisected; a segment reaching the top edge is open-ended, unstable to the end of the sweep); ×: the best design, at the speed of its worst ζ; grey: no trim.", axis_label(&scan.parameters[0]))
    } else {
        format!("Worst-case damping ratio ζ [–] over U > 0 per design ({} × {}); the colour scale is clipped at the 5th and 95th percentiles (cells beyond marked ≤/≥); ×: the best design; grey: a speed without a trim.", axis_label(&scan.parameters[0]), axis_label(&scan.parameters[1]))
    };
    page.svg("stability-map.svg", &svg, &map_caption);
    let worst = if one {
        let w = worst_zeta_plot(scan).map_err(|message| ReportError::Plot {
            plot: "worst-zeta.svg".into(),
            message,
        })?;
        page.svg(
            "worst-zeta.svg",
            &w,
            &format!("Worst-case damping ratio ζ [–] over U > 0 against {}; ζ < 0 (unstable) shaded; ×: the best design (largest worst-case ζ).", axis_label(&scan.parameters[0])),
        );
        Some(w)
    } else {
        None
    };
    let mut response_figures: Vec<(String, String)> = vec![];
    if with_response {
        page.h2("Gust response");
        page.p("Per design, the largest rms over the wind speeds above zero of the payload's focal-plane errors and of the winch powers (the case's turbulence section; expected maxima not computed). A design with an unstable mode at a speed has no stationary response there, and no value. The winch power is the sum of the three winches' rms (an upper bound on the rms of the total power).");
        let figures = if one {
            vec![(
                "response-rms.svg".to_string(),
                response_lines(scan, &winches)?,
                format!("The payload's focal-plane error rms [m] (out of plane, the in-plane components and their root-sum-square, the 3-D offset) and each winch's power rms with their sum [W], the largest over U > 0, against {}; the designs unstable at a speed (no stationary response) or without a trim shaded, the lines broken across them.", axis_label(&scan.parameters[0])),
            )]
        } else {
            response_maps(scan)?
        };
        for (file, svg, caption) in figures {
            page.svg(&file, &svg, &caption);
            response_figures.push((file, svg));
        }
    }
    let mut header: Vec<String> = scan.parameters.iter().map(|p| p.path.clone()).collect();
    header.extend(["worst ζ (U > 0)".into(), "unstable ranges".into(), "no trim at".into()]);
    if with_response {
        header.extend([
            "in-plane error rms, worst [m]".into(),
            "winch power Σ rms, worst [W]".into(),
        ]);
    }
    let rows: Vec<Vec<String>> = scan
        .points
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let mut r: Vec<String> = p.design.iter().map(|v| format!("{v}")).collect();
            r.push(num(p.worst_zeta, 4));
            r.push(
                p.instability_ranges
                    .iter()
                    .map(|x| format!("{} {} {}", x.block.as_str(), x.mode, x.describe()))
                    .collect::<Vec<_>>()
                    .join("; "),
            );
            r.push(
                p.failures
                    .iter()
                    .map(|f| format!("{}", f.0))
                    .collect::<Vec<_>>()
                    .join(", "),
            );
            if with_response {
                r.push(num(worst_in_plane(scan, k), 5));
                r.push(num(worst_power(scan, k), 3));
            }
            r
        })
        .collect();
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    page.table(&header, &rows);
    let mut files: Files = vec![
        (
            "report.json".into(),
            serde_json::to_string_pretty(&report).expect("serializes").into_bytes(),
        ),
        ("scan.csv".into(), csv.into_bytes()),
        ("stability-map.svg".into(), svg.into_bytes()),
    ];
    if let Some(w) = worst {
        files.push(("worst-zeta.svg".into(), w.into_bytes()));
    }
    for (file, svg) in response_figures {
        files.push((file, svg.into_bytes()));
    }
    files.push(("index.html".into(), page.finish().into_bytes()));
    Ok(files)
}
