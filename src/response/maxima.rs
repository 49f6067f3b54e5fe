//! Expected maxima of a stationary Gaussian output over a duration T (RESPONSE.md
//! section 9; Rice 1944, Davenport 1964).
//!
//! ```text
//! ν₀ = σ_ẏ / (2π σ_y)                       mean up-crossing rate of the mean [1/s]
//! E[max |y − ȳ|] ≈ σ_y (√(2 ln ν T) + γ/√(2 ln ν T)),   ν T = 2 ν₀ T,   γ = 0.5772
//! ```
//!
//! The largest excursion either way crosses at 2ν₀ (up-crossings of +a and down-crossings
//! of −a). The asymptotic formula is used only when `2ν₀T ≥ 10` [choice of the spec]; below
//! that, and for an output whose rate has infinite variance (it reads a gust velocity
//! directly: relative degree 1 filters), there is no Rice estimate and the reason says so.

use serde::Serialize;

/// Euler's constant γ, to the spec's digits.
pub const EULER_GAMMA: f64 = 0.5772;

/// The smallest expected number of excursions 2ν₀T for the asymptotic formula [choice].
pub const MIN_CROSSINGS: f64 = 10.0;

/// An expected maximum, or why there is none.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ExpectedMaximum {
    /// E[max |y − ȳ|] over the duration [the output's unit].
    Rice { value: f64, crossings: f64 },
    /// 2ν₀T below [`MIN_CROSSINGS`]: the asymptotic formula is poor.
    TooFewCrossings { crossings: f64 },
    /// σ_ẏ is infinite (the output reads white-noise-driven states directly).
    UnboundedRate,
    /// σ_y = 0: the output does not move.
    Still,
}

impl ExpectedMaximum {
    /// The value, when there is one.
    pub fn value(&self) -> Option<f64> {
        match self {
            Self::Rice { value, .. } => Some(*value),
            Self::Still => Some(0.0),
            _ => None,
        }
    }

    /// Why there is no value, in words.
    pub fn note(&self) -> Option<String> {
        match self {
            Self::Rice { .. } | Self::Still => None,
            Self::TooFewCrossings { crossings } => Some(format!(
                "2ν₀T = {} < {MIN_CROSSINGS}: the Rice estimate is poor (a Monte Carlo is needed)",
                crate::format::fmt_num(*crossings)
            )),
            Self::UnboundedRate => {
                Some("the output's rate has infinite variance (it reads a gust velocity): no Rice estimate".into())
            }
        }
    }
}

/// ν₀ = σ_ẏ/(2πσ_y) [1/s]; None when σ_y = 0 or σ_ẏ is not finite.
pub fn zero_crossing_rate(sigma: f64, sigma_rate: Option<f64>) -> Option<f64> {
    match sigma_rate {
        Some(r) if sigma > 0.0 && r.is_finite() => Some(r / (2.0 * std::f64::consts::PI * sigma)),
        _ => None,
    }
}

/// The expected largest |y − ȳ| over `duration` [s] of a Gaussian output with standard
/// deviation `sigma` and rate standard deviation `sigma_rate` (None: infinite).
pub fn expected_maximum(sigma: f64, sigma_rate: Option<f64>, duration: f64) -> ExpectedMaximum {
    if sigma == 0.0 {
        return ExpectedMaximum::Still;
    }
    let Some(nu0) = zero_crossing_rate(sigma, sigma_rate) else {
        return ExpectedMaximum::UnboundedRate;
    };
    let crossings = 2.0 * nu0 * duration;
    if crossings < MIN_CROSSINGS {
        return ExpectedMaximum::TooFewCrossings { crossings };
    }
    let root = (2.0 * crossings.ln()).sqrt();
    ExpectedMaximum::Rice {
        value: sigma * (root + EULER_GAMMA / root),
        crossings,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// By hand: σ = 1, σ_ẏ = 2π (ν₀ = 1 Hz), T = 80 s: 2ν₀T = 160, ln 160 = 5.07517,
    /// √(2 ln 160) = 3.18596, + 0.5772/3.18596 = 0.18117: 3.36713.
    #[test]
    fn rice_by_hand() {
        let m = expected_maximum(1.0, Some(2.0 * std::f64::consts::PI), 80.0);
        let ExpectedMaximum::Rice { value, crossings } = m else {
            panic!("{m:?}")
        };
        assert!((crossings - 160.0).abs() < 1e-12);
        assert!((value - 3.36713).abs() < 1e-5, "{value}");
        // It scales with σ (σ_ẏ/σ fixed keeps ν₀).
        let twice = expected_maximum(2.0, Some(4.0 * std::f64::consts::PI), 80.0);
        assert!((twice.value().unwrap() - 2.0 * value).abs() < 1e-12);
    }

    #[test]
    fn no_estimate_cases() {
        assert_eq!(expected_maximum(0.0, Some(1.0), 80.0), ExpectedMaximum::Still);
        assert_eq!(expected_maximum(1.0, None, 80.0), ExpectedMaximum::UnboundedRate);
        assert!(matches!(
            expected_maximum(1.0, Some(0.01), 80.0),
            ExpectedMaximum::TooFewCrossings { .. }
        ));
        assert!(expected_maximum(1.0, None, 80.0).note().is_some());
    }
}
