//! The trim against wind speed U [m/s], from a sweep report's analysed points, in panels
//! ([`super::lines`]): pitch θ [deg] (positive nose-down); blow-down [deg], the angle of
//! the aerostat's c.m. from the vertical above the anchor, atan2(√(x² + y²), z); the c.m.
//! position x and z [m] (inertial, anchor at the origin); the top element's tension [N];
//! and the safety factor (the report's: break strength / largest element tension [-]) with
//! the line SF = 1 and the region below it shaded.

use super::lines::{self, Floor, Line, LinePanel};
use super::style::Dash;
use super::{color, PlotResult};
use crate::report::sweep_json::SweepReport;

/// The blow-down angle of a c.m. position [deg].
pub fn blow_down_deg(p: [f64; 3]) -> f64 {
    p[0].hypot(p[1]).atan2(p[2]).to_degrees()
}

fn line(label: &str, k: usize, points: Vec<(f64, f64)>) -> Line {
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
            vec![line(
                "c.m. from vertical",
                1,
                series(&|t| blow_down_deg(t.aerostat_position)),
            )],
            None,
        ),
        panel(
            "aerostat c.m. position",
            "position [m]",
            vec![
                line("x", 2, series(&|t| t.aerostat_position[0])),
                line("z (height)", 3, series(&|t| t.aerostat_position[2])),
            ],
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
        &format!("{}: trim against wind speed", report.case.name),
        "wind speed U [m/s]",
        &panels,
        3,
    )
}

#[cfg(test)]
mod tests {
    use super::blow_down_deg;

    #[test]
    fn blow_down_is_measured_from_the_vertical() {
        assert!(blow_down_deg([0.0, 0.0, 300.0]).abs() < 1e-12);
        assert!((blow_down_deg([-100.0, 0.0, 100.0]) - 45.0).abs() < 1e-12);
    }
}
