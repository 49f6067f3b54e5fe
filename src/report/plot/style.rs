//! Line style and marker of a series: the colour comes with the series; when a panel holds
//! more series than the palette has colours, the repeats of a colour get the next dash
//! pattern and marker (solid + circle, dashed + triangle, dotted + square), so every
//! (colour, style) pair in a panel is distinct.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{err, Series};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Dash {
    Solid,
    Dashed,
    Dotted,
}

/// The style of each series of a panel, in order.
pub fn dashes(series: &[Series]) -> Vec<Dash> {
    series
        .iter()
        .enumerate()
        .map(|(k, s)| {
            let repeats = series[..k].iter().filter(|o| o.color == s.color).count();
            [Dash::Solid, Dash::Dashed, Dash::Dotted][repeats % 3]
        })
        .collect()
}

/// Markers of this style at data points.
pub fn draw_markers<X, Y>(
    chart: &mut ChartContext<'_, SVGBackend<'_>, Cartesian2d<X, Y>>,
    pts: &[(f64, f64)],
    r: i32,
    dash: Dash,
    color: RGBColor,
) -> Result<(), String>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let it = pts.iter().copied();
    match dash {
        Dash::Solid => chart.draw_series(it.map(|p| Circle::new(p, r, color.filled()))),
        Dash::Dashed => chart.draw_series(it.map(|p| TriangleMarker::new(p, r + 1, color.filled()))),
        Dash::Dotted => {
            chart.draw_series(it.map(|p| EmptyElement::at(p) + Rectangle::new([(-r, -r), (r, r)], color.filled())))
        }
    }
    .map(|_| ())
    .map_err(err)
}

/// A marker of this style at a pixel position of an area.
pub fn draw_pixel_marker(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    p: (i32, i32),
    r: i32,
    dash: Dash,
    color: RGBColor,
) -> Result<(), String> {
    match dash {
        Dash::Solid => area.draw(&Circle::new(p, r, color.filled())),
        Dash::Dashed => area.draw(&TriangleMarker::new(p, r + 1, color.filled())),
        Dash::Dotted => area.draw(&(EmptyElement::at(p) + Rectangle::new([(-r, -r), (r, r)], color.filled()))),
    }
    .map_err(err)
}

/// Line pieces in this style.
pub fn draw_line<X, Y>(
    chart: &mut ChartContext<'_, SVGBackend<'_>, Cartesian2d<X, Y>>,
    line: Vec<(f64, f64)>,
    dash: Dash,
    color: RGBColor,
) -> Result<(), String>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    match pattern(dash) {
        None => chart.draw_series(LineSeries::new(line, color.stroke_width(2))),
        Some((on, off)) => chart.draw_series(DashedLineSeries::new(line, on, off, color.stroke_width(2))),
    }
    .map(|_| ())
    .map_err(err)
}

/// (dash length, gap) in pixels; `None` for a solid line.
pub fn pattern(dash: Dash) -> Option<(u32, u32)> {
    match dash {
        Dash::Solid => None,
        Dash::Dashed => Some((8, 5)),
        Dash::Dotted => Some((2, 4)),
    }
}
