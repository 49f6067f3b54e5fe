//! A legend drawn in its own area beside the plotting area (never over the data): a framed
//! box, one row per series with a line sample in the series' colour and dash pattern, its
//! marker and its label.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::labels::pixel_size;
use super::style::{draw_pixel_marker, pattern, Dash};
use super::{err, LEGEND_FILL};

/// One legend row.
pub struct Entry<'a> {
    pub label: &'a str,
    pub color: RGBColor,
    pub dash: Dash,
    pub marker: bool,
}

/// One row per series, with its line style and a marker.
pub fn series_entries<'a>(series: &'a [super::Series], dash: &[Dash]) -> Vec<Entry<'a>> {
    series
        .iter()
        .zip(dash)
        .map(|(s, &d)| Entry {
            label: &s.label,
            color: s.color,
            dash: d,
            marker: true,
        })
        .collect()
}

pub const FONT: f64 = 16.0;
const ROW: i32 = 22;

/// The width a legend of these labels needs, in pixels.
pub fn width(labels: &[&str]) -> u32 {
    let chars = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0);
    (0.6 * pixel_size(FONT) * chars as f64) as u32 + 60
}

/// Draw the legend with its top-left corner at `at` of `area`.
pub fn draw(area: &DrawingArea<SVGBackend, Shift>, at: (i32, i32), entries: &[Entry]) -> Result<(), String> {
    if entries.is_empty() {
        return Ok(());
    }
    let labels: Vec<&str> = entries.iter().map(|e| e.label).collect();
    let w = width(&labels) as i32;
    let h = ROW * entries.len() as i32 + 10;
    let (x, y) = at;
    area.draw(&Rectangle::new([(x, y), (x + w, y + h)], LEGEND_FILL.filled()))
        .map_err(err)?;
    area.draw(&Rectangle::new([(x, y), (x + w, y + h)], BLACK.mix(0.4)))
        .map_err(err)?;
    for (k, e) in entries.iter().enumerate() {
        let cy = y + 5 + ROW * k as i32 + ROW / 2;
        let (x0, x1) = (x + 8, x + 38);
        match pattern(e.dash) {
            None => area
                .draw(&PathElement::new(vec![(x0, cy), (x1, cy)], e.color.stroke_width(2)))
                .map_err(err)?,
            Some((on, off)) => {
                let mut s = x0;
                while s < x1 {
                    let t = (s + on as i32).min(x1);
                    area.draw(&PathElement::new(vec![(s, cy), (t, cy)], e.color.stroke_width(2)))
                        .map_err(err)?;
                    s = t + off as i32;
                }
            }
        }
        if e.marker {
            draw_pixel_marker(area, (x0 + 15, cy), 4, e.dash, e.color)?;
        }
        area.draw(&Text::new(
            e.label.to_string(),
            (x + 46, cy - (pixel_size(FONT) / 2.0) as i32),
            ("sans-serif", FONT).into_font(),
        ))
        .map_err(err)?;
    }
    Ok(())
}
