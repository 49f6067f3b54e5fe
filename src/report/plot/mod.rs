//! SVG plots with plotters (SVG backend only: text is written as `<text>` elements, so no
//! font library is needed). A plot is drawn into a string and written with the rest of a
//! report.
//!
//! - [`root_locus`]: eigenvalues in the complex plane, one branch per tracked mode;
//! - [`curves`]: a quantity (ζ, τ) against wind speed, in panels;
//! - [`curves`] with [`curves::Quantity::Frequency`]: the Campbell diagram (ω_n against U);
//! - [`lines`]: plain quantities against one variable ([`trim_plot`]: the trim against U);
//! - [`tether_shape`]: the tether at each trim; [`mode_shape`]: the named modes' shapes,
//!   from the data of [`shapes`];
//! - [`heatmap`]: stability maps of a design scan; [`response`]: time responses;
//! - [`spectra`]: a gust response's output PSDs and gust transfer functions (log–log).
//!
//! Conventions every plot keeps (the tests read them from the SVG): the plotting (data)
//! area is filled with [`DATA_AREA_FILL`]; legends are boxes filled with [`LEGEND_FILL`]
//! beside the data area, never on it; unstable regions (σ > 0, ζ < 0, unstable wind-speed
//! ranges) are shaded with [`UNSTABLE_FILL`]; labels inside a data area are placed by
//! [`labels::Placer`] so that no two overlap.

pub mod clip;
pub mod curves;
pub mod flag_bands;
pub mod heatmap;
pub mod labels;
pub mod legend;
pub mod lines;
pub mod mode_shape;
pub mod network;
pub mod region_map;
pub mod response;
pub mod root_locus;
pub mod shapes;
pub mod spectra;
pub mod style;
pub mod tether_shape;
pub mod ticks;
pub mod trim_plot;
pub mod units;

use plotters::style::RGBColor;

/// One curve: a label, a colour and its points.
#[derive(Debug, Clone)]
pub struct Series {
    pub label: String,
    pub color: RGBColor,
    pub points: Vec<SeriesPoint>,
}

#[derive(Debug, Clone, Copy)]
pub struct SeriesPoint {
    pub wind_speed: f64,
    pub sigma: f64,
    pub omega_d: f64,
    pub zeta: Option<f64>,
    pub period: Option<f64>,
    /// Whether the point counts for the least-damped choice, as in the reports' ranking:
    /// resolved by the chain (`Mode::resolved`) and not neutral (at U = 0 every mode is
    /// undamped aerodynamically). Other points are drawn but never make their branch the
    /// critical one.
    pub ranked: bool,
}

/// Tableau-10 qualitative colours: distinct in print and for most colour-blind readers.
pub const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Background of every data area.
pub const DATA_AREA_FILL: RGBColor = RGBColor(252, 252, 252);
/// Background of every legend box.
pub const LEGEND_FILL: RGBColor = RGBColor(254, 254, 254);
/// Shading of unstable regions.
pub const UNSTABLE_FILL: RGBColor = RGBColor(253, 222, 218);

pub fn color(k: usize) -> RGBColor {
    PALETTE[k % PALETTE.len()]
}

/// `#rrggbb` of a colour, as plotters writes it into the SVG.
pub fn hex(c: &RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

/// Errors of drawing are plotters' own; they become report errors upstream.
pub type PlotResult = Result<String, String>;

fn err<E: std::fmt::Debug>(e: E) -> String {
    format!("{e:?}")
}
