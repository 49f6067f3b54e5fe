//! Time responses: one panel per variable, two per row (the single tether's six: the
//! aerostat's x, y, z, φ, θ, ψ deviations from the trim; a network's bodies and tensions),
//! the linear response solid and the nonlinear one dashed — the thesis' Figure 3.1. Tick
//! labels carry the precision the axis range needs (see [`super::ticks`]); one legend sits
//! in a strip below the title, off every panel.

use plotters::prelude::*;

use super::style::Dash;
use super::{color, err, legend, ticks, PlotResult, DATA_AREA_FILL};

/// One panel's curves: (label, unit, linear, nonlinear) over `times`.
pub struct ResponsePanel<'a> {
    pub label: &'a str,
    pub unit: &'a str,
    pub linear: Vec<f64>,
    pub nonlinear: Vec<f64>,
}

pub fn draw(title: &str, times: &[f64], panels: &[ResponsePanel]) -> PlotResult {
    let mut svg = String::new();
    {
        // Three rows of two in 1000 px (the single tether's six panels); more rows, taller.
        let rows = panels.len().div_ceil(2).max(3);
        let height = (1000 * rows / 3) as u32;
        let root = SVGBackend::with_string(&mut svg, (1400, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let root = root.titled(title, ("sans-serif", 26)).map_err(err)?;
        let (strip, root) = root.split_vertically(40);
        let (lc, nc) = (color(0), color(3));
        let entries = [
            legend::Entry {
                label: "linear",
                color: lc,
                dash: Dash::Solid,
                marker: false,
            },
            legend::Entry {
                label: "nonlinear",
                color: nc,
                dash: Dash::Dashed,
                marker: false,
            },
        ];
        legend::draw(&strip, (1150, 0), &entries[..1])?;
        legend::draw(&strip, (1260, 0), &entries[1..])?;
        let areas = root.split_evenly((rows, 2));
        let t1 = times.last().copied().unwrap_or(1.0).max(1e-9);
        for (p, area) in panels.iter().zip(areas.iter()) {
            let all = p.linear.iter().chain(&p.nonlinear).copied();
            let (lo, hi) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(v), h.max(v)));
            let (lo, hi) = if lo.is_finite() && hi > lo {
                (lo, hi)
            } else {
                (-1e-6, 1e-6)
            };
            let pad = 0.08 * (hi - lo);
            let mut chart = ChartBuilder::on(area)
                .caption(p.label, ("sans-serif", 20))
                .margin(10)
                .x_label_area_size(44)
                .y_label_area_size(84)
                .build_cartesian_2d(0.0..t1, (lo - pad)..(hi + pad))
                .map_err(err)?;
            chart.plotting_area().fill(&DATA_AREA_FILL).map_err(err)?;
            let xf = ticks::formatter(0.0, t1, 8);
            let yf = ticks::formatter(lo - pad, hi + pad, 8);
            chart
                .configure_mesh()
                .x_labels(8)
                .y_labels(8)
                .x_label_formatter(&xf)
                .y_label_formatter(&yf)
                .x_desc("time t [s]")
                .y_desc(format!("Δ{} [{}]", p.label, p.unit))
                .axis_desc_style(("sans-serif", 16))
                .label_style(("sans-serif", 13))
                .light_line_style(WHITE.mix(0.0))
                .draw()
                .map_err(err)?;
            chart
                .draw_series(LineSeries::new(
                    times.iter().copied().zip(p.linear.iter().copied()),
                    lc.stroke_width(2),
                ))
                .map_err(err)?;
            chart
                .draw_series(DashedLineSeries::new(
                    times.iter().copied().zip(p.nonlinear.iter().copied()),
                    7,
                    5,
                    nc.stroke_width(2),
                ))
                .map_err(err)?;
        }
        root.present().map_err(err)?;
    }
    Ok(svg)
}
