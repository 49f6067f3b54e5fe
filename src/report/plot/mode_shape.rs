//! Mode shapes of one block: a row per named mode, a column per chosen speed. Each cell
//! has the tether's displacement envelope (the amplitude of each node's displacement,
//! normalized, against the position along the tether s/L, 0 at the anchor and 1 at the
//! attachment point; drawn upright like the tether) and bars for the aerostat's motion:
//! c.m. translation amplitudes x, y, z and rotation amplitudes φ, θ, ψ times the
//! attachment lever |r₁|, on the same normalized scale ([`super::shapes`]).

use plotters::coord::Shift;
use plotters::prelude::*;

use super::shapes::ModeShape;
use super::{color, err, PlotResult, DATA_AREA_FILL};

const CELL: (u32, u32) = (600, 300);
const BARS: [&str; 6] = ["x", "y", "z", "ℓφ", "ℓθ", "ℓψ"];

fn cell(area: &DrawingArea<SVGBackend, Shift>, m: &ModeShape, k: usize) -> Result<(), String> {
    let area = area
        .titled(
            &format!(
                "{}{}, U = {} m/s",
                m.key,
                if m.resolved { "" } else { " (unresolved)" },
                m.wind_speed
            ),
            ("sans-serif", 18),
        )
        .map_err(err)?;
    let (left, right) = area.split_horizontally(CELL.0 / 2);
    let c = color(k);
    let mut chart = ChartBuilder::on(&left)
        .margin(8)
        .margin_right(16)
        .x_label_area_size(42)
        .y_label_area_size(56)
        .build_cartesian_2d(0.0..1.08, 0.0..1.0)
        .map_err(err)?;
    chart.plotting_area().fill(&DATA_AREA_FILL).map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("node amplitude (max 1)")
        .y_desc("s/L")
        .x_labels(3)
        .y_labels(3)
        .x_label_formatter(&|v| format!("{v:.1}"))
        .y_label_formatter(&|v| format!("{v:.1}"))
        .axis_desc_style(("sans-serif", 15))
        .label_style(("sans-serif", 13))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(err)?;
    let upright: Vec<(f64, f64)> = m.envelope.iter().map(|&(s, a)| (a, s)).collect();
    let mut band = upright.clone();
    band.push((0.0, 1.0));
    band.push((0.0, 0.0));
    chart
        .draw_series(std::iter::once(Polygon::new(band, c.mix(0.2).filled())))
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(upright.clone(), c.stroke_width(2)))
        .map_err(err)?;
    chart
        .draw_series(upright.iter().map(|&p| Circle::new(p, 3, c.filled())))
        .map_err(err)?;
    let mut bars = ChartBuilder::on(&right)
        .margin(8)
        .margin_right(12)
        .x_label_area_size(42)
        .y_label_area_size(48)
        .build_cartesian_2d(-0.5..5.5, 0.0..1.08)
        .map_err(err)?;
    bars.plotting_area().fill(&DATA_AREA_FILL).map_err(err)?;
    let name = |v: &f64| {
        let k = v.round();
        if (v - k).abs() < 1e-6 && (0.0..6.0).contains(&k) {
            BARS[k as usize].to_string()
        } else {
            String::new()
        }
    };
    bars.configure_mesh()
        .x_desc("aerostat (max 1)")
        .x_labels(7)
        .y_labels(3)
        .x_label_formatter(&name)
        .y_label_formatter(&|v| format!("{v:.1}"))
        .axis_desc_style(("sans-serif", 15))
        .label_style(("sans-serif", 13))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(err)?;
    bars.draw_series(m.aerostat.iter().enumerate().map(|(j, &v)| {
        let x = j as f64;
        Rectangle::new([(x - 0.35, 0.0), (x + 0.35, v)], c.filled())
    }))
    .map_err(err)?;
    Ok(())
}

/// The figure: `modes` of one block, drawn in rows (the order of first appearance) and
/// columns (`speeds`); a missing (mode, speed) leaves its cell empty.
pub fn draw(title: &str, modes: &[ModeShape], speeds: &[f64]) -> PlotResult {
    let mut names: Vec<&str> = vec![];
    for m in modes {
        if !names.contains(&m.name.as_str()) {
            names.push(&m.name);
        }
    }
    let columns = speeds.len().max(1);
    let rows = names.len().max(1);
    let mut svg = String::new();
    {
        let full =
            SVGBackend::with_string(&mut svg, (CELL.0 * columns as u32, 60 + CELL.1 * rows as u32)).into_drawing_area();
        full.fill(&WHITE).map_err(err)?;
        let root = full.titled(title, ("sans-serif", 24)).map_err(err)?;
        let areas = root.split_evenly((rows, columns));
        for (r, name) in names.iter().enumerate() {
            for (col, u) in speeds.iter().enumerate() {
                if let Some(m) = modes.iter().find(|m| m.name == *name && m.wind_speed == *u) {
                    cell(&areas[r * columns + col], m, r)?;
                }
            }
        }
        full.present().map_err(err)?;
    }
    Ok(svg)
}
