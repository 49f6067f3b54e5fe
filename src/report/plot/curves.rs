//! A modal quantity against wind speed, one panel per group (e.g. longitudinal and
//! lateral blocks, or one named mode each), one line with markers per series — the form of
//! the thesis' Figure 3.3. A dashed line marks ζ = 0 on damping plots.

use plotters::prelude::*;

use super::{err, PlotResult, Series, SeriesPoint};

/// Which quantity a plot shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// ζ [-].
    Damping,
    /// τ_n [s].
    Period,
}

impl Quantity {
    fn value(&self, p: &SeriesPoint) -> Option<f64> {
        match self {
            Self::Damping => p.zeta,
            Self::Period => p.period,
        }
    }
    fn axis(&self) -> &'static str {
        match self {
            Self::Damping => "damping ratio ζ [-]",
            Self::Period => "natural period τ_n [s]",
        }
    }
}

/// A titled panel of series.
pub struct Panel<'a> {
    pub title: String,
    pub series: &'a [Series],
}

pub fn draw(title: &str, quantity: Quantity, panels: &[Panel]) -> PlotResult {
    let columns = if panels.len() <= 2 { panels.len().max(1) } else { 3 };
    let rows = panels.len().div_ceil(columns).max(1);
    let (w, h) = (560 * columns as u32, 60 + 440 * rows as u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let root = root.titled(title, ("sans-serif", 28)).map_err(err)?;
        let areas = root.split_evenly((rows, columns));
        for (panel, area) in panels.iter().zip(areas.iter()) {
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
            if quantity == Quantity::Damping {
                lo = lo.min(0.0);
            }
            let pad = ((hi - lo) * 0.08).max(1e-3);
            // Headroom above the curves for the legend.
            let top = hi + (hi - lo).max(1e-3) * (0.12 + 0.055 * panel.series.len() as f64);
            let mut chart = ChartBuilder::on(area)
                .caption(&panel.title, ("sans-serif", 22))
                .margin(12)
                .x_label_area_size(52)
                .y_label_area_size(92)
                .build_cartesian_2d(u0..u1, (lo - pad)..top)
                .map_err(err)?;
            chart
                .configure_mesh()
                .x_desc("wind speed U [m/s]")
                .y_desc(quantity.axis())
                .axis_desc_style(("sans-serif", 18))
                .label_style(("sans-serif", 15))
                .light_line_style(WHITE.mix(0.0))
                .draw()
                .map_err(err)?;
            if quantity == Quantity::Damping {
                chart
                    .draw_series(DashedLineSeries::new(
                        vec![(u0, 0.0), (u1, 0.0)],
                        6,
                        4,
                        BLACK.stroke_width(2),
                    ))
                    .map_err(err)?;
            }
            for s in panel.series {
                let color = s.color;
                // Break the line where the quantity is undefined (zero modes).
                let mut segments: Vec<Vec<(f64, f64)>> = vec![vec![]];
                for p in &s.points {
                    match quantity.value(p) {
                        Some(v) => segments.last_mut().expect("non-empty").push((p.wind_speed, v)),
                        None => segments.push(vec![]),
                    }
                }
                let mut first = true;
                for seg in segments.into_iter().filter(|s| !s.is_empty()) {
                    let drawn = chart
                        .draw_series(LineSeries::new(seg.clone(), color.stroke_width(2)))
                        .map_err(err)?;
                    if first {
                        drawn
                            .label(&s.label)
                            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(3)));
                        first = false;
                    }
                    chart
                        .draw_series(seg.iter().map(|&p| Circle::new(p, 3, color.filled())))
                        .map_err(err)?;
                }
            }
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .border_style(BLACK.mix(0.4))
                .background_style(WHITE.mix(0.9))
                .label_font(("sans-serif", 16))
                .draw()
                .map_err(err)?;
        }
        root.present().map_err(err)?;
    }
    Ok(svg)
}
