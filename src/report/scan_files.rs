//! The files of a design scan: `report.json` (the [`Scan`] record with the case and tool),
//! `scan.csv` (one row per design point and wind speed: the parameters in the case file's
//! units, `wind_speed [m/s]`, `min_zeta [-]` (the smallest ζ over the resolved, non-neutral
//! modes at that speed) and `least_damped` (`block mode`)), `stability-map.svg` and
//! `index.html`.
//!
//! One parameter: the map is parameter × wind speed, coloured by the smallest ζ, with each
//! design's instability ranges drawn as black segments. Two parameters: parameter ×
//! parameter coloured by the worst-case ζ over the wind range.

use serde::Serialize;

use super::folder::Files;
use super::html::{esc, num, Page};
use super::json::ToolInfo;
use super::plot::heatmap::{draw, Map};
use super::ReportError;
use crate::model::Case;
use crate::scan::Scan;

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
    let map = if scan.parameters.len() == 1 {
        let xs = &scan.parameters[0].values;
        Map {
            title: format!("{}: smallest damping ratio", scan.title),
            x_label: scan.parameters[0].path.clone(),
            y_label: "wind speed U [m/s]".into(),
            xs,
            ys: &scan.wind_speeds,
            cells: scan.points.iter().map(|p| p.min_zeta.clone()).collect(),
            boundary: scan
                .points
                .iter()
                .flat_map(|p| p.instability_ranges.iter().map(move |r| (p.design[0], r.from, r.to)))
                .collect(),
            best: None,
        }
    } else {
        let (xs, ys) = (&scan.parameters[0].values, &scan.parameters[1].values);
        Map {
            title: format!("{}: worst ζ over U > 0", scan.title),
            x_label: scan.parameters[0].path.clone(),
            y_label: scan.parameters[1].path.clone(),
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
            best: scan.best.map(|k| (scan.points[k].design[0], scan.points[k].design[1])),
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
    page.image("stability-map.svg", "stability map");
    let mut header: Vec<String> = scan.parameters.iter().map(|p| p.path.clone()).collect();
    header.extend([
        "worst ζ (U > 0)".into(),
        "unstable ranges [m/s]".into(),
        "no trim at".into(),
    ]);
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
    Ok(vec![
        (
            "report.json".into(),
            serde_json::to_string_pretty(&report).expect("serializes").into_bytes(),
        ),
        ("scan.csv".into(), csv.into_bytes()),
        ("stability-map.svg".into(), svg.into_bytes()),
        ("index.html".into(), page.finish().into_bytes()),
    ])
}
