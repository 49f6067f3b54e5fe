//! The `response` text report and CSV table: one row per output (its trim value, standard
//! deviation, expected maximum over T and the mode that carries most of its variance).
//!
//! CSV columns: `name,unit,mean,rms,rate_rms,zero_crossing_rate,expected_max,total_rms,
//! dominant_mode,dominant_fraction` (empty where undefined); magnitudes follow with their
//! `mean`, `rms` and `total_rms` only.
//!
//! With a winch controller the table has two more columns, the passive rms and the ratio
//! controlled/passive ([`crate::response::passive_ratio`]), '-' where there is none, and a
//! line on the passive response they compare with.
//!
//! With vortex shedding the text ends with the harmonic amplitudes and, for `response`, the
//! table of their sensitivity to the tethers' C_dn and n_t
//! ([`crate::response::vortex_sensitivity`]): one row per variant, a failed variant with its
//! reason.

use crate::format::fmt_num;
use crate::response::vortex_sensitivity::{NearestMode, SensitivityRow};
use crate::response::Response;

fn opt(v: Option<f64>) -> String {
    v.map(fmt_num).unwrap_or_default()
}

/// The text report.
pub fn render_response(title: &str, r: &Response) -> String {
    let mut t = format!("{title}: gust response at U = {} m/s\n", fmt_num(r.wind_speed));
    t.push_str(&format!(
        "  turbulence: {} spectrum, I_u = {}, coherence {}, expected maxima over T = {} s\n",
        r.spectrum.as_str(),
        fmt_num(r.intensity),
        r.coherence.as_str(),
        fmt_num(r.duration)
    ));
    t.push_str(&r.gust_inertia_line());
    for s in &r.stations {
        t.push_str(&format!(
            "  station {:<12} h = {:>8} m  V = {:>6} m/s  σ = ({}, {}, {}) m/s  L = ({}, {}, {}) m\n",
            s.name,
            fmt_num(s.height),
            fmt_num(s.mean_speed),
            fmt_num(s.sigma[0]),
            fmt_num(s.sigma[1]),
            fmt_num(s.sigma[2]),
            fmt_num(s.scale_length[0]),
            fmt_num(s.scale_length[1]),
            fmt_num(s.scale_length[2])
        ));
    }
    if let Some(message) = r.status.message(r.wind_speed) {
        t.push_str(&format!("  {message}\n"));
        t.push_str(&render_vortex(r));
        return t;
    }
    if let Some(c) = &r.covariance {
        t.push_str(&format!("  covariance: {}\n", c.sentence()));
    }
    if let Some(p) = &r.passive {
        t.push_str(&p.line());
    }
    let compared = r.passive.is_some();
    let passive_header = if compared {
        format!(" {:>12} {:>9}", "passive rms", "ratio")
    } else {
        String::new()
    };
    t.push_str(&format!(
        "\n  {:<28} {:>6} {:>12} {:>12}{passive_header} {:>12} {:>23}  dominant mode (share of variance)\n",
        "output", "unit", "mean", "rms", "E[max|dev|]", "MC median 95 % CI"
    ));
    for o in &r.outputs {
        let dominant = o
            .shares
            .first()
            .map(|s| format!("{} ({:.0} %)", s.mode, 100.0 * s.fraction))
            .unwrap_or_default();
        let interval = match (o.expected_max_method, &o.monte_carlo) {
            (Some("monte_carlo"), Some(b)) => median_interval(b),
            _ => String::new(),
        };
        let passive = match (compared, &o.passive) {
            (true, Some(p)) => format!(" {:>12} {:>9}", cell(p.passive_rms), ratio(p.ratio_to_passive)),
            (true, None) => format!(" {:>12} {:>9}", "-", "-"),
            (false, _) => String::new(),
        };
        t.push_str(&format!(
            "  {:<28} {:>6} {:>12} {:>12}{passive} {:>12} {:>23}  {dominant}\n",
            o.name,
            o.unit,
            fmt_num(o.mean),
            fmt_num(o.rms),
            o.expected_max.map(fmt_num).unwrap_or_else(|| "-".into()),
            interval,
        ));
    }
    let blank = if compared {
        format!(" {:>12} {:>9}", "", "")
    } else {
        String::new()
    };
    for m in &r.magnitudes {
        t.push_str(&format!(
            "  {:<28} {:>6} {:>12} {:>12}{blank} {:>12} {:>23}  magnitude of {} (its max: of ‖mean + fluctuation‖)\n",
            m.name,
            m.unit,
            fmt_num(m.mean),
            fmt_num(m.rms),
            m.expected_max.map(|b| fmt_num(b.median)).unwrap_or_else(|| "-".into()),
            m.expected_max.as_ref().map(median_interval).unwrap_or_default(),
            m.components.join(", ")
        ));
    }
    t.push_str("  rms: standard deviation about the mean; E[max|dev|]: expected largest |y − mean| over T — Rice/Davenport where 2ν₀T ≥ 10, else the median of the linear Monte Carlo; '-' where there is none (the JSON's expected_max_note)\n");
    t.push_str("  MC median 95 % CI: the Monte Carlo median's own sampling error (order statistics of the records; its exact coverage is the JSON's monte_carlo.median_coverage) — mirror images and reruns with other seeds differ within it\n");
    if let Some(m) = &r.maxima {
        match &m.skipped {
            None => {
                t.push_str(&format!(
                    "  Monte Carlo of the maxima: {} records of {} steps of Δt = {} s (seed {}), {} modes kept (they carry ≥ {:.4} of every output's variance)\n",
                    m.records,
                    m.steps,
                    fmt_num(m.dt),
                    m.seed,
                    m.modes_kept,
                    m.least_retained
                ));
                t.push_str(&maxima_resolution(m));
            }
            Some(why) => t.push_str(&format!("  Monte Carlo of the maxima did not run: {why}\n")),
        }
    }
    t.push_str(&render_vortex(r));
    t
}

/// How well the Monte Carlo's samples resolve the peaks (its Δt rule, the predicted and the
/// measured sampling loss), newline-terminated; empty without a step.
fn maxima_resolution(m: &crate::response::MaximaRun) -> String {
    let Some(step) = &m.step else {
        return String::new();
    };
    let by = match (&step.bandwidth_output, step.bandwidth) {
        (Some(name), Some(w)) if m.dt < crate::response::mc_step::MAX_STEP => {
            format!("Δt = 0.2/ω_y of {name} (ω_y = σ_ẏ/σ_y = {} rad/s)", fmt_num(w))
        }
        (Some(name), Some(w)) => format!(
            "Δt at its 0.05 s cap (fastest output {name}: ω_y = σ_ẏ/σ_y = {} rad/s)",
            fmt_num(w)
        ),
        _ => "Δt at its 0.05 s cap (no output has a finite rate)".into(),
    };
    let gap = |g: &Option<crate::response::SamplingGap>| {
        g.as_ref()
            .map(|g| format!("{:.2} % ({})", 100.0 * g.relative, g.output))
            .unwrap_or_else(|| "-".into())
    };
    format!(
        "  sampling: {by}; a sampled maximum misses ≈ (ω_y Δt)²/24 = {:.3} % of the continuous one; measured change of the maxima from 2Δt to Δt: at most {} for outputs with a finite rate (bounds their loss), {} for rough ones (gust-reading, converge as √Δt)\n",
        100.0 * step.predicted_loss,
        gap(&m.gap_smooth),
        gap(&m.gap_rough)
    )
}

/// The vortex-shedding block, when the response has one.
fn render_vortex(r: &Response) -> String {
    let Some(v) = &r.vortex else {
        return String::new();
    };
    let mut t = format!("\n  vortex shedding ({:?} law): {}\n", v.law, v.force_sentence());
    t.push_str(&format!(
        "  {:<28} {:>6} {:>12} {:>12} {:>16}\n",
        "output", "unit", "amplitude", "rms", "with turbulence"
    ));
    let combined = |name: &str| r.with_vortex_rms(name).map(fmt_num).unwrap_or_else(|| "-".into());
    for o in v.outputs.iter().chain(&v.magnitudes) {
        t.push_str(&format!(
            "  {:<28} {:>6} {:>12} {:>12} {:>16}\n",
            o.name,
            o.unit,
            fmt_num(o.amplitude),
            fmt_num(o.rms),
            combined(&o.name)
        ));
    }
    if let Some(rows) = &v.sensitivity {
        t.push_str(&render_sensitivity(rows));
    }
    t
}

/// A controlled/passive ratio, 4 decimals; '-' where there is none.
pub fn ratio(v: Option<f64>) -> String {
    v.map(|x| format!("{x:.4}")).unwrap_or_else(|| "-".into())
}

/// A value of a sensitivity row, '-' where the variant has none.
fn cell(v: Option<f64>) -> String {
    v.map(fmt_num).unwrap_or_else(|| "-".into())
}

/// The mode nearest ω, `name (ω_d 1.31 rad/s, ζ 0.34)`.
pub fn nearest_mode_text(m: &NearestMode) -> String {
    format!(
        "{} ({} block, ω_d = {} rad/s, ω_n = {} rad/s, ζ = {}, detuning {:+.1} %)",
        m.name,
        m.block.as_str(),
        fmt_num(m.omega_d),
        fmt_num(m.omega_n),
        cell(m.zeta),
        100.0 * m.detuning
    )
}

/// The sensitivity table (RESPONSE.md section 5.3).
fn render_sensitivity(rows: &[SensitivityRow]) -> String {
    let mut t = format!("\n  vortex response's sensitivity to the tethers' C_dn and n_t: {SENSITIVITY_NOTE}\n");
    let tensions: Vec<String> = rows
        .iter()
        .find(|r| !r.tensions.is_empty())
        .map(|r| r.tensions.iter().map(|x| x.name.clone()).collect())
        .unwrap_or_default();
    t.push_str(&format!(
        "  {:<16} {:>8} {:>5} {:>10} {:>10} {:>12} {:>12} {:>12}",
        "variant", "C_dn", "n_t", "ω [rad/s]", "F₀ [N]", "|y| [m]", "|e_out| [m]", "e_in pk [m]"
    ));
    for name in &tensions {
        t.push_str(&format!(" {:>22}", format!("|{name}| [N]")));
    }
    t.push_str("  nearest mode to ω\n");
    for r in rows {
        let v = &r.variant;
        t.push_str(&format!(
            "  {:<16} {:>8} {:>5} {:>10} {:>10} {:>12} {:>12} {:>12}",
            v.label(),
            fmt_num(v.c_dn),
            v.tether_elements,
            cell(r.omega),
            cell(r.force),
            cell(r.aerostat_y),
            cell(r.payload_out_of_plane),
            cell(r.payload_in_plane_peak)
        ));
        for name in &tensions {
            let a = r.tensions.iter().find(|x| &x.name == name).map(|x| x.amplitude);
            t.push_str(&format!(" {:>22}", cell(a)));
        }
        match (&r.failure, &r.nearest_mode) {
            (Some(why), _) => t.push_str(&format!("  failed: {why}\n")),
            (None, Some(m)) => t.push_str(&format!("  {}\n", nearest_mode_text(m))),
            (None, None) => t.push_str("  -\n"),
        }
    }
    t
}

/// What the sensitivity table varies and keeps (the text and the page).
pub const SENSITIVITY_NOTE: &str = "each variant re-trimmed and re-linearized; C_dn is the case's rope normal drag (the ground tethers' and the leash's), n_t the ground tethers' element count (the leash's kept); F₀ and ω depend on U and f_n alone (eq. 2.5: the sphere and the leash length), so they are the same in every row; amplitudes |a| of aerostat.y and payload.out_of_plane, the peak of payload.in_plane, the ground tethers' tension amplitudes; the nearest mode: the oscillatory mode of an excited block with ω_d closest to ω (--set vortex_shedding.sensitivity=false leaves the table out)";

/// The CSV table.
pub fn response_csv(r: &Response) -> String {
    let mut t = String::from(
        "name,unit,mean,rms,rate_rms,zero_crossing_rate,expected_max,total_rms,dominant_mode,dominant_fraction\n",
    );
    for o in &r.outputs {
        let (mode, fraction) = o
            .shares
            .first()
            .map(|s| (s.mode.clone(), fmt_num(s.fraction)))
            .unwrap_or_default();
        t.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{}\n",
            o.name,
            o.unit,
            fmt_num(o.mean),
            fmt_num(o.rms),
            opt(o.rate_rms),
            opt(o.zero_crossing_rate),
            opt(o.expected_max),
            fmt_num(o.total_rms),
            mode,
            fraction
        ));
    }
    for m in &r.magnitudes {
        t.push_str(&format!(
            "{},{},{},{},,,,{},,\n",
            m.name,
            m.unit,
            fmt_num(m.mean),
            fmt_num(m.rms),
            fmt_num(m.total_rms)
        ));
    }
    t
}

/// `[low, high]` of a Monte Carlo median's 95 % confidence interval.
fn median_interval(b: &crate::response::monte_carlo::Band) -> String {
    format!("[{}, {}]", fmt_num(b.median_low), fmt_num(b.median_high))
}
