//! The "sampled-data loop" section of `analyze`'s text report: T_s, d, the verdict (the
//! case's stability verdict with `delay_model: sampled`), the least-damped mode, and the
//! slowest-decaying resolved discrete modes as s = ln z / T_s (the unresolved chain
//! harmonics are counted, not listed: they are in the JSON).

use std::fmt::Write;

use super::{DiscreteMode, SampledAnalysis};
use crate::format::fmt_num;

/// How many modes (largest |z| first) the table lists.
pub const LISTED: usize = 16;

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("–".into(), |v| format!("{v:.digits$}"))
}

fn row(s: &mut String, m: &DiscreteMode) {
    let name = if m.aliased {
        format!("{} (aliased)", m.name)
    } else {
        m.name.clone()
    };
    let _ = writeln!(
        s,
        "  {:<56} {:>9.6} {:>11} {:>11} {:>9} {:>12} {:<10} {:.2}",
        name,
        m.modulus,
        m.sigma.map_or("−∞".into(), |v| format!("{v:.4e}")),
        opt(m.omega, 5),
        opt(m.zeta, 4),
        m.stability.as_str(),
        m.group.as_str(),
        m.group_share
    );
}

/// The section (starting with a blank line).
pub fn render(a: &SampledAnalysis) -> String {
    let mut s = String::new();
    let verdict = if a.stable {
        "stable".to_string()
    } else {
        let failing: Vec<&str> = a
            .modes
            .iter()
            .filter(|m| {
                !matches!(
                    m.stability,
                    crate::modes::Stability::Stable | crate::modes::Stability::Neutral
                )
            })
            .map(|m| m.name.as_str())
            .collect();
        format!("UNSTABLE: {}", failing.join(", "))
    };
    let _ = writeln!(
        s,
        "\nSampled-data loop (RESPONSE.md §7(b), speed command; this decides the stability): T_s = {} s, d = {} register samples (τ_L = {} s modelled as {} s), {} states",
        fmt_num(a.period),
        a.shift,
        fmt_num(a.latency),
        fmt_num(a.modelled_latency),
        a.states.len()
    );
    let least = a.least_damped.as_ref().map_or(String::new(), |m| {
        format!("; least damped: {} (ζ = {})", m.name, opt(m.zeta, 4))
    });
    let _ = writeln!(
        s,
        "  verdict: {verdict} (spectral radius max|z| = {:.6}){least}",
        a.spectral_radius
    );
    let _ = writeln!(
        s,
        "  s = ln z / T_s (principal branch): a mode above the Nyquist π/T_s = {} rad/s shows at its alias; the blocks above are the continuous companion (Padé(2), τ = τ_L + T_s = {} s), named after which the discrete modes are",
        fmt_num(a.nyquist),
        fmt_num(a.effective_delay)
    );
    let _ = writeln!(
        s,
        "  {:<56} {:>9} {:>11} {:>11} {:>9} {:>12} {:<10} share",
        "mode (resolved, largest |z| first)", "|z|", "σ [1/s]", "ω [rad/s]", "ζ [-]", "stability", "group"
    );
    let resolved: Vec<&DiscreteMode> = a.modes.iter().filter(|m| m.resolved).collect();
    for m in resolved.iter().take(LISTED) {
        row(&mut s, m);
    }
    let unresolved = a.modes.len() - resolved.len();
    let more = resolved.len().saturating_sub(LISTED);
    if more + unresolved > 0 {
        let _ = writeln!(
            s,
            "  … {more} more resolved and {unresolved} named after unresolved chain harmonics (all in the JSON report)"
        );
    }
    s
}
