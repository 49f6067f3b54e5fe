//! Plain quantities against one variable (trim quantities against wind speed, a scan's
//! worst-case ζ against its parameter), in panels: one line with markers per [`Line`], its
//! legend at the right of the panel (outside the data area), an optional [`Floor`] (a
//! dashed line at a limit with the region below it shaded with [`UNSTABLE_FILL`], e.g.
//! safety factor 1 or ζ = 0) and optional [`Mark`]s (a black × with its label, placed by
//! [`labels::Placer`] inside the data area). [`draw_with_bands`] adds [`Bands`]: ranges of x
//! shaded with [`UNSTABLE_FILL`] between dashed [`BAND_EDGE`] edges in every panel (one legend
//! entry), across which every line is broken (drawn in separate pieces, never bridged).

use plotters::prelude::*;

use super::labels::{self, Placer};
use super::legend::{self, Entry};
use super::style::{draw_line, draw_markers, Dash};
use super::{err, ticks, PlotResult, DATA_AREA_FILL, UNSTABLE_FILL};

/// One curve in data units.
pub struct Line {
    pub label: String,
    pub color: RGBColor,
    pub dash: Dash,
    pub points: Vec<(f64, f64)>,
}

/// A limit: the line y = `value`, and the region below it shaded as unsafe/unstable.
pub struct Floor {
    pub value: f64,
    pub label: String,
}

/// A marked point (×) with its label.
pub struct Mark {
    pub at: (f64, f64),
    pub label: String,
}

pub struct LinePanel {
    pub title: String,
    pub y_label: String,
    pub lines: Vec<Line>,
    pub floor: Option<Floor>,
    pub marks: Vec<Mark>,
}

/// Ranges of x where the lines' quantities do not exist (e.g. the wind speeds without a
/// stationary response), shaded in every panel with one legend entry.
pub struct Bands {
    /// (from, to) in x data units.
    pub ranges: Vec<(f64, f64)>,
    pub label: String,
}

/// The colour of a band's edges and of its legend entry.
pub const BAND_EDGE: RGBColor = RGBColor(200, 90, 80);

/// The pieces of a line: a new piece starts wherever a band overlaps the span between two
/// consecutive points.
pub fn pieces(points: &[(f64, f64)], bands: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = vec![];
    let mut current: Vec<(f64, f64)> = vec![];
    for &p in points {
        if let Some(&last) = current.last() {
            let (lo, hi) = if last.0 <= p.0 { (last.0, p.0) } else { (p.0, last.0) };
            if bands.iter().any(|&(a, b)| a.min(b) <= hi && a.max(b) >= lo) {
                out.push(std::mem::take(&mut current));
            }
        }
        current.push(p);
    }
    if !current.is_empty() {
        out.push(current);
    }
    out
}

const PLOT_W: u32 = 540;
const LABEL_FONT: f64 = 15.0;

/// The padded range of the finite values (a non-finite one, such as the safety factor ∞
/// of a rope without a break strength, is not drawn: an infinite axis has no ticks).
fn range(values: impl Iterator<Item = f64>, include: Option<f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.chain(include).filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.08).max(1e-3 * hi.abs().max(1.0));
    (lo - pad, hi + pad)
}

/// The points with both coordinates finite: the ones a panel draws.
fn finite(points: &[(f64, f64)]) -> impl Iterator<Item = (f64, f64)> + '_ {
    points.iter().copied().filter(|p| p.0.is_finite() && p.1.is_finite())
}

/// Draw the panels in `columns` columns; every panel shares the x axis label.
pub fn draw(title: &str, x_label: &str, panels: &[LinePanel], columns: usize) -> PlotResult {
    draw_with_bands(title, x_label, panels, columns, None)
}

/// [`draw`] with `bands` shaded in every panel and the lines broken across them.
pub fn draw_with_bands(
    title: &str,
    x_label: &str,
    panels: &[LinePanel],
    columns: usize,
    bands: Option<&Bands>,
) -> PlotResult {
    let ranges: &[(f64, f64)] = bands.map(|b| b.ranges.as_slice()).unwrap_or(&[]);
    let columns = columns.clamp(1, panels.len().max(1));
    let rows = panels.len().div_ceil(columns).max(1);
    let band_label = bands.filter(|b| !b.ranges.is_empty()).map(|b| b.label.as_str());
    let legend_w = panels
        .iter()
        .map(|p| {
            legend::width(
                &p.lines
                    .iter()
                    .map(|l| l.label.as_str())
                    .chain(band_label)
                    .collect::<Vec<_>>(),
            )
        })
        .max()
        .unwrap_or(0);
    let panel_w = PLOT_W + legend_w + 20;
    let most = panels
        .iter()
        .map(|p| p.lines.len() + usize::from(band_label.is_some()))
        .max()
        .unwrap_or(0) as u32;
    let panel_h = 380.max(22 * most + 80);
    let (w, h) = (panel_w * columns as u32, 60 + panel_h * rows as u32);
    let mut svg = String::new();
    {
        let full = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        full.fill(&WHITE).map_err(err)?;
        let root = full.titled(title, ("sans-serif", 26)).map_err(err)?;
        let areas = root.split_evenly((rows, columns));
        for (panel, area) in panels.iter().zip(areas.iter()) {
            let (area, legend_area) = area.split_horizontally(PLOT_W);
            let all = || panel.lines.iter().flat_map(|l| finite(&l.points));
            let band_x = ranges.iter().flat_map(|&(a, b)| [a, b]);
            let (x0, x1) = range(all().map(|p| p.0).chain(band_x), None);
            let (y0, y1) = range(all().map(|p| p.1), panel.floor.as_ref().map(|f| f.value));
            let mut chart = panel_chart(&area, &panel.title, x0..x1, y0..y1)?;
            let xf = ticks::formatter(x0, x1, 8);
            let yf = ticks::formatter(y0, y1, 8);
            draw_mesh(
                &mut chart,
                Axis {
                    desc: x_label,
                    labels: 8,
                    formatter: &xf,
                },
                Axis {
                    desc: &panel.y_label,
                    labels: 8,
                    formatter: &yf,
                },
            )?;
            let mut entries: Vec<Entry> = vec![];
            if let Some(f) = &panel.floor {
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(x0, y0), (x1, f.value.max(y0))],
                        UNSTABLE_FILL.filled(),
                    )))
                    .map_err(err)?;
                chart
                    .draw_series(DashedLineSeries::new(
                        vec![(x0, f.value), (x1, f.value)],
                        6,
                        4,
                        BLACK.stroke_width(2),
                    ))
                    .map_err(err)?;
                entries.push(Entry {
                    label: &f.label,
                    color: BLACK,
                    dash: Dash::Dashed,
                    marker: false,
                });
            }
            if let Some(b) = bands.filter(|b| !b.ranges.is_empty()) {
                for &(a, c) in &b.ranges {
                    chart
                        .draw_series(std::iter::once(Rectangle::new(
                            [(a, y0), (c, y1)],
                            UNSTABLE_FILL.filled(),
                        )))
                        .map_err(err)?;
                    for x in [a, c] {
                        chart
                            .draw_series(DashedLineSeries::new(
                                vec![(x, y0), (x, y1)],
                                4,
                                4,
                                BAND_EDGE.stroke_width(1),
                            ))
                            .map_err(err)?;
                    }
                }
                entries.push(Entry {
                    label: &b.label,
                    color: BAND_EDGE,
                    dash: Dash::Dashed,
                    marker: false,
                });
            }
            for l in &panel.lines {
                let points: Vec<(f64, f64)> = finite(&l.points).collect();
                for piece in pieces(&points, ranges) {
                    draw_line(&mut chart, piece, l.dash, l.color)?;
                }
                draw_markers(&mut chart, &points, 3, l.dash, l.color)?;
                entries.push(Entry {
                    label: &l.label,
                    color: l.color,
                    dash: l.dash,
                    marker: true,
                });
            }
            let (px, py) = chart.plotting_area().get_pixel_range();
            let mut placer = Placer::new((px.start as f64, py.start as f64, px.end as f64, py.end as f64));
            for m in &panel.marks {
                chart
                    .draw_series(std::iter::once(Cross::new(m.at, 9, BLACK.stroke_width(3))))
                    .map_err(err)?;
                let p = chart.backend_coord(&m.at);
                let around = labels::around(&m.label, LABEL_FONT, p);
                let candidates = [around[1], around[3], around[0], around[2]];
                if let Some(at) = placer.place(&m.label, LABEL_FONT, &candidates) {
                    full.draw(&Text::new(m.label.clone(), at, ("sans-serif", LABEL_FONT).into_font()))
                        .map_err(err)?;
                }
            }
            legend::draw(&legend_area, (0, 50), &entries)?;
        }
        full.present().map_err(err)?;
    }
    Ok(svg)
}

/// A panel's chart in the style every panel plot of the reports keeps (its caption, margins
/// and label areas; the data area filled with [`DATA_AREA_FILL`]), on linear axes over
/// `x` × `y` (the log–log spectra pass log₁₀ values).
pub(super) fn panel_chart<'a, 'b>(
    area: &'a DrawingArea<SVGBackend<'b>, plotters::coord::Shift>,
    caption: &str,
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
) -> Result<
    ChartContext<
        'a,
        SVGBackend<'b>,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    String,
> {
    let chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 20))
        .margin(12)
        .margin_right(24)
        .x_label_area_size(52)
        .y_label_area_size(92)
        .build_cartesian_2d(x, y)
        .map_err(err)?;
    chart.plotting_area().fill(&DATA_AREA_FILL).map_err(err)?;
    Ok(chart)
}

/// One axis of [`draw_mesh`]: its description, number of labels and their formatter.
pub(super) struct Axis<'a> {
    pub desc: &'a str,
    pub labels: usize,
    pub formatter: &'a dyn Fn(&f64) -> String,
}

/// The mesh of a [`panel_chart`] in the same style: the axes' descriptions and labels, no
/// light grid lines.
pub(super) fn draw_mesh(
    chart: &mut ChartContext<
        SVGBackend,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    x: Axis,
    y: Axis,
) -> Result<(), String> {
    chart
        .configure_mesh()
        .x_desc(x.desc)
        .y_desc(y.desc)
        .x_labels(x.labels)
        .y_labels(y.labels)
        .x_label_formatter(x.formatter)
        .y_label_formatter(y.formatter)
        .axis_desc_style(("sans-serif", 17))
        .label_style(("sans-serif", 15))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(err)
}
