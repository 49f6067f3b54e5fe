//! The spread of a sampled statistic over Monte Carlo records: median, 5 % and 95 %
//! quantiles and mean. Quantiles by sorting (`f64::total_cmp`, a total order) and linear
//! interpolation between order statistics (Hyndman & Fan 1996, type 7, NumPy's default):
//! for n values `x₍₀₎ ≤ … ≤ x₍ₙ₋₁₎`, `q(p) = x₍ₗ₎ + (h − l)(x₍ₗ₊₁₎ − x₍ₗ₎)`, `h = (n − 1)p`,
//! `l = ⌊h⌋`. Every step is a sum, difference or product with a fixed fraction, so scaling all
//! values by a power of two scales the band exactly.

use serde::Serialize;

/// Median, 5–95 % band and mean of one statistic over the records (same unit as it).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Band {
    pub median: f64,
    pub p5: f64,
    pub p95: f64,
    pub mean: f64,
}

impl Band {
    /// The band of `values` (at least one, all finite: the caller checks).
    pub fn of(values: &[f64]) -> Band {
        assert!(!values.is_empty(), "a band needs at least one value");
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        let mean = values.iter().sum::<f64>() / values.len() as f64;
        Band {
            median: quantile(&sorted, 0.5),
            p5: quantile(&sorted, 0.05),
            p95: quantile(&sorted, 0.95),
            mean,
        }
    }
}

/// Type-7 quantile of sorted values.
fn quantile(sorted: &[f64], p: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * p;
    let l = h.floor() as usize;
    match sorted.get(l + 1) {
        Some(next) => sorted[l] + (h - l as f64) * (next - sorted[l]),
        None => sorted[l],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numpy_type_7() {
        // numpy.quantile([3, 1, 4, 1, 5, 9, 2, 6], [0.05, 0.5, 0.95]) = [1.0, 3.5, 7.95].
        let band = Band::of(&[3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0]);
        assert_eq!(band.p5, 1.0);
        assert_eq!(band.median, 3.5);
        assert!((band.p95 - 7.95).abs() < 1e-14);
        assert_eq!(band.mean, 31.0 / 8.0);
        let one = Band::of(&[2.5]);
        assert_eq!((one.p5, one.median, one.p95, one.mean), (2.5, 2.5, 2.5, 2.5));
    }
}
