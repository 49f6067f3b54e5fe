//! The outcome of one check: what was expected, what was found, how far apart they are
//! and the tolerance — the deviation always in the tolerance's own kind and unit (per
//! cent of the expected value for a per-cent tolerance, the quantity's unit for an
//! absolute one), so "14.0 % vs 5 %" is never printed as "5.7461 s vs 5 %".

use serde::Serialize;

use crate::trim::warning::ValidityWarning;

/// Relative (per cent of the expected value) or absolute (the quantity's unit).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MeasureKind {
    Relative,
    Absolute,
}

/// A number with its kind and unit (`%` for a relative one; `s`, `-`, … otherwise).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Measure {
    pub value: f64,
    pub kind: MeasureKind,
    pub unit: String,
}

impl Measure {
    pub fn relative(value: f64) -> Self {
        Self {
            value,
            kind: MeasureKind::Relative,
            unit: "%".into(),
        }
    }
    pub fn absolute(value: f64, unit: &str) -> Self {
        Self {
            value,
            kind: MeasureKind::Absolute,
            unit: unit.into(),
        }
    }
    /// `+14.03 %`, `-0.0040 s` (signed: a deviation).
    pub fn signed_text(&self) -> String {
        match self.kind {
            MeasureKind::Relative => format!("{:+.2} %", self.value),
            MeasureKind::Absolute => with_unit(format!("{:+.4}", self.value), &self.unit),
        }
    }
    /// `5 %`, `0.01 s` (a bound, as given).
    pub fn text(&self) -> String {
        with_unit(crate::format::fmt_num(self.value), &self.unit)
    }
}

fn with_unit(number: String, unit: &str) -> String {
    if unit == "-" {
        number
    } else {
        format!("{number} {unit}")
    }
}

/// One wind-speed range where a mode is unstable (from the sweep, ends bisected).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UnstableRange {
    pub block: String,
    pub mode: String,
    /// [m/s].
    pub from: f64,
    pub to: f64,
}

/// The speeds a stability check examined.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Over {
    /// [m/s].
    pub from: f64,
    pub to: f64,
    /// Grid step [m/s]; `None` for an explicit list of speeds (a case's `sweep.wind_speeds`).
    pub step: Option<f64>,
    /// How many speeds of the grid were analysed.
    pub analysed: usize,
    pub speeds: usize,
}

#[derive(Debug, Clone, Serialize)]
pub struct CheckResult {
    pub case: String,
    /// What is checked, in words.
    pub check: String,
    /// `reference` (a case's value of a mode), `analytic` (MODEL.md section 12),
    /// `decided` (the stability of every mode decided), `no_unstable`, `min_zeta`.
    pub kind: &'static str,
    /// The expected value (`min_zeta`: the bound), `None` for a check without one.
    pub expected: Option<f64>,
    /// The value found (`min_zeta`: the smallest ζ over the range).
    pub got: Option<f64>,
    /// Unit of `expected` and `got` (`s`, `-`).
    pub unit: &'static str,
    /// got − expected in the tolerance's kind and unit (`min_zeta`: the margin got − bound).
    pub deviation: Option<Measure>,
    pub tolerance: Option<Measure>,
    pub passed: bool,
    /// A mode check's mode is resolved by the chain's element count (`Mode::resolved`);
    /// left out for a check without a mode, or whose mode was not found.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub resolved: Option<bool>,
    /// Why it failed (mode not found, no trim, unstable range, overload…).
    pub reason: Option<String>,
    pub source: String,
    pub note: String,
    /// A stability check's speeds.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub over: Option<Over>,
    /// A stability check's unstable ranges inside its speeds.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub unstable_ranges: Vec<UnstableRange>,
    /// A stability check's disqualifying validity warnings (`overload`, `strain_limit`),
    /// each with its `kind` and a message naming the speeds and the first speed's numbers.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<ValidityWarning>,
}

impl CheckResult {
    /// A failing result with nothing measured yet.
    pub fn new(case: &str, check: String, kind: &'static str, source: String, note: String) -> Self {
        Self {
            case: case.to_string(),
            check,
            kind,
            expected: None,
            got: None,
            unit: "-",
            deviation: None,
            tolerance: None,
            passed: false,
            resolved: None,
            reason: None,
            source,
            note,
            over: None,
            unstable_ranges: vec![],
            warnings: vec![],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_measure_shows_its_own_unit() {
        assert_eq!(Measure::relative(14.034).signed_text(), "+14.03 %");
        assert_eq!(Measure::relative(5.0).text(), "5 %");
        assert_eq!(Measure::absolute(-0.004, "s").signed_text(), "-0.0040 s");
        assert_eq!(Measure::absolute(0.01, "-").text(), "0.01");
    }
}
