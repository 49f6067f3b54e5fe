//! `sweep --response`: the gust response against wind speed, three files beside the sweep's:
//!
//! - `response.json`: `[{ "wind_speed", "response": {…as in the response report's
//!   "response"…} | null, "reason"? }]`, one entry per speed (an unstable speed carries its
//!   `not_stationary` status, a failed one its reason);
//! - `response.csv`: `wind_speed,name,unit,mean,rms,expected_max,expected_max_method,status`
//!   (one row per speed and output; a speed without statistics one row with its status);
//! - `rms.svg`: the rms of the main outputs against wind speed, one panel per unit; a speed
//!   without a response (a mode not damped, or no analysis) is shaded and breaks every line
//!   (the pieces on either side are drawn apart, never bridged). The sweep's `index.html`
//!   shows it ([`rms_figure`], [`super::sweep_files::SweepFigure`]).

use super::folder::Files;
use super::plot::color;
use super::plot::lines::{draw_with_bands, Bands, Line, LinePanel};
use super::plot::style::Dash;
use super::sweep_files::SweepFigure;
use super::ReportError;
use crate::format::fmt_num;
use crate::response::Status;
use crate::sweep::responses::SweepResponse;

fn status_word(s: &Status) -> &'static str {
    match s {
        Status::Stationary => "stationary",
        Status::NotStationary { .. } => "not_stationary",
        Status::NoTurbulence { .. } => "no_turbulence",
    }
}

/// The CSV table.
pub fn response_sweep_csv(responses: &[SweepResponse]) -> String {
    let mut t = String::from("wind_speed,name,unit,mean,rms,expected_max,expected_max_method,status\n");
    for s in responses {
        let u = fmt_num(s.wind_speed);
        match &s.response {
            Some(r) if !r.outputs.is_empty() => {
                for o in &r.outputs {
                    t.push_str(&format!(
                        "{u},{},{},{},{},{},{},{}\n",
                        o.name,
                        o.unit,
                        fmt_num(o.mean),
                        fmt_num(o.rms),
                        o.expected_max.map(fmt_num).unwrap_or_default(),
                        o.expected_max_method.unwrap_or(""),
                        status_word(&r.status)
                    ));
                }
            }
            Some(r) => t.push_str(&format!("{u},,,,,,,{}\n", status_word(&r.status))),
            None => t.push_str(&format!("{u},,,,,,,no_response\n")),
        }
    }
    t
}

/// The outputs drawn, by unit: positions, angles, tensions.
const PANELS: [(&str, &str); 3] = [
    ("m", "displacement rms [m]"),
    ("deg", "attitude rms [deg]"),
    ("N", "tension rms [N]"),
];

/// Whether a speed has no response: a mode not damped, or no analysis (a speed without
/// turbulence, U = 0, has none to show but exists).
fn missing(s: &SweepResponse) -> bool {
    match &s.response {
        None => true,
        Some(r) => matches!(r.status, Status::NotStationary { .. }),
    }
}

/// The bands of the speeds without a response: from halfway to the previous speed to
/// halfway to the next (the sweep's first and last speeds end a band), adjacent ones merged.
pub fn missing_bands(responses: &[SweepResponse]) -> Option<Bands> {
    let mut speeds: Vec<(f64, bool, bool)> = responses
        .iter()
        .map(|s| (s.wind_speed, missing(s), s.response.is_none()))
        .collect();
    speeds.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut ranges: Vec<(f64, f64)> = vec![];
    for (k, &(u, gone, _)) in speeds.iter().enumerate() {
        if !gone {
            continue;
        }
        let from = if k > 0 { 0.5 * (speeds[k - 1].0 + u) } else { u };
        let to = speeds.get(k + 1).map_or(u, |next| 0.5 * (u + next.0));
        match ranges.last_mut() {
            Some(last) if last.1 >= from => last.1 = to,
            _ => ranges.push((from, to)),
        }
    }
    if ranges.is_empty() {
        return None;
    }
    let unstable = speeds.iter().any(|s| s.1 && !s.2);
    let failed = speeds.iter().any(|s| s.2);
    let label = match (unstable, failed) {
        (true, true) => "no response: unstable, or no trim",
        (true, false) => "no response: a mode not damped",
        _ => "no response: no trim",
    };
    Some(Bands {
        ranges,
        label: label.into(),
    })
}

/// The rms plot.
pub fn rms_plot(title: &str, responses: &[SweepResponse]) -> Result<String, ReportError> {
    let mut names: Vec<(String, &'static str)> = vec![];
    for r in responses.iter().filter_map(|s| s.response.as_ref()) {
        for o in &r.outputs {
            let shown = matches!(o.unit, "m" | "deg" | "N") && !o.name.contains(".fin");
            if shown && !names.iter().any(|(n, _)| *n == o.name) {
                names.push((o.name.clone(), o.unit));
            }
        }
    }
    let panels: Vec<LinePanel> = PANELS
        .iter()
        .filter_map(|(unit, label)| {
            let lines: Vec<Line> = names
                .iter()
                .filter(|(_, u)| u == unit)
                .enumerate()
                .map(|(k, (name, _))| Line {
                    label: name.clone(),
                    color: color(k),
                    dash: if k < 10 { Dash::Solid } else { Dash::Dashed },
                    points: responses
                        .iter()
                        .filter_map(|s| {
                            let r = s.response.as_ref()?;
                            let o = r.outputs.iter().find(|o| &o.name == name)?;
                            Some((s.wind_speed, o.rms))
                        })
                        .collect(),
                })
                .collect();
            (!lines.is_empty()).then(|| LinePanel {
                title: label.to_string(),
                y_label: label.to_string(),
                lines,
                floor: None,
                marks: vec![],
            })
        })
        .collect();
    if panels.is_empty() {
        return Ok(String::new());
    }
    let bands = missing_bands(responses);
    draw_with_bands(title, "wind speed U [m/s]", &panels, 1, bands.as_ref()).map_err(|message| ReportError::Plot {
        plot: RMS_FILE.into(),
        message,
    })
}

/// The rms plot's file.
pub const RMS_FILE: &str = "rms.svg";

/// The rms plot as a figure of the sweep's page (None when no speed has statistics).
pub fn rms_figure(title: &str, responses: &[SweepResponse]) -> Result<Option<SweepFigure>, ReportError> {
    let svg = rms_plot(&format!("{title}: gust response rms against wind speed"), responses)?;
    Ok((!svg.is_empty()).then(|| SweepFigure {
        section: "Gust response against wind speed",
        file: RMS_FILE.into(),
        svg,
        caption: "Standard deviation (rms about the trim) of the main outputs in turbulence against wind speed U [m/s] (sweep --response: the case's turbulence section, expected maxima by Rice's formula only; response.json, response.csv): positions [m], attitudes [deg], tensions [N]. A speed without a stationary response (a mode not damped) or without an analysis is shaded and breaks the lines.".into(),
    }))
}

/// The data files, `response.json` and `response.csv` (the plot is the page's figure,
/// [`rms_figure`], which the sweep's folder writes as `rms.svg`).
pub fn response_sweep_files(responses: &[SweepResponse]) -> Files {
    vec![
        (
            "response.json".into(),
            serde_json::to_string_pretty(responses)
                .expect("serializes")
                .into_bytes(),
        ),
        ("response.csv".into(), response_sweep_csv(responses).into_bytes()),
    ]
}
