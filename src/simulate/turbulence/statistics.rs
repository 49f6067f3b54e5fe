//! Estimates over independent records: a statistic of the records' pooled averages with
//! its jackknife standard error, and the Student-t 95 % confidence interval.
//!
//! - **Pooling**: every record has the same number of samples, so the pooled average of a
//!   per-record average is their plain mean.
//! - **Jackknife** (Efron & Stein 1981; Efron 1982, "The jackknife, the bootstrap and other
//!   resampling plans"): with θ the statistic of all N records and θ₍ᵢ₎ that of the N − 1
//!   others, `SE = sqrt((N − 1)/N Σᵢ (θ₍ᵢ₎ − θ̄₍.₎)²)`. For a plain mean it is exactly the
//!   sample standard deviation over √N; for a smooth function of means (an rms, a ratio of
//!   two rms over the same records) it is the delta method's error without its algebra.
//! - **95 % interval**: `θ ± t₀.₉₇₅(N − 1) · SE`, the records being the independent
//!   samples (N − 1 degrees of freedom).

use serde::Serialize;

/// A value with its standard error and 95 % half-width.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Estimate {
    pub value: f64,
    /// Jackknife standard error over the records.
    pub standard_error: f64,
    /// Half-width of the 95 % confidence interval (t₀.₉₇₅(N − 1) · SE).
    pub ci95: f64,
}

/// θ = `statistic(pooled means)` of the per-record averages `records[r][k]` (k: the
/// averaged quantities), with its jackknife error. At least two records.
pub fn jackknife(records: &[Vec<f64>], statistic: impl Fn(&[f64]) -> f64) -> Estimate {
    let n = records.len();
    assert!(n >= 2, "the jackknife needs two records");
    let width = records[0].len();
    let total: Vec<f64> = (0..width).map(|k| records.iter().map(|r| r[k]).sum()).collect();
    let all: Vec<f64> = total.iter().map(|t| t / n as f64).collect();
    let value = statistic(&all);
    let leave_out: Vec<f64> = records
        .iter()
        .map(|r| {
            let others: Vec<f64> = (0..width).map(|k| (total[k] - r[k]) / (n - 1) as f64).collect();
            statistic(&others)
        })
        .collect();
    let mean = leave_out.iter().sum::<f64>() / n as f64;
    let ss: f64 = leave_out.iter().map(|t| (t - mean).powi(2)).sum();
    let standard_error = ((n - 1) as f64 / n as f64 * ss).sqrt();
    Estimate {
        value,
        standard_error,
        ci95: t975(n - 1) * standard_error,
    }
}

/// t₀.₉₇₅ for 1 … 30 degrees of freedom (to 6 decimals, as tabulated).
const T975: [f64; 30] = [
    12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004, 2.262157, 2.228139, 2.200985,
    2.178813, 2.160369, 2.144787, 2.131450, 2.119905, 2.109816, 2.100922, 2.093024, 2.085963, 2.079614, 2.073873,
    2.068658, 2.063899, 2.059539, 2.055529, 2.051831, 2.048407, 2.045230, 2.042272,
];

/// The 0.975 quantile of Student's t with `dof` degrees of freedom: the table up to 30,
/// beyond it the Cornish–Fisher expansion in 1/ν to third order (Abramowitz & Stegun
/// 26.7.5), within 2e-6 at ν = 30 and closer beyond.
pub fn t975(dof: usize) -> f64 {
    const Z: f64 = 1.959_963_984_540_054;
    match dof {
        0 => f64::INFINITY,
        1..=30 => T975[dof - 1],
        _ => {
            let v = dof as f64;
            let z3 = Z.powi(3);
            let z5 = Z.powi(5);
            let z7 = Z.powi(7);
            Z + (z3 + Z) / (4.0 * v)
                + (5.0 * z5 + 16.0 * z3 + 3.0 * Z) / (96.0 * v * v)
                + (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * Z) / (384.0 * v * v * v)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The expansion continues the table: at 30 dof it is within 2e-6 of the tabulated
    /// value (its third-order error, 1.5e-6), and t₀.₉₇₅(60) = 2.000298, t₀.₉₇₅(120) =
    /// 1.979930 (scipy) within 1e-6 (the table's rounding).
    #[test]
    fn the_expansion_continues_the_table() {
        let v = 30.0_f64;
        let z: f64 = 1.959_963_984_540_054;
        let cf = z
            + (z.powi(3) + z) / (4.0 * v)
            + (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / (96.0 * v * v)
            + (3.0 * z.powi(7) + 19.0 * z.powi(5) + 17.0 * z.powi(3) - 15.0 * z) / (384.0 * v * v * v);
        assert!((cf - t975(30)).abs() < 2e-6, "{cf} vs {}", t975(30));
        assert!((t975(60) - 2.000298).abs() < 1e-6, "{}", t975(60));
        assert!((t975(120) - 1.979930).abs() < 1e-6, "{}", t975(120));
    }

    /// For a plain mean the jackknife error is the sample standard deviation over √N.
    #[test]
    fn jackknife_of_a_mean_is_the_standard_error() {
        let x = [1.0, 4.0, 2.0, 7.0, 3.0];
        let records: Vec<Vec<f64>> = x.iter().map(|v| vec![*v]).collect();
        let e = jackknife(&records, |m| m[0]);
        let mean = x.iter().sum::<f64>() / 5.0;
        let sd = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / 4.0).sqrt();
        assert!((e.value - mean).abs() < 1e-15);
        assert!((e.standard_error - sd / 5f64.sqrt()).abs() < 1e-14);
        assert!((e.ci95 - t975(4) * e.standard_error).abs() < 1e-15);
    }
}
