//! Gust-response spectra (RESPONSE.md sections 4 and 9): the one-sided output PSDs per Hz
//! and the gust transfer functions, sampled on one frequency grid and drawn log–log.
//!
//! - **PSD**: `S(f) = 2π Φ(2πf)` [unit²/Hz], Φ the one-sided PSD per rad/s of
//!   [`ModalTransfer::output_psd`] (`H_n H_nᴴ/π`, unit-intensity noise), so `∫₀^∞ S df = σ²`.
//!   One panel per kind of output ([`panel_of`]: positions, payload errors, attitudes, air
//!   angles, airspeed, tensions); each panel marks, by a vertical grey line labelled with
//!   the mode's name, `f_n = ω_n/2π` of every mode carrying ≥ [`MARKER_SHARE`] of the
//!   variance of one of its outputs (the response's modal shares, their absolute value).
//! - **Transfer**: `|H_g(j2πf)|` [unit/(m/s)] from each gust velocity u, v, w at the body
//!   stations (the aerostat, and the payload P of a network; element stations are left out)
//!   to the main outputs ([`main_outputs`]), one panel per output.
//! - **Grid** ([`grid`], in rad/s): log-spaced ([`BASE_POINTS`]) from 1e-3 × the slowest to
//!   10 × the fastest mode that matters (one with a listed share, ≥ 1 %, of some output;
//!   every mode when there are no shares), widened to 1/100 and 10 × the filters' corners
//!   1/τ, plus points spaced `ζω_n/4` over `ω_n ± 4ζω_n` at each light pole (ζ < 0.2) that
//!   matters, lightest first, [`MAX_POINTS`] in all, so that resonance peaks are drawn.
//! - **Evaluation**: through the analysis' modal basis ([`ModalTransfer`]); when the modes
//!   do not span the state (frozen rotation), by a dense complex solve of `(jωI − A_a)`.
//!
//! Axes are log10 of the values with decade labels ([`ticks::decade`]); a panel's y axis
//! spans at most [`DECADES`] decades below its largest value (lower values are clipped).

use nalgebra::{Complex, DMatrix};
use plotters::prelude::*;

use super::labels::Placer;
use super::legend::{self, Entry};
use super::lines::{draw_mesh, panel_chart, Axis};
use super::style::{draw_line, Dash};
use super::{clip, color, err, ticks, PlotResult};
use crate::analysis::Analysis;
use crate::linearize::BlockKind;
use crate::response::augmented::Augmented;
use crate::response::modal_basis::modal_basis;
use crate::response::transfer::ModalTransfer;
use crate::response::{OutputStatistics, Response};

type C64 = Complex<f64>;

/// Log-spaced points of the grid.
pub const BASE_POINTS: usize = 300;
/// The most points of the grid, refinement included.
pub const MAX_POINTS: usize = 600;
/// Refinement points per light pole (at most).
pub const POLE_POINTS: usize = 33;
/// A pole with ζ below this is refined.
pub const LIGHT_DAMPING: f64 = 0.2;
/// A mode is marked in a panel when it carries this fraction of one output's variance.
pub const MARKER_SHARE: f64 = 0.05;
/// Decades a panel's y axis spans at most.
pub const DECADES: f64 = 8.0;
/// Colour of the mode-frequency lines.
pub const MARKER_COLOR: RGBColor = RGBColor(110, 110, 110);

/// A mode's frequency line in a panel.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeMarker {
    pub label: String,
    /// f_n [Hz].
    pub frequency: f64,
}

/// A panel of PSDs: outputs of one kind and unit.
#[derive(Debug, Clone)]
pub struct PsdPanel {
    pub title: String,
    pub unit: String,
    /// Indices into [`Spectra::outputs`].
    pub outputs: Vec<usize>,
    pub markers: Vec<ModeMarker>,
}

/// One output's PSD on the grid.
#[derive(Debug, Clone)]
pub struct OutputSpectrum {
    pub name: String,
    pub unit: String,
    /// S(f) [unit²/Hz] at [`Spectra::frequencies`].
    pub psd: Vec<f64>,
}

/// |H_g| from each body station's gust components to one output.
#[derive(Debug, Clone)]
pub struct TransferPanel {
    pub output: String,
    pub unit: String,
    /// (`<station>.u` …, |H| [unit/(m/s)] at [`Spectra::frequencies`]).
    pub curves: Vec<(String, Vec<f64>)>,
}

/// Everything the two plots draw.
#[derive(Debug, Clone)]
pub struct Spectra {
    /// f [Hz], increasing.
    pub frequencies: Vec<f64>,
    pub outputs: Vec<OutputSpectrum>,
    pub panels: Vec<PsdPanel>,
    pub transfers: Vec<TransferPanel>,
}

/// The panel of an output: (order, title).
pub fn panel_of(name: &str, unit: &str) -> (usize, &'static str) {
    let last = name.rsplit('.').next().unwrap_or(name);
    match unit {
        "m" if name.starts_with("payload.out_of_plane") || name.starts_with("payload.in_plane") => {
            (1, "payload focal-plane errors")
        }
        "m" => (0, "positions"),
        "deg" if ["phi", "theta", "psi"].contains(&last) => (2, "attitudes"),
        "deg" => (3, "air angles"),
        "m/s" => (4, "airspeed"),
        "N" => (5, "tensions"),
        _ => (6, "other outputs"),
    }
}

/// The outputs of the transfer plot: a network's payload errors and its leash tension, else
/// the aerostat's position and the top tension.
pub fn main_outputs(outputs: &[OutputStatistics]) -> Vec<usize> {
    let network = [
        "payload.out_of_plane",
        "payload.in_plane.azimuthal",
        "payload.in_plane.zenithal",
        "leash.tension",
    ];
    let single = ["aerostat.x", "aerostat.y", "aerostat.z", "tether.top_tension"];
    let names: &[&str] = if outputs.iter().any(|o| o.name == network[0]) {
        &network
    } else {
        &single
    };
    names
        .iter()
        .filter_map(|n| outputs.iter().position(|o| o.name == *n))
        .collect()
}

/// The frequency grid [rad/s] for poles (ω_n, ζ) that matter and filter corners 1/τ
/// (module docs).
pub fn grid(poles: &[(f64, Option<f64>)], corners: &[f64]) -> Vec<f64> {
    let omegas = poles.iter().map(|p| p.0).filter(|w| *w > 0.0 && w.is_finite());
    let (slow, fast) = omegas.fold((f64::INFINITY, 0.0_f64), |(a, b), w| (a.min(w), b.max(w)));
    let corners = corners.iter().copied().filter(|c| *c > 0.0 && c.is_finite());
    let (c_lo, c_hi) = corners.fold((f64::INFINITY, 0.0_f64), |(a, b), c| (a.min(c), b.max(c)));
    let lo = (1e-3 * slow).min(1e-2 * c_lo);
    let hi = (10.0 * fast).max(10.0 * c_hi);
    let (lo, hi) = if lo.is_finite() && hi > lo {
        (lo, hi)
    } else {
        (1e-3, 10.0)
    };
    let (a, b) = (lo.ln(), hi.ln());
    let mut w: Vec<f64> = (0..BASE_POINTS)
        .map(|k| (a + (b - a) * k as f64 / (BASE_POINTS - 1) as f64).exp())
        .collect();
    let mut light: Vec<(f64, f64)> = poles
        .iter()
        .filter_map(|&(wn, z)| z.filter(|z| *z > 0.0 && *z < LIGHT_DAMPING).map(|z| (wn, z)))
        .filter(|(wn, _)| *wn >= lo && *wn <= hi)
        .collect();
    light.sort_by(|p, q| p.1.total_cmp(&q.1).then(p.0.total_cmp(&q.0)));
    let mut budget = MAX_POINTS - BASE_POINTS;
    let per_pole = (budget / light.len().max(1)).clamp(5, POLE_POINTS);
    for (wn, z) in light {
        if budget < per_pole {
            break;
        }
        budget -= per_pole;
        for k in 0..per_pole {
            let t = -4.0 + 8.0 * k as f64 / (per_pole - 1) as f64;
            let p = wn * (1.0 + z * t);
            if p > lo && p < hi {
                w.push(p);
            }
        }
    }
    w.sort_by(f64::total_cmp);
    w.dedup_by(|b, a| (*b - *a) <= 1e-9 * a.abs());
    w
}

/// The transfer functions of a response: modal when the analysis' modes span the state.
enum Transfer<'a> {
    Modal(Box<ModalTransfer>),
    Dense { aug: &'a Augmented, c: &'a DMatrix<f64> },
}

fn complex(m: &DMatrix<f64>) -> DMatrix<C64> {
    m.map(|v| C64::new(v, 0.0))
}

/// `(jωI − a)⁻¹ b` by LU (zero when singular: ω is never an eigenvalue of a Hurwitz A).
fn resolve(a: &DMatrix<f64>, b: &DMatrix<f64>, omega: f64) -> DMatrix<C64> {
    let n = a.nrows();
    let m = DMatrix::from_fn(n, n, |i, j| C64::new(-a[(i, j)], if i == j { omega } else { 0.0 }));
    m.lu()
        .solve(&complex(b))
        .unwrap_or_else(|| DMatrix::zeros(n, b.ncols()))
}

impl Transfer<'_> {
    /// Φ per rad/s of every output at ω.
    fn psd(&self, omega: f64) -> Vec<f64> {
        match self {
            Self::Modal(t) => t.output_psd(omega),
            Self::Dense { aug, c } => {
                let h = complex(c) * resolve(&aug.a, &aug.noise, omega);
                (0..h.nrows())
                    .map(|i| h.row(i).iter().map(|v| v.norm_sqr()).sum::<f64>() / std::f64::consts::PI)
                    .collect()
            }
        }
    }

    /// H_g at ω (outputs × each turbulent station's u, v, w).
    fn gusts(&self, omega: f64) -> DMatrix<C64> {
        match self {
            Self::Modal(t) => t.from_gusts(omega),
            Self::Dense { aug, c } => {
                let n = aug.mechanical;
                let cols: Vec<usize> = aug.gust_states.iter().flat_map(|(_, s)| s.iter().copied()).collect();
                let a = aug.a.view((0, 0), (n, n)).clone_owned();
                // B_g + jω B_ġ (gust inertia: augmented's docs).
                let input = resolve(&a, &aug.gust_input, omega)
                    + resolve(&a, &aug.gust_acceleration_input, omega) * C64::new(0.0, omega);
                let c_g = DMatrix::from_fn(c.nrows(), cols.len(), |i, j| c[(i, cols[j])]);
                complex(&c.columns(0, n).clone_owned()) * input + complex(&c_g)
            }
        }
    }
}

/// The modes named by the shares, with (ω_n, ζ): the poles of [`grid`] and the markers.
fn mode_frequencies(analysis: &Analysis, block: BlockKind, name: &str) -> Vec<(f64, Option<f64>)> {
    analysis
        .find_block(block)
        .map(|b| b.named(name).map(|m| (m.metrics.omega_n, m.metrics.zeta)).collect())
        .unwrap_or_default()
}

/// The spectra of a stationary response (None without its system: no statistics).
pub fn spectra(response: &Response, analysis: &Analysis) -> Option<Spectra> {
    let system = response.system.as_ref()?;
    let transfer = match modal_basis(analysis)
        .and_then(|b| ModalTransfer::new(&system.augmented, &system.c, &b.eigenvalues, &b.eigenvectors).ok())
    {
        Some(t) => Transfer::Modal(Box::new(t)),
        None => Transfer::Dense {
            aug: &system.augmented,
            c: &system.c,
        },
    };
    let mut poles: Vec<(f64, Option<f64>)> = vec![];
    for o in &response.outputs {
        for s in &o.shares {
            if let Some(block) = s.block {
                poles.extend(mode_frequencies(analysis, block, &s.mode));
            }
        }
    }
    if poles.is_empty() {
        poles = analysis.modes().map(|m| (m.metrics.omega_n, m.metrics.zeta)).collect();
    }
    poles.sort_by(|a, b| a.0.total_cmp(&b.0));
    poles.dedup_by(|a, b| a.0 == b.0);
    let corners: Vec<f64> = response
        .stations
        .iter()
        .flat_map(|s| s.time_constant)
        .filter(|t| *t > 0.0)
        .map(|t| 1.0 / t)
        .collect();
    let omegas = grid(&poles, &corners);
    let tau = std::f64::consts::TAU;
    let mut outputs: Vec<OutputSpectrum> = response
        .outputs
        .iter()
        .map(|o| OutputSpectrum {
            name: o.name.clone(),
            unit: o.unit.to_string(),
            psd: Vec::with_capacity(omegas.len()),
        })
        .collect();
    let main = main_outputs(&response.outputs);
    let stations: Vec<(usize, &str)> = system
        .augmented
        .gust_states
        .iter()
        .enumerate()
        .filter(|(_, (name, _))| name == "aerostat" || name == "payload")
        .map(|(s, (name, _))| (s, name.as_str()))
        .collect();
    let mut transfers: Vec<TransferPanel> = main
        .iter()
        .map(|&k| TransferPanel {
            output: response.outputs[k].name.clone(),
            unit: response.outputs[k].unit.to_string(),
            curves: stations
                .iter()
                .flat_map(|(_, name)| ["u", "v", "w"].map(|c| (format!("{name}.{c}"), vec![])))
                .collect(),
        })
        .collect();
    for &w in &omegas {
        for (o, phi) in outputs.iter_mut().zip(transfer.psd(w)) {
            o.psd.push(tau * phi);
        }
        if transfers.is_empty() || stations.is_empty() {
            continue;
        }
        let h = transfer.gusts(w);
        for (panel, &k) in transfers.iter_mut().zip(&main) {
            for (j, (s, _)) in stations.iter().enumerate() {
                for c in 0..3 {
                    panel.curves[3 * j + c].1.push(h[(k, 3 * s + c)].norm());
                }
            }
        }
    }
    let panels = psd_panels(response, analysis);
    Some(Spectra {
        frequencies: omegas.iter().map(|w| w / tau).collect(),
        outputs,
        panels,
        transfers,
    })
}

/// The panels of the PSD plot with their markers.
fn psd_panels(response: &Response, analysis: &Analysis) -> Vec<PsdPanel> {
    let mut keyed: Vec<((usize, &'static str), usize)> = response
        .outputs
        .iter()
        .enumerate()
        .map(|(k, o)| (panel_of(&o.name, o.unit), k))
        .collect();
    keyed.sort_by(|a, b| a.0 .0.cmp(&b.0 .0).then(a.1.cmp(&b.1)));
    let mut panels: Vec<PsdPanel> = vec![];
    let mut found: Vec<Vec<(String, BlockKind, f64)>> = vec![];
    for ((_, title), k) in keyed {
        let o = &response.outputs[k];
        let same = panels.last().is_some_and(|p| p.title == title);
        if !same {
            panels.push(PsdPanel {
                title: title.to_string(),
                unit: o.unit.to_string(),
                outputs: vec![],
                markers: vec![],
            });
            found.push(vec![]);
        }
        let panel = panels.last_mut().expect("a panel was pushed");
        panel.outputs.push(k);
        for s in o.shares.iter().filter(|s| s.fraction.abs() >= MARKER_SHARE) {
            let Some(block) = s.block else { continue };
            for (wn, _) in mode_frequencies(analysis, block, &s.mode) {
                let marker = (s.mode.clone(), block, wn / std::f64::consts::TAU);
                if !found[panels.len() - 1].contains(&marker) {
                    found[panels.len() - 1].push(marker);
                }
            }
        }
    }
    for (p, found) in panels.iter_mut().zip(found) {
        // A name two blocks share (the single tether's two pendulums) gets its block.
        let shared = |name: &str| {
            analysis
                .blocks
                .iter()
                .filter(|b| b.named(name).next().is_some())
                .count()
                > 1
        };
        p.markers = found
            .iter()
            .map(|(name, block, frequency)| ModeMarker {
                label: if shared(name) {
                    format!("{name} ({})", block.as_str())
                } else {
                    name.clone()
                },
                frequency: *frequency,
            })
            .collect();
        p.markers
            .sort_by(|a, b| a.frequency.total_cmp(&b.frequency).then_with(|| a.label.cmp(&b.label)));
    }
    panels
}

/// One panel to draw: curves (label, values at the grid), markers.
struct Drawn<'a> {
    title: String,
    y_label: String,
    curves: Vec<(&'a str, &'a [f64])>,
    markers: &'a [ModeMarker],
}

const PLOT_W: u32 = 620;
const LABEL_FONT: f64 = 14.0;

/// The y range [log10] of a panel: the decades holding its largest value, at most
/// [`DECADES`] below it.
fn y_range(curves: &[(&str, &[f64])]) -> (f64, f64) {
    let positive = || {
        curves
            .iter()
            .flat_map(|c| c.1.iter().copied())
            .filter(|v| *v > 0.0 && v.is_finite())
    };
    let hi = positive().fold(0.0_f64, f64::max);
    let lo = positive().fold(f64::INFINITY, f64::min);
    if hi <= 0.0 {
        return (-1.0, 0.0);
    }
    let top = hi.log10().ceil();
    let bottom = lo.log10().floor().max(top - DECADES);
    (bottom, top.max(bottom + 1.0))
}

fn draw_panels(title: &str, frequencies: &[f64], panels: &[Drawn]) -> PlotResult {
    let columns = panels.len().clamp(1, 2);
    let rows = panels.len().div_ceil(columns).max(1);
    let legend_w = panels
        .iter()
        .map(|p| {
            let mut labels: Vec<&str> = p.curves.iter().map(|c| c.0).collect();
            labels.push("mode frequency");
            legend::width(&labels)
        })
        .max()
        .unwrap_or(0);
    let most = panels.iter().map(|p| p.curves.len() + 1).max().unwrap_or(0) as u32;
    let panel_h = 440.max(22 * most + 80);
    let panel_w = PLOT_W + legend_w + 20;
    let (w, h) = (panel_w * columns as u32, 60 + panel_h * rows as u32);
    let f_lo = frequencies.first().copied().unwrap_or(1e-3);
    let f_hi = frequencies.last().copied().unwrap_or(1.0);
    let (a, b) = ticks::decade_range(f_lo, f_hi);
    let (x0, x1) = (a.log10().round(), b.log10().round());
    let logf: Vec<f64> = frequencies.iter().map(|f| f.log10()).collect();
    let decade_label = |v: &f64| {
        if (v - v.round()).abs() < 1e-9 {
            ticks::decade(&10f64.powf(*v))
        } else {
            String::new()
        }
    };
    let mut svg = String::new();
    {
        let full = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        full.fill(&WHITE).map_err(err)?;
        let root = full.titled(title, ("sans-serif", 26)).map_err(err)?;
        let areas = root.split_evenly((rows, columns));
        for (panel, area) in panels.iter().zip(areas.iter()) {
            let (area, legend_area) = area.split_horizontally(PLOT_W);
            let (y0, y1) = y_range(&panel.curves);
            let mut chart = panel_chart(&area, &panel.title, x0..x1, y0..y1)?;
            draw_mesh(
                &mut chart,
                Axis {
                    desc: "frequency f [Hz] (log scale)",
                    labels: (x1 - x0).round() as usize + 1,
                    formatter: &decade_label,
                },
                Axis {
                    desc: &panel.y_label,
                    labels: (y1 - y0).round() as usize + 1,
                    formatter: &decade_label,
                },
            )?;
            let (px, py) = chart.plotting_area().get_pixel_range();
            let mut placer = Placer::new((px.start as f64, py.start as f64, px.end as f64, py.end as f64));
            for m in panel.markers {
                let x = m.frequency.log10();
                if !(x0..=x1).contains(&x) {
                    continue;
                }
                chart
                    .draw_series(LineSeries::new(vec![(x, y0), (x, y1)], MARKER_COLOR.stroke_width(1)))
                    .map_err(err)?;
                let (sx, _) = chart.backend_coord(&(x, y1));
                let row = (1.2 * super::labels::pixel_size(LABEL_FONT)) as i32 + 2;
                let width = (0.6 * super::labels::pixel_size(LABEL_FONT) * m.label.chars().count() as f64) as i32;
                let rows = ((py.end - py.start) / row).max(1);
                let y = |k: i32| py.start + 4 + k * row;
                // Beside the line in some row, else centred on it as far as the area allows.
                let centred = (sx - width / 2).clamp(px.start + 3, (px.end - width - 3).max(px.start + 3));
                let candidates: Vec<(i32, i32)> = (0..rows)
                    .flat_map(|k| [(sx + 3, y(k)), (sx - width - 3, y(k))])
                    .chain((0..rows).map(|k| (centred, y(k))))
                    .collect();
                if let Some(at) = placer.place(&m.label, LABEL_FONT, &candidates) {
                    full.draw(&Text::new(
                        m.label.clone(),
                        at,
                        ("sans-serif", LABEL_FONT).into_font().color(&MARKER_COLOR),
                    ))
                    .map_err(err)?;
                }
            }
            let mut entries: Vec<Entry> = vec![];
            for (k, (label, values)) in panel.curves.iter().enumerate() {
                let (c, dash) = (color(k), [Dash::Solid, Dash::Dashed, Dash::Dotted][(k / 10) % 3]);
                let line: Vec<(f64, f64)> = logf
                    .iter()
                    .zip(values.iter())
                    .filter(|(_, v)| **v > 0.0 && v.is_finite())
                    .map(|(x, v)| (*x, v.log10()))
                    .collect();
                for piece in clip::polyline(&line, x0, x1, y0, y1) {
                    draw_line(&mut chart, piece, dash, c)?;
                }
                entries.push(Entry {
                    label,
                    color: c,
                    dash,
                    marker: false,
                });
            }
            if !panel.markers.is_empty() {
                entries.push(Entry {
                    label: "mode frequency",
                    color: MARKER_COLOR,
                    dash: Dash::Solid,
                    marker: false,
                });
            }
            legend::draw(&legend_area, (0, 50), &entries)?;
        }
        full.present().map_err(err)?;
    }
    Ok(svg)
}

/// The PSD plot.
pub fn draw_psd(title: &str, s: &Spectra) -> PlotResult {
    let panels: Vec<Drawn> = s
        .panels
        .iter()
        .map(|p| Drawn {
            title: format!("{} [{}]", p.title, p.unit),
            y_label: format!("PSD S(f) [{}²/Hz] (log scale)", p.unit),
            curves: p
                .outputs
                .iter()
                .map(|&k| (s.outputs[k].name.as_str(), s.outputs[k].psd.as_slice()))
                .collect(),
            markers: &p.markers,
        })
        .collect();
    draw_panels(title, &s.frequencies, &panels)
}

/// The transfer-function plot.
pub fn draw_transfer(title: &str, s: &Spectra) -> PlotResult {
    let panels: Vec<Drawn> = s
        .transfers
        .iter()
        .map(|p| Drawn {
            title: format!("to {}", p.output),
            y_label: format!("|H| [{}/(m/s)] (log scale)", p.unit),
            curves: p.curves.iter().map(|(l, v)| (l.as_str(), v.as_slice())).collect(),
            markers: &[],
        })
        .collect();
    draw_panels(title, &s.frequencies, &panels)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The dense route (used when the modes do not span the state) gives the modal route's
    /// PSDs and gust transfer functions on the baseline at 10 m/s, to 1e-8 relative (both
    /// are exact: the modal one carries cond(V) ≈ 8e3 times round-off).
    #[test]
    fn the_dense_route_agrees_with_the_modal_route() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/baseline.json");
        let case = crate::model::load_case(&path, &[]).expect("case");
        let model = crate::trim::system::model_of(&case).expect("model");
        let a = crate::analysis::analyze(&model, 10.0, &case.settings).expect("analysis");
        let r = crate::response::respond(&case, &model, &a).expect("response");
        let system = r.system.as_ref().expect("stationary");
        let basis = modal_basis(&a).expect("a modal basis");
        let modal = Transfer::Modal(Box::new(
            ModalTransfer::new(&system.augmented, &system.c, &basis.eigenvalues, &basis.eigenvectors).unwrap(),
        ));
        let dense = Transfer::Dense {
            aug: &system.augmented,
            c: &system.c,
        };
        for w in [1e-3, 0.1, 0.17, 1.0, 5.0] {
            for (p, q) in modal.psd(w).iter().zip(dense.psd(w)) {
                assert!((p - q).abs() <= 1e-8 * q.abs().max(1e-300), "ω = {w}: {p} vs {q}");
            }
            let (hm, hd) = (modal.gusts(w), dense.gusts(w));
            let scale = hd.iter().map(|v| v.norm()).fold(0.0, f64::max);
            assert!((hm - hd).iter().all(|v| v.norm() <= 1e-8 * scale), "ω = {w}");
        }
    }
}
