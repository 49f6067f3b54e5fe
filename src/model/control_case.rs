//! The case's `control` section (RESPONSE.md sections 6–7): the winch controller of a
//! network case, with its defaults. Every field is overridable with `--set`
//! (`--set control.gains=g_base`, `--set control.latency=0.2`); a case without the section
//! is passive.
//!
//! ```json
//! "control": {
//!   "enabled": true,             // default true when the section is present
//!   "gains": "g_base",           // optional preset g_base | g_grid | g_high (RESPONSE.md §6.3)
//!   "kp": 5.0,                   // k_p [-]   } explicit gains override the preset's;
//!   "ki": 1.5,                   // k_i [1/s] } with neither preset nor gain: refused
//!   "kd": 1.5,                   // k_d [s]   }
//!   "derivative_filter": 0.0,    // T_f [s]: k_d s/(1 + T_f s); 0 = ideal derivative
//!   "winch_lag": 0.0,            // τ_w [s]: τ_w L̇ + L = L_cmd; 0 = ideal winch
//!   "latency": 0.1,              // τ_L [s], in [0, 10]
//!   "update_rate_hz": 10.0,      // 1/T_s [Hz], in (0, 1e4]
//!   "delay_model": "pade",       // none | pade (τ = τ_L + T_s/2) | sampled (exact, crate::margins::sampled)
//!   "pade_order": 2,             // 1 | 2 (pade; the sampled loop's companion is order 2)
//!   "command": "speed"           // speed (the sampled model only; length: not built yet)
//! }
//! ```
//!
//! Only a network case (a payload P and three winches) may have the section.

use serde::{Deserialize, Serialize};

use super::error::Problem;
use crate::format::fmt_num;
use crate::settings::Rules;

/// The largest gain magnitude accepted (k_p [-], k_i [1/s], k_d [s]).
pub const MAX_GAIN: f64 = 1e4;
/// The longest latency accepted [s].
pub const MAX_LATENCY: f64 = 10.0;
/// The fastest update rate accepted [Hz].
pub const MAX_RATE_HZ: f64 = 1e4;
/// The longest latency register of the sampled loop accepted, in samples (a 3 × 200 shift
/// register; τ_L ≤ 20 s at 10 Hz).
pub const MAX_SHIFT: usize = 200;
/// The longest derivative filter or winch lag accepted [s].
pub const MAX_TIME_CONSTANT: f64 = 1e3;

/// A gain set of RESPONSE.md section 6.3.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GainPreset {
    GBase,
    GGrid,
    GHigh,
}

impl GainPreset {
    /// (k_p, k_i, k_d).
    pub fn gains(self) -> (f64, f64, f64) {
        match self {
            Self::GBase => (5.0, 1.5, 1.5),
            Self::GGrid => (5.0, 1.73, 1.73),
            Self::GHigh => (13.5, 3.0, 4.0),
        }
    }

    pub fn as_str(self) -> &'static str {
        match self {
            Self::GBase => "g_base",
            Self::GGrid => "g_grid",
            Self::GHigh => "g_high",
        }
    }
}

/// How the measurement delay is modelled (RESPONSE.md section 7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DelayModel {
    /// No delay: the thesis' loop.
    None,
    /// A Padé approximant of τ = τ_L + T_s/2 per channel.
    Pade,
    /// The exact sampled-data loop ([`crate::margins::sampled`]; the model carries a Padé(2)
    /// companion at τ_L + T_s for its trim and continuous modes).
    Sampled,
}

impl DelayModel {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Pade => "pade",
            Self::Sampled => "sampled",
        }
    }
}

/// What the sampled controller holds between samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Command {
    Speed,
    Length,
}

fn default_true() -> bool {
    true
}
fn default_latency() -> f64 {
    0.1
}
fn default_rate() -> f64 {
    10.0
}
fn default_delay() -> DelayModel {
    DelayModel::Pade
}
fn default_order() -> usize {
    2
}
fn default_command() -> Command {
    Command::Speed
}

/// The `control` section as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlSpec {
    #[serde(default = "default_true")]
    pub enabled: bool,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gains: Option<GainPreset>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kp: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ki: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kd: Option<f64>,
    #[serde(default)]
    pub derivative_filter: f64,
    #[serde(default)]
    pub winch_lag: f64,
    #[serde(default = "default_latency")]
    pub latency: f64,
    #[serde(default = "default_rate")]
    pub update_rate_hz: f64,
    #[serde(default = "default_delay")]
    pub delay_model: DelayModel,
    #[serde(default = "default_order")]
    pub pade_order: usize,
    #[serde(default = "default_command")]
    pub command: Command,
}

/// The resolved gains (k_p [-], k_i [1/s], k_d [s]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    pub kp: f64,
    pub ki: f64,
    pub kd: f64,
}

impl ControlSpec {
    /// The gains: explicit values over the preset's; None when a gain has neither.
    pub fn resolved_gains(&self) -> Option<Gains> {
        let preset = self.gains.map(GainPreset::gains);
        let pick = |given: Option<f64>, k: fn((f64, f64, f64)) -> f64| given.or(preset.map(k));
        Some(Gains {
            kp: pick(self.kp, |g| g.0)?,
            ki: pick(self.ki, |g| g.1)?,
            kd: pick(self.kd, |g| g.2)?,
        })
    }

    /// T_s = 1/rate [s].
    pub fn sample_period(&self) -> f64 {
        1.0 / self.update_rate_hz
    }

    /// The Padé delay τ = τ_L + T_s/2 [s].
    pub fn pade_delay(&self) -> f64 {
        self.latency + 0.5 * self.sample_period()
    }
}

/// The section's rules; `network`: the case is a network case.
pub fn problems(s: &ControlSpec, network: bool, c: &mut Rules<Problem>) {
    let at = |k: &str| format!("control.{k}");
    if !network {
        c.fail(
            "control",
            "only a network case (a payload and three winches) has a winch controller: remove `control`",
        );
    }
    for (name, value) in [("kp", s.kp), ("ki", s.ki), ("kd", s.kd)] {
        if let Some(v) = value {
            if c.finite(&at(name), v) && v.abs() > MAX_GAIN {
                c.fail(
                    &at(name),
                    format!("must be within ±{}, got {}", fmt_num(MAX_GAIN), fmt_num(v)),
                );
            }
        }
    }
    if s.resolved_gains().is_none() {
        let missing = [("kp", s.kp), ("ki", s.ki), ("kd", s.kd)]
            .iter()
            .find(|(_, v)| v.is_none())
            .map_or("kp", |(n, _)| n);
        c.fail(
            &at(missing),
            "required: give `control.gains` (g_base | g_grid | g_high) or all of `control.kp`, `control.ki`, `control.kd`",
        );
    }
    if c.finite(&at("latency"), s.latency) && !(0.0..=MAX_LATENCY).contains(&s.latency) {
        c.fail(
            &at("latency"),
            format!("must be in [0, {}] s, got {}", fmt_num(MAX_LATENCY), fmt_num(s.latency)),
        );
    }
    if c.finite(&at("update_rate_hz"), s.update_rate_hz) && !(s.update_rate_hz > 0.0 && s.update_rate_hz <= MAX_RATE_HZ)
    {
        c.fail(
            &at("update_rate_hz"),
            format!(
                "must be in (0, {}] Hz, got {}",
                fmt_num(MAX_RATE_HZ),
                fmt_num(s.update_rate_hz)
            ),
        );
    }
    for (name, value) in [("derivative_filter", s.derivative_filter), ("winch_lag", s.winch_lag)] {
        if c.finite(&at(name), value) && !(0.0..=MAX_TIME_CONSTANT).contains(&value) {
            c.fail(
                &at(name),
                format!(
                    "must be in [0, {}] s (0: off), got {}",
                    fmt_num(MAX_TIME_CONSTANT),
                    fmt_num(value)
                ),
            );
        }
    }
    if !(1..=2).contains(&s.pade_order) {
        c.fail(
            &at("pade_order"),
            format!(
                "must be 1 or 2 (the (1,1) or (2,2) Padé approximant), got {}",
                s.pade_order
            ),
        );
    }
    if s.delay_model == DelayModel::Sampled && s.latency.is_finite() && s.update_rate_hz.is_finite() {
        let shift = (s.latency * s.update_rate_hz).round();
        if shift > MAX_SHIFT as f64 {
            c.fail(
                &at("latency"),
                format!(
                    "with delay_model: sampled, round(τ_L/T_s) = {} register samples; at most {}",
                    fmt_num(shift),
                    MAX_SHIFT
                ),
            );
        }
    }
    if s.delay_model == DelayModel::Sampled {
        for (name, value) in [("derivative_filter", s.derivative_filter), ("winch_lag", s.winch_lag)] {
            if value != 0.0 {
                c.fail(
                    &at(name),
                    "must be 0 with delay_model: sampled (the sampled loop's derivative is the backward difference, its winch the ideal one)",
                );
            }
        }
    }
    if s.command == Command::Length {
        let why = if s.delay_model == DelayModel::Sampled {
            "`length` (a held length, an impulsive winch speed) is not built yet: the sampled loop takes `speed`"
        } else {
            "`length` applies to the sampled model only (delay_model: sampled); remove it"
        };
        c.fail(&at("command"), why);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(json: &str) -> ControlSpec {
        serde_json::from_str(json).expect("parses")
    }

    fn fields(s: &ControlSpec, network: bool) -> Vec<String> {
        let mut c = Rules::<Problem>::new();
        problems(s, network, &mut c);
        c.problems.into_iter().map(|p| p.field).collect()
    }

    #[test]
    fn defaults_presets_and_explicit_gains() {
        let s = spec(r#"{"gains": "g_base"}"#);
        assert!(s.enabled);
        assert_eq!(s.delay_model, DelayModel::Pade);
        assert_eq!(s.pade_order, 2);
        assert!((s.pade_delay() - 0.15).abs() < 1e-15);
        assert_eq!(
            s.resolved_gains(),
            Some(Gains {
                kp: 5.0,
                ki: 1.5,
                kd: 1.5
            })
        );
        let s = spec(r#"{"gains": "g_high", "ki": 0}"#);
        assert_eq!(s.resolved_gains().map(|g| (g.kp, g.ki, g.kd)), Some((13.5, 0.0, 4.0)));
        assert!(fields(&s, true).is_empty());
    }

    #[test]
    fn refusals_name_their_field() {
        assert_eq!(fields(&spec("{}"), true), vec!["control.kp"]);
        assert_eq!(fields(&spec(r#"{"kp": 1, "ki": 1}"#), true), vec!["control.kd"]);
        assert_eq!(fields(&spec(r#"{"gains": "g_base"}"#), false), vec!["control"]);
        assert!(fields(&spec(r#"{"gains": "g_base", "delay_model": "sampled"}"#), true).is_empty());
        assert_eq!(
            fields(
                &spec(r#"{"gains": "g_base", "delay_model": "sampled", "command": "length"}"#),
                true
            ),
            vec!["control.command"]
        );
        assert_eq!(
            fields(&spec(r#"{"gains": "g_base", "command": "length"}"#), true),
            vec!["control.command"]
        );
        assert_eq!(
            fields(&spec(r#"{"gains": "g_base", "kp": 2e4, "latency": 11}"#), true),
            vec!["control.kp", "control.latency"]
        );
        assert_eq!(
            fields(
                &spec(r#"{"gains": "g_base", "update_rate_hz": 0, "pade_order": 3}"#),
                true
            ),
            vec!["control.update_rate_hz", "control.pade_order"]
        );
        assert!(serde_json::from_str::<ControlSpec>(r#"{"gain": "g_base"}"#).is_err());
    }
}
