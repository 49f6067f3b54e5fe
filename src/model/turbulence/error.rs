//! Why a turbulence law refuses its input: a number that breaks its rule (named by the
//! parameter, e.g. `sigma_u`, `tau_w`; the caller maps it to its case field), or a
//! spectrum that has no rational shaping filter.

use super::spectrum::SpectrumKind;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TurbulenceError {
    /// A number that breaks its rule.
    #[error("turbulence: {field} = {value}: {rule}")]
    Invalid {
        field: &'static str,
        value: f64,
        rule: &'static str,
    },
    /// The spectrum is not rational (Kaimal's −5/3 law): it has only the frequency route
    /// (RESPONSE.md section 3.2).
    #[error("turbulence: the {} spectrum has no rational shaping filter (frequency route only)", kind.as_str())]
    NoRationalFilter { kind: SpectrumKind },
}

/// The rule of [`non_negative`].
pub const NON_NEGATIVE: &str = "must be finite and non-negative";
/// The rule of [`positive`].
pub const POSITIVE: &str = "must be finite and positive";

/// `value` when finite and ≥ 0 (an rms, a mean wind speed), else the error naming `field`.
pub fn non_negative(field: &'static str, value: f64) -> Result<f64, TurbulenceError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(TurbulenceError::Invalid {
            field,
            value,
            rule: NON_NEGATIVE,
        })
    }
}

/// `value` when finite and > 0 (a time constant, a scale length), else the error naming
/// `field`.
pub fn positive(field: &'static str, value: f64) -> Result<f64, TurbulenceError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(TurbulenceError::Invalid {
            field,
            value,
            rule: POSITIVE,
        })
    }
}
