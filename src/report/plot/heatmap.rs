//! Stability maps: a colour per grid cell for the damping ratio ζ [–] on a diverging scale
//! (red below zero, white at zero, blue above) with a colour bar, the instability boundary
//! drawn over it, and the best design marked with ×.
//!
//! The scale is robust ([`Scale::robust`]): its ends are the 5th and 95th percentiles of the
//! cells (the negative end at least as far from 0 as the positive one when fewer than 5 %
//! of the cells are negative), so one divergent cell (ζ = −1) does not wash out the
//! differences among the stable designs; cells beyond an end take the end's colour and are
//! marked ≤ or ≥ (when the cells are large enough for the sign), and so are the ends of
//! the bar.

use plotters::prelude::*;

use super::{err, ticks, PlotResult};

/// The colour scale: ζ from `lo` (< 0, full red) through 0 (white) to `hi` (> 0, full blue).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scale {
    pub lo: f64,
    pub hi: f64,
}

/// The q-quantile of sorted values (linear between order statistics).
fn quantile(sorted: &[f64], q: f64) -> f64 {
    let x = q * (sorted.len() - 1) as f64;
    let (i, f) = (x.floor() as usize, x - x.floor());
    let j = (i + 1).min(sorted.len() - 1);
    sorted[i] + f * (sorted[j] - sorted[i])
}

impl Scale {
    /// Ends at the 5th and 95th percentiles of the finite values, each at least 1e-3 from 0.
    pub fn robust(values: impl Iterator<Item = f64>) -> Self {
        let mut v: Vec<f64> = values.filter(|z| z.is_finite()).collect();
        if v.is_empty() {
            return Self { lo: -1e-3, hi: 1e-3 };
        }
        v.sort_by(f64::total_cmp);
        let (p5, p95) = (quantile(&v, 0.05), quantile(&v, 0.95));
        let hi = if p95 > 0.0 { p95 } else { p5.abs() }.max(1e-3);
        let lo = if p5 < 0.0 { p5.min(-1e-3) } else { -hi };
        Self { lo, hi }
    }

    /// −1 (below `lo`) or 1 (above `hi`) for a clipped value, else 0.
    pub fn clipped(&self, z: f64) -> i32 {
        if z < self.lo {
            -1
        } else if z > self.hi {
            1
        } else {
            0
        }
    }
}

/// Colour of a damping ratio on the diverging scale (grey: no value).
pub fn zeta_colour(zeta: Option<f64>, scale: Scale) -> RGBColor {
    let Some(z) = zeta else {
        return RGBColor(160, 160, 160);
    };
    let t = if z < 0.0 { -(z / scale.lo) } else { z / scale.hi }.clamp(-1.0, 1.0);
    let mix = |a: u8, b: u8, s: f64| (a as f64 + (b as f64 - a as f64) * s).round() as u8;
    if t < 0.0 {
        RGBColor(mix(255, 200, -t), mix(255, 20, -t), mix(255, 30, -t))
    } else {
        RGBColor(mix(255, 30, t), mix(255, 90, t), mix(255, 200, t))
    }
}

/// A map over (x, y) cells: `cells[ix][iy]`, with vertical boundary segments `(x, y0, y1)`
/// and a marked point (the best design).
pub struct Map<'a> {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    /// What the colour shows, e.g. "smallest ζ [–]" (the colour bar's title).
    pub colour_label: String,
    pub xs: &'a [f64],
    pub ys: &'a [f64],
    pub cells: Vec<Vec<Option<f64>>>,
    pub boundary: Vec<(f64, f64, f64)>,
    pub best: Option<(f64, f64)>,
}

/// The cell edges of grid values `v` (midpoints; half a step beyond each end; ±0.5 for one
/// value).
pub(crate) fn edges(v: &[f64]) -> Vec<f64> {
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

const MAP_W: u32 = 860;
const BAR_W: u32 = 190;

pub fn draw(map: &Map) -> PlotResult {
    let (xe, ye) = (edges(map.xs), edges(map.ys));
    let scale = Scale::robust(map.cells.iter().flatten().flatten().copied());
    let mut svg = String::new();
    {
        let full = SVGBackend::with_string(&mut svg, (MAP_W + BAR_W, 780)).into_drawing_area();
        full.fill(&WHITE).map_err(err)?;
        let root = full.titled(&map.title, ("sans-serif", 24)).map_err(err)?;
        let (body, _) = root.split_vertically(680);
        let (left, bar_area) = body.split_horizontally(MAP_W);
        let mut chart = ChartBuilder::on(&left)
            .margin(16)
            .x_label_area_size(56)
            .y_label_area_size(80)
            .build_cartesian_2d(xe[0]..xe[xe.len() - 1], ye[0]..ye[ye.len() - 1])
            .map_err(err)?;
        let (xf, yf) = (
            ticks::formatter(xe[0], xe[xe.len() - 1], 10),
            ticks::formatter(ye[0], ye[ye.len() - 1], 10),
        );
        chart
            .configure_mesh()
            .x_desc(&map.x_label)
            .y_desc(&map.y_label)
            .x_label_formatter(&xf)
            .y_label_formatter(&yf)
            .axis_desc_style(("sans-serif", 18))
            .label_style(("sans-serif", 15))
            .disable_mesh()
            .draw()
            .map_err(err)?;
        let mut clipped = vec![];
        for (ix, column) in map.cells.iter().enumerate() {
            for (iy, z) in column.iter().enumerate() {
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(xe[ix], ye[iy]), (xe[ix + 1], ye[iy + 1])],
                        zeta_colour(*z, scale).filled(),
                    )))
                    .map_err(err)?;
                if let Some(c) = z.map(|z| scale.clipped(z)).filter(|c| *c != 0) {
                    clipped.push(((xe[ix] + xe[ix + 1]) / 2.0, (ye[iy] + ye[iy + 1]) / 2.0, c));
                }
            }
        }
        // The clipped cells' signs, when a cell is at least 14 px in both directions.
        let (a, b) = (
            chart.backend_coord(&(xe[0], ye[0])),
            chart.backend_coord(&(xe[1], ye[1])),
        );
        let big = (b.0 - a.0).abs() >= 14 && (b.1 - a.1).abs() >= 14;
        if big {
            for &(x, y, c) in &clipped {
                let p = chart.backend_coord(&(x, y));
                full.draw(&Text::new(
                    if c < 0 { "≤" } else { "≥" },
                    (p.0 - 6, p.1 - 10),
                    ("sans-serif", 24).into_font().color(&WHITE),
                ))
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
                .draw_series(std::iter::once(Cross::new(b, 12, WHITE.stroke_width(6))))
                .map_err(err)?;
            chart
                .draw_series(std::iter::once(Cross::new(b, 10, BLACK.stroke_width(3))))
                .map_err(err)?;
        }
        colour_bar(&bar_area, &map.colour_label, scale)?;
        let note = format!(
            "colour: {} (red < 0 unstable, white 0, blue > 0; scale clipped at the 5th/95th percentiles, {} cell(s) beyond marked ≤/≥{}; grey: no trim)",
            map.colour_label,
            clipped.len(),
            if big || clipped.is_empty() { "" } else { " on the bar only" }
        );
        full.draw(&Text::new(
            note,
            (20, 738),
            ("sans-serif", 14).into_font().color(&BLACK.mix(0.75)),
        ))
        .map_err(err)?;
        full.draw(&Text::new(
            "black: unstable range (bisected); ×: best design",
            (20, 758),
            ("sans-serif", 14).into_font().color(&BLACK.mix(0.75)),
        ))
        .map_err(err)?;
        full.present().map_err(err)?;
    }
    Ok(svg)
}

/// A vertical colour bar from `lo` to `hi` with its title and ≤/≥ at its ends.
fn colour_bar(area: &DrawingArea<SVGBackend, plotters::coord::Shift>, title: &str, scale: Scale) -> Result<(), String> {
    let mut bar = ChartBuilder::on(area)
        .margin_top(70)
        .margin_bottom(72)
        .margin_left(10)
        .margin_right(10)
        .y_label_area_size(0)
        .right_y_label_area_size(70)
        .build_cartesian_2d(0.0..1.0, scale.lo..scale.hi)
        .map_err(err)?;
    let steps = 120;
    let dz = (scale.hi - scale.lo) / steps as f64;
    bar.draw_series((0..steps).map(|k| {
        let z0 = scale.lo + dz * k as f64;
        Rectangle::new(
            [(0.0, z0), (1.0, z0 + dz)],
            zeta_colour(Some(z0 + dz / 2.0), scale).filled(),
        )
    }))
    .map_err(err)?;
    let f = ticks::formatter(scale.lo, scale.hi, 6);
    bar.configure_mesh()
        .disable_x_axis()
        .disable_mesh()
        .y_labels(6)
        .y_label_formatter(&f)
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(err)?;
    bar.draw_series(std::iter::once(PathElement::new(
        vec![(0.0, 0.0), (1.0, 0.0)],
        BLACK.stroke_width(1),
    )))
    .map_err(err)?;
    let top = bar.backend_coord(&(0.0, scale.hi));
    let bottom = bar.backend_coord(&(0.0, scale.lo));
    let font = ("sans-serif", 15).into_font();
    let base = area.get_base_pixel();
    let at = |p: (i32, i32)| (p.0 - base.0, p.1 - base.1);
    area.draw(&Text::new(title.to_string(), at((top.0 - 4, top.1 - 58)), font.clone()))
        .map_err(err)?;
    area.draw(&Text::new(
        format!("≥ {}", f(&scale.hi)),
        at((top.0, top.1 - 30)),
        font.clone(),
    ))
    .map_err(err)?;
    area.draw(&Text::new(
        format!("≤ {}", f(&scale.lo)),
        at((bottom.0, bottom.1 + 12)),
        font,
    ))
    .map_err(err)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::Scale;

    #[test]
    fn one_divergent_cell_does_not_set_the_scale() {
        let mut cells: Vec<f64> = (0..48).map(|k| 0.01 + 0.001 * k as f64).collect();
        cells.push(-1.0);
        let s = Scale::robust(cells.iter().copied());
        assert!(s.hi < 0.06 && s.hi > 0.05, "{s:?}");
        assert!(s.lo > -0.1, "{s:?}");
        assert_eq!(s.clipped(-1.0), -1);
        assert_eq!(s.clipped(0.02), 0);
        assert_eq!(s.clipped(0.058), 1);
    }
}
