//! The trim against wind speed U [m/s], from a sweep report's analysed points, in panels
//! ([`super::lines`]): pitch θ [deg] (positive nose-down); blow-down [deg], the angle of
//! the tether's attachment point from the vertical above the anchor, atan2(√(x² + y²), z)
//! (the report's `blow_down_deg`, the one the `blow_down` warning tests; zero at zero wind);
//! the c.m. downwind position x and height z [m] in two panels (inertial, anchor at the
//! origin); the top element's tension [N];
//! and the safety factor (the report's: break strength / largest element tension [-]) with
//! the line SF = 1 and the region below it shaded.

use super::lines::{self, Floor, Line, LinePanel};
use super::style::Dash;
use super::{color, PlotResult};
use crate::report::sweep_json::SweepReport;

/// A curve in the k-th colour, solid and dashed by turns.
pub(super) fn line(label: &str, k: usize, points: Vec<(f64, f64)>) -> Line {
    Line {
        label: label.into(),
        color: color(k),
        dash: [Dash::Solid, Dash::Dashed][k % 2],
        points,
    }
}

pub fn draw(report: &SweepReport) -> PlotResult {
    let trims: Vec<(f64, &crate::report::sweep_json::TrimRecord)> = report
        .points
        .iter()
        .filter_map(|p| p.trim.as_ref().map(|t| (p.wind_speed, t)))
        .collect();
    let series = |f: &dyn Fn(&crate::report::sweep_json::TrimRecord) -> f64| -> Vec<(f64, f64)> {
        trims.iter().map(|(u, t)| (*u, f(t))).collect()
    };
    let panel = |title: &str, y: &str, lines: Vec<Line>, floor: Option<Floor>| LinePanel {
        title: title.into(),
        y_label: y.into(),
        lines,
        floor,
        marks: vec![],
    };
    let panels = vec![
        panel(
            "pitch",
            "pitch θ [deg] (+ nose-down)",
            vec![line("θ", 0, series(&|t| t.pitch_deg))],
            None,
        ),
        panel(
            "blow-down from the vertical",
            "blow-down [deg]",
            vec![line("attachment point from vertical", 1, series(&|t| t.blow_down_deg))],
            None,
        ),
        panel(
            "aerostat c.m. downwind position",
            "x [m] (wind toward −x)",
            vec![line("c.m. x", 2, series(&|t| t.aerostat_position[0]))],
            None,
        ),
        panel(
            "aerostat c.m. height",
            "z [m]",
            vec![line("c.m. z", 3, series(&|t| t.aerostat_position[2]))],
            None,
        ),
        panel(
            "top tension",
            "top tension [N]",
            vec![line("top element", 4, series(&|t| t.top_tension))],
            None,
        ),
        panel(
            "safety factor",
            "break strength / largest tension [-]",
            vec![line("safety factor", 5, series(&|t| t.safety_factor))],
            Some(Floor {
                value: 1.0,
                label: "SF = 1 (break)".into(),
            }),
        ),
    ];
    lines::draw(
        &format!("{}: trim against wind speed", report.title),
        "wind speed U [m/s]",
        &panels,
        3,
    )
}
