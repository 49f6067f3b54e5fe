//! A grid written `START:STOP:STEP` (wind speeds, a design parameter's values): from START
//! by STEP > 0 up to STOP, inclusive of STOP when the steps land on it (within 1e-9 of a
//! step); each value rounded to 1e-9 so that `0:1:0.1` ends at exactly 1. A `-0` is read
//! as 0. The one parser of such grids ([`parse_range`]).

use crate::format::{fmt_num, unsigned_zero};

/// Why a `START:STOP:STEP` text is not a grid.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RangeError {
    #[error("expected START:STOP:STEP, e.g. 0:20:1")]
    Shape,
    #[error("`{text}` is not a finite number")]
    NotANumber { text: String },
    #[error("the step must be > 0, got {}", fmt_num(*step))]
    Step { step: f64 },
    #[error("STOP {} is below START {}", fmt_num(*stop), fmt_num(*start))]
    Reversed { start: f64, stop: f64 },
    #[error("more values than the limit of {limit} ((STOP − START) / STEP overflows)")]
    Overflow { limit: usize },
    #[error("{} values exceed the limit of {limit}", fmt_num(*count))]
    TooMany { count: f64, limit: usize },
}

/// True when the text is written as a range (it holds a `:`), not as a list.
pub fn is_range(text: &str) -> bool {
    text.contains(':')
}

/// The values of `START:STOP:STEP` (any sign, increasing), at most `limit` of them.
pub fn parse_range(text: &str, limit: usize) -> Result<Vec<f64>, RangeError> {
    let parts: Vec<&str> = text.split(':').collect();
    let [start, stop, step] = parts.as_slice() else {
        return Err(RangeError::Shape);
    };
    let num = |s: &str| -> Result<f64, RangeError> {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .map(unsigned_zero)
            .ok_or_else(|| RangeError::NotANumber { text: s.to_string() })
    };
    let (start, stop, step) = (num(start)?, num(stop)?, num(step)?);
    if step <= 0.0 {
        return Err(RangeError::Step { step });
    }
    if stop < start {
        return Err(RangeError::Reversed { start, stop });
    }
    // Counted in f64: a cast to usize first would saturate (1e300 steps) and wrap at + 1.
    let count = ((stop - start) / step + 1e-9).floor() + 1.0;
    if !count.is_finite() {
        return Err(RangeError::Overflow { limit });
    }
    if count > limit as f64 {
        return Err(RangeError::TooMany { count, limit });
    }
    let count = count as usize;
    Ok((0..count)
        .map(|k| unsigned_zero(((start + k as f64 * step) * 1e9).round() / 1e9))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grids_and_their_refusals() {
        assert_eq!(parse_range("0:20:1", 100).unwrap().len(), 21);
        assert_eq!(parse_range("0:1:0.1", 100).unwrap().last(), Some(&1.0));
        assert_eq!(parse_range("-2:2:1", 100).unwrap(), vec![-2.0, -1.0, 0.0, 1.0, 2.0]);
        // −0 is zero, positive zero: it is echoed as `0`, never `-0`.
        assert_eq!(parse_range("-0:1:1", 100).unwrap()[0].to_bits(), 0.0f64.to_bits());
        assert_eq!(parse_range("1:2", 100), Err(RangeError::Shape));
        assert_eq!(parse_range("0:20:0", 100), Err(RangeError::Step { step: 0.0 }));
        assert_eq!(parse_range("0:20:-1", 100), Err(RangeError::Step { step: -1.0 }));
        assert_eq!(
            parse_range("5:1:1", 100),
            Err(RangeError::Reversed { start: 5.0, stop: 1.0 })
        );
        assert!(matches!(parse_range("a:b:c", 100), Err(RangeError::NotANumber { .. })));
        assert!(matches!(
            parse_range("0:1:inf", 100),
            Err(RangeError::NotANumber { .. })
        ));
        assert_eq!(
            parse_range("-1e308:1e308:1e307", 100),
            Err(RangeError::Overflow { limit: 100 })
        );
        assert!(matches!(parse_range("0:1e300:1", 100), Err(RangeError::TooMany { .. })));
        assert!(matches!(parse_range("0:100:1", 100), Err(RangeError::TooMany { .. })));
        assert_eq!(
            parse_range("0:1e300:1e-300", 100),
            Err(RangeError::Overflow { limit: 100 })
        );
        assert_eq!(parse_range("0:99:1", 100).unwrap().len(), 100);
    }
}
