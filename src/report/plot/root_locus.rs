//! Root locus: each tracked mode's eigenvalue λ = σ + iω_d in the upper half plane, one
//! coloured branch with markers, wind speed written at a few points and an arrowhead at
//! the end in the direction of increasing U; rays of constant damping ratio ζ
//! (ω_d = −σ sqrt(1 − ζ²)/ζ) and the imaginary axis (σ = 0, the stability boundary) drawn
//! heavier.

use plotters::prelude::*;

use super::{err, PlotResult, Series};

/// Damping ratios drawn as rays.
const ZETA_RAYS: [f64; 6] = [0.02, 0.05, 0.1, 0.2, 0.4, 0.7];

/// Speeds labelled along a branch: every `k`-th point so that about 4 labels show.
fn label_every(n: usize) -> usize {
    (n / 4).max(1)
}

/// Modes slower than this fraction of the fastest plotted one get a zoomed second panel.
const ZOOM_FRACTION: f64 = 0.1;

pub fn draw(title: &str, series: &[Series]) -> PlotResult {
    let peak = |s: &Series| {
        s.points
            .iter()
            .map(|p| p.omega_d.hypot(p.sigma))
            .fold(0.0_f64, f64::max)
    };
    let fastest = series.iter().map(peak).fold(0.0_f64, f64::max);
    let slow: Vec<Series> = series
        .iter()
        .filter(|s| peak(s) < ZOOM_FRACTION * fastest)
        .cloned()
        .collect();
    let mut svg = String::new();
    {
        let width = if slow.is_empty() { 960 } else { 1600 };
        let root = SVGBackend::with_string(&mut svg, (width, 700)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let root = root.titled(title, ("sans-serif", 28)).map_err(err)?;
        if slow.is_empty() {
            draw_panel(&root, "all plotted modes", series)?;
        } else {
            let (left, right) = root.split_horizontally(960);
            draw_panel(&left, "all plotted modes", series)?;
            draw_panel(&right, "zoom: the slow modes", &slow)?;
        }
        root.draw(&Text::new(
            "numbers: wind speed U [m/s]; arrow: increasing U; heavy line: σ = 0 (stability boundary)",
            (70, 650),
            ("sans-serif", 16).into_font().color(&BLACK.mix(0.7)),
        ))
        .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

fn draw_panel(
    root: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    caption: &str,
    series: &[Series],
) -> Result<(), String> {
    let pts: Vec<(f64, f64)> = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| (p.sigma, p.omega_d)))
        .collect();
    let sigma_min = pts.iter().map(|p| p.0).fold(0.0_f64, f64::min);
    let sigma_max = pts.iter().map(|p| p.0).fold(0.0_f64, f64::max);
    let omega_max = pts.iter().map(|p| p.1).fold(0.0_f64, f64::max).max(1e-3);
    let span = (sigma_max - sigma_min).max(1e-3);
    let x0 = sigma_min - 0.08 * span;
    let x1 = sigma_max + 0.15 * span.max(0.1 * omega_max);
    let y1 = omega_max * 1.1;
    let mut chart = ChartBuilder::on(root)
        .caption(caption, ("sans-serif", 20))
        .margin(16)
        .x_label_area_size(56)
        .y_label_area_size(76)
        .build_cartesian_2d(x0..x1, 0.0..y1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("σ = Re λ [1/s]")
        .y_desc("ω_d = Im λ [rad/s]")
        .axis_desc_style(("sans-serif", 18))
        .label_style(("sans-serif", 15))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(err)?;
    for zeta in ZETA_RAYS {
        let slope = (1.0 - zeta * zeta).sqrt() / zeta;
        // From the origin to the frame edge (left or top).
        let (ex, ey) = if -x0 * slope <= y1 {
            (x0, -x0 * slope)
        } else {
            (-y1 / slope, y1)
        };
        chart
            .draw_series(LineSeries::new(
                vec![(0.0, 0.0), (ex, ey)],
                BLACK.mix(0.25).stroke_width(1),
            ))
            .map_err(err)?;
        chart
            .draw_series(std::iter::once(Text::new(
                format!("ζ={zeta}"),
                (ex * 0.97, ey * 0.97),
                ("sans-serif", 15).into_font().color(&BLACK.mix(0.6)),
            )))
            .map_err(err)?;
    }
    chart
        .draw_series(LineSeries::new(vec![(0.0, 0.0), (0.0, y1)], BLACK.stroke_width(3)))
        .map_err(err)?;
    for s in series {
        let line: Vec<(f64, f64)> = s.points.iter().map(|p| (p.sigma, p.omega_d)).collect();
        let color = s.color;
        chart
            .draw_series(LineSeries::new(line.clone(), color.stroke_width(2)))
            .map_err(err)?
            .label(&s.label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(3)));
        chart
            .draw_series(line.iter().map(|&p| Circle::new(p, 3, color.filled())))
            .map_err(err)?;
        let every = label_every(s.points.len());
        for (k, p) in s.points.iter().enumerate() {
            if k % every == 0 || k + 1 == s.points.len() {
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!("{}", p.wind_speed),
                        (p.sigma, p.omega_d),
                        ("sans-serif", 14).into_font().color(&color),
                    )))
                    .map_err(err)?;
            }
        }
        // Arrowhead along the last segment, in pixels (the axes have different scales).
        if line.len() >= 2 {
            // backend_coord is in whole-image pixels; the panel draws relative to its corner.
            let base = root.get_base_pixel();
            let shift = |p: (i32, i32)| (p.0 - base.0, p.1 - base.1);
            let a = shift(chart.backend_coord(&line[line.len() - 2]));
            let b = shift(chart.backend_coord(&line[line.len() - 1]));
            let (dx, dy) = ((b.0 - a.0) as f64, (b.1 - a.1) as f64);
            let len = dx.hypot(dy);
            if len > 0.5 {
                let (ux, uy) = (dx / len, dy / len);
                let tip = (b.0 as f64, b.1 as f64);
                let corner = |side: f64| {
                    (
                        (tip.0 - 11.0 * ux + side * 5.0 * uy) as i32,
                        (tip.1 - 11.0 * uy - side * 5.0 * ux) as i32,
                    )
                };
                root.draw(&Polygon::new(vec![b, corner(1.0), corner(-1.0)], color.filled()))
                    .map_err(err)?;
            }
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .border_style(BLACK.mix(0.4))
        .background_style(WHITE.mix(0.9))
        .label_font(("sans-serif", 16))
        .draw()
        .map_err(err)?;
    Ok(())
}
