//! Tick-label formatting: the precision follows the axis range so that consecutive labels
//! always differ (plotters' key points are at least range/`count` apart), engineering
//! notation (exponent a multiple of 3) for very small or very large magnitudes, and `-0`
//! written as `0`.

/// A formatter for an axis over `lo..hi` with at most `count` labels.
pub fn formatter(lo: f64, hi: f64, count: usize) -> impl Fn(&f64) -> String {
    let span = (hi - lo).abs().max(f64::MIN_POSITIVE);
    let step = span / count.max(1) as f64;
    let magnitude = lo.abs().max(hi.abs());
    let engineering = magnitude > 0.0 && !(1e-3..1e5).contains(&magnitude);
    let exponent = if engineering {
        3 * (magnitude.log10() / 3.0).floor() as i32
    } else {
        0
    };
    let scaled_step = step / 10f64.powi(exponent);
    let decimals = (-scaled_step.log10().floor()).max(0.0) as usize;
    move |v: &f64| {
        let m = v / 10f64.powi(exponent);
        let text = format!("{m:.decimals$}");
        let zero = text.trim_start_matches('-').chars().all(|c| c == '0' || c == '.');
        let text = if zero { "0".to_string() } else { text };
        if engineering && !zero {
            format!("{text}e{exponent}")
        } else {
            text
        }
    }
}

/// A decade label on a logarithmic axis: 0.01, 0.1, 1, 10, 100 …
pub fn decade(v: &f64) -> String {
    let e = v.log10().round() as i32;
    if e >= 0 {
        format!("{}", 10f64.powi(e))
    } else {
        format!("{:.*}", (-e) as usize, 10f64.powi(e))
    }
}

/// The decades enclosing `lo..hi` (at least one decade wide), for a log axis.
pub fn decade_range(lo: f64, hi: f64) -> (f64, f64) {
    let a = 10f64.powf(lo.log10().floor());
    let mut b = 10f64.powf(hi.log10().ceil());
    if b <= a * 1.000001 {
        b = a * 10.0;
    }
    (a, b)
}
