//! Reference wind speeds [m/s], validated once where they enter (a case's
//! `sweep.wind_speeds`, `--wind`, `--at`) and passed down as [`WindSpeeds`].
//!
//! The rules: every speed finite and in [0, [`MAX_WIND_SPEED`]] m/s (one speed is checked
//! by [`check_speed`], the same rule), at least one and at most [`MAX_SPEEDS`] speeds,
//! strictly increasing (a sweep continues each trim from the one before). Text is
//! `START:STOP:STEP` ([`super::range`], the one grid parser) or a comma list `0,2,5,10`;
//! a `-0` is read as 0.

use std::ops::Deref;

use super::range::{is_range, parse_range, RangeError};
use super::wind::{is_valid_wind_speed, MAX_WIND_SPEED};
use crate::format::{fmt_num, unsigned_zero};

/// At most this many speeds in one sweep.
pub const MAX_SPEEDS: usize = 10_000;

/// A wind speed outside the model: not finite, negative or past [`MAX_WIND_SPEED`].
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("must be a finite wind speed in [0, {MAX_WIND_SPEED}] m/s (incompressible aerodynamics, Mach < 0.3), got {}", fmt_num(*value))]
pub struct WindSpeedError {
    pub value: f64,
}

/// One reference wind speed: finite and in [0, [`MAX_WIND_SPEED`]] m/s.
pub fn check_speed(value: f64) -> Result<f64, WindSpeedError> {
    if is_valid_wind_speed(value) {
        Ok(value)
    } else {
        Err(WindSpeedError { value })
    }
}

/// Why a list of wind speeds is refused. Each displays as the rule it breaks (the caller
/// names the field or flag).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WindSpeedsError {
    #[error("must hold at least one wind speed")]
    Empty,
    /// `count` speeds given (a range's count, in f64: it may be huge).
    #[error("{} speeds exceed the limit of {MAX_SPEEDS}", fmt_num(*count))]
    TooMany { count: f64 },
    /// The speed at `index` (from 0).
    #[error("{source}")]
    Speed { index: usize, source: WindSpeedError },
    /// The speed at `index` is not above the one before it.
    #[error("must be strictly increasing (the trims are continued from one speed to the next), got {} after {}", fmt_num(*value), fmt_num(*previous))]
    NotIncreasing { index: usize, previous: f64, value: f64 },
    #[error("`{text}` is not a number")]
    NotANumber { text: String },
    #[error(transparent)]
    Range(#[from] RangeError),
}

/// A validated, strictly increasing, non-empty list of reference wind speeds [m/s].
#[derive(Debug, Clone, PartialEq)]
pub struct WindSpeeds(Vec<f64>);

impl WindSpeeds {
    /// The speeds when they keep every rule (module doc), else the first rule broken.
    pub fn new(speeds: Vec<f64>) -> Result<Self, WindSpeedsError> {
        match Self::problems(&speeds).into_iter().next() {
            Some(e) => Err(e),
            None => Ok(Self(speeds)),
        }
    }

    /// Every rule the list breaks, in order (a case file lists them all).
    pub fn problems(speeds: &[f64]) -> Vec<WindSpeedsError> {
        let mut problems = vec![];
        if speeds.is_empty() {
            problems.push(WindSpeedsError::Empty);
        }
        if speeds.len() > MAX_SPEEDS {
            problems.push(WindSpeedsError::TooMany {
                count: speeds.len() as f64,
            });
            return problems;
        }
        for (index, &u) in speeds.iter().enumerate() {
            if let Err(source) = check_speed(u) {
                problems.push(WindSpeedsError::Speed { index, source });
            }
        }
        if let Some(k) = speeds.windows(2).position(|w| w[1] <= w[0]) {
            problems.push(WindSpeedsError::NotIncreasing {
                index: k + 1,
                previous: speeds[k],
                value: speeds[k + 1],
            });
        }
        problems
    }

    /// Speeds written `START:STOP:STEP` or as a comma list.
    pub fn parse(text: &str) -> Result<Self, WindSpeedsError> {
        let speeds = if is_range(text) {
            parse_range(text, MAX_SPEEDS).map_err(|e| match e {
                RangeError::TooMany { count, .. } => WindSpeedsError::TooMany { count },
                e => e.into(),
            })?
        } else {
            text.split(',')
                .map(|s| {
                    s.trim()
                        .parse::<f64>()
                        .map(unsigned_zero)
                        .map_err(|_| WindSpeedsError::NotANumber { text: s.to_string() })
                })
                .collect::<Result<_, _>>()?
        };
        Self::new(speeds)
    }

    /// The default sweep: 0, 1, …, 20 m/s.
    pub fn default_sweep() -> Self {
        Self((0..=20).map(f64::from).collect())
    }

    /// A case's `sweep.wind_speeds`, else [`Self::default_sweep`].
    pub fn of_case(case: &super::Case) -> Result<Self, WindSpeedsError> {
        match &case.sweep {
            Some(s) => Self::new(s.wind_speeds.clone()),
            None => Ok(Self::default_sweep()),
        }
    }

    pub fn into_vec(self) -> Vec<f64> {
        self.0
    }
}

impl Deref for WindSpeeds {
    type Target = [f64];
    fn deref(&self) -> &[f64] {
        &self.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_and_lists() {
        assert_eq!(WindSpeeds::parse("0:20:1").unwrap().len(), 21);
        assert_eq!(WindSpeeds::parse("0:1:0.1").unwrap().last(), Some(&1.0));
        assert_eq!(*WindSpeeds::parse("1,2,5").unwrap(), [1.0, 2.0, 5.0]);
        assert_eq!(WindSpeeds::parse("0:20:1").unwrap(), WindSpeeds::default_sweep());
        // −0 is zero, positive zero: it is echoed as `0`, never `-0`.
        for zero in [
            WindSpeeds::parse("-0").unwrap()[0],
            WindSpeeds::parse("-0.0:1:1").unwrap()[0],
        ] {
            assert_eq!(zero.to_bits(), 0.0f64.to_bits());
        }
        for bad in [
            "0:20:0",
            "0:20:-1",
            "5:1:1",
            "a:b:c",
            "1,1",
            "2,1",
            "-1,2",
            "-1:2:1",
            "0:101:1",
            "1,nan",
            "0:1e9:1e-6",
            "0:1e300:1",
            "0:1e300:1e-300",
            "1:2",
            "",
        ] {
            assert!(WindSpeeds::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn each_rule_names_what_breaks_it() {
        assert_eq!(WindSpeeds::new(vec![]), Err(WindSpeedsError::Empty));
        assert_eq!(
            WindSpeeds::new(vec![1.0, -2.0]),
            Err(WindSpeedsError::Speed {
                index: 1,
                source: WindSpeedError { value: -2.0 }
            })
        );
        // Every problem is listed (NaN is never equal to itself: matched, not compared).
        let problems = WindSpeeds::problems(&[f64::NAN, 3.0, 3.0]);
        assert_eq!(problems.len(), 2, "{problems:?}");
        assert!(
            matches!(problems[0], WindSpeedsError::Speed { index: 0, source } if source.value.is_nan()),
            "{problems:?}"
        );
        assert_eq!(
            problems[1],
            WindSpeedsError::NotIncreasing {
                index: 2,
                previous: 3.0,
                value: 3.0
            }
        );
        assert_eq!(
            WindSpeeds::new(vec![1.0; MAX_SPEEDS + 1]),
            Err(WindSpeedsError::TooMany {
                count: (MAX_SPEEDS + 1) as f64
            })
        );
        assert!(check_speed(100.0).is_ok() && check_speed(0.0).is_ok());
        for bad in [-1e-9, 100.000001, f64::INFINITY, f64::NAN] {
            assert!(check_speed(bad).is_err(), "{bad}");
        }
        assert_eq!(
            WindSpeeds::parse("0:100:1e-300").unwrap_err().to_string(),
            "1e302 speeds exceed the limit of 10000"
        );
        let text = WindSpeedsError::Speed {
            index: 0,
            source: WindSpeedError { value: 1e200 },
        }
        .to_string();
        assert!(text.contains("[0, 100] m/s") && text.contains("got 1e200"), "{text}");
    }
}
