//! The tether at each trim: x–z of the nodes (inertial frame, z up, wind toward −x, anchor
//! at the origin) [m], one curve per analysed speed labelled with U in the legend (outside
//! the data area), the same scale on both axes, the ground (z = 0) drawn, the anchor (the
//! ground point) marked with a black triangle and the aerostat's c.m. with a ring in the
//! curve's colour, joined to the attachment point.

use plotters::prelude::*;

use super::legend::{self, Entry};
use super::shapes::TetherShape;
use super::style::{draw_line, Dash};
use super::{err, ticks, PlotResult, DATA_AREA_FILL};

const PLOT: (u32, u32) = (820, 820);
const MARGIN: u32 = 14;
const X_AREA: u32 = 52;
const Y_AREA: u32 = 80;

/// Colour and dash of the k-th of `n` speeds: a sequential scale from blue (lowest U) to
/// red (highest U), so that no two speeds share a colour and the order reads at a glance;
/// dashes alternate to tell neighbours apart.
pub fn style(k: usize, n: usize) -> (RGBColor, Dash) {
    let t = if n > 1 { k as f64 / (n - 1) as f64 } else { 0.0 };
    let mix = |a: u8, b: u8| (f64::from(a) + t * (f64::from(b) - f64::from(a))).round() as u8;
    let (low, high) = ((31u8, 90u8, 200u8), (200u8, 30u8, 40u8));
    (
        RGBColor(mix(low.0, high.0), mix(low.1, high.1), mix(low.2, high.2)),
        [Dash::Solid, Dash::Dashed][k % 2],
    )
}

/// Data ranges holding every point with the same metres per pixel on both axes.
pub fn equal_aspect(points: &[(f64, f64)], pixels: (f64, f64)) -> ((f64, f64), (f64, f64)) {
    let fold = |f: fn(&(f64, f64)) -> f64| {
        points
            .iter()
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)))
    };
    let (mut x, mut z) = (fold(|p| p.0), fold(|p| p.1));
    if !x.0.is_finite() {
        (x, z) = ((-1.0, 1.0), (0.0, 1.0));
    }
    z.0 = z.0.min(0.0);
    let pad = 0.05 * (x.1 - x.0).max(z.1 - z.0).max(1.0);
    let (x, z) = ((x.0 - pad, x.1 + pad), (z.0 - pad, z.1 + pad));
    let scale = ((x.1 - x.0) / pixels.0).max((z.1 - z.0) / pixels.1);
    let grow = |r: (f64, f64), px: f64| {
        let extra = (scale * px - (r.1 - r.0)) / 2.0;
        (r.0 - extra, r.1 + extra)
    };
    (grow(x, pixels.0), grow(z, pixels.1))
}

pub fn draw(title: &str, shapes: &[TetherShape]) -> PlotResult {
    let labels: Vec<String> = shapes.iter().map(|s| format!("U = {} m/s", s.wind_speed)).collect();
    let fixed = ["anchor (ground point)", "aerostat c.m."];
    let legend_w = legend::width(&labels.iter().map(String::as_str).chain(fixed).collect::<Vec<_>>());
    let h = (PLOT.1 + 50).max(22 * (shapes.len() as u32 + 2) + 120);
    let mut svg = String::new();
    {
        let full = SVGBackend::with_string(&mut svg, (PLOT.0 + legend_w + 30, h)).into_drawing_area();
        full.fill(&WHITE).map_err(err)?;
        let root = full.titled(title, ("sans-serif", 24)).map_err(err)?;
        let (area, legend_area) = root.split_horizontally(PLOT.0);
        let points: Vec<(f64, f64)> = shapes
            .iter()
            .flat_map(|s| s.nodes.iter().copied().chain([s.aerostat]))
            .collect();
        let (aw, ah) = area.dim_in_pixel();
        let pixels = (
            (aw - 2 * MARGIN - Y_AREA) as f64,
            (ah.saturating_sub(2 * MARGIN + X_AREA)).max(1) as f64,
        );
        let ((x0, x1), (z0, z1)) = equal_aspect(&points, pixels);
        let mut chart = ChartBuilder::on(&area)
            .margin(MARGIN)
            .x_label_area_size(X_AREA)
            .y_label_area_size(Y_AREA)
            .build_cartesian_2d(x0..x1, z0..z1)
            .map_err(err)?;
        chart.plotting_area().fill(&DATA_AREA_FILL).map_err(err)?;
        let (xf, zf) = (ticks::formatter(x0, x1, 10), ticks::formatter(z0, z1, 10));
        chart
            .configure_mesh()
            .x_desc("x [m] (wind toward −x)")
            .y_desc("height z [m]")
            .x_labels(10)
            .y_labels(10)
            .x_label_formatter(&xf)
            .y_label_formatter(&zf)
            .axis_desc_style(("sans-serif", 18))
            .label_style(("sans-serif", 15))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err)?;
        chart
            .draw_series(LineSeries::new(
                vec![(x0, 0.0), (x1, 0.0)],
                RGBColor(90, 90, 90).stroke_width(2),
            ))
            .map_err(err)?;
        let mut entries: Vec<Entry> = vec![];
        for (k, (s, label)) in shapes.iter().zip(&labels).enumerate() {
            let (c, d) = style(k, shapes.len());
            draw_line(&mut chart, s.nodes.clone(), d, c)?;
            let top = *s.nodes.last().expect("anchor and attachment");
            chart
                .draw_series(LineSeries::new(vec![top, s.aerostat], c.stroke_width(1)))
                .map_err(err)?;
            chart
                .draw_series(std::iter::once(Circle::new(s.aerostat, 6, c.stroke_width(2))))
                .map_err(err)?;
            entries.push(Entry {
                label,
                color: c,
                dash: d,
                marker: false,
            });
        }
        chart
            .draw_series(std::iter::once(TriangleMarker::new((0.0, 0.0), 8, BLACK.filled())))
            .map_err(err)?;
        entries.push(Entry {
            label: fixed[0],
            color: BLACK,
            dash: Dash::Dashed,
            marker: true,
        });
        entries.push(Entry {
            label: fixed[1],
            color: BLACK,
            dash: Dash::Solid,
            marker: true,
        });
        legend::draw(&legend_area, (0, 50), &entries)?;
        full.present().map_err(err)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::equal_aspect;

    #[test]
    fn equal_scale_on_both_axes_and_every_point_inside() {
        let pts = [(0.0, 0.0), (-250.0, 150.0), (-10.0, 300.0)];
        let ((x0, x1), (z0, z1)) = equal_aspect(&pts, (700.0, 500.0));
        assert!(((x1 - x0) / 700.0 - (z1 - z0) / 500.0).abs() < 1e-9);
        for p in pts {
            assert!(p.0 > x0 && p.0 < x1 && p.1 > z0 && p.1 < z1);
        }
    }
}
