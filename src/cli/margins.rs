//! `aerostab margins CASE --wind U|LIST [--latency LIST] [--json FILE] [--out DIR] [--force]
//! [--set k=v]…`: the gain and delay margins of the winch loop ([`crate::margins`]). One
//! wind speed and at most one latency: the single report (text and JSON). Several: the
//! series ([`crate::margins::series`]), each (τ_L, U) a full margins run, as a table, the
//! JSON `{case, title, points}` and the folder ([`crate::report::margins_files`]). Every
//! output path is checked before the work. Exit 0 when the report is made (an unstable
//! nominal loop's, or a series with failed points, too: it says so), 2 for bad input (a
//! case without `control`, a refused latency), 1 when the single point's trim or analysis
//! fails.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::args::MarginsArgs;
use super::error::CliError;
use super::out;
use crate::budget::Estimate;
use crate::format::fmt_num;
use crate::margins::refine::Refined;
use crate::margins::series::{margin_series, MarginSeries, SeriesPoint};
use crate::margins::{margins, Check, Failing, GainMargins, Margin, MarginError, Margins};
use crate::model::load_case_recorded;
use crate::report::folder::{check_folder, write_folder};
use crate::report::margins_files::{margins_files, series_json, series_text};
use crate::report::write::{check_target, write_atomic};

/// The evaluations of a full report, for the run-time estimate.
const EVALUATIONS: f64 = 200.0;

/// At most this many latencies in one `--latency` list.
pub const MAX_LATENCIES: usize = 1000;

/// The `--latency` values [s]: `START:STOP:STEP` or a comma list of numbers, increasing
/// (each is then checked by the case's rule for `control.latency`).
fn parse_latencies(text: &str) -> Result<Vec<f64>, CliError> {
    let bad = |why: String| CliError::BadArgument(format!("--latency {text}: {why}"));
    let values: Vec<f64> = if crate::model::range::is_range(text) {
        crate::model::range::parse_range(text, MAX_LATENCIES).map_err(|e| bad(e.to_string()))?
    } else {
        text.split(',')
            .map(|v| match v.trim().parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(crate::format::unsigned_zero(x)),
                _ => Err(bad(format!("`{}` is not a finite number", v.trim()))),
            })
            .collect::<Result<_, _>>()?
    };
    if values.len() > MAX_LATENCIES {
        return Err(bad(format!(
            "{} values exceed the limit of {MAX_LATENCIES}",
            values.len()
        )));
    }
    if let Some(w) = values.windows(2).find(|w| w[1] <= w[0]) {
        return Err(bad(format!(
            "the values must increase, got {} then {}",
            fmt_num(w[0]),
            fmt_num(w[1])
        )));
    }
    Ok(values)
}

pub fn run(args: &MarginsArgs) -> Result<(), CliError> {
    let latencies = args.latency.as_deref().map(parse_latencies).transpose()?;
    // One latency is a `--set control.latency=…`: the single report, with it in the title.
    let mut overrides = args.case.overrides.clone();
    if let Some([t]) = latencies.as_deref() {
        overrides.push(format!("control.latency={t}"));
    }
    let (case, provenance) = load_case_recorded(&args.case.case, &overrides)?;
    let speeds = super::speeds::parse("--wind", &args.wind)?;
    let Some(control) = case.control.as_ref().filter(|c| c.enabled) else {
        return Err(MarginError::NoController.into());
    };
    let latencies = match latencies {
        Some(l) if l.len() > 1 => l,
        _ => vec![control.latency],
    };
    if let Some(path) = &args.json {
        check_target(path)?;
    }
    if let Some(dir) = &args.out {
        check_folder(dir, args.force)?;
    }
    let points = speeds.len() * latencies.len();
    Estimate::sequential(case.budget_elements(), EVALUATIONS * points as f64).check("margins", args.case.allow_long)?;
    let title = provenance.title(&case.name);
    let series = if points == 1 {
        let model = crate::trim::system::model_of(&case)?;
        let m = margins(&model, speeds[0], &case.settings)?;
        out(&render(&title, &m))?;
        if let Some(path) = &args.json {
            let mut value = serde_json::to_value(&m).expect("the margins serialize");
            value["case"] = serde_json::Value::String(case.name.clone());
            value["title"] = serde_json::Value::String(title.clone());
            let text = serde_json::to_string_pretty(&value).expect("the margins serialize");
            write_atomic(path, text.as_bytes())?;
            out(&format!("\nJSON report: {}\n", path.display()))?;
        }
        MarginSeries {
            wind_speeds: speeds.to_vec(),
            latencies: latencies.clone(),
            points: vec![SeriesPoint {
                wind_speed: speeds[0],
                latency: latencies[0],
                margins: Some(m),
                reason: None,
            }],
        }
    } else {
        let bar = ProgressBar::with_draw_target(
            Some(points as u64),
            if std::io::stderr().is_terminal() {
                ProgressDrawTarget::stderr()
            } else {
                ProgressDrawTarget::hidden()
            },
        );
        bar.set_style(ProgressStyle::with_template("{bar:40} {pos}/{len} points, ETA {eta}").expect("valid template"));
        let series = margin_series(&case, &speeds, &latencies, &|| bar.inc(1))?;
        bar.finish_and_clear();
        out(&series_text(&title, &series))?;
        if let Some(path) = &args.json {
            let text =
                serde_json::to_string_pretty(&series_json(&case.name, &title, &series)).expect("the margins serialize");
            write_atomic(path, text.as_bytes())?;
            out(&format!("\nJSON report: {}\n", path.display()))?;
        }
        series
    };
    if let Some(dir) = &args.out {
        write_folder(dir, &margins_files(&case.name, &title, &series)?, args.force)?;
        out(&format!("report: {}\n", dir.join("index.html").display()))?;
    }
    Ok(())
}

fn mode(f: &Failing) -> String {
    format!(
        "{} (σ = {} 1/s, ω = {} rad/s)",
        f.name,
        fmt_num(f.sigma),
        fmt_num(f.omega_d)
    )
}

fn check(c: &Check) -> String {
    let verdict = if c.stable { "stable" } else { "unstable" };
    let ok = if c.passed { "ok" } else { "FAILED" };
    format!("{} {verdict} ({ok})", fmt_num(c.value))
}

fn margin_line(label: &str, unit: &str, m: &Margin) -> String {
    let how = match &m.refinement {
        Refined::Root { iterations, .. } => format!("σ = 0 in {iterations} steps"),
        Refined::Unrefined { reason } => format!("bisection midpoint: {reason}"),
    };
    format!(
        "  {label:<14} {}{unit} ({how})  [bisection: stable {} | unstable {}]  crossing: {}  checks: {}, {}\n",
        fmt_num(m.value),
        fmt_num(m.stable_side),
        fmt_num(m.unstable_side),
        m.mode.as_ref().map_or("–".into(), mode),
        check(&m.inside),
        check(&m.outside)
    )
}

fn gains_block(name: &str, g: &GainMargins) -> String {
    let mut t = format!("{name}:\n");
    for (label, m) in [
        ("upper κ", &g.upper),
        ("lower κ", &g.lower),
        ("stable below κ", &g.stable_below),
    ] {
        if let Some(m) = m {
            t.push_str(&margin_line(label, "", m));
        }
    }
    for n in &g.notes {
        t.push_str(&format!("  note: {n}\n"));
    }
    t
}

fn render(title: &str, m: &Margins) -> String {
    let mut t = format!(
        "{title}, U = {} m/s\nloop: k_p {} k_i {} 1/s k_d {} s, τ_L = {} s, delay {}; bisection of the verdict to {} relative, then σ = 0 of the crossing mode to {} relative; κ in [{}, {}], τ_L up to {} s\n\n",
        fmt_num(m.wind_speed),
        fmt_num(m.kp),
        fmt_num(m.ki),
        fmt_num(m.kd),
        fmt_num(m.latency),
        m.delay_model,
        fmt_num(m.tolerance),
        fmt_num(crate::margins::refine::ROOT_TOLERANCE),
        fmt_num(m.gain_floor),
        fmt_num(m.gain_cap),
        fmt_num(m.delay_cap)
    );
    if m.nominal.stable {
        t.push_str("nominal loop: STABLE\n");
    } else {
        t.push_str("nominal loop: UNSTABLE — no margins; the failing modes:\n");
        for f in &m.nominal.failing {
            t.push_str(&format!("  {}\n", mode(f)));
        }
    }
    t.push('\n');
    t.push_str(&gains_block("gain margin (all gains × κ)", &m.gain_margin));
    t.push_str(&gains_block("k_p alone × κ", &m.per_gain.kp));
    t.push_str(&gains_block("k_i alone × κ", &m.per_gain.ki));
    t.push_str(&gains_block("k_d alone × κ", &m.per_gain.kd));
    t.push_str("delay margin (total latency τ_L):\n");
    if let Some(d) = &m.delay_margin {
        t.push_str(&margin_line("τ_L", " s", d));
    }
    if let Some(n) = &m.delay_margin_note {
        // A note beside a margin explains it (the sampled loop's whole samples).
        let lead = if m.delay_margin.is_some() { "note" } else { "none" };
        t.push_str(&format!("  {lead}: {n}\n"));
    }
    t.push('\n');
    match (&m.loop_transfer, &m.loop_transfer_note) {
        (Some(r), _) => t.push_str(&crate::margins::loop_text::render(r)),
        (None, Some(n)) => t.push_str(&format!("loop transfer: none: {n}\n")),
        (None, None) => {}
    }
    t.push_str(&format!("\n{} evaluations (trim + eigen-analysis)\n", m.evaluations));
    t
}
