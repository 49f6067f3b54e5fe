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

use serde::Serialize;

use super::folder::Files;
use super::html::{esc, num, Page};
use super::json::ToolInfo;
use super::plot::heatmap::{draw, Map};
use super::plot::lines::{self, Floor, Line, LinePanel, Mark};
use super::plot::style::Dash;
use super::plot::units;
use super::ReportError;
use crate::model::Case;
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

pub fn scan_files(case: &Case, scan: &Scan) -> Result<Files, ReportError> {
    let mut csv = String::new();
    for p in &scan.parameters {
        csv.push_str(&p.path);
        csv.push(',');
    }
    csv.push_str("wind_speed [m/s],min_zeta [-],least_damped\n");
    for point in &scan.points {
        for (k, u) in scan.wind_speeds.iter().enumerate() {
            for v in &point.design {
                csv.push_str(&format!("{v},"));
            }
            csv.push_str(&format!(
                "{u},{},{}\n",
                point.min_zeta[k].map(|z| z.to_string()).unwrap_or_default(),
                point.least_damped[k].clone().unwrap_or_default()
            ));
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
    let mut header: Vec<String> = scan.parameters.iter().map(|p| p.path.clone()).collect();
    header.extend(["worst ζ (U > 0)".into(), "unstable ranges".into(), "no trim at".into()]);
    let rows: Vec<Vec<String>> = scan
        .points
        .iter()
        .map(|p| {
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
    files.push(("index.html".into(), page.finish().into_bytes()));
    Ok(files)
}
