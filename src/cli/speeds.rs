//! Wind-speed lists on the command line: `START:STOP:STEP` (inclusive of STOP when the
//! steps land on it) or a comma list `0,2,5,10`. A `-0` is read as 0, and the numbers in
//! messages are printed by [`fmt_num`].

use crate::format::{fmt_num, unsigned_zero};
use crate::trim::MAX_WIND_SPEED;

/// At most this many speeds in one sweep.
pub const MAX_SPEEDS: usize = 10_000;

/// `START:STOP:STEP` of any sign (a design parameter's grid), increasing.
pub fn parse_range(text: &str) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = text.split(':').collect();
    let [start, stop, step] = parts.as_slice() else {
        return Err("expected START:STOP:STEP".into());
    };
    let num = |s: &str| -> Result<f64, String> {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .map(unsigned_zero)
            .ok_or_else(|| format!("`{s}` is not a finite number"))
    };
    let (start, stop, step) = (num(start)?, num(stop)?, num(step)?);
    if step <= 0.0 {
        return Err(format!("the step must be > 0, got {}", fmt_num(step)));
    }
    if stop < start {
        return Err(format!("STOP {} is below START {}", fmt_num(stop), fmt_num(start)));
    }
    // Counted in f64: a cast to usize first would saturate (1e300 steps) and wrap at + 1.
    let count = ((stop - start) / step + 1e-9).floor() + 1.0;
    if !count.is_finite() {
        return Err(format!(
            "more values than the limit of {MAX_SPEEDS} ((STOP − START) / STEP overflows)"
        ));
    }
    if count > MAX_SPEEDS as f64 {
        return Err(format!("{} values exceed the limit of {MAX_SPEEDS}", fmt_num(count)));
    }
    let count = count as usize;
    Ok((0..count)
        .map(|k| unsigned_zero(((start + k as f64 * step) * 1e9).round() / 1e9))
        .collect())
}

pub fn parse_speeds(text: &str) -> Result<Vec<f64>, String> {
    let bad = |why: String| format!("--wind {text}: {why}");
    let number = |s: &str| -> Result<f64, String> {
        let v: f64 = s.trim().parse().map_err(|_| bad(format!("`{s}` is not a number")))?;
        let v = unsigned_zero(v);
        if !crate::model::wind::is_valid_wind_speed(v) {
            return Err(bad(format!(
                "wind speeds must be finite and in [0, {MAX_WIND_SPEED}] m/s (incompressible aerodynamics), got {}",
                fmt_num(v)
            )));
        }
        Ok(v)
    };
    let speeds = if text.contains(':') {
        let parts: Vec<&str> = text.split(':').collect();
        let [start, stop, step] = parts.as_slice() else {
            return Err(bad("expected START:STOP:STEP, e.g. 0:20:1".into()));
        };
        let (start, stop) = (number(start)?, number(stop)?);
        let step: f64 = step
            .trim()
            .parse()
            .map_err(|_| bad(format!("step `{step}` is not a number")))?;
        if !(step.is_finite() && step > 0.0) {
            return Err(bad(format!("the step must be > 0, got {}", fmt_num(step))));
        }
        if stop < start {
            return Err(bad(format!("STOP {} is below START {}", fmt_num(stop), fmt_num(start))));
        }
        let count = ((stop - start) / step + 1e-9).floor() + 1.0;
        if count > MAX_SPEEDS as f64 {
            return Err(bad(format!(
                "{} speeds exceed the limit of {MAX_SPEEDS}",
                fmt_num(count)
            )));
        }
        let count = count as usize;
        (0..count)
            .map(|k| start + k as f64 * step)
            .map(|u| unsigned_zero((u * 1e9).round() / 1e9))
            .collect()
    } else {
        text.split(',').map(number).collect::<Result<Vec<_>, _>>()?
    };
    if speeds.is_empty() {
        return Err(bad("no wind speed".into()));
    }
    if speeds.windows(2).any(|w| w[1] <= w[0]) {
        return Err(bad("speeds must be strictly increasing".into()));
    }
    Ok(speeds)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_and_lists() {
        assert_eq!(parse_speeds("0:20:1").unwrap().len(), 21);
        assert_eq!(parse_speeds("0:1:0.1").unwrap().last(), Some(&1.0));
        assert_eq!(parse_speeds("1,2,5").unwrap(), vec![1.0, 2.0, 5.0]);
        // −0 is zero, positive zero: it is echoed as `0`, never `-0`.
        for zero in [parse_speeds("-0").unwrap()[0], parse_speeds("-0.0:1:1").unwrap()[0]] {
            assert_eq!(zero.to_bits(), 0.0f64.to_bits());
        }
        assert_eq!(parse_range("-0:1:1").unwrap()[0].to_bits(), 0.0f64.to_bits());
        assert!(parse_range("-1e300:1e300:1").is_err());
        for bad in [
            "0:20:0",
            "0:20:-1",
            "5:1:1",
            "a:b:c",
            "1,1",
            "-1,2",
            "0:1e9:1e-6",
            "0:1e300:1",
            "0:1e300:1e-300",
            "1:2",
            "",
        ] {
            assert!(parse_speeds(bad).is_err(), "{bad}");
        }
    }
}
