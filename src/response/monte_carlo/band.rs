//! The spread of a sampled statistic over Monte Carlo records: median, 5 % and 95 %
//! quantiles and mean. Quantiles by sorting (`f64::total_cmp`, a total order) and linear
//! interpolation between order statistics (Hyndman & Fan 1996, type 7, NumPy's default):
//! for n values `x₍₀₎ ≤ … ≤ x₍ₙ₋₁₎`, `q(p) = x₍ₗ₎ + (h − l)(x₍ₗ₊₁₎ − x₍ₗ₎)`, `h = (n − 1)p`,
//! `l = ⌊h⌋`. Every step is a sum, difference or product with a fixed fraction, so scaling all
//! values by a power of two scales the band exactly.
//!
//! **The median's own sampling error.** A median of N records is itself random: the records
//! reshuffle with any change of the noise (a seed, or round-off in the stationary covariance
//! that rotates the discrete noise factor), and the median moves by a few per cent at N = 200.
//! The band carries the distribution-free 95 % confidence interval of the population median
//! from order statistics (Hahn & Meeker 1991, *Statistical Intervals*, §5.2): with
//! `B ~ Binomial(N, ½)` the number of records below the true median, `[x₍ⱼ₎, x₍ₖ₎]` (1-based
//! ranks) holds it with probability `P(j ≤ B < k)`; j is the largest rank with
//! `P(B ≤ j − 1) ≤ 0.025` and `k = N + 1 − j`, so the coverage is at least 95 % (96.0 % at
//! N = 200: ranks 86 and 115). Below N = 6 no such ranks exist and the interval is the
//! whole sample range, with its coverage `1 − 2^(1−N)` (stated as `median_coverage`).

use serde::Serialize;

/// Median, 5–95 % band and mean of one statistic over the records (same unit as it).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Band {
    pub median: f64,
    pub p5: f64,
    pub p95: f64,
    pub mean: f64,
    /// The 95 % confidence interval of the median (module docs): its low and high ends.
    pub median_low: f64,
    pub median_high: f64,
    /// The interval's exact coverage probability (≥ 0.95 from N = 6 on).
    pub median_coverage: f64,
}

impl Band {
    /// The band of `values` (at least one, all finite: the caller checks).
    pub fn of(values: &[f64]) -> Band {
        assert!(!values.is_empty(), "a band needs at least one value");
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        let mean = values.iter().sum::<f64>() / values.len() as f64;
        let n = sorted.len();
        let (j, k, coverage) = median_ranks(n);
        Band {
            median: quantile(&sorted, 0.5),
            p5: quantile(&sorted, 0.05),
            p95: quantile(&sorted, 0.95),
            mean,
            median_low: sorted[j - 1],
            median_high: sorted[k - 1],
            median_coverage: coverage,
        }
    }
}

/// The 1-based ranks (j, k) of the median's 95 % interval among n sorted values and its
/// coverage `P(j ≤ B < k)`, `B ~ Binomial(n, ½)` (module docs). The binomial terms in log
/// space: `ln C(n, i) − n ln 2`, exact enough for any n (no 2⁻ⁿ underflow).
fn median_ranks(n: usize) -> (usize, usize, f64) {
    // pmf(i) for i = 0 …, by ln C(n, i + 1) = ln C(n, i) + ln((n − i)/(i + 1)).
    let mut ln_choose = 0.0;
    let ln_half_n = n as f64 * std::f64::consts::LN_2;
    let mut below = 0.0; // P(B ≤ i − 1)
    let mut j = 0;
    for i in 0..n {
        let pmf = (ln_choose - ln_half_n).exp();
        if below + pmf > 0.025 {
            break;
        }
        below += pmf;
        j = i + 1;
        ln_choose += ((n - i) as f64 / (i + 1) as f64).ln();
    }
    if j == 0 {
        // No rank qualifies: the whole range, which holds the median unless every record
        // falls on one side of it.
        return (1, n, 1.0 - 2f64.powi(1 - n as i32));
    }
    // P(B ≤ j − 1) = below; by symmetry P(B ≥ n + 1 − j) = below too.
    (j, n + 1 - j, 1.0 - 2.0 * below)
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
        assert_eq!((one.median_low, one.median_high, one.median_coverage), (2.5, 2.5, 0.0));
    }

    /// The median's interval ranks and coverage against SciPy's exact binomial
    /// (`binom.cdf`): n = 6 → (1, 6, 0.96875), 10 → (2, 9, 0.978515625),
    /// 20 → (6, 15, 0.95861053466796875), 200 → (86, 115, 0.9599628083866),
    /// 5000 → (2431, 2570, 0.95068414189583). Below 6 the whole range.
    #[test]
    fn median_interval_is_the_binomial_one() {
        for (n, j, k, coverage) in [
            (6, 1, 6, 0.96875),
            (10, 2, 9, 0.978515625),
            (20, 6, 15, 0.958_610_534_667_968_8),
            (200, 86, 115, 0.959_962_808_386_600_5),
            (5000, 2431, 2570, 0.950_684_141_895_828_5),
        ] {
            let (jj, kk, c) = median_ranks(n);
            assert_eq!((jj, kk), (j, k), "n = {n}");
            assert!((c - coverage).abs() < 1e-9, "n = {n}: {c} vs {coverage}");
        }
        assert_eq!(median_ranks(5), (1, 5, 1.0 - 1.0 / 16.0));
        let values: Vec<f64> = (1..=200).rev().map(f64::from).collect();
        let band = Band::of(&values);
        assert_eq!((band.median_low, band.median_high), (86.0, 115.0));
    }
}
