//! The folder of `aerostab response CASE --wind U --out DIR` (written as a whole by
//! [`super::folder::write_folder`], like every report folder):
//!
//! - `index.html`: self-contained (no script, no network fetch; the SVGs inlined): the case,
//!   the turbulence and its stations, how the covariance was solved, the table of every
//!   output (unit, trim value, rms about it, its rate's rms, ν₀, the expected largest
//!   excursion over T or why there is none, the total rms and the modes' shares of the
//!   variance), the magnitudes, the two plots and, for a spherical aerostat, the vortex
//!   shedding (the force, each output's harmonic amplitude, and the table of its
//!   sensitivity to the tethers' C_dn and n_t: [`crate::response::vortex_sensitivity`]);
//!   with a winch controller, the outputs table has two more columns (the passive rms and
//!   the ratio controlled/passive, [`crate::response::passive_ratio`]) after a sentence on
//!   the passive response they compare with;
//! - `response.json`: the JSON report ([`super::response_json`]);
//! - `outputs.csv`: the CSV table ([`super::response_text::response_csv`]);
//! - `psd.svg`, `transfer.svg`: the output PSDs and the gust transfer functions
//!   ([`super::plot::spectra`]).
//!
//! A point without statistics (a mode not damped, no turbulence) gets the page with the
//! status message in place of the statistics, the JSON and the CSV (its header only), and
//! no spectra.

use super::folder::Files;
use super::html::{esc, Page};
use super::plot::spectra::{draw_psd, draw_transfer, spectra, MARKER_SHARE};
use super::response_json::ResponseReport;
use super::response_text::{nearest_mode_text, ratio, response_csv, SENSITIVITY_NOTE};
use super::ReportError;
use crate::analysis::Analysis;
use crate::format::fmt_num;
use crate::model::{Case, Provenance};
use crate::response::{OutputStatistics, Response};

/// The file names a stationary response's folder holds (besides the marker).
pub const FILES: [&str; 5] = ["index.html", "response.json", "outputs.csv", "psd.svg", "transfer.svg"];

fn opt(v: Option<f64>) -> String {
    v.map(fmt_num).unwrap_or_else(|| "–".into())
}

fn plot_error(plot: &str) -> impl Fn(String) -> ReportError + '_ {
    move |message| ReportError::Plot {
        plot: plot.into(),
        message,
    }
}

/// The shares of an output, `pendulum 81 %, pitch 12 %`.
fn shares(o: &OutputStatistics) -> String {
    o.shares
        .iter()
        .map(|s| format!("{} {:.0} %", s.mode, 100.0 * s.fraction))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The files of the response report.
pub fn response_files(
    case: &Case,
    provenance: &Provenance,
    analysis: &Analysis,
    r: &Response,
) -> Result<Files, ReportError> {
    let title = provenance.title(&case.name);
    let u = fmt_num(r.wind_speed);
    let mut page = Page::new(&format!("aerostab response — {title}, U = {u} m/s"));
    page.h1(&format!("Gust response: {title} at U = {u} m/s"));
    page.p(&case.description);
    page.raw("<p class=\"note\">data: <a href=\"response.json\">response.json</a>, <a href=\"outputs.csv\">outputs.csv</a></p>");
    let message = r.status.message(r.wind_speed);
    if let Some(m) = &message {
        page.raw(&format!("<p class=\"bad\" id=\"status\">{}</p>", esc(m)));
    }
    page.h2("Turbulence");
    page.p(&format!(
        "{} spectrum, intensity I_u = {}, coherence {}, expected maxima over T = {} s (frozen turbulence at each station's mean wind).",
        r.spectrum.as_str(),
        fmt_num(r.intensity),
        r.coherence.as_str(),
        fmt_num(r.duration)
    ));
    let rows: Vec<Vec<String>> = r
        .stations
        .iter()
        .map(|s| {
            let mut row = vec![s.name.clone(), fmt_num(s.height), fmt_num(s.mean_speed)];
            row.extend(s.sigma.iter().map(|v| fmt_num(*v)));
            row.extend(s.scale_length.iter().map(|v| fmt_num(*v)));
            row.extend(s.time_constant.iter().map(|v| fmt_num(*v)));
            row
        })
        .collect();
    page.table(
        &[
            "station",
            "h [m]",
            "V [m/s]",
            "σ_u [m/s]",
            "σ_v [m/s]",
            "σ_w [m/s]",
            "L_u [m]",
            "L_v [m]",
            "L_w [m]",
            "τ_u [s]",
            "τ_v [s]",
            "τ_w [s]",
        ],
        &rows,
    );
    let mut files: Files = vec![];
    if message.is_none() {
        if let Some(c) = &r.covariance {
            page.p(&format!("Covariance: {}.", c.sentence()));
        }
        statistics(&mut page, r);
        let spectra = spectra(r, analysis).ok_or_else(|| plot_error("psd.svg")("no response system".into()))?;
        let psd = draw_psd(&format!("{title}: output PSDs at U = {u} m/s"), &spectra).map_err(plot_error("psd.svg"))?;
        let transfer = draw_transfer(&format!("{title}: gust transfer functions at U = {u} m/s"), &spectra)
            .map_err(plot_error("transfer.svg"))?;
        page.h2("Spectra");
        page.svg(
            "psd.svg",
            &psd,
            &format!(
                "One-sided output PSDs per Hz, S(f) = 2π Φ(2πf) (∫ S df = rms²), on {} frequencies; grey lines: the natural frequencies f_n = ω_n/2π of the modes carrying at least {:.0} % of an output's variance.",
                spectra.frequencies.len(),
                100.0 * MARKER_SHARE
            ),
        );
        page.svg(
            "transfer.svg",
            &transfer,
            "Gust transfer functions |H_g(j2πf)|: the output per m/s of a gust component u (along the mean wind), v, w at the aerostat (and at the payload in a network).",
        );
        files.push(("psd.svg".into(), psd.into_bytes()));
        files.push(("transfer.svg".into(), transfer.into_bytes()));
    }
    vortex_section(&mut page, r);
    let json = ResponseReport::new(case, provenance, analysis, r).to_json();
    let mut all: Files = vec![
        ("index.html".into(), page.finish().into_bytes()),
        ("response.json".into(), json.into_bytes()),
        ("outputs.csv".into(), response_csv(r).into_bytes()),
    ];
    all.extend(files);
    Ok(all)
}

/// The rms table, the expected maxima's notes and the magnitudes.
fn statistics(page: &mut Page, r: &Response) {
    page.h2("Outputs");
    page.p("rms: the standard deviation about the trim (mean) value; E[max |y − ȳ|]: the expected largest excursion over T (Rice/Davenport), – where there is no estimate (the reason follows the table); total rms: sqrt(mean² + rms²); shares: each mode's fraction of the variance (≥ 1 %; a cross term can make one negative). Where E[max] is a Monte Carlo median, its own 95 % confidence interval (order statistics of the records) follows it: mirror images and other seeds differ within it.");
    if let Some(p) = &r.passive {
        page.p(p.line().trim());
    }
    let compared = r.passive.is_some();
    let rows: Vec<Vec<String>> = r
        .outputs
        .iter()
        .map(|o| {
            let mut row = vec![o.name.clone(), o.unit.to_string(), fmt_num(o.mean), fmt_num(o.rms)];
            if compared {
                let p = o.passive.unwrap_or(crate::response::passive_ratio::PassiveRatio {
                    passive_rms: None,
                    ratio_to_passive: None,
                });
                row.push(p.passive_rms.map(fmt_num).unwrap_or_else(|| "–".into()));
                row.push(ratio(p.ratio_to_passive));
            }
            row.extend([
                o.rate_rms.map(fmt_num).unwrap_or_else(|| "infinite".into()),
                opt(o.zero_crossing_rate),
                opt(o.expected_max),
                match (o.expected_max_method, &o.monte_carlo) {
                    (Some("monte_carlo"), Some(b)) => {
                        format!("[{}, {}]", fmt_num(b.median_low), fmt_num(b.median_high))
                    }
                    _ => String::new(),
                },
                fmt_num(o.total_rms),
                shares(o),
            ]);
            row
        })
        .collect();
    let passive_columns: &[&str] = if compared {
        &["passive rms", "controlled/passive"]
    } else {
        &[]
    };
    let header: Vec<&str> = ["output", "unit", "mean", "rms"]
        .into_iter()
        .chain(passive_columns.iter().copied())
        .chain([
            "rate rms [unit/s]",
            "ν₀ [1/s]",
            "E[max |y − ȳ|]",
            "Monte Carlo median, 95 % CI",
            "total rms",
            "modes (share of the variance)",
        ])
        .collect();
    page.table(&header, &rows);
    let notes: Vec<String> = r
        .outputs
        .iter()
        .filter_map(|o| o.expected_max_note.as_ref().map(|n| format!("{}: {n}", o.name)))
        .collect();
    if !notes.is_empty() {
        let items: String = notes.iter().map(|n| format!("<li>{}</li>", esc(n))).collect();
        page.raw(&format!("<ul class=\"note\" id=\"maxima-notes\">{items}</ul>"));
    }
    if !r.magnitudes.is_empty() {
        page.h2("Magnitudes");
        let rows: Vec<Vec<String>> = r
            .magnitudes
            .iter()
            .map(|m| {
                vec![
                    m.name.clone(),
                    m.unit.to_string(),
                    m.components.join(", "),
                    fmt_num(m.mean),
                    fmt_num(m.rms),
                    fmt_num(m.total_rms),
                    m.expected_max.map(|b| fmt_num(b.median)).unwrap_or_else(|| "–".into()),
                    m.expected_max
                        .map(|b| format!("[{}, {}]", fmt_num(b.p5), fmt_num(b.p95)))
                        .unwrap_or_default(),
                    m.expected_max
                        .map(|b| format!("[{}, {}]", fmt_num(b.median_low), fmt_num(b.median_high)))
                        .unwrap_or_default(),
                ]
            })
            .collect();
        page.table(
            &[
                "magnitude",
                "unit",
                "of",
                "‖mean‖",
                "rms (sqrt Σ variances)",
                "total rms",
                "max over T of ‖mean + fluctuation‖ (Monte Carlo median)",
                "5–95 % of the records",
                "median, 95 % CI",
            ],
            &rows,
        );
    }
}

/// The vortex-shedding section: the force, the harmonic amplitudes and their sensitivity.
fn vortex_section(page: &mut Page, r: &Response) {
    let Some(v) = &r.vortex else {
        return;
    };
    page.h2("Vortex shedding");
    page.p(&format!(
        "{:?} law: {}. Harmonic amplitude |a| and rms |a|/√2 of each output (a vector's peak sqrt((‖a‖² + |aᵀa|)/2)); with turbulence: sqrt(σ² + |a|²/2).",
        v.law,
        v.force_sentence()
    ));
    let combined = |name: &str| r.with_vortex_rms(name);
    let rows: Vec<Vec<String>> = v
        .outputs
        .iter()
        .chain(&v.magnitudes)
        .map(|o| {
            vec![
                o.name.clone(),
                o.unit.to_string(),
                fmt_num(o.amplitude),
                fmt_num(o.rms),
                opt(o.phase_deg),
                opt(combined(&o.name)),
            ]
        })
        .collect();
    page.table(
        &[
            "output",
            "unit",
            "amplitude",
            "rms",
            "phase [deg]",
            "rms with turbulence",
        ],
        &rows,
    );
    let Some(rows) = &v.sensitivity else {
        return;
    };
    page.raw("<h3 id=\"vortex-sensitivity\">Sensitivity to the tethers' C_dn and n_t</h3>");
    page.p(&format!("RESPONSE.md section 5.3: {SENSITIVITY_NOTE}."));
    let tensions: Vec<String> = rows
        .iter()
        .find(|x| !x.tensions.is_empty())
        .map(|x| x.tensions.iter().map(|t| t.name.clone()).collect())
        .unwrap_or_default();
    let mut header: Vec<String> = [
        "variant",
        "C_dn",
        "n_t",
        "ω [rad/s]",
        "F₀ [N]",
        "|aerostat.y| [m]",
        "|payload.out_of_plane| [m]",
        "payload.in_plane peak [m]",
    ]
    .iter()
    .map(|h| h.to_string())
    .collect();
    header.extend(tensions.iter().map(|t| format!("|{t}| [N]")));
    header.push("nearest mode to ω".into());
    let table: Vec<Vec<String>> = rows
        .iter()
        .map(|x| {
            let variant = &x.variant;
            let mut row = vec![
                variant.label(),
                fmt_num(variant.c_dn),
                variant.tether_elements.to_string(),
                opt(x.omega),
                opt(x.force),
                opt(x.aerostat_y),
                opt(x.payload_out_of_plane),
                opt(x.payload_in_plane_peak),
            ];
            row.extend(
                tensions
                    .iter()
                    .map(|name| opt(x.tensions.iter().find(|t| &t.name == name).map(|t| t.amplitude))),
            );
            row.push(match (&x.failure, &x.nearest_mode) {
                (Some(why), _) => format!("failed: {why}"),
                (None, Some(m)) => nearest_mode_text(m),
                (None, None) => "–".into(),
            });
            row
        })
        .collect();
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    page.table(&header, &table);
}
