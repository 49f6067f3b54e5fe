//! The files of a sweep report, rendered from the [`SweepReport`] record: `report.json`,
//! `modes.csv`, `root-locus-longitudinal.svg`, `root-locus-lateral.svg`, `damping.svg`,
//! `period.svg`, `campbell.svg` (ω_n against U), `trim.svg` (the trim against U) and
//! `index.html`; with the sweep's [`SweepShapes`] also `tether-shapes.svg` and
//! `mode-shapes-longitudinal.svg`, `mode-shapes-lateral.svg`. The page inlines every SVG
//! with its caption and lists the trims' validity warnings (per speed, with their kind)
//! near the top; other reports' figures follow the sweep's own ([`sweep_files_with_figures`]:
//! `sweep --response`'s `rms.svg`).
//!
//! A network case (its points carry `payload` and `lines`) also gets [`FOCAL_ERROR_FILE`]
//! (P's focal-plane errors against U), [`LINE_TENSIONS_FILE`] (every line's tensions and
//! safety factor against U), tables of both, and, with the shapes, [`NETWORK_SHAPE_FILE`]
//! (every line at a few speeds, side and plan views) in place of `tether-shapes.svg`; with
//! both added-mass forms ([`super::added_mass_forms`]) a section comparing them. The single
//! tether's files are unchanged.

use super::folder::Files;
use super::html::{esc, num, Page};
use super::plot::shapes::{ModeShape, SweepShapes};
use super::plot::{
    self, curves, curves::Quantity, mode_shape, root_locus, tether_shape, trim_plot, Series, SeriesPoint,
};
use super::sweep_json::{modes_csv, SweepReport, TrackRecord};
use super::ReportError;
use crate::format::fmt_num;
use crate::linearize::BlockKind;

/// How many of each block's lowest modes the plots show (unless all are asked for).
pub const PLOTTED_MODES: usize = 6;

/// The single tether's plots from the record: its two blocks' root loci
/// ([`root_locus_file`]), damping and period.
pub const PLOT_FILES: [&str; 4] = [
    "root-locus-longitudinal.svg",
    "root-locus-lateral.svg",
    "damping.svg",
    "period.svg",
];

/// The root locus of block `kind`: `root-locus-<block>.svg` ([`PLOT_FILES`] for the single
/// tether's two blocks).
pub fn root_locus_file(kind: BlockKind) -> String {
    format!("root-locus-{}.svg", kind.as_str())
}

/// The mode shapes of block `kind`: `mode-shapes-<block>.svg` ([`SHAPE_FILES`]).
pub fn mode_shape_file(kind: BlockKind) -> String {
    format!("mode-shapes-{}.svg", kind.as_str())
}

/// The tracked modes a plot shows for a block: branches with at least two points and a
/// defined frequency, the [`PLOTTED_MODES`] lowest by median ω_n (or all).
pub fn plotted_tracks(report: &SweepReport, block: BlockKind, all: bool) -> Vec<&TrackRecord> {
    let median = |t: &TrackRecord| {
        let mut w: Vec<f64> = t.points.iter().map(|p| p.omega_n).collect();
        w.sort_by(f64::total_cmp);
        w[w.len() / 2]
    };
    let mut tracks: Vec<&TrackRecord> = report
        .tracked_modes
        .iter()
        .filter(|t| t.block == block && t.points.len() >= 2 && t.points.iter().any(|p| p.zeta.is_some()))
        .collect();
    // A branch whose classifier name changes is split into pieces (`continues`): short
    // pieces of a badly named branch must not push the long tracks (roll, the harmonics)
    // off the plot, so tracks covering fewer than a quarter of the analysed speeds come
    // after the others.
    let analysed = report.points.iter().filter(|p| p.trim.is_some()).count();
    let short = |t: &TrackRecord| 4 * t.points.len() < analysed;
    tracks.sort_by(|a, b| {
        short(a)
            .cmp(&short(b))
            .then(median(a).total_cmp(&median(b)))
            .then(a.key.cmp(&b.key))
    });
    if !all {
        tracks.truncate(PLOTTED_MODES);
    }
    tracks
}

pub fn series_of(track: &TrackRecord, color: usize, label: String) -> Series {
    Series {
        label,
        color: plot::color(color),
        points: track
            .points
            .iter()
            .map(|p| SeriesPoint {
                wind_speed: p.wind_speed,
                sigma: p.sigma,
                omega_d: p.omega_d,
                zeta: p.zeta,
                period: p.period_n,
                ranked: p.resolved && p.stability != crate::modes::Stability::Neutral,
            })
            .collect(),
    }
}

fn block_series(report: &SweepReport, block: BlockKind, all: bool) -> Vec<Series> {
    plotted_tracks(report, block, all)
        .into_iter()
        .enumerate()
        .map(|(k, t)| series_of(t, k, format!("{}{}", t.key, unresolved_mark(t))))
        .collect()
}

/// The legend's mark for a track the chain does not resolve: " (unresolved)" when no point
/// is resolved, " (unresolved at U = a–b m/s)" when some are not.
pub fn unresolved_mark(t: &TrackRecord) -> String {
    let speeds: Vec<f64> = t.points.iter().filter(|p| !p.resolved).map(|p| p.wind_speed).collect();
    match (speeds.first(), speeds.last()) {
        _ if speeds.len() == t.points.len() && !speeds.is_empty() => " (unresolved)".into(),
        (Some(a), Some(b)) => format!(" (unresolved at U = {}–{} m/s)", fmt_num(*a), fmt_num(*b)),
        _ => String::new(),
    }
}

fn plot_error(plot: &str) -> impl Fn(String) -> ReportError + '_ {
    move |message| ReportError::Plot {
        plot: plot.to_string(),
        message,
    }
}

/// The figures a sweep report holds beyond [`PLOT_FILES`], from the report record.
pub const CAMPBELL_FILE: &str = "campbell.svg";
pub const TRIM_FILE: &str = "trim.svg";
/// A network's payload offset against U ([`plot::network::focal_error`]).
pub const FOCAL_ERROR_FILE: &str = "focal-error.svg";
/// A network's line tensions against U ([`plot::network::line_tensions`]).
pub const LINE_TENSIONS_FILE: &str = "line-tensions.svg";
/// A network's trim shape ([`plot::network::network_shape`]).
pub const NETWORK_SHAPE_FILE: &str = "network-shape.svg";
/// The figures drawn from the analyses ([`SweepShapes`]).
/// (The single tether's: the trim shapes, then its two blocks' [`mode_shape_file`]s.)
pub const SHAPE_FILES: [&str; 3] = [
    "tether-shapes.svg",
    "mode-shapes-longitudinal.svg",
    "mode-shapes-lateral.svg",
];

/// A figure of the page: its section, file, SVG and caption (the figures another report
/// adds, e.g. `sweep --response`'s rms plot, [`sweep_files_with_figures`]).
pub struct SweepFigure {
    pub section: &'static str,
    pub file: String,
    pub svg: String,
    pub caption: String,
}

type Figure = SweepFigure;

/// The report folder from the record alone: every figure but the tether and mode shapes,
/// which need the analyses ([`sweep_files_with_shapes`]); for a report read back from JSON.
pub fn sweep_files(report: &SweepReport, all_modes: bool) -> Result<Files, ReportError> {
    build(report, None, all_modes, vec![])
}

/// The full report folder: [`sweep_files`] plus the tether's trim shapes and the named
/// modes' shapes, from `shapes` ([`SweepShapes::of`] the sweep).
pub fn sweep_files_with_shapes(
    report: &SweepReport,
    shapes: &SweepShapes,
    all_modes: bool,
) -> Result<Files, ReportError> {
    build(report, Some(shapes), all_modes, vec![])
}

/// [`sweep_files_with_shapes`] with `extra` figures after the sweep's own (each written
/// as its file and shown on the page).
pub fn sweep_files_with_figures(
    report: &SweepReport,
    shapes: &SweepShapes,
    all_modes: bool,
    extra: Vec<SweepFigure>,
) -> Result<Files, ReportError> {
    build(report, Some(shapes), all_modes, extra)
}

fn build(
    report: &SweepReport,
    shapes: Option<&SweepShapes>,
    all_modes: bool,
    extra: Vec<SweepFigure>,
) -> Result<Files, ReportError> {
    let blocks = report.blocks();
    let series: Vec<Vec<Series>> = blocks.iter().map(|&b| block_series(report, b, all_modes)).collect();
    let name = &report.title;
    let mut figures: Vec<Figure> = vec![];
    let mut add = |section, file: &str, svg: Result<String, String>, caption: String| -> Result<(), ReportError> {
        figures.push(Figure {
            section,
            file: file.into(),
            svg: svg.map_err(plot_error(file))?,
            caption,
        });
        Ok(())
    };
    for (kind, series) in blocks.iter().zip(&series) {
        let block = kind.as_str();
        add(
            "Root loci",
            &root_locus_file(*kind),
            root_locus::draw(&format!("{name}: root locus, {block} block"), series),
            format!("Root locus of the {block} block: eigenvalues λ = σ + iω_d [1/s] of the plotted tracked modes over the sweep, with rays of constant ζ; σ > 0 (unstable) shaded."),
        )?;
    }
    // The bisected instability ranges (to 0.01 m/s), not the grid's zero crossings.
    let bisected = |block: BlockKind| {
        Some(
            report
                .instability_ranges
                .iter()
                .filter(|r| r.block == block)
                .map(|r| (r.from, r.to))
                .collect(),
        )
    };
    let panels: Vec<curves::Panel> = blocks
        .iter()
        .zip(&series)
        .map(|(&kind, series)| curves::Panel {
            title: kind.as_str().into(),
            series,
            unstable: bisected(kind),
        })
        .collect();
    for (file, q, what, caption) in [
        (PLOT_FILES[2], Quantity::Damping, "damping ratio", "Damping ratio ζ [–] of each plotted tracked mode against wind speed U [m/s]; ζ < 0 and the bisected instability ranges shaded."),
        (PLOT_FILES[3], Quantity::Period, "natural period", "Natural period τ_n = 2π/ω_n [s] (log scale) of each plotted tracked mode against wind speed U [m/s]."),
        (CAMPBELL_FILE, Quantity::Frequency, "Campbell diagram, natural frequency", "Campbell diagram: natural frequency ω_n = |λ| [rad/s] (log scale) of each plotted tracked mode against wind speed U [m/s], one curve per track (colour, dash and marker as in the other plots)."),
    ] {
        add(
            "Damping, period and frequency against wind speed",
            file,
            curves::draw(&format!("{name}: {what} against wind speed"), q, &panels),
            caption.into(),
        )?;
    }
    add(
        "Trim against wind speed",
        TRIM_FILE,
        trim_plot::draw(report),
        "Trim against wind speed U [m/s]: pitch θ [deg] (positive nose-down); blow-down [deg], the angle of the tether's attachment point from the vertical above the anchor (the table's blow-down; the `blow_down` warning is beyond 60°); the c.m.'s downwind position x [m] (wind toward −x) and height z [m] (anchor at the origin); top-element tension [N]; safety factor = break strength / largest element tension [–], with SF = 1 dashed and the region below it shaded.".into(),
    )?;
    let network = report.points.iter().any(|p| p.payload.is_some());
    if network {
        add(
            "Payload and lines against wind speed",
            FOCAL_ERROR_FILE,
            plot::network::focal_error(report),
            "The payload's mean-wind offset e = p − p_d from the focal point [m] against wind speed U [m/s] (NETWORK.md section 12.1): left, the in-plane error e_in = ‖(I − n̂n̂ᵀ)e‖, the out-of-plane error (defocus) e_out = n̂ᵀe, positive away from the reflector, and the 3-D error ‖e‖; right, the in-plane components on ê_ze and ê_az (on the wind frame's û and v̂ when the receiver points at the zenith).".into(),
        )?;
        add(
            "Payload and lines against wind speed",
            LINE_TENSIONS_FILE,
            plot::network::line_tensions(report),
            "Every line's tension [N] against wind speed U [m/s]: the top element's, the bottom element's (the winch tension of a ground tether; at the payload for the leash), and the safety factor = break strength / largest element tension [–], with SF = 1 dashed and the region below it shaded.".into(),
        )?;
    }
    if let Some(shapes) = shapes.filter(|s| !s.network.is_empty()) {
        let speeds: Vec<String> = shapes.network.iter().map(|n| format!("{}", n.wind_speed)).collect();
        add(
            "Network shape at the trims",
            NETWORK_SHAPE_FILE,
            plot::network::network_shape(&format!("{name}: the network at its trims"), &shapes.network),
            format!("The network's trim shape at U = {} m/s (lowest, middle and highest analysed speed) [m], inertial axes: top, the side view (x–z); middle, the plan view from above (x–y); bottom, the side view zoomed on the payload (the leash and the ground tethers' top two elements), where the wind's deflection shows. Every line from its bottom end (a winch, or the payload P for the leash) to its top, coloured by speed (blue lowest to red highest) and dashed by line; × the bodies' c.m. (payload, aerostat) labelled with U, and the winches. The axes of a panel are not to the same scale.", speeds.join(", ")),
        )?;
    }
    if let Some(shapes) = shapes {
        if shapes.network.is_empty() {
            add(
            "Tether shape at each trim",
            SHAPE_FILES[0],
            tether_shape::draw(&format!("{name}: tether at each trim"), &shapes.tethers),
            "The tether's nodes in the x–z plane [m] at every analysed wind speed (one curve per U, equal scales on both axes); ▲ the anchor (ground point), ○ the aerostat's c.m., joined to the attachment point; the brown line is the ground.".into(),
        )?;
        }
        for &block in &blocks {
            let file = &mode_shape_file(block);
            let modes: Vec<ModeShape> = shapes.modes.iter().filter(|m| m.block == block).cloned().collect();
            let speeds: Vec<String> = shapes.mode_speeds.iter().map(|u| format!("{u}")).collect();
            add(
                "Mode shapes",
                file,
                mode_shape::draw(&format!("{name}: mode shapes, {} block", block.as_str()), &modes, &shapes.mode_speeds),
                format!("Mode shapes of the named {} modes at U = {} m/s (lowest, middle and highest analysed speed), from the eigenvectors: left, the amplitude of each tether node's displacement against the position along the tether s/L (0 anchor, 1 attachment point); right, the aerostat's c.m. translation amplitudes x, y, z [m] and rotation amplitudes φ, θ, ψ [rad] times the attachment lever ℓ = |r₁| [m]; all divided by the largest, so the largest is 1 (an eigenvector's scale is arbitrary; phases are not shown).", block.as_str(), speeds.join(", ")),
            )?;
        }
    }
    figures.extend(extra);
    let mut files: Files = vec![
        ("report.json".into(), report.to_json().into_bytes()),
        ("modes.csv".into(), modes_csv(report).into_bytes()),
    ];
    files.extend(figures.iter().map(|f| (f.file.clone(), f.svg.clone().into_bytes())));
    files.push((
        "index.html".into(),
        index_html(report, &figures, all_modes).into_bytes(),
    ));
    Ok(files)
}

/// One-line verdict on stability over the sweep.
pub fn stability_summary(report: &SweepReport) -> String {
    let analyzed: Vec<f64> = report
        .points
        .iter()
        .filter(|p| p.is_analyzed())
        .map(|p| p.wind_speed)
        .collect();
    let failed = report.points.len() - analyzed.len();
    let (Some(lo), Some(hi)) = (analyzed.first(), analyzed.last()) else {
        return "No wind speed could be analysed (no trim at any of them).".into();
    };
    let missing = if failed > 0 {
        format!(" ({failed} speed(s) without a trim)")
    } else {
        String::new()
    };
    if report.instability_ranges.is_empty() {
        return format!("No mode is unstable over the analysed U = {lo} … {hi} m/s{missing}.");
    }
    let ranges: Vec<String> = report
        .instability_ranges
        .iter()
        .map(|r| format!("{} {} (`{}`) {}", r.block.as_str(), r.mode, r.key, r.describe()))
        .collect();
    format!("UNSTABLE: {}{missing}.", ranges.join("; "))
}

/// The validity warnings of every analysed speed, as (U, kind, message).
pub fn warnings(r: &SweepReport) -> Vec<(f64, &'static str, &str)> {
    r.points
        .iter()
        .filter_map(|p| p.trim.as_ref().map(|t| (p.wind_speed, t)))
        .flat_map(|(u, t)| {
            t.validity_warnings
                .iter()
                .map(move |w| (u, w.kind.as_str(), w.message.as_str()))
        })
        .collect()
}

fn index_html(r: &SweepReport, figures: &[Figure], all_modes: bool) -> String {
    let mut page = Page::new(&format!("aerostab — {}", r.title));
    page.h1(&format!("Stability report: {}", r.title));
    page.p(&r.case.description);
    let verdict = stability_summary(r);
    let class = if r.instability_ranges.is_empty() { "ok" } else { "bad" };
    page.raw(&format!("<p class=\"{class}\">{}</p>", esc(&verdict)));
    let failed: Vec<String> = r
        .points
        .iter()
        .filter(|p| !p.is_analyzed())
        .map(|p| format!("U = {} m/s: {}", p.wind_speed, p.reason.as_deref().unwrap_or("")))
        .collect();
    if !failed.is_empty() {
        page.raw(&format!(
            "<p class=\"bad\">No trim at {} speed(s): {}</p>",
            failed.len(),
            esc(&failed.join("; "))
        ));
    }
    let warned = warnings(r);
    if !warned.is_empty() {
        let speeds = {
            let mut u: Vec<f64> = warned.iter().map(|w| w.0).collect();
            u.dedup();
            u.len()
        };
        let mut html = format!(
            "<div class=\"warnings\" id=\"warnings\"><h2>Validity warnings</h2><p class=\"bad\">{} warning(s) at {speeds} wind speed(s): the model computes these points, but the model or the hardware no longer holds there.</p><table><tr><th class=\"l\">U [m/s]</th><th class=\"l\">kind</th><th class=\"l\">message</th></tr>\n",
            warned.len()
        );
        for (u, kind, message) in &warned {
            html.push_str(&format!(
                "<tr><td class=\"l\">{u}</td><td class=\"l\"><code>{}</code></td><td class=\"l\">{}</td></tr>\n",
                esc(kind),
                esc(message)
            ));
        }
        html.push_str("</table></div>");
        page.raw(&html);
    }
    page.raw(&format!(
        "<p class=\"note\">{} {} · {} wind speeds · data: <a href=\"report.json\">report.json</a>, <a href=\"modes.csv\">modes.csv</a></p>",
        esc(&r.tool.name),
        esc(&r.tool.version),
        r.wind_speeds.len()
    ));
    if !r.instability_ranges.is_empty() {
        page.h2("Instability ranges");
        let rows: Vec<Vec<String>> = r
            .instability_ranges
            .iter()
            .map(|x| {
                vec![
                    x.block.as_str().into(),
                    x.key.clone(),
                    format!("{:.2}{}", x.from, if x.open_start { " (start of sweep)" } else { "" }),
                    format!("{:.2}{}", x.to, if x.open_end { " (end of sweep)" } else { "" }),
                ]
            })
            .collect();
        page.table(&["block", "mode", "from U [m/s]", "to U [m/s]"], &rows);
    }
    page.h2("Trim");
    let rows: Vec<Vec<String>> = r
        .points
        .iter()
        .map(|p| match &p.trim {
            Some(t) => vec![
                format!("{}", p.wind_speed),
                t.status.clone(),
                format!("{:.2}", t.pitch_deg),
                format!("{:.1}", t.aerostat_position[0]),
                format!("{:.1}", t.aerostat_position[2]),
                format!("{:.0}", t.top_tension),
                format!("{:.1}", t.safety_factor),
                format!("{:.1}", t.blow_down_deg),
                format!("{:.1e}", t.residual),
                t.validity_warnings
                    .iter()
                    .map(|w| w.message.as_str())
                    .collect::<Vec<_>>()
                    .join("; "),
            ],
            None => vec![
                format!("{}", p.wind_speed),
                "failed".into(),
                p.reason.clone().unwrap_or_default(),
            ],
        })
        .collect();
    page.table(
        &[
            "U [m/s]",
            "status",
            "pitch [deg]",
            "c.m. x [m]",
            "c.m. z [m]",
            "top tension [N]",
            "safety factor",
            "blow-down [deg]",
            "residual",
            "warnings",
        ],
        &rows,
    );
    page.h2("Least-damped mode per wind speed");
    let rows: Vec<Vec<String>> = r
        .least_damped
        .iter()
        .map(|l| {
            vec![
                format!("{}", l.wind_speed),
                l.block.as_str().into(),
                l.mode.clone(),
                format!("{:.4}", l.zeta),
            ]
        })
        .collect();
    page.table(&["U [m/s]", "block", "mode", "ζ"], &rows);
    network_tables(&mut page, r);
    page.p("Unresolved modes are left out here: a chain harmonic whose expected discretization error (in ω or ζ: src/modes/discretization.rs) is above settings.modes.max_discretization_error, or a mode that mixes a harmonic with a body mode. With the element-mean drag lumping the chain under-damps harmonic k by about cos²(kπ/2n); see `aerostab converge`.");
    let mut section = "";
    for f in figures {
        if f.section != section {
            section = f.section;
            page.h2(section);
        }
        page.svg(&f.file, &f.svg, &f.caption);
    }
    for block in r.blocks() {
        page.h2(&format!("Modes, {} block", block.as_str()));
        let tracks = plotted_tracks(r, block, all_modes);
        let mut header: Vec<String> = vec!["U [m/s]".into()];
        for t in &tracks {
            header.push(format!("{}{} ζ [-]", t.key, unresolved_mark(t)));
            header.push(format!("{}{} τ_n [s]", t.key, unresolved_mark(t)));
        }
        let rows: Vec<Vec<String>> = r
            .wind_speeds
            .iter()
            .map(|&u| {
                let mut row = vec![format!("{u}")];
                for t in &tracks {
                    let p = t.points.iter().find(|p| p.wind_speed == u);
                    row.push(num(p.and_then(|p| p.zeta), 4));
                    row.push(num(p.and_then(|p| p.period_n), 3));
                }
                row
            })
            .collect();
        let header: Vec<&str> = header.iter().map(String::as_str).collect();
        page.table(&header, &rows);
        let flags: Vec<String> = tracks
            .iter()
            .flat_map(|t| t.flags.iter().map(move |f| format!("{}: {f}", t.key)))
            .collect();
        if !flags.is_empty() {
            page.raw(&format!(
                "<p class=\"note\">Tracking notes: {}</p>",
                esc(&flags.join("; "))
            ));
        }
    }
    page.finish()
}

/// A network's payload and line tables and the added-mass forms' comparison (nothing for
/// the single tether).
fn network_tables(page: &mut Page, r: &SweepReport) {
    if let Some(forms) = &r.added_mass_forms {
        page.h2("Added-mass forms");
        let class = if forms.differs { "bad" } else { "ok" };
        page.raw(&format!("<p class=\"{class}\">{}</p>", esc(&forms.statement)));
        let names: Vec<String> = forms
            .forms
            .iter()
            .map(|f| {
                format!(
                    "{}{}",
                    super::added_mass_forms::form_name(f.form),
                    if f.as_run { " (as run)" } else { "" }
                )
            })
            .collect();
        let rows: Vec<Vec<String>> = forms
            .forms
            .iter()
            .zip(&names)
            .flat_map(|(f, name)| {
                let none = vec![vec![name.clone(), "none".into(), String::new(), String::new()]];
                let ranges: Vec<Vec<String>> = f
                    .instability_ranges
                    .iter()
                    .map(|x| {
                        vec![
                            name.clone(),
                            format!("{} {}", x.block.as_str(), x.key),
                            format!("{:.2}{}", x.from, if x.open_start { " (start of sweep)" } else { "" }),
                            format!("{:.2}{}", x.to, if x.open_end { " (end of sweep)" } else { "" }),
                        ]
                    })
                    .collect();
                if ranges.is_empty() {
                    none
                } else {
                    ranges
                }
            })
            .collect();
        page.table(
            &["added-mass form", "unstable mode", "from U [m/s]", "to U [m/s]"],
            &rows,
        );
        let mut header = vec!["U [m/s]".to_string()];
        for name in &names {
            header.push(format!("{name}: least-damped mode"));
            header.push(format!("{name}: ζ"));
        }
        let rows: Vec<Vec<String>> = r
            .wind_speeds
            .iter()
            .map(|&u| {
                let mut row = vec![format!("{u}")];
                for f in &forms.forms {
                    match f.least_damped.iter().find(|l| l.wind_speed == u) {
                        Some(l) => {
                            row.push(format!("{} {}", l.block.as_str(), l.mode));
                            row.push(format!("{:.4}", l.zeta));
                        }
                        None => row.extend([String::new(), String::new()]),
                    }
                }
                row
            })
            .collect();
        let header: Vec<&str> = header.iter().map(String::as_str).collect();
        page.table(&header, &rows);
    }
    if !r.points.iter().any(|p| p.payload.is_some()) {
        return;
    }
    page.h2("Payload offset from the focal point");
    let rows: Vec<Vec<String>> = r
        .points
        .iter()
        .filter_map(|p| p.payload.as_ref().map(|q| (p.wind_speed, q)))
        .map(|(u, q)| {
            let e = &q.offset;
            vec![
                format!("{u}"),
                format!("{:.3}", q.position[0]),
                format!("{:.3}", q.position[1]),
                format!("{:.3}", q.position[2]),
                format!("{:.4}", e.in_plane),
                format!("{:.4}", e.out_of_plane),
                format!("{:.4}", e.norm),
            ]
        })
        .collect();
    page.table(
        &[
            "U [m/s]",
            "P x [m]",
            "P y [m]",
            "P z [m]",
            "e_in [m]",
            "e_out [m]",
            "‖e‖ [m]",
        ],
        &rows,
    );
    page.h2("Line tensions");
    let names: Vec<String> = r
        .points
        .iter()
        .find_map(|p| p.lines.as_ref())
        .map(|l| l.iter().map(|l| l.name.clone()).collect())
        .unwrap_or_default();
    let mut header = vec!["U [m/s]".to_string()];
    for n in &names {
        header.push(format!("{n} top [N]"));
        header.push(format!("{n} bottom [N]"));
        header.push(format!("{n} SF"));
    }
    let rows: Vec<Vec<String>> = r
        .points
        .iter()
        .filter_map(|p| p.lines.as_ref().map(|l| (p.wind_speed, l)))
        .map(|(u, lines)| {
            let mut row = vec![format!("{u}")];
            for n in &names {
                match lines.iter().find(|l| &l.name == n) {
                    Some(l) => row.extend([
                        format!("{:.1}", l.top_tension),
                        format!("{:.1}", l.bottom_tension),
                        format!("{:.1}", l.safety_factor),
                    ]),
                    None => row.extend([String::new(), String::new(), String::new()]),
                }
            }
            row
        })
        .collect();
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    page.table(&header, &rows);
}
