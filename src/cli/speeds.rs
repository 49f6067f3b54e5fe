//! Wind speeds on the command line, each checked once by the model's rules
//! ([`crate::model::wind_speeds`]) as it enters: a list (`--wind 0:20:1`, `--at 1,5`), the
//! case's `sweep.wind_speeds` when no list is given, or one speed (`--wind U`). A refused
//! list is bad input (exit 2) naming the flag or field and the rule.

use super::error::CliError;
use crate::model::wind_speeds::{check_speed, WindSpeedsError};
use crate::model::{Case, WindSpeeds};

fn refused(flag: &'static str, text: Option<&str>, source: WindSpeedsError) -> CliError {
    CliError::WindSpeeds {
        flag,
        text: text.map(str::to_string),
        source,
    }
}

/// The speeds of a flag's text (`START:STOP:STEP` or a comma list).
pub fn parse(flag: &'static str, text: &str) -> Result<WindSpeeds, CliError> {
    WindSpeeds::parse(text).map_err(|e| refused(flag, Some(text), e))
}

/// The sweep's speeds: the flag's text when given, else the case's `sweep.wind_speeds`,
/// else 0, 1, …, 20 m/s.
pub fn sweep_speeds(flag: &'static str, text: Option<&str>, case: &Case) -> Result<WindSpeeds, CliError> {
    match text {
        Some(t) => parse(flag, t),
        None => WindSpeeds::of_case(case).map_err(|e| refused("sweep.wind_speeds", None, e)),
    }
}

/// A single `--wind U`, by the same rule as every speed of a list.
pub fn single(flag: &'static str, u: f64) -> Result<f64, CliError> {
    check_speed(u).map_err(|source| refused(flag, None, WindSpeedsError::Speed { index: 0, source }))
}
