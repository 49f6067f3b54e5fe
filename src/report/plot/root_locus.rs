//! Root locus: each tracked mode's eigenvalue λ = σ + iω_d in the upper half plane, one
//! branch per mode (colour, dash pattern and marker distinct within the plot), wind speed
//! written at a few points and an arrowhead at the end in the direction of increasing U;
//! rays of constant damping ratio ζ (ω_d = −σ sqrt(1 − ζ²)/ζ), the imaginary axis (σ = 0,
//! the stability boundary) drawn heavier and the unstable half-plane σ > 0 shaded.
//!
//! Two panels: all plotted modes, and a zoom on the critical branch — the branch with the
//! smallest ζ anywhere (ties: the first) — scaled to that branch's points with 15 % margins
//! and always including σ = 0, so an unstable slow mode is not a dot at the origin. The
//! zoom panel draws the other branches clipped to its range. The legend sits at the right,
//! outside both data areas.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::labels::{around, extent, Placer};
use super::style::{dashes, draw_line, draw_markers, Dash};
use super::{clip, err, legend, ticks, PlotResult, Series, DATA_AREA_FILL, UNSTABLE_FILL};

/// Damping ratios drawn as rays.
const ZETA_RAYS: [f64; 6] = [0.02, 0.05, 0.1, 0.2, 0.4, 0.7];

/// Speeds labelled along a branch: every `k`-th point so that about 4 labels show.
fn label_every(n: usize) -> usize {
    (n / 4).max(1)
}

const LABEL_FONT: f64 = 14.0;

/// A panel's data range: σ in x0..x1, ω_d in y0..y1.
#[derive(Debug, Clone, Copy)]
struct Range {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
}

fn full_range(series: &[Series]) -> Range {
    let pts = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| (p.sigma, p.omega_d)));
    let (mut smin, mut smax, mut omax) = (0.0_f64, 0.0_f64, 1e-3_f64);
    for (s, o) in pts {
        smin = smin.min(s);
        smax = smax.max(s);
        omax = omax.max(o);
    }
    let span = (smax - smin).max(1e-3);
    Range {
        x0: smin - 0.08 * span,
        x1: smax + 0.15 * span.max(0.1 * omax),
        y0: 0.0,
        y1: omax * 1.1,
    }
}

/// The index of the critical branch: the smallest ζ over its ranked points (resolved, not
/// neutral; first on ties); none when no branch has a ranked point with a ζ.
pub fn critical(series: &[Series]) -> Option<usize> {
    let worst = |s: &Series| {
        s.points
            .iter()
            .filter(|p| p.ranked)
            .filter_map(|p| p.zeta)
            .fold(f64::INFINITY, f64::min)
    };
    (0..series.len())
        .filter(|&k| worst(&series[k]).is_finite())
        .min_by(|&a, &b| worst(&series[a]).total_cmp(&worst(&series[b])).then(a.cmp(&b)))
}

fn zoom_range(s: &Series) -> Range {
    let (mut smin, mut smax, mut omin, mut omax) = (0.0_f64, 0.0_f64, f64::INFINITY, 0.0_f64);
    for p in &s.points {
        smin = smin.min(p.sigma);
        smax = smax.max(p.sigma);
        omin = omin.min(p.omega_d);
        omax = omax.max(p.omega_d);
    }
    let xspan = (smax - smin).max(1e-6);
    let ospan = (omax - omin).max(1e-6);
    let y0 = (omin - 0.15 * ospan).max(0.0);
    Range {
        x0: smin - 0.15 * xspan,
        x1: smax + 0.15 * xspan,
        y0: if y0 < 0.5 * omin { 0.0 } else { y0 },
        y1: (omax + 0.15 * ospan).max(1e-6),
    }
}

pub fn draw(title: &str, series: &[Series]) -> PlotResult {
    let dash = dashes(series);
    let labels: Vec<&str> = series.iter().map(|s| s.label.as_str()).collect();
    let legend_w = legend::width(&labels);
    let crit = critical(series);
    let mut svg = String::new();
    {
        let (w1, w2) = (900u32, 760u32);
        let width = w1 + if crit.is_some() { w2 } else { 0 } + legend_w + 30;
        let full = SVGBackend::with_string(&mut svg, (width, 730)).into_drawing_area();
        full.fill(&WHITE).map_err(err)?;
        let root = full.titled(title, ("sans-serif", 28)).map_err(err)?;
        let (root, _note) = root.split_vertically(640);
        let (left, rest) = root.split_horizontally(w1);
        draw_panel(&full, &left, "all plotted modes", series, &dash, full_range(series))?;
        if let Some(k) = crit {
            let (right, _) = rest.split_horizontally(w2);
            let caption = format!("zoom: critical branch {} (least damped)", series[k].label);
            draw_panel(&full, &right, &caption, series, &dash, zoom_range(&series[k]))?;
        }
        let entries = legend::series_entries(series, &dash);
        let lx = (width - legend_w - 20) as i32;
        legend::draw(&full, (lx, 90), &entries)?;
        full.draw(&Text::new(
            "numbers: wind speed U [m/s]; arrow: increasing U; heavy line: σ = 0 (stability boundary); shaded: σ > 0 (unstable)",
            (70, 704),
            ("sans-serif", 16).into_font().color(&BLACK.mix(0.7)),
        ))
        .map_err(err)?;
        full.present().map_err(err)?;
    }
    Ok(svg)
}

fn draw_panel(
    full: &DrawingArea<SVGBackend, Shift>,
    area: &DrawingArea<SVGBackend, Shift>,
    caption: &str,
    series: &[Series],
    dash: &[Dash],
    r: Range,
) -> Result<(), String> {
    let Range { x0, x1, y0, y1 } = r;
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 20))
        .margin(16)
        .margin_right(30)
        .x_label_area_size(56)
        .y_label_area_size(86)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    chart.plotting_area().fill(&DATA_AREA_FILL).map_err(err)?;
    let xf = ticks::formatter(x0, x1, 8);
    let yf = ticks::formatter(y0, y1, 10);
    chart
        .configure_mesh()
        .x_desc("σ = Re λ [1/s]")
        .y_desc("ω_d = Im λ [rad/s]")
        .x_labels(8)
        .y_labels(10)
        .x_label_formatter(&xf)
        .y_label_formatter(&yf)
        .axis_desc_style(("sans-serif", 18))
        .label_style(("sans-serif", 15))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(err)?;
    if x1 > 0.0 {
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(0.0_f64.max(x0), y0), (x1, y1)],
                UNSTABLE_FILL.filled(),
            )))
            .map_err(err)?;
    }
    let (px0, py0) = chart.backend_coord(&(x0, y1));
    let (px1, py1) = chart.backend_coord(&(x1, y0));
    let mut placer = Placer::new((px0 as f64, py0 as f64, px1 as f64, py1 as f64));
    let text = |s: String, at: (i32, i32), color: RGBColor| -> Result<(), String> {
        full.draw(&Text::new(s, at, ("sans-serif", LABEL_FONT).into_font().color(&color)))
            .map_err(err)
    };
    for zeta in ZETA_RAYS {
        let slope = (1.0 - zeta * zeta).sqrt() / zeta;
        // From the origin to the frame edge (left or top).
        let ray = [(0.0, 0.0), (x0.min(-y1 / slope), -x0.min(-y1 / slope) * slope)];
        let pieces = clip::polyline(&ray, x0, x1, y0, y1);
        for piece in &pieces {
            chart
                .draw_series(LineSeries::new(piece.clone(), BLACK.mix(0.25).stroke_width(1)))
                .map_err(err)?;
        }
        if let Some(end) = pieces.last().and_then(|p| p.last()) {
            let label = format!("ζ={zeta}");
            let p = chart.backend_coord(end);
            let b = extent(&label, LABEL_FONT, (0, 0));
            let (w, h) = ((b.2 - b.0) as i32, (b.3 - b.1) as i32);
            let mut candidates = vec![(p.0 + 4, p.1 + 4), (p.0 - w - 4, p.1 + 4), (p.0 + 4, p.1 - h - 4)];
            candidates.extend((1..6).map(|k| (p.0 + 4, p.1 + 4 + k * h)));
            candidates.extend((1..6).map(|k| (p.0 + 4 + k * w / 2, p.1 + 4)));
            if let Some(at) = placer.place(&label, LABEL_FONT, &candidates) {
                text(label, at, RGBColor(100, 100, 100))?;
            }
        }
    }
    if x0 < 0.0 && x1 > 0.0 {
        chart
            .draw_series(LineSeries::new(vec![(0.0, y0), (0.0, y1)], BLACK.stroke_width(3)))
            .map_err(err)?;
    }
    for (s, &d) in series.iter().zip(dash) {
        let line: Vec<(f64, f64)> = s.points.iter().map(|p| (p.sigma, p.omega_d)).collect();
        let color = s.color;
        for piece in clip::polyline(&line, x0, x1, y0, y1) {
            draw_line(&mut chart, piece, d, color)?;
        }
        let shown: Vec<(f64, f64)> = line
            .iter()
            .copied()
            .filter(|&p| clip::inside(p, x0, x1, y0, y1))
            .collect();
        draw_markers(&mut chart, &shown, 3, d, color)?;
        let every = label_every(s.points.len());
        for (k, p) in s.points.iter().enumerate() {
            let q = (p.sigma, p.omega_d);
            if (k % every == 0 || k + 1 == s.points.len()) && clip::inside(q, x0, x1, y0, y1) {
                let label = format!("{}", p.wind_speed);
                let at = chart.backend_coord(&q);
                if let Some(at) = placer.place(&label, LABEL_FONT, &around(&label, LABEL_FONT, at)) {
                    text(label, at, color)?;
                }
            }
        }
        // Arrowhead along the last segment, in whole-image pixels.
        if line.len() >= 2 && clip::inside(line[line.len() - 1], x0, x1, y0, y1) {
            let a = chart.backend_coord(&line[line.len() - 2]);
            let b = chart.backend_coord(&line[line.len() - 1]);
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
                full.draw(&Polygon::new(vec![b, corner(1.0), corner(-1.0)], color.filled()))
                    .map_err(err)?;
            }
        }
    }
    Ok(())
}
