//! A modal quantity against wind speed, one panel per group (e.g. longitudinal and
//! lateral blocks, or one named mode each), one line with markers per series — the form of
//! the thesis' Figure 3.3. Each panel has its legend at its right, outside the data area;
//! series sharing a colour get distinct dash patterns and markers.
//!
//! Damping: a dashed line at ζ = 0, the region ζ < 0 shaded and the wind-speed ranges where
//! some series has ζ < 0 (crossings linearly interpolated between points) shaded over the
//! full height. Period and frequency: a logarithmic axis (log10 τ_n or log10 ω_n drawn,
//! decade labels); the frequency plot is the Campbell diagram, ω_n = |λ| = √(σ² + ω_d²)
//! of each tracked mode against wind speed (drawn where the mode's ζ is defined, so the
//! zero modes do not stretch the axis).

use plotters::prelude::*;

use super::style::{dashes, draw_line, draw_markers};
use super::{err, legend, ticks, PlotResult, Series, SeriesPoint, DATA_AREA_FILL, UNSTABLE_FILL};

/// Which quantity a plot shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// ζ [-].
    Damping,
    /// τ_n [s], on a log axis.
    Period,
    /// ω_n [rad/s], on a log axis (a Campbell diagram).
    Frequency,
}

impl Quantity {
    /// The plotted value: ζ, or log10 τ_n.
    fn value(&self, p: &SeriesPoint) -> Option<f64> {
        match self {
            Self::Damping => p.zeta,
            Self::Period => p.period.filter(|t| *t > 0.0).map(f64::log10),
            Self::Frequency => p
                .zeta
                .map(|_| p.sigma.hypot(p.omega_d))
                .filter(|w| *w > 0.0 && w.is_finite())
                .map(f64::log10),
        }
    }
    fn axis(&self) -> &'static str {
        match self {
            Self::Damping => "damping ratio ζ [-]",
            Self::Period => "natural period τ_n [s] (log scale)",
            Self::Frequency => "natural frequency ω_n [rad/s] (log scale)",
        }
    }
}

/// A titled panel of series.
pub struct Panel<'a> {
    pub title: String,
    pub series: &'a [Series],
    /// The wind-speed ranges to shade as unstable, when known exactly (a sweep's bisected
    /// ranges); `None`: estimated from the series' zero crossings ([`unstable_ranges`]).
    pub unstable: Option<Vec<(f64, f64)>>,
}

/// The wind-speed ranges where some series has ζ < 0.
pub fn unstable_ranges(series: &[Series]) -> Vec<(f64, f64)> {
    let mut out = vec![];
    for s in series {
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .filter_map(|p| p.zeta.map(|z| (p.wind_speed, z)))
            .collect();
        let mut start: Option<f64> = pts.first().filter(|p| p.1 < 0.0).map(|p| p.0);
        for w in pts.windows(2) {
            let (a, b) = (w[0], w[1]);
            let cross = a.0 + (b.0 - a.0) * a.1 / (a.1 - b.1);
            if a.1 >= 0.0 && b.1 < 0.0 {
                start = Some(cross);
            } else if a.1 < 0.0 && b.1 >= 0.0 {
                out.push((start.take().unwrap_or(a.0), cross));
            }
        }
        if let (Some(s0), Some(last)) = (start, pts.last()) {
            out.push((s0, last.0));
        }
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    out
}

pub fn draw(title: &str, quantity: Quantity, panels: &[Panel]) -> PlotResult {
    let columns = if panels.len() <= 2 { panels.len().max(1) } else { 3 };
    let rows = panels.len().div_ceil(columns).max(1);
    let legend_w = panels
        .iter()
        .map(|p| legend::width(&p.series.iter().map(|s| s.label.as_str()).collect::<Vec<_>>()))
        .max()
        .unwrap_or(0);
    let panel_w = 560 + legend_w + 20;
    let most = panels.iter().map(|p| p.series.len()).max().unwrap_or(0) as u32;
    let panel_h = 440.max(22 * most + 80);
    let (w, h) = (panel_w * columns as u32, 60 + panel_h * rows as u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let root = root.titled(title, ("sans-serif", 28)).map_err(err)?;
        let areas = root.split_evenly((rows, columns));
        for (panel, area) in panels.iter().zip(areas.iter()) {
            let (area, legend_area) = area.split_horizontally(560);
            let values: Vec<(f64, f64)> = panel
                .series
                .iter()
                .flat_map(|s| {
                    s.points
                        .iter()
                        .filter_map(|p| quantity.value(p).map(|v| (p.wind_speed, v)))
                })
                .collect();
            let u0 = values.iter().map(|v| v.0).fold(f64::INFINITY, f64::min).min(0.0);
            let u1 = values.iter().map(|v| v.0).fold(0.0_f64, f64::max).max(1.0);
            let mut lo = values.iter().map(|v| v.1).fold(f64::INFINITY, f64::min);
            let mut hi = values.iter().map(|v| v.1).fold(f64::NEG_INFINITY, f64::max);
            if !lo.is_finite() {
                (lo, hi) = (0.0, 1.0);
            }
            let (y0, y1) = match quantity {
                Quantity::Damping => {
                    lo = lo.min(0.0);
                    let pad = ((hi - lo) * 0.08).max(1e-3);
                    (lo - pad, hi + pad)
                }
                Quantity::Period | Quantity::Frequency => {
                    let (a, b) = ticks::decade_range(10f64.powf(lo), 10f64.powf(hi));
                    (a.log10().round(), b.log10().round())
                }
            };
            let mut chart = ChartBuilder::on(&area)
                .caption(&panel.title, ("sans-serif", 22))
                .margin(12)
                .margin_right(28)
                .x_label_area_size(52)
                .y_label_area_size(92)
                .build_cartesian_2d(u0..u1, y0..y1)
                .map_err(err)?;
            chart.plotting_area().fill(&DATA_AREA_FILL).map_err(err)?;
            let xf = ticks::formatter(u0, u1, 10);
            let yf = ticks::formatter(y0, y1, 10);
            let decades = (y1 - y0).round() as usize;
            let yd = |v: &f64| {
                if (v - v.round()).abs() < 1e-9 {
                    ticks::decade(&10f64.powf(*v))
                } else {
                    String::new()
                }
            };
            let mut mesh = chart.configure_mesh();
            mesh.x_desc("wind speed U [m/s]")
                .y_desc(quantity.axis())
                .x_labels(10)
                .x_label_formatter(&xf)
                .axis_desc_style(("sans-serif", 18))
                .label_style(("sans-serif", 15))
                .light_line_style(WHITE.mix(0.0));
            match quantity {
                Quantity::Damping => mesh.y_labels(10).y_label_formatter(&yf),
                Quantity::Period | Quantity::Frequency => mesh.y_labels(decades + 1).y_label_formatter(&yd),
            };
            mesh.draw().map_err(err)?;
            if quantity == Quantity::Damping {
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(u0, y0), (u1, 0.0)],
                        UNSTABLE_FILL.mix(0.6).filled(),
                    )))
                    .map_err(err)?;
                let ranges = panel.unstable.clone().unwrap_or_else(|| unstable_ranges(panel.series));
                for (a, b) in ranges {
                    chart
                        .draw_series(std::iter::once(Rectangle::new(
                            [(a, y0), (b, y1)],
                            UNSTABLE_FILL.filled(),
                        )))
                        .map_err(err)?;
                }
                chart
                    .draw_series(DashedLineSeries::new(
                        vec![(u0, 0.0), (u1, 0.0)],
                        6,
                        4,
                        BLACK.stroke_width(2),
                    ))
                    .map_err(err)?;
            }
            let dash = dashes(panel.series);
            for (s, &d) in panel.series.iter().zip(&dash) {
                // Break the line where the quantity is undefined (zero modes).
                let mut segments: Vec<Vec<(f64, f64)>> = vec![vec![]];
                for p in &s.points {
                    match quantity.value(p) {
                        Some(v) => segments.last_mut().expect("non-empty").push((p.wind_speed, v)),
                        None => segments.push(vec![]),
                    }
                }
                for seg in segments.into_iter().filter(|s| !s.is_empty()) {
                    draw_line(&mut chart, seg.clone(), d, s.color)?;
                    draw_markers(&mut chart, &seg, 3, d, s.color)?;
                }
            }
            let entries = legend::series_entries(panel.series, &dash);
            legend::draw(&legend_area, (0, 50), &entries)?;
        }
        root.present().map_err(err)?;
    }
    Ok(svg)
}
