//! A network sweep's payload and line quantities against wind speed U [m/s], from the
//! report record's analysed points ([`super::lines`] panels):
//!
//! - [`focal_error`]: P's mean-wind offset from the focal point (NETWORK.md section 12.1):
//!   in the focal plane e_in = ‖(I − n̂n̂ᵀ)e‖, out of it e_out = n̂ᵀe (defocus, + away from
//!   the reflector) and ‖e‖ [m], one panel; their in-plane components on ê_az, ê_ze (û, v̂
//!   at the zenith) in a second.
//! - [`line_tensions`]: every line's top and bottom tension [N] (bottom = the winch for a
//!   ground tether, P for the leash) and safety factor (break strength / largest tension
//!   [-], SF = 1 dashed and the region below it shaded), one curve per line.

use super::lines::{self, Floor, Line, LinePanel};
use super::shapes::NetworkShape;
use super::style::Dash;
use super::trim_plot::line;
use super::PlotResult;
use crate::report::sweep_json::{LineRecord, SweepReport};

fn panel(title: &str, y: &str, lines: Vec<Line>, floor: Option<Floor>) -> LinePanel {
    LinePanel {
        title: title.into(),
        y_label: y.into(),
        lines,
        floor,
        marks: vec![],
    }
}

/// The payload's focal-plane errors against U.
pub fn focal_error(report: &SweepReport) -> PlotResult {
    let offsets: Vec<(f64, &crate::analysis::payload::FocalError)> = report
        .points
        .iter()
        .filter_map(|p| p.payload.as_ref().map(|q| (p.wind_speed, &q.offset)))
        .collect();
    let series = |f: fn(&crate::analysis::payload::FocalError) -> f64| -> Vec<(f64, f64)> {
        offsets.iter().map(|(u, e)| (*u, f(e))).collect()
    };
    let panels = vec![
        panel(
            "focal-plane errors",
            "error [m]",
            vec![
                line("e_in (in the focal plane)", 0, series(|e| e.in_plane)),
                line("e_out (out of plane, + away)", 1, series(|e| e.out_of_plane)),
                line("‖e‖ (3-D)", 2, series(|e| e.norm)),
            ],
            None,
        ),
        panel(
            "in-plane components",
            "component [m]",
            vec![
                line("on ê_ze (û at the zenith)", 3, series(|e| e.zenithal)),
                line("on ê_az (v̂ at the zenith)", 4, series(|e| e.azimuthal)),
            ],
            None,
        ),
    ];
    lines::draw(
        &format!(
            "{}: payload offset from the focal point against wind speed",
            report.title
        ),
        "wind speed U [m/s]",
        &panels,
        2,
    )
}

/// Every line's tensions and safety factor against U.
pub fn line_tensions(report: &SweepReport) -> PlotResult {
    let analysed: Vec<(f64, &[LineRecord])> = report
        .points
        .iter()
        .filter_map(|p| p.lines.as_deref().map(|l| (p.wind_speed, l)))
        .collect();
    let names: Vec<&str> = analysed
        .first()
        .map(|(_, l)| l.iter().map(|l| l.name.as_str()).collect())
        .unwrap_or_default();
    let per_line = |f: fn(&LineRecord) -> f64| -> Vec<Line> {
        names
            .iter()
            .enumerate()
            .map(|(k, name)| {
                let points = analysed
                    .iter()
                    .filter_map(|(u, lines)| lines.iter().find(|l| l.name == *name).map(|l| (*u, f(l))))
                    .collect();
                line(name, k, points)
            })
            .collect()
    };
    let panels = vec![
        panel(
            "top tension",
            "top-element tension [N]",
            per_line(|l| l.top_tension),
            None,
        ),
        panel(
            "bottom tension (winch; P for the leash)",
            "bottom-element tension [N]",
            per_line(|l| l.bottom_tension),
            None,
        ),
        panel(
            "safety factor",
            "break strength / largest tension [-]",
            per_line(|l| l.safety_factor),
            Some(Floor {
                value: 1.0,
                label: "SF = 1 (break)".into(),
            }),
        ),
    ];
    lines::draw(
        &format!("{}: line tensions against wind speed", report.title),
        "wind speed U [m/s]",
        &panels,
        3,
    )
}

/// The network's trim shape at a few wind speeds projected on two planes ([`NetworkShape`],
/// inertial [m], z up): the wind plane x–z (side view) and the plan view x–y (from above).
/// One curve per line and speed, coloured by speed (blue lowest to red highest, as the
/// tether shapes) and dashed by line; × marks every body's c.m. (P and the aerostat) at
/// each speed and, in the plan view, the winches (the ground tethers' bottom ends); a third
/// panel zooms on P: the leash and the ground tethers' top two elements in x–z, where the
/// wind's deflection shows. The two axes of a panel are not to the same scale.
pub fn network_shape(title: &str, shapes: &[NetworkShape]) -> PlotResult {
    use super::lines::Mark;
    const DASHES: [Dash; 3] = [Dash::Solid, Dash::Dashed, Dash::Dotted];
    const NEAR: usize = 3;
    // `near`: only the top NEAR points of the ground tethers (the zoom around P and the leash).
    let project = |axes: (usize, usize), near: bool| -> (Vec<Line>, Vec<Mark>) {
        let mut curves = vec![];
        let mut marks = vec![];
        for (k, s) in shapes.iter().enumerate() {
            let (colour, _) = super::tether_shape::style(k, shapes.len());
            for (j, (name, points)) in s.lines.iter().enumerate() {
                let skip = if near && name != "leash" {
                    points.len().saturating_sub(NEAR)
                } else {
                    0
                };
                curves.push(Line {
                    label: format!("{name}, U = {} m/s", s.wind_speed),
                    color: colour,
                    dash: DASHES[j % DASHES.len()],
                    points: points[skip..].iter().map(|p| (p[axes.0], p[axes.1])).collect(),
                });
            }
            for (name, c) in &s.bodies {
                marks.push(Mark {
                    at: (c[axes.0], c[axes.1]),
                    label: format!("{name} {}", s.wind_speed),
                });
            }
        }
        if axes.1 == 1 && !near {
            if let Some(s) = shapes.first() {
                for (name, points) in s.lines.iter().filter(|(n, _)| n.starts_with("tether")) {
                    if let Some(w) = points.first() {
                        marks.push(Mark {
                            at: (w[0], w[1]),
                            label: format!("winch {}", name.trim_start_matches("tether")),
                        });
                    }
                }
            }
        }
        (curves, marks)
    };
    let panel_of = |title: &str, y: &str, axes, near| {
        let (lines, marks) = project(axes, near);
        LinePanel {
            title: title.into(),
            y_label: y.into(),
            lines,
            floor: None,
            marks,
        }
    };
    let panels = vec![
        panel_of("wind plane (side view, x–z)", "z [m]", (0, 2), false),
        panel_of("plan view (from above, x–y)", "y [m]", (0, 1), false),
        panel_of("near the payload (side view, x–z)", "z [m]", (0, 2), true),
    ];
    lines::draw(title, "x [m] (wind toward +x at θ_w = 0)", &panels, 1)
}
