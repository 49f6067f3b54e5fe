//! The `checks` of a case — what `aerostab check` verifies — parsed and resolved into
//! typed checks ([`Check`]), with every problem named by its dotted field and rule (bad
//! input, exit 2, before any analysis runs).
//!
//! Each entry has a `kind` (default `reference`):
//!
//! | kind | fields | passes when |
//! |---|---|---|
//! | `reference` | `block`, `mode`, `wind_speed` [m/s], `period_s` [s] and/or `zeta` [-], exactly one of `tolerance_pct` [%] and `tolerance_abs` [s or -] | the named mode's τ_n (ζ) at that speed is within the tolerance of the expected value |
//! | `no_unstable` | `wind_range` [m/s] `[a, b]`, `wind_step` [m/s] (default [`DEFAULT_WIND_STEP`]) | no mode is unstable or undetermined over U ∈ [a, b] |
//! | `min_zeta` | `wind_range`, `wind_step`, `zeta_min` [-] in [-1, 1] | the least-damped resolved mode has ζ ≥ `zeta_min` at every speed of the grid over [a, b] (and, for `zeta_min` ≥ 0, no mode is unstable anywhere in [a, b]) |
//!
//! Every kind takes `source` (required, not empty: where the statement comes from) and
//! `note` (why this tolerance or range). A stability check (`no_unstable`, `min_zeta`) is
//! evaluated by a sweep over the grid a, a + step, …, b (b included) with the sweep's
//! bisected instability ranges, so an unstable window between grid points is found where
//! the sweep finds it; it also fails where any analysed speed of the range has an
//! `overload` or `strain_limit` validity warning (the tether breaks, or leaves its
//! elastic law), or where a speed has no trim. All the stability checks of one case share
//! one sweep over the union of their grids.
//!
//! `mode` must be a name the classifier can give ([`mode_name_rule`], from the
//! classifier's own name set, [`super::mode_names`]): `pendulum`, `pitch`, `roll`,
//! `yaw`, `axial_spring`, `tether_harmonic_<k>`, `axial_harmonic_<k>` (k ≥ 1),
//! `pendulum.slow` / `pendulum.fast` (the two real roots of an overdamped swing) or
//! `mixed:<a>+<b>` of two different names of the first seven; a typo (`pendulm`) or
//! `mixed:pendulum+pendulum` is bad input naming the known names. A field of another kind (e.g. `period_s` in a `no_unstable` check) is bad
//! input too, so a check never silently ignores what it was given.

use serde::{Deserialize, Serialize};

use super::error::Problem;
use super::mode_names::{FAMILY_NAMES, HARMONIC_PREFIXES, OVERDAMPED_FAST, OVERDAMPED_SLOW};
use super::state::BlockKind;
use super::wind::{is_valid_wind_speed, MAX_WIND_SPEED};
use crate::format::fmt_num;

/// Grid step of a stability check without `wind_step` [m/s].
pub const DEFAULT_WIND_STEP: f64 = 0.5;
/// At most this many speeds in one stability check's grid.
pub const MAX_GRID_SPEEDS: usize = 10_000;

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CheckKind {
    /// A reference value of a named mode at one speed.
    #[default]
    Reference,
    /// No unstable mode over a wind-speed range.
    NoUnstable,
    /// The least-damped resolved ζ at least a bound over a wind-speed range.
    MinZeta,
}

impl CheckKind {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Reference => "reference",
            Self::NoUnstable => "no_unstable",
            Self::MinZeta => "min_zeta",
        }
    }
    fn is_reference(&self) -> bool {
        *self == Self::Reference
    }
}

/// One entry of a case's `checks`, as written (the table in the module doc).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct CheckSpec {
    #[serde(default, skip_serializing_if = "CheckKind::is_reference")]
    pub kind: CheckKind,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub block: Option<BlockKind>,
    /// A classifier name, e.g. `pendulum`, `tether_harmonic_1`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mode: Option<String>,
    /// [m/s].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wind_speed: Option<f64>,
    /// Expected natural period τ_n [s].
    #[serde(default)]
    pub period_s: Option<f64>,
    /// Expected damping ratio ζ [-].
    #[serde(default)]
    pub zeta: Option<f64>,
    /// Tolerance in per cent of the expected value. Give this or `tolerance_abs`.
    #[serde(default)]
    pub tolerance_pct: Option<f64>,
    /// Absolute tolerance, in the checked quantity's unit (s for a period, - for ζ).
    #[serde(default)]
    pub tolerance_abs: Option<f64>,
    /// `[a, b]` [m/s] of a stability check.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wind_range: Option<[f64; 2]>,
    /// Grid step of a stability check [m/s].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wind_step: Option<f64>,
    /// Lower bound on the least-damped resolved ζ (`min_zeta`) [-].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub zeta_min: Option<f64>,
    /// Where the expected value comes from, e.g. "Lambert 2002 Table 3.2".
    pub source: String,
    /// Why this tolerance, and what the check really checks.
    #[serde(default)]
    pub note: String,
}

/// How far a reference value may be off.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Tolerance {
    /// Per cent of the expected value.
    Relative(f64),
    /// In the quantity's unit.
    Absolute(f64),
}

/// A reference quantity of a mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Natural period τ_n [s].
    Period,
    /// Damping ratio ζ [-].
    Zeta,
}

impl Quantity {
    pub fn unit(self) -> &'static str {
        match self {
            Self::Period => "s",
            Self::Zeta => "-",
        }
    }
}

/// What a stability check demands over its range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Demand {
    NoUnstable,
    MinZeta(f64),
}

/// A resolved check.
#[derive(Debug, Clone, PartialEq)]
pub enum Check {
    Reference {
        block: BlockKind,
        mode: String,
        wind_speed: f64,
        /// One or two (period, then ζ).
        expected: Vec<(Quantity, f64)>,
        tolerance: Tolerance,
    },
    Stability {
        demand: Demand,
        from: f64,
        to: f64,
        step: f64,
    },
}

/// The speeds a stability check examines: a, a + step, …, up to b, and b itself.
pub fn grid(from: f64, to: f64, step: f64) -> Vec<f64> {
    let mut speeds = vec![];
    let mut k = 0.0;
    loop {
        let u = from + k * step;
        if u >= to - 1e-9 * step || speeds.len() >= MAX_GRID_SPEEDS {
            break;
        }
        speeds.push(u);
        k += 1.0;
    }
    speeds.push(to);
    speeds
}

/// The names the classifier gives, in words (for messages).
pub fn known_mode_names() -> String {
    format!(
        "{}, {}; {}, {} (the two real roots of an overdamped swing); or mixed:<a>+<b> of two different names of the first list",
        FAMILY_NAMES.join(", "),
        HARMONIC_PREFIXES.map(|n| format!("{n}_<k> (k >= 1)")).join(", "),
        OVERDAMPED_SLOW,
        OVERDAMPED_FAST,
    )
}

/// A name a motion family gives ([`FAMILY_NAMES`] or `<prefix>_<k>`, k ≥ 1).
fn family_name(name: &str) -> bool {
    FAMILY_NAMES.contains(&name)
        || HARMONIC_PREFIXES.iter().any(|prefix| {
            name.strip_prefix(prefix)
                .and_then(|rest| rest.strip_prefix('_'))
                .is_some_and(|k| {
                    !k.is_empty() && !k.starts_with('0') && k.len() <= 6 && k.bytes().all(|b| b.is_ascii_digit())
                })
        })
}

/// A mode name the classifier can give ([`super::mode_names`]), else the rule.
pub fn mode_name_rule(name: &str) -> Result<(), String> {
    let known = match name.strip_prefix("mixed:") {
        Some(pair) => pair
            .split_once('+')
            .is_some_and(|(a, b)| a != b && family_name(a) && family_name(b)),
        None => family_name(name) || name == OVERDAMPED_SLOW || name == OVERDAMPED_FAST,
    };
    if known {
        Ok(())
    } else {
        Err(format!(
            "unknown mode `{name}`; the known names are {}",
            known_mode_names()
        ))
    }
}

struct Problems<'a> {
    at: &'a str,
    list: Vec<Problem>,
}

impl Problems<'_> {
    fn fail(&mut self, key: &str, rule: impl Into<String>) {
        let field = if key.is_empty() {
            self.at.to_string()
        } else {
            format!("{}.{key}", self.at)
        };
        self.list.push(Problem {
            field,
            rule: rule.into(),
        });
    }
    fn finite(&mut self, key: &str, x: f64) -> bool {
        if !x.is_finite() {
            self.fail(key, format!("must be a finite number, got {}", fmt_num(x)));
        }
        x.is_finite()
    }
    fn positive(&mut self, key: &str, x: f64) -> bool {
        if self.finite(key, x) && x <= 0.0 {
            self.fail(key, format!("must be > 0, got {}", fmt_num(x)));
            return false;
        }
        x.is_finite()
    }
    fn speed(&mut self, key: &str, u: f64) -> bool {
        if self.finite(key, u) && !is_valid_wind_speed(u) {
            self.fail(
                key,
                format!("must be a wind speed in [0, {MAX_WIND_SPEED}] m/s, got {}", fmt_num(u)),
            );
            return false;
        }
        u.is_finite()
    }
    /// Fields that do not belong to this kind of check.
    fn absent(&mut self, kind: CheckKind, fields: &[(&str, bool)]) {
        for (key, given) in fields {
            if *given {
                self.fail(key, format!("is not a field of a `{}` check", kind.as_str()));
            }
        }
    }
}

impl CheckSpec {
    /// The typed check, or every problem of this entry (`at`: its dotted path, `checks.3`).
    pub fn resolve(&self, at: &str) -> Result<Check, Vec<Problem>> {
        let mut p = Problems { at, list: vec![] };
        if self.source.trim().is_empty() {
            p.fail("source", "must say where the expected value comes from");
        }
        let check = match self.kind {
            CheckKind::Reference => self.reference(&mut p),
            kind => self.stability(kind, &mut p),
        };
        match check {
            Some(c) if p.list.is_empty() => Ok(c),
            _ => Err(p.list),
        }
    }

    fn reference(&self, p: &mut Problems) -> Option<Check> {
        p.absent(
            CheckKind::Reference,
            &[
                ("wind_range", self.wind_range.is_some()),
                ("wind_step", self.wind_step.is_some()),
                ("zeta_min", self.zeta_min.is_some()),
            ],
        );
        if self.block.is_none() {
            p.fail("block", "required in a `reference` check: `longitudinal` or `lateral`");
        }
        match self.mode.as_deref() {
            None => p.fail("mode", "required in a `reference` check, e.g. `pendulum`"),
            Some(m) if m.trim().is_empty() => p.fail("mode", "must name a mode, e.g. `pendulum`"),
            Some(m) => {
                if let Err(rule) = mode_name_rule(m) {
                    p.fail("mode", rule);
                }
            }
        }
        match self.wind_speed {
            None => p.fail("wind_speed", "required in a `reference` check [m/s]"),
            Some(u) => {
                p.speed("wind_speed", u);
            }
        }
        let mut expected = vec![];
        if let Some(t) = self.period_s {
            if p.positive("period_s", t) {
                expected.push((Quantity::Period, t));
            }
        }
        if let Some(z) = self.zeta {
            if p.finite("zeta", z) {
                expected.push((Quantity::Zeta, z));
            }
        }
        if self.period_s.is_none() && self.zeta.is_none() {
            p.fail("", "give `period_s` and/or `zeta`");
        }
        let tolerance = match (self.tolerance_pct, self.tolerance_abs) {
            (Some(t), None) => p.positive("tolerance_pct", t).then_some(Tolerance::Relative(t)),
            (None, Some(t)) => p.positive("tolerance_abs", t).then_some(Tolerance::Absolute(t)),
            _ => {
                p.fail("", "give exactly one of `tolerance_pct` and `tolerance_abs`");
                None
            }
        };
        if self.zeta == Some(0.0) && self.tolerance_pct.is_some() {
            p.fail(
                "tolerance_pct",
                "a per-cent tolerance of an expected ζ = 0 is empty; give `tolerance_abs`",
            );
        }
        Some(Check::Reference {
            block: self.block?,
            mode: self.mode.clone()?,
            wind_speed: self.wind_speed?,
            expected,
            tolerance: tolerance?,
        })
    }

    fn stability(&self, kind: CheckKind, p: &mut Problems) -> Option<Check> {
        p.absent(
            kind,
            &[
                ("block", self.block.is_some()),
                ("mode", self.mode.is_some()),
                ("wind_speed", self.wind_speed.is_some()),
                ("period_s", self.period_s.is_some()),
                ("zeta", self.zeta.is_some()),
                ("tolerance_pct", self.tolerance_pct.is_some()),
                ("tolerance_abs", self.tolerance_abs.is_some()),
            ],
        );
        let demand = match kind {
            CheckKind::MinZeta => match self.zeta_min {
                None => {
                    p.fail("zeta_min", "required in a `min_zeta` check: the lowest ζ allowed");
                    None
                }
                Some(z) if p.finite("zeta_min", z) && !(-1.0..=1.0).contains(&z) => {
                    p.fail(
                        "zeta_min",
                        format!("must be a damping ratio in [-1, 1], got {}", fmt_num(z)),
                    );
                    None
                }
                Some(z) => z.is_finite().then_some(Demand::MinZeta(z)),
            },
            _ => {
                p.absent(kind, &[("zeta_min", self.zeta_min.is_some())]);
                Some(Demand::NoUnstable)
            }
        };
        let Some([from, to]) = self.wind_range else {
            p.fail(
                "wind_range",
                format!("required in a `{}` check: [a, b] in m/s", kind.as_str()),
            );
            return None;
        };
        let ends_ok = p.speed("wind_range.0", from) & p.speed("wind_range.1", to);
        if ends_ok && from > to {
            p.fail(
                "wind_range",
                format!("must be increasing, got [{}, {}]", fmt_num(from), fmt_num(to)),
            );
        }
        let step = self.wind_step.unwrap_or(DEFAULT_WIND_STEP);
        if p.positive("wind_step", step) && ends_ok && (to - from) / step >= MAX_GRID_SPEEDS as f64 {
            p.fail(
                "wind_step",
                format!(
                    "the grid over [{}, {}] would hold more than {MAX_GRID_SPEEDS} speeds",
                    fmt_num(from),
                    fmt_num(to)
                ),
            );
        }
        Some(Check::Stability {
            demand: demand?,
            from,
            to,
            step,
        })
    }
}

/// Every problem of a case's `checks`.
pub fn problems(checks: &[CheckSpec]) -> Vec<Problem> {
    checks
        .iter()
        .enumerate()
        .filter_map(|(i, c)| c.resolve(&format!("checks.{i}")).err())
        .flatten()
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mode_names_follow_the_classifier() {
        for ok in [
            "pendulum",
            "tether_harmonic_2",
            "axial_harmonic_13",
            "mixed:roll+tether_harmonic_1",
            "pendulum.slow",
            "pendulum.fast",
        ] {
            assert!(mode_name_rule(ok).is_ok(), "{ok}");
        }
        for bad in [
            "pendulm",
            "tether_harmonic_0",
            "tether_harmonic_",
            "mixed:roll",
            "mixed:roll+x",
            "mixed:pendulum+pendulum",
            "mixed:pendulum.slow+roll",
            "pendulum.medium",
            "Pitch",
        ] {
            let rule = mode_name_rule(bad).unwrap_err();
            assert!(
                rule.contains(&format!("`{bad}`"))
                    && rule.contains("pendulum, pitch")
                    && rule.contains("pendulum.slow, pendulum.fast"),
                "{rule}"
            );
        }
    }

    #[test]
    fn the_grid_holds_both_ends() {
        assert_eq!(grid(4.0, 5.0, 0.5), vec![4.0, 4.5, 5.0]);
        assert_eq!(grid(0.0, 1.2, 0.5), vec![0.0, 0.5, 1.0, 1.2]);
        assert_eq!(grid(3.0, 3.0, 0.5), vec![3.0]);
    }
}
