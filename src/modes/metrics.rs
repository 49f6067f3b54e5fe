//! Modal metrics of an eigenvalue (MODEL.md section 10).
//!
//! For `λ = σ ± i ω_d`: `ω_n = |λ|` [rad/s], `ζ = −σ/ω_n` (positive = damped),
//! `τ_n = 2π/ω_n`, `τ_d = 2π/ω_d` [s]; every eigenvalue off the neutral band, real or
//! complex, has its time to half (σ < 0) or double (σ > 0) the amplitude `ln 2/|σ|`.
//!
//! The verdict on the sign of σ ([`StabilityRule`]), with `e` = 10 × the mode's
//! finite-difference uncertainty (the eigenvalue's move when the steps are halved):
//! - |σ| ≤ neutral rate: **neutral** (zero wind has no aerodynamic damping, the yaw is
//!   neutral);
//! - |σ| > e: **stable** or **unstable** by the sign of σ — decided;
//! - otherwise the finite differences cannot decide the sign: **neutral** while
//!   e ≤ the largest neutral uncertainty (the mode's growth, if any, is too slow to matter:
//!   doubling in at least ln 2 / that rate), else **undetermined**. A positive σ is never
//!   neutral because its uncertainty is large.

use nalgebra::Complex;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stability {
    Stable,
    Neutral,
    Unstable,
    /// The finite-difference uncertainty is too large to decide the sign of σ.
    Undetermined,
}

impl Stability {
    /// The serde (snake_case) name, as every report spells it.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Stable => "stable",
            Self::Neutral => "neutral",
            Self::Unstable => "unstable",
            Self::Undetermined => "undetermined",
        }
    }
}

/// The verdict on a set of modes (a block, an analysis): unstable if any mode is, else
/// undetermined if any mode's sign is undecided, else neutral if every mode is, else
/// stable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    Stable,
    Neutral,
    Unstable,
    Undetermined,
}

impl Verdict {
    pub fn of(stabilities: impl IntoIterator<Item = Stability>) -> Self {
        let (mut any, mut unstable, mut undetermined, mut all_neutral) = (false, false, false, true);
        for s in stabilities {
            any = true;
            unstable |= s == Stability::Unstable;
            undetermined |= s == Stability::Undetermined;
            all_neutral &= s == Stability::Neutral;
        }
        if unstable {
            Self::Unstable
        } else if undetermined {
            Self::Undetermined
        } else if any && all_neutral {
            Self::Neutral
        } else {
            Self::Stable
        }
    }

    /// No mode is unstable or undecided.
    pub fn is_stable(self) -> bool {
        matches!(self, Self::Stable | Self::Neutral)
    }

    pub fn as_str(self) -> &'static str {
        match self {
            Self::Stable => "stable",
            Self::Neutral => "neutral",
            Self::Unstable => "unstable",
            Self::Undetermined => "undetermined",
        }
    }
}

/// How the sign of a real part is decided (module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StabilityRule {
    /// |σ| at or below this [1/s] is neutral.
    pub neutral_rate: f64,
    /// 10 × the mode's finite-difference uncertainty [1/s].
    pub uncertainty: f64,
    /// An undecided sign is neutral while `uncertainty` is at most this [1/s].
    pub max_neutral_uncertainty: f64,
}

/// The factor on the finite-difference uncertainty within which a sign is undecided.
pub const UNCERTAINTY_FACTOR: f64 = 10.0;

impl StabilityRule {
    pub fn new(neutral_rate: f64, fd_uncertainty: f64, max_neutral_uncertainty: f64) -> Self {
        Self {
            neutral_rate,
            uncertainty: UNCERTAINTY_FACTOR * fd_uncertainty,
            max_neutral_uncertainty,
        }
    }

    /// A rule with no uncertainty: only the neutral rate.
    pub fn exact(neutral_rate: f64) -> Self {
        Self::new(neutral_rate, 0.0, 0.0)
    }

    pub fn verdict(&self, sigma: f64) -> Stability {
        if sigma.abs() <= self.neutral_rate {
            Stability::Neutral
        } else if sigma.abs() > self.uncertainty {
            if sigma < 0.0 {
                Stability::Stable
            } else {
                Stability::Unstable
            }
        } else if self.uncertainty <= self.max_neutral_uncertainty {
            Stability::Neutral
        } else {
            Stability::Undetermined
        }
    }

    /// |λ| below this is a zero eigenvalue: no frequency, damping or period.
    fn zero_band(&self) -> f64 {
        self.neutral_rate
            .max(self.uncertainty.min(self.max_neutral_uncertainty))
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ModeMetrics {
    pub sigma: f64,
    pub omega_d: f64,
    pub omega_n: f64,
    /// None for λ = 0 (|λ| within the neutral band).
    pub zeta: Option<f64>,
    /// None for λ = 0 (|λ| within the neutral band) and for a real eigenvalue.
    pub period_n: Option<f64>,
    /// None for a real eigenvalue.
    pub period_d: Option<f64>,
    /// ln 2/|σ| for a decaying mode (σ < 0, outside the neutral band), real or complex.
    pub time_to_half: Option<f64>,
    /// ln 2/σ for a growing mode (σ > 0, outside the neutral band), real or complex.
    pub time_to_double: Option<f64>,
    pub stability: Stability,
}

impl ModeMetrics {
    /// Metrics of `lambda` (its ω_d is taken as |Im λ|), its stability by `rule`.
    pub fn of(lambda: Complex<f64>, rule: &StabilityRule) -> Self {
        let sigma = lambda.re;
        let omega_d = lambda.im.abs();
        let omega_n = lambda.norm();
        let tau = std::f64::consts::TAU;
        let real = omega_d == 0.0;
        // A zero eigenvalue (within the neutral band): no frequency, damping or period.
        let zero = omega_n <= rule.zero_band();
        let stability = rule.verdict(sigma);
        let ln2 = std::f64::consts::LN_2;
        Self {
            sigma,
            omega_d,
            omega_n,
            zeta: (!zero).then(|| -sigma / omega_n),
            // A real root does not oscillate: its time constant is the time to half/double.
            period_n: (!zero && !real).then(|| tau / omega_n),
            period_d: (!zero && !real).then(|| tau / omega_d),
            time_to_half: (stability != Stability::Neutral && sigma < 0.0).then(|| ln2 / -sigma),
            time_to_double: (stability != Stability::Neutral && sigma > 0.0).then(|| ln2 / sigma),
            stability,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn damped_oscillator() {
        // ω_n = 2, ζ = 0.1: λ = −0.2 ± i 2 sqrt(0.99).
        let m = ModeMetrics::of(Complex::new(-0.2, 2.0 * 0.99f64.sqrt()), &StabilityRule::exact(1e-9));
        assert!((m.omega_n - 2.0).abs() < 1e-12);
        assert!((m.zeta.unwrap() - 0.1).abs() < 1e-12);
        assert!((m.period_n.unwrap() - std::f64::consts::PI).abs() < 1e-12);
        assert_eq!(m.stability, Stability::Stable);
        // Issue 11: an oscillatory mode has its time to half too (ln 2/0.2).
        assert!((m.time_to_half.unwrap() - std::f64::consts::LN_2 / 0.2).abs() < 1e-12);
        assert!(m.time_to_double.is_none());
        let growing = ModeMetrics::of(Complex::new(0.00155, 0.3), &StabilityRule::exact(1e-6));
        assert!((growing.time_to_double.unwrap() - std::f64::consts::LN_2 / 0.00155).abs() < 1e-9);
    }

    #[test]
    fn real_and_zero_eigenvalues() {
        let grow = ModeMetrics::of(Complex::new(0.5, 0.0), &StabilityRule::exact(1e-9));
        assert_eq!(grow.stability, Stability::Unstable);
        assert!((grow.time_to_double.unwrap() - 2f64.ln() / 0.5).abs() < 1e-12);
        assert!(grow.period_d.is_none() && grow.period_n.is_none());
        let zero = ModeMetrics::of(Complex::new(0.0, 0.0), &StabilityRule::exact(1e-9));
        assert_eq!(zero.stability, Stability::Neutral);
        assert!(zero.zeta.is_none() && zero.period_n.is_none());
    }

    #[test]
    fn a_sign_the_uncertainty_cannot_decide_is_neutral_only_when_slow() {
        // Issue 10 item 7: σ = +10 1/s with a large FD uncertainty was called neutral.
        let rule = StabilityRule::new(1e-6, 5.0, 1e-4);
        assert_eq!(rule.verdict(10.0), Stability::Undetermined);
        assert_eq!(rule.verdict(-10.0), Stability::Undetermined);
        assert_eq!(rule.verdict(60.0), Stability::Unstable);
        assert_eq!(rule.verdict(5e-7), Stability::Neutral);
        // Zero wind: σ = −1.9e-6 with uncertainty 9.4e-7 (10× = 9.4e-6 ≤ 1e-4).
        let zero_wind = StabilityRule::new(1e-6, 9.4e-7, 1e-4);
        assert_eq!(zero_wind.verdict(-1.9e-6), Stability::Neutral);
        assert_eq!(zero_wind.verdict(1.9e-6), Stability::Neutral);
        assert_eq!(zero_wind.verdict(2e-5), Stability::Unstable);
        let m = ModeMetrics::of(Complex::new(10.0, 1.0), &rule);
        assert_eq!(m.stability, Stability::Undetermined);
        assert!(m.zeta.is_some(), "an undetermined mode still has its ζ");
    }

    #[test]
    fn stability_text_is_the_serde_name() {
        use Stability::*;
        for s in [Stable, Neutral, Unstable, Undetermined] {
            assert_eq!(serde_json::to_value(s).unwrap(), s.as_str(), "{s:?}");
        }
    }
}
