//! `sweep --response`: the gust response against wind speed, three files beside the sweep's:
//!
//! - `response.json`: `[{ "wind_speed", "response": {…as in the response report's
//!   "response"…} | null, "reason"? }]`, one entry per speed (an unstable speed carries its
//!   `not_stationary` status, a failed one its reason);
//! - `response.csv`: `wind_speed,name,unit,mean,rms,expected_max,expected_max_method,status`
//!   (one row per speed and output; a speed without statistics one row with its status);
//! - `rms.svg`: the rms of the main outputs against wind speed, one panel per unit.

use super::folder::Files;
use super::plot::color;
use super::plot::lines::{draw, Line, LinePanel};
use super::plot::style::Dash;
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
    draw(title, "wind speed U [m/s]", &panels, 1).map_err(|message| ReportError::Plot {
        plot: "rms.svg".into(),
        message,
    })
}

/// The three files.
pub fn response_sweep_files(title: &str, responses: &[SweepResponse]) -> Result<Files, ReportError> {
    let mut files: Files = vec![
        (
            "response.json".into(),
            serde_json::to_string_pretty(responses)
                .expect("serializes")
                .into_bytes(),
        ),
        ("response.csv".into(), response_sweep_csv(responses).into_bytes()),
    ];
    let svg = rms_plot(&format!("{title}: gust response rms against wind speed"), responses)?;
    if !svg.is_empty() {
        files.push(("rms.svg".into(), svg.into_bytes()));
    }
    Ok(files)
}
