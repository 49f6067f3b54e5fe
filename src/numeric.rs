//! Small numerical helpers shared by the layers.

/// max |v| over the values; +∞ when any value is not finite, so that a NaN can never hide
/// behind a maximum (`f64::max` ignores NaN).
pub fn max_abs<I: IntoIterator<Item = f64>>(values: I) -> f64 {
    values.into_iter().fold(
        0.0_f64,
        |m, v| if v.is_finite() { m.max(v.abs()) } else { f64::INFINITY },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nan_is_never_hidden() {
        assert_eq!(max_abs([1.0, -3.0, 2.0]), 3.0);
        assert_eq!(max_abs([1.0, f64::NAN, 2.0]), f64::INFINITY);
        assert_eq!(max_abs(std::iter::empty()), 0.0);
    }
}
