//! Stability maps: a colour per grid cell for the smallest damping ratio (red below zero,
//! white at zero, blue above), the instability boundary drawn over it, and the best design
//! marked.

use plotters::prelude::*;

use super::{err, PlotResult};

/// Colour of a damping ratio on a diverging scale saturating at ±`limit`.
pub fn zeta_colour(zeta: Option<f64>, limit: f64) -> RGBColor {
    let Some(z) = zeta else {
        return RGBColor(160, 160, 160);
    };
    let t = (z / limit).clamp(-1.0, 1.0);
    let mix = |a: u8, b: u8, s: f64| (a as f64 + (b as f64 - a as f64) * s).round() as u8;
    if t < 0.0 {
        RGBColor(mix(255, 200, -t), mix(255, 20, -t), mix(255, 30, -t))
    } else {
        RGBColor(mix(255, 30, t), mix(255, 90, t), mix(255, 200, t))
    }
}

/// A map over (x, y) cells: `cells[ix][iy]`, with vertical boundary segments `(x, y0, y1)`
/// and a marked point.
pub struct Map<'a> {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub xs: &'a [f64],
    pub ys: &'a [f64],
    pub cells: Vec<Vec<Option<f64>>>,
    pub boundary: Vec<(f64, f64, f64)>,
    pub best: Option<(f64, f64)>,
}

fn edges(v: &[f64]) -> Vec<f64> {
    let n = v.len();
    if n == 1 {
        return vec![v[0] - 0.5, v[0] + 0.5];
    }
    let mut e = vec![v[0] - (v[1] - v[0]) / 2.0];
    for k in 0..n - 1 {
        e.push((v[k] + v[k + 1]) / 2.0);
    }
    e.push(v[n - 1] + (v[n - 1] - v[n - 2]) / 2.0);
    e
}

pub fn draw(map: &Map) -> PlotResult {
    let (xe, ye) = (edges(map.xs), edges(map.ys));
    let limit = map
        .cells
        .iter()
        .flatten()
        .flatten()
        .fold(0.0_f64, |m, z| m.max(z.abs()))
        .max(1e-3);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1000, 760)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(&map.title, ("sans-serif", 24))
            .margin(16)
            .x_label_area_size(56)
            .y_label_area_size(80)
            .build_cartesian_2d(xe[0]..xe[xe.len() - 1], ye[0]..ye[ye.len() - 1])
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(&map.x_label)
            .y_desc(&map.y_label)
            .axis_desc_style(("sans-serif", 18))
            .label_style(("sans-serif", 15))
            .disable_mesh()
            .draw()
            .map_err(err)?;
        for (ix, column) in map.cells.iter().enumerate() {
            for (iy, z) in column.iter().enumerate() {
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(xe[ix], ye[iy]), (xe[ix + 1], ye[iy + 1])],
                        zeta_colour(*z, limit).filled(),
                    )))
                    .map_err(err)?;
            }
        }
        for &(x, y0, y1) in &map.boundary {
            chart
                .draw_series(LineSeries::new(vec![(x, y0), (x, y1)], BLACK.stroke_width(4)))
                .map_err(err)?;
            for y in [y0, y1] {
                chart
                    .draw_series(std::iter::once(Circle::new((x, y), 5, BLACK.filled())))
                    .map_err(err)?;
            }
        }
        if let Some(b) = map.best {
            chart
                .draw_series(std::iter::once(Cross::new(b, 10, BLACK.stroke_width(3))))
                .map_err(err)?;
        }
        root.draw(&Text::new(
            format!("colour: smallest ζ (red < 0 unstable, white 0, blue up to {limit:.3}; grey: no trim); black: unstable range (bisected); ×: best design"),
            (60, 738),
            ("sans-serif", 14).into_font().color(&BLACK.mix(0.75)),
        ))
        .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}
