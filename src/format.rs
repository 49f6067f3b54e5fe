//! Numbers in messages: [`fmt_num`] prints a user's or a computed value the way an engineer
//! reads it — at most 6 significant digits, exponent form for |x| ≥ 1e6 and 0 < |x| < 1e-3,
//! never `-0` — so that an echoed `1e300` is `1e300`, not 301 digits. Every bad-input and
//! outcome message formats its numbers with it.

/// Significant digits of [`fmt_num`].
const DIGITS: i32 = 6;

/// `x` with at most 6 significant digits, trailing zeros dropped: `300`, `0.1`, `-4.5`,
/// `123457`, `1e300`, `1.5e-9`; −0.0 prints as `0`; `NaN`, `inf`, `-inf` as such.
pub fn fmt_num(x: f64) -> String {
    if x.is_nan() {
        return "NaN".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    if x == 0.0 {
        return "0".into();
    }
    let a = x.abs();
    if (1e-3..1e6).contains(&a) {
        let decimals = (DIGITS - 1 - a.log10().floor() as i32).max(0) as usize;
        let text = trim_zeros(&format!("{x:.decimals$}"));
        // Rounding can carry 999999.7 up to 1000000: then the exponent form is the right one.
        if text.parse::<f64>().is_ok_and(|r| r.abs() < 1e6) {
            return text;
        }
    }
    let text = format!("{x:.prec$e}", prec = (DIGITS - 1) as usize);
    let (mantissa, exponent) = text.split_once('e').expect("exponent form has an `e`");
    format!("{}e{exponent}", trim_zeros(mantissa))
}

/// −0.0 → 0.0 (any other value unchanged): a user's `-0` is zero and is echoed as `0`.
pub fn unsigned_zero(x: f64) -> f64 {
    if x == 0.0 {
        0.0
    } else {
        x
    }
}

fn trim_zeros(text: &str) -> String {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn engineering_form() {
        for (x, want) in [
            (300.0, "300"),
            (0.1, "0.1"),
            (-1.0, "-1"),
            (-4.5, "-4.5"),
            (123456.789, "123457"),
            (999999.7, "1e6"),
            (1e6, "1e6"),
            (1e300, "1e300"),
            (-1e300, "-1e300"),
            (1.5e-9, "1.5e-9"),
            (1e-300, "1e-300"),
            (0.001, "0.001"),
            (0.000999, "9.99e-4"),
            (0.1 + 0.2, "0.3"),
            (2.0 / 3.0, "0.666667"),
            (-0.0, "0"),
            (0.0, "0"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            assert_eq!(fmt_num(x), want, "{x:e}");
        }
    }

    #[test]
    fn never_long() {
        for x in [f64::MAX, f64::MIN, f64::MIN_POSITIVE, 5e-324, 123456.5, 1.0 / 3.0] {
            assert!(fmt_num(x).len() <= 13, "{x:e} -> {}", fmt_num(x));
        }
        assert_eq!(unsigned_zero(-0.0).to_bits(), 0.0f64.to_bits());
        assert_eq!(unsigned_zero(-2.0), -2.0);
    }
}
