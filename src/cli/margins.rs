//! `aerostab margins CASE --wind U [--json FILE] [--set k=v]…`: the gain and delay margins
//! of the winch loop ([`crate::margins`]). Exit 0 when the report is made (an unstable
//! nominal loop's report too: it says so), 2 for bad input (a case without `control`), 1
//! when a trim or an analysis fails.

use super::args::MarginsArgs;
use super::error::CliError;
use super::out;
use crate::budget::Estimate;
use crate::format::fmt_num;
use crate::margins::{margins, Check, Failing, GainMargins, Margin, MarginError, Margins};
use crate::model::load_case_recorded;
use crate::report::write::{check_target, write_atomic};

/// The evaluations of a full report, for the run-time estimate.
const EVALUATIONS: f64 = 200.0;

pub fn run(args: &MarginsArgs) -> Result<(), CliError> {
    let (case, provenance) = load_case_recorded(&args.case.case, &args.case.overrides)?;
    super::speeds::single("--wind", args.wind)?;
    if !case.control.as_ref().is_some_and(|c| c.enabled) {
        return Err(MarginError::NoController.into());
    }
    if let Some(path) = &args.json {
        check_target(path)?;
    }
    Estimate::sequential(case.budget_elements(), EVALUATIONS).check("margins", args.case.allow_long)?;
    let model = crate::trim::system::model_of(&case)?;
    let m = margins(&model, args.wind, &case.settings)?;
    out(&render(&provenance.title(&case.name), &m))?;
    if let Some(path) = &args.json {
        let mut value = serde_json::to_value(&m).expect("the margins serialize");
        value["case"] = serde_json::Value::String(case.name.clone());
        value["title"] = serde_json::Value::String(provenance.title(&case.name));
        let text = serde_json::to_string_pretty(&value).expect("the margins serialize");
        write_atomic(path, text.as_bytes())?;
        out(&format!("\nJSON report: {}\n", path.display()))?;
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
    format!(
        "  {label:<14} {}{unit}  [stable {} | unstable {}]  crossing: {}  checks: {}, {}\n",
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
        "{title}, U = {} m/s\nloop: k_p {} k_i {} 1/s k_d {} s, τ_L = {} s, delay {}; bisection to {} relative; κ in [{}, {}], τ_L up to {} s\n\n",
        fmt_num(m.wind_speed),
        fmt_num(m.kp),
        fmt_num(m.ki),
        fmt_num(m.kd),
        fmt_num(m.latency),
        m.delay_model,
        fmt_num(m.tolerance),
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
