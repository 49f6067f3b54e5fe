//! The text of the frequency-domain report ([`super::loop_transfer::LoopReport`]) for
//! `aerostab margins`: κ [-], ω [rad/s], τ [s], phase margins [deg].

use super::loop_transfer::LoopReport;
use crate::format::fmt_num;

fn opt(v: Option<f64>) -> String {
    v.map_or("–".into(), fmt_num)
}

/// The block's lines (ending with a newline).
pub fn render(r: &LoopReport) -> String {
    let mut t = format!(
        "loop transfer L(jω) (broken at the errors; {} frequencies, {} … {} rad/s):\n",
        r.grid_points,
        fmt_num(r.omega_min),
        fmt_num(r.omega_max)
    );
    let crossings: Vec<String> = r
        .kappa_crossings
        .iter()
        .map(|g| format!("κ {} at ω {}", fmt_num(g.kappa), fmt_num(g.omega)))
        .collect();
    t.push_str(&format!(
        "  eigenloci on the negative real axis (model's delay, κ ≤ {}): {}{}\n",
        fmt_num(super::GAIN_CAP),
        if crossings.is_empty() {
            "none".into()
        } else {
            crossings.join(", ")
        },
        match r.kappa_crossings_above_cap {
            0 => String::new(),
            k => format!(" ({k} more above the cap, not listed)"),
        }
    ));
    t.push_str(&format!(
        "  all gains: upper κ {} (eigenvalues {}, relative difference {}, inside the checked interval: {}), lower κ {}\n",
        opt(r.kappa_upper),
        opt(r.kappa_upper_bisection),
        opt(r.kappa_upper_relative_difference),
        r.kappa_upper_in_bracket.map_or("–", |b| if b { "yes" } else { "NO" }),
        opt(r.kappa_lower)
    ));
    let units: Vec<String> = r
        .unit_crossings
        .iter()
        .map(|u| format!("ω {} (Δτ {} s)", fmt_num(u.omega), fmt_num(u.extra_delay)))
        .collect();
    t.push_str(&format!(
        "  |λ| = 1 with the exact delay: {}\n",
        if units.is_empty() {
            "none".into()
        } else {
            units.join(", ")
        }
    ));
    t.push_str(&format!(
        "  delay margin, exact delay: τ_L {} s at ω {} rad/s (Padé bisection: {} s)\n",
        opt(r.delay_margin_exact),
        opt(r.delay_crossover),
        opt(r.delay_margin_pade)
    ));
    for l in &r.per_loop {
        let critical = l.critical.as_ref().map_or("–".into(), |c| {
            format!(
                "PM {}° at ω_c {} rad/s, PM/ω_c {} s",
                fmt_num(c.phase_margin_deg),
                fmt_num(c.omega),
                fmt_num(c.delay_margin)
            )
        });
        t.push_str(&format!(
            "  loop {} alone (others closed): upper κ {}, lower κ {}, {}\n",
            l.winch,
            opt(l.upper),
            opt(l.lower),
            critical
        ));
    }
    for n in &r.notes {
        t.push_str(&format!("  note: {n}\n"));
    }
    t
}
