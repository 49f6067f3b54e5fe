//! The discrete loop's eigenvalues z of Φ_cl as modes: `s = ln z / T_s` (principal branch,
//! so |ω| ≤ π/T_s: a mode above the Nyquist frequency π/T_s shows at its alias), the
//! verdict from |z| with the continuous verdict's neutral rate (|ln|z|| ≤ T_s·neutral_rate,
//! i.e. |σ| ≤ neutral_rate, is neutral; [`crate::modes::StabilityRule::exact`]), and a name:
//! - the nearest continuous companion mode (the Padé(2) loop at τ_L + T_s the model
//!   carries) when s lies within [`NAME_MATCH`] × |λ_a| of it, λ_a being λ at its alias
//!   (ω folded into [0, π/T_s]: a companion mode above the Nyquist frequency is compared
//!   where it shows; such a discrete mode is `aliased`);
//! - otherwise `sampled.<group>`: the group (mechanical, payout, controller) holding the
//!   largest share of |v|² of the discrete eigenvector (mixed units: a coarse label).
//!
//! A mode named after an unresolved chain harmonic of the companion ([`Mode::resolved`]) is
//! unresolved too: not ranked as the least damped (as in the continuous report).
//!
//! z = 0 (the register's and a deadbeat pay-out's exact zeros) has no s: σ = −∞, stable.

use nalgebra::Complex;
use serde::Serialize;

use super::layout::{DiscreteLayout, Group};
use crate::modes::eigen::EigenTriple;
use crate::modes::{Mode, Stability, StabilityRule};

/// A discrete mode takes a continuous mode's name within this relative distance |s − λ|/|λ|.
pub const NAME_MATCH: f64 = 0.1;

/// One eigenvalue z of Φ_cl with Im z ≥ 0.
#[derive(Debug, Clone, Serialize)]
pub struct DiscreteMode {
    pub name: String,
    /// [Re z, Im z].
    pub z: [f64; 2],
    /// |z|.
    pub modulus: f64,
    /// σ = ln|z|/T_s [1/s]; null for z = 0.
    pub sigma: Option<f64>,
    /// ω = arg z / T_s ∈ [0, π/T_s] [rad/s]; null for z = 0.
    pub omega: Option<f64>,
    /// ζ = −σ/|s|; null for z = 0 or s = 0.
    pub zeta: Option<f64>,
    pub stability: Stability,
    /// The eigenvector's dominant group and its share of |v|².
    pub group: Group,
    pub group_share: f64,
    /// The nearest continuous companion mode and |s − λ| [1/s] (null without companion).
    pub companion: Option<String>,
    pub companion_distance: Option<f64>,
    /// Named after a companion mode above the Nyquist frequency (s is its alias).
    pub aliased: bool,
    /// False when named after an unresolved chain harmonic of the companion.
    pub resolved: bool,
}

impl DiscreteMode {
    /// s = ln z / T_s, None for z = 0.
    pub fn s(&self) -> Option<Complex<f64>> {
        Some(Complex::new(self.sigma?, self.omega?))
    }
}

/// s = ln z / T_s (principal branch), None for z = 0.
pub fn continuous(z: Complex<f64>, period: f64) -> Option<Complex<f64>> {
    (z.norm() > 0.0).then(|| z.ln() / period)
}

/// λ with its frequency folded into [0, π/T_s] (where exp(λT_s) shows).
pub fn alias(l: Complex<f64>, period: f64) -> Complex<f64> {
    let turn = 2.0 * std::f64::consts::PI / period;
    let folded = l.im.abs() - turn * (l.im.abs() / turn).round();
    Complex::new(l.re, folded.abs())
}

/// The modes of the eigen-triples (Im z ≥ 0 kept), named against `companion` (module doc).
pub fn modes(
    triples: &[EigenTriple],
    layout: &DiscreteLayout,
    period: f64,
    neutral_rate: f64,
    companion: &[&Mode],
) -> Vec<DiscreteMode> {
    let rule = StabilityRule::exact(neutral_rate);
    let mut out: Vec<DiscreteMode> = triples
        .iter()
        .filter(|t| t.value.im >= 0.0)
        .map(|t| {
            let z = t.value;
            let s = continuous(z, period);
            let sigma = s.map_or(f64::NEG_INFINITY, |s| s.re);
            let mut shares = [0.0; 3];
            for (v, g) in t.vector.iter().zip(&layout.groups) {
                shares[*g as usize] += v.norm_sqr();
            }
            let total: f64 = shares.iter().sum();
            let (k, top) = shares
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.total_cmp(b.1).then(b.0.cmp(&a.0)))
                .expect("three groups");
            let group = [Group::Mechanical, Group::Payout, Group::Controller][k];
            let nearest = s.and_then(|s| {
                companion
                    .iter()
                    .map(|m| {
                        let l = alias(Complex::new(m.eigenvalue[0], m.eigenvalue[1].abs()), period);
                        (m, (s - l).norm(), l.norm())
                    })
                    .min_by(|a, b| a.1.total_cmp(&b.1).then_with(|| a.0.name.cmp(&b.0.name)))
            });
            let nyquist = std::f64::consts::PI / period;
            let (name, resolved, aliased) = match nearest {
                Some((m, d, size)) if d <= NAME_MATCH * size => {
                    (m.name.clone(), m.resolved, m.eigenvalue[1].abs() > nyquist)
                }
                _ => (format!("sampled.{}", group.as_str()), true, false),
            };
            DiscreteMode {
                name,
                z: [z.re, z.im],
                modulus: z.norm(),
                sigma: s.map(|s| s.re),
                omega: s.map(|s| s.im),
                zeta: s.filter(|s| s.norm() > 0.0).map(|s| -s.re / s.norm()),
                stability: rule.verdict(sigma),
                group,
                group_share: if total > 0.0 { top / total } else { 0.0 },
                companion: nearest.map(|n| n.0.name.clone()),
                companion_distance: nearest.map(|n| n.1),
                aliased,
                resolved,
            }
        })
        .collect();
    // Slowest decay first (largest |z|), then frequency, then name: a total order.
    out.sort_by(|a, b| {
        b.modulus
            .total_cmp(&a.modulus)
            .then(a.z[1].total_cmp(&b.z[1]))
            .then_with(|| a.name.cmp(&b.name))
    });
    out
}

/// The least-damped mode: smallest ζ among the resolved modes that are not neutral and
/// have an s.
pub fn least_damped(modes: &[DiscreteMode]) -> Option<&DiscreteMode> {
    modes
        .iter()
        .filter(|m| m.stability != Stability::Neutral && m.resolved)
        .filter_map(|m| m.zeta.map(|z| (m, z)))
        .min_by(|a, b| a.1.total_cmp(&b.1).then_with(|| a.0.name.cmp(&b.0.name)))
        .map(|(m, _)| m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn s_of_z() {
        let t = 0.1;
        let s = Complex::new(-0.5, 3.0);
        let back = continuous((s * t).exp(), t).expect("z ≠ 0");
        assert!((back - s).norm() < 1e-12);
        // Above Nyquist (π/T_s ≈ 31.4 rad/s): the alias.
        let fast = Complex::new(-0.5, 40.0);
        let shown = continuous((fast * t).exp(), t).expect("z ≠ 0");
        assert!((shown.im - (40.0 - 2.0 * std::f64::consts::PI / t)).abs() < 1e-9);
        assert!(continuous(Complex::new(0.0, 0.0), t).is_none());
        assert!((alias(fast, t) - Complex::new(-0.5, shown.im.abs())).norm() < 1e-9);
    }
}
