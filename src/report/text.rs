//! The `analyze` terminal output: the trim, the coupling figure and one mode table per
//! block, with the analytic reference periods beside the modes they describe.

use std::fmt::Write;

use crate::analysis::{Analysis, BlockAnalysis};
use crate::modes::{Mode, Stability, Verdict};

/// `x` rounded to `digits` significant digits.
fn significant(x: f64, digits: i32) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let scale = 10f64.powi(digits - 1 - x.abs().log10().floor() as i32);
    (x * scale).round() / scale
}

fn opt(v: Option<f64>, width: usize, precision: usize) -> String {
    match v {
        Some(x) => format!("{x:>width$.precision$}"),
        None => format!("{:>width$}", "–"),
    }
}

pub fn render_analysis(case_name: &str, a: &Analysis) -> String {
    let mut s = String::new();
    let t = &a.trim;
    let m = &a.summary;
    let _ = writeln!(
        s,
        "aerostab {} — case {case_name}, U = {} m/s",
        env!("CARGO_PKG_VERSION"),
        a.wind_speed
    );
    let _ = writeln!(s);
    let stage = t
        .convex_stage
        .as_ref()
        .map(|c| {
            format!(
                ", convex stage {} alternations / {} QP iterations",
                c.alternations, c.qp_iterations
            )
        })
        .unwrap_or_default();
    let _ = writeln!(
        s,
        "Trim: {:?} (Newton {} iterations + {} with a reused Jacobian{stage})",
        t.status, t.newton_iterations, t.reused_jacobian_steps
    );
    let p = m.aerostat_position;
    let _ = writeln!(
        s,
        "  aerostat c.m.     x = {:.3} m, z = {:.3} m, pitch θ = {:.3}° ({})",
        p[0],
        p[2],
        m.pitch_deg,
        if m.pitch_deg < 0.0 { "nose up" } else { "nose down" }
    );
    if m.lines.len() > 1 {
        // A network: every line's tensions and safety factor, every body's position.
        for l in &m.lines {
            let _ = writeln!(
                s,
                "  line {:<12} top {:.1} N, bottom {:.1} N, max {:.1} N, safety factor {:.2}, lowest point z = {:.2} m",
                l.name, l.top_tension, l.bottom_tension, l.max_tension, l.safety_factor, l.lowest_z
            );
        }
        for b in &m.bodies {
            let _ = writeln!(
                s,
                "  body {:<12} at ({:.4}, {:.4}, {:.4}) m",
                b.name, b.position[0], b.position[1], b.position[2]
            );
        }
    } else {
        let _ = writeln!(
            s,
            "  tether            top tension {:.1} N, max {:.1} N, safety factor {:.2}",
            m.top_tension, m.max_tension, m.safety_factor
        );
    }
    let _ = writeln!(
        s,
        "  blow-down         {:.2}° (elevation at top {:.2}°, at anchor {:.2}°), airspeed {:.2} m/s",
        m.blow_down_deg, m.top_elevation_deg, m.anchor_elevation_deg, m.airspeed
    );
    let fins: Vec<String> = m
        .fins
        .iter()
        .map(|f| {
            format!(
                "{} {:.2}°{}",
                f.name,
                f.alpha_deg,
                if f.stalled { " STALLED" } else { "" }
            )
        })
        .collect();
    let _ = writeln!(s, "  fin angles        {}", fins.join(", "));
    let _ = writeln!(
        s,
        "  residual          static {:.2e} (scaled), ‖f(X*)‖∞ {:.2e}, lateral {:.2e}",
        t.residual, t.state_residual, t.lateral_residual
    );
    for w in &m.validity_warnings {
        let _ = writeln!(
            s,
            "  WARNING           outside the model's validity ({}): {w}",
            w.kind.as_str()
        );
    }
    let c = &a.coupling;
    let _ = writeln!(
        s,
        "Coupling: max|A_long,lat| = {:.2e}, max|A_lat,long| = {:.2e}, max|A| = {:.3e} (relative {:.1e})",
        c.longitudinal_from_lateral, c.lateral_from_longitudinal, c.matrix_max, c.relative
    );
    let e = &a.state_matrix.step_error;
    let _ = writeln!(
        s,
        "FD step check: max|A(h) − A(h/2)| = {:.2e} ({:.1e} of max|A|)",
        e.max_change, e.relative
    );
    for b in &a.blocks {
        let _ = writeln!(s);
        render_block(&mut s, b);
    }
    s
}

fn render_block(s: &mut String, b: &BlockAnalysis) {
    let named = |stability| {
        b.modes
            .iter()
            .filter(|m| m.metrics.stability == stability)
            .map(|m| m.name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let verdict = match b.verdict() {
        Verdict::Neutral => "neutral: no mode is damped (zero wind has no aerodynamic damping)".to_string(),
        Verdict::Stable => "stable".to_string(),
        Verdict::Unstable => format!("UNSTABLE: {}", named(Stability::Unstable)),
        Verdict::Undetermined => format!(
            "UNDETERMINED: the finite-difference uncertainty cannot decide the sign of σ for {}",
            named(Stability::Undetermined)
        ),
    };
    let least = b
        .least_damped()
        .map(|m| {
            format!(
                "; least damped: {} (ζ = {:.4})",
                m.name,
                m.metrics.zeta.unwrap_or(f64::NAN)
            )
        })
        .unwrap_or_default();
    let unresolved = b.modes.iter().filter(|m| !m.resolved).count();
    let not_ranked = if unresolved > 0 {
        format!(" (among resolved modes; {unresolved} marked (unresolved) below are not ranked)")
    } else {
        String::new()
    };
    let _ = writeln!(
        s,
        "{} block ({} states): {verdict}{least}{not_ranked}",
        title(b.kind.as_str()),
        b.states.len()
    );
    let width = b
        .modes
        .iter()
        .map(|m| shown_name(m).chars().count())
        .max()
        .unwrap_or(0)
        .max(24);
    let _ = writeln!(
        s,
        "  {:<width$} {:>11} {:>11} {:>11} {:>9} {:>10} {:>10} {:>12} {:>12} {:>5}  reference τ_n [s]: point mass / lumped / continuum",
        "mode", "σ [1/s]", "ω_d [rad/s]", "ω_n [rad/s]", "ζ [-]", "τ_n [s]", "τ_d [s]", "t½|t×2 [s]", "stability", "conf"
    );
    for m in &b.modes {
        let _ = writeln!(s, "{}", mode_row(m, width));
    }
    if b.modes.iter().any(|m| !m.resolved) {
        let _ = writeln!(
            s,
            "  (unresolved): the element count does not resolve it (expected discretization error above settings.modes.max_discretization_error, or a harmonic mixed with a body mode; see `aerostab converge`); not ranked as least damped"
        );
    }
    for name in duplicate_names(b) {
        let _ = writeln!(
            s,
            "  note: several modes are named `{name}`: their energy and shape look alike; tell them apart by ω_n and ζ"
        );
    }
}

fn title(name: &str) -> String {
    let mut c = name.chars();
    c.next()
        .map(|f| f.to_uppercase().collect::<String>() + c.as_str())
        .unwrap_or_default()
}

/// The name shown in the tables: `(unresolved)` marks a chain harmonic the element count
/// does not resolve.
fn shown_name(m: &Mode) -> String {
    if m.resolved {
        m.name.clone()
    } else {
        format!("{} (unresolved)", m.name)
    }
}

fn mode_row(m: &Mode, width: usize) -> String {
    let x = &m.metrics;
    let reference = m
        .reference
        .as_ref()
        .map(|r| {
            format!(
                "{:.3} / {} / {:.3}",
                r.point_mass,
                r.lumped_chain
                    .or(r.heavy_spring)
                    .map(|v| format!("{v:.3}"))
                    .unwrap_or("–".into()),
                r.continuum
            )
        })
        .unwrap_or_default();
    let name = shown_name(m);
    // Time to half (σ < 0) or to double (σ > 0) the amplitude.
    let halving = match (x.time_to_half, x.time_to_double) {
        (Some(t), _) => format!("½ {}", crate::format::fmt_num(significant(t, 4))),
        (_, Some(t)) => format!("×2 {}", crate::format::fmt_num(significant(t, 4))),
        _ => "–".into(),
    };
    format!(
        "  {:<width$} {:>11.3e} {:>11.5} {:>11.5} {} {} {} {halving:>12} {:>12} {:>5.2}  {reference}",
        name,
        x.sigma,
        x.omega_d,
        x.omega_n,
        opt(x.zeta, 9, 4),
        opt(x.period_n, 10, 3),
        opt(x.period_d, 10, 3),
        x.stability.as_str(),
        m.confidence
    )
}

/// Names used by more than one mode of the block.
pub fn duplicate_names(b: &BlockAnalysis) -> Vec<&str> {
    let mut names: Vec<&str> = vec![];
    for (i, m) in b.modes.iter().enumerate() {
        if b.modes[..i].iter().any(|o| o.name == m.name) && !names.contains(&m.name.as_str()) {
            names.push(&m.name);
        }
    }
    names
}

/// The closed-loop header line of a controlled model's analysis (with the trim's pay-outs
/// ΔL_j* = L_j* − L_j⁰), None for a passive model.
pub fn closed_loop_line(model: &crate::model::Model, a: &Analysis) -> Option<String> {
    let c = model.control()?;
    let payouts = crate::trim::controlled::payouts(model, &a.trim.state).unwrap_or_default();
    Some(format!(
        "{}; pay-outs ΔL* = [{}] m\n",
        c.describe(),
        payouts.iter().map(|v| format!("{v:.4}")).collect::<Vec<_>>().join(", ")
    ))
}
