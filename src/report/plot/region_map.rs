//! A map over two design parameters with the stable region marked (`scan --response`): a
//! colour per cell, either the damping ratio ζ [–] on the stability maps' diverging scale
//! ([`heatmap::zeta_colour`], robust ends) or a non-negative magnitude (an rms) on a
//! sequential scale from white (the smallest value) to dark purple (the largest) with its
//! colour bar; the unstable cells hatched (an unstable design has no stationary response:
//! its rms cells have no value and are filled with [`UNSTABLE_FILL`]); the boundary of the
//! stable region drawn in black along the cell edges between a stable cell and one that is
//! not; grey: no value for another reason (no trim); × on the best design.

use plotters::prelude::*;

use super::heatmap::{edges, zeta_colour, Scale};
use super::lines::BAND_EDGE;
use super::{err, ticks, PlotResult, UNSTABLE_FILL};

/// How the cells are coloured.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Colours {
    /// ζ: red below 0, white at 0, blue above.
    Zeta,
    /// A non-negative magnitude: white (smallest) to dark purple (largest).
    Magnitude,
}

/// The map: `cells[ix][iy]` and `stable[ix][iy]` over `xs` × `ys`.
pub struct RegionMap<'a> {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    /// The colour bar's title, e.g. "in-plane error rms [m]".
    pub colour_label: String,
    pub xs: &'a [f64],
    pub ys: &'a [f64],
    pub cells: Vec<Vec<Option<f64>>>,
    /// Some(true): stable; Some(false): unstable (hatched); None: unknown (no trim).
    pub stable: Vec<Vec<Option<bool>>>,
    pub colours: Colours,
    pub best: Option<(f64, f64)>,
}

/// The sequential colour of `t` in [0, 1].
fn sequential(t: f64) -> RGBColor {
    let t = t.clamp(0.0, 1.0);
    let mix = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * t).round() as u8;
    RGBColor(mix(255, 70), mix(255, 20), mix(255, 120))
}

/// The magnitude scale's ends: the finite values' minimum and maximum (apart by at least
/// 1e-12 relative).
fn magnitude_range(cells: &[Vec<Option<f64>>]) -> (f64, f64) {
    let (lo, hi) = cells
        .iter()
        .flatten()
        .flatten()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = (1e-12 * hi.abs()).max(f64::MIN_POSITIVE);
    if hi - lo < pad {
        (lo - pad, hi + pad)
    } else {
        (lo, hi)
    }
}

const MAP_W: u32 = 820;
const BAR_W: u32 = 190;

pub fn draw(map: &RegionMap) -> PlotResult {
    let (xe, ye) = (edges(map.xs), edges(map.ys));
    let zeta_scale = Scale::robust(map.cells.iter().flatten().flatten().copied());
    let (lo, hi) = magnitude_range(&map.cells);
    let colour = |v: Option<f64>, stable: Option<bool>| match (v, map.colours) {
        (Some(z), Colours::Zeta) => zeta_colour(Some(z), zeta_scale),
        (Some(m), Colours::Magnitude) => sequential((m - lo) / (hi - lo)),
        (None, _) if stable == Some(false) => UNSTABLE_FILL,
        (None, _) => RGBColor(160, 160, 160),
    };
    let stable_at = |ix: usize, iy: usize| map.stable[ix][iy] == Some(true);
    let mut svg = String::new();
    {
        let full = SVGBackend::with_string(&mut svg, (MAP_W + BAR_W, 760)).into_drawing_area();
        full.fill(&WHITE).map_err(err)?;
        let root = full.titled(&map.title, ("sans-serif", 24)).map_err(err)?;
        let (body, _) = root.split_vertically(660);
        let (left, bar_area) = body.split_horizontally(MAP_W);
        let (x0, x1, y0, y1) = (xe[0], xe[xe.len() - 1], ye[0], ye[ye.len() - 1]);
        let mut chart = ChartBuilder::on(&left)
            .margin(16)
            .x_label_area_size(56)
            .y_label_area_size(80)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        let (xf, yf) = (ticks::formatter(x0, x1, 10), ticks::formatter(y0, y1, 10));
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
        for (ix, column) in map.cells.iter().enumerate() {
            for (iy, v) in column.iter().enumerate() {
                let s = map.stable[ix][iy];
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(xe[ix], ye[iy]), (xe[ix + 1], ye[iy + 1])],
                        colour(*v, s).filled(),
                    )))
                    .map_err(err)?;
                if s == Some(false) {
                    // Hatching: three diagonals across the cell.
                    let (dx, dy) = (xe[ix + 1] - xe[ix], ye[iy + 1] - ye[iy]);
                    for f in [0.25, 0.5, 0.75] {
                        let (a, b) = if f <= 0.5 {
                            ((xe[ix], ye[iy] + 2.0 * f * dy), (xe[ix] + 2.0 * f * dx, ye[iy]))
                        } else {
                            (
                                (xe[ix] + (2.0 * f - 1.0) * dx, ye[iy + 1]),
                                (xe[ix + 1], ye[iy] + (2.0 * f - 1.0) * dy),
                            )
                        };
                        chart
                            .draw_series(std::iter::once(PathElement::new(vec![a, b], BAND_EDGE.stroke_width(2))))
                            .map_err(err)?;
                    }
                }
            }
        }
        // The stable region's boundary: the edges between a stable cell and one that is not.
        let (nx, ny) = (map.xs.len(), map.ys.len());
        let mut boundary: Vec<[(f64, f64); 2]> = vec![];
        for ix in 0..nx {
            for iy in 0..ny {
                if ix + 1 < nx && stable_at(ix, iy) != stable_at(ix + 1, iy) {
                    boundary.push([(xe[ix + 1], ye[iy]), (xe[ix + 1], ye[iy + 1])]);
                }
                if iy + 1 < ny && stable_at(ix, iy) != stable_at(ix, iy + 1) {
                    boundary.push([(xe[ix], ye[iy + 1]), (xe[ix + 1], ye[iy + 1])]);
                }
            }
        }
        for seg in &boundary {
            chart
                .draw_series(std::iter::once(PathElement::new(seg.to_vec(), BLACK.stroke_width(4))))
                .map_err(err)?;
        }
        if let Some(b) = map.best {
            chart
                .draw_series(std::iter::once(Cross::new(b, 12, WHITE.stroke_width(6))))
                .map_err(err)?;
            chart
                .draw_series(std::iter::once(Cross::new(b, 10, BLACK.stroke_width(3))))
                .map_err(err)?;
        }
        let (blo, bhi, bar_colour): (f64, f64, Box<dyn Fn(f64) -> RGBColor>) = match map.colours {
            Colours::Zeta => (
                zeta_scale.lo,
                zeta_scale.hi,
                Box::new(move |z| zeta_colour(Some(z), zeta_scale)),
            ),
            Colours::Magnitude => (lo, hi, Box::new(move |m| sequential((m - lo) / (hi - lo)))),
        };
        colour_bar(&bar_area, &map.colour_label, blo, bhi, &*bar_colour)?;
        let scale_note = match map.colours {
            Colours::Zeta => "red < 0 unstable, white 0, blue > 0; clipped at the 5th/95th percentiles",
            Colours::Magnitude => "white: smallest, purple: largest",
        };
        full.draw(&Text::new(
            format!("colour: {} ({scale_note}); grey: no value (no trim)", map.colour_label),
            (20, 716),
            ("sans-serif", 14).into_font().color(&BLACK.mix(0.75)),
        ))
        .map_err(err)?;
        full.draw(&Text::new(
            "hatched: unstable (no stationary response); black line: boundary of the stable region; ×: best design",
            (20, 738),
            ("sans-serif", 14).into_font().color(&BLACK.mix(0.75)),
        ))
        .map_err(err)?;
        full.present().map_err(err)?;
    }
    Ok(svg)
}

/// A vertical colour bar from `lo` to `hi` with its title.
fn colour_bar(
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    title: &str,
    lo: f64,
    hi: f64,
    colour: &dyn Fn(f64) -> RGBColor,
) -> Result<(), String> {
    let mut bar = ChartBuilder::on(area)
        .margin_top(70)
        .margin_bottom(72)
        .margin_left(10)
        .margin_right(10)
        .y_label_area_size(0)
        .right_y_label_area_size(80)
        .build_cartesian_2d(0.0..1.0, lo..hi)
        .map_err(err)?;
    let steps = 120;
    let dz = (hi - lo) / steps as f64;
    bar.draw_series((0..steps).map(|k| {
        let z0 = lo + dz * k as f64;
        Rectangle::new([(0.0, z0), (1.0, z0 + dz)], colour(z0 + dz / 2.0).filled())
    }))
    .map_err(err)?;
    let f = ticks::formatter(lo, hi, 6);
    bar.configure_mesh()
        .disable_x_axis()
        .disable_mesh()
        .y_labels(6)
        .y_label_formatter(&f)
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(err)?;
    let top = bar.backend_coord(&(0.0, hi));
    let base = area.get_base_pixel();
    area.draw(&Text::new(
        title.to_string(),
        (top.0 - 4 - base.0, top.1 - 40 - base.1),
        ("sans-serif", 15).into_font(),
    ))
    .map_err(err)?;
    Ok(())
}
