//! Expected maxima by a linear Monte Carlo (RESPONSE.md section 9): N records (default
//! 200) of the exact discrete system `z_{k+1} = Φ z_k + L ε_k` ([`super::discrete`]), each
//! started from `z₀ ~ N(0, P)` so that every sample is stationary, run for
//! `⌈duration/Δt⌉` steps. Per record it keeps, for each scalar output `y = C z` (a deviation
//! from the mean), the largest `|y_k|`, and for each magnitude the largest `‖mean + y_rows‖`
//! over the samples k = 0 … steps; then a [`Band`] over the records.
//!
//! Sampled maxima depend on Δt (a peak between samples is missed): report Δt with them.
//! Each record also keeps the largest `|y_k|` over the even samples k = 0, 2, 4 … alone (the
//! same record sampled at 2Δt, at no extra cost); the mean over the records of the
//! difference, [`MonteCarloMaxima::coarse_gap`], measures how much the maxima still move
//! with the step. When the underestimate ε(Δt) of the continuous maximum grows at least
//! linearly with Δt (`ε(2Δt) ≥ 2ε(Δt)`: a path with a finite rate, whose peaks are locally
//! `y* − O(|t − t*|^(1+α))`), the gap `ε(2Δt) − ε(Δt)` bounds ε(Δt) itself; for a smooth
//! peak (ε ∝ Δt²) it is 3ε(Δt).
//! The sample standard deviation of each output over all records and samples checks the
//! records against `sqrt(C P Cᵀ)`.
//!
//! Reproducible: record k draws from the seeded xoshiro256** stream jumped k times
//! ([`super::rng`]); records run on rayon but are combined in record order, so the result is
//! the same for any thread count and machine.

use nalgebra::DMatrix;
use rayon::prelude::*;
use serde::Serialize;

use super::band::Band;
use super::dense::{add_mul_vec, check_finite, check_shape, mul_vec_into};
use super::discrete::{discrete_system, DiscreteSystem};
use super::error::MonteCarloError;
use super::rng::{Normal, Xoshiro256StarStar};

/// Records when the caller does not choose (RESPONSE.md section 9 [choice]).
pub const DEFAULT_RECORDS: usize = 200;

/// The largest `4 × records × steps × r²` flops (Φz and Lε, a multiply and an add per
/// entry) a run may take: about 4 s on one core of this machine kind (the default run at
/// r = 60, 200 records × 1600 steps, is 4.6e9 flops and takes 0.95 s).
pub const WORK_CAP_FLOPS: f64 = 2e10;

/// A duration within this many steps above a whole number of steps counts as that number
/// (`1.1/0.1 = 11.000000000000002` must give 11 steps, not 12).
const STEP_ROUNDING: f64 = 1e-9;

/// A magnitude `‖mean + y_rows‖`: the rows of C (scalar outputs, deviations) that form a
/// vector, and that vector's mean (same length), e.g. the payload's in-plane error with its
/// mean offset.
#[derive(Debug, Clone, PartialEq)]
pub struct Magnitude {
    pub rows: Vec<usize>,
    pub mean: Vec<f64>,
}

/// One Monte Carlo run: A (r×r, Hurwitz), its stationary covariance P (r×r), the outputs C
/// (k×r, rows are scalar outputs about their means), the magnitudes over those outputs, the
/// step `dt` (s), the `duration` (s), the number of `records` and the `seed`.
#[derive(Debug, Clone)]
pub struct MonteCarloProblem<'a> {
    pub a: &'a DMatrix<f64>,
    pub p: &'a DMatrix<f64>,
    pub c: &'a DMatrix<f64>,
    pub magnitudes: &'a [Magnitude],
    pub dt: f64,
    pub duration: f64,
    pub records: usize,
    pub seed: u64,
}

impl<'a> MonteCarloProblem<'a> {
    /// No magnitudes, [`DEFAULT_RECORDS`] records.
    pub fn new(
        a: &'a DMatrix<f64>,
        p: &'a DMatrix<f64>,
        c: &'a DMatrix<f64>,
        dt: f64,
        duration: f64,
        seed: u64,
    ) -> Self {
        Self {
            a,
            p,
            c,
            magnitudes: &[],
            dt,
            duration,
            records: DEFAULT_RECORDS,
            seed,
        }
    }
}

/// The bands of the maxima and what they were computed with.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MonteCarloMaxima {
    /// Per row of C: the band of `max_k |y_k|` over the records.
    pub outputs: Vec<Band>,
    /// Per magnitude: the band of `max_k ‖mean + y_rows,k‖`.
    pub magnitudes: Vec<Band>,
    /// Per row of C: the mean over the records of `max_k |y_k| − max_{k even} |y_k|`, the
    /// maxima's change from 2Δt to Δt (module docs) [the output's unit].
    pub coarse_gap: Vec<f64>,
    /// Per row of C: the sample standard deviation of `y` over all records and samples
    /// (about the sample mean, n − 1), to set against `sqrt(C P Cᵀ)`.
    pub output_std: Vec<f64>,
    pub dt: f64,
    pub steps: usize,
    pub records: usize,
    /// [`DiscreteSystem::clipped_fraction`] of `Q_d`.
    pub clipped_fraction: f64,
    /// [`DiscreteSystem::initial_clipped_fraction`] of P.
    pub initial_clipped_fraction: f64,
}

/// What one record keeps.
struct RecordStats {
    output_max: Vec<f64>,
    /// The same over the even samples only (the record at 2Δt).
    output_max_even: Vec<f64>,
    magnitude_max: Vec<f64>,
    sum: Vec<f64>,
    sum_sq: Vec<f64>,
}

/// Run the Monte Carlo.
pub fn run(problem: &MonteCarloProblem) -> Result<MonteCarloMaxima, MonteCarloError> {
    let steps = validate(problem)?;
    let system = discrete_system(problem.a, problem.p, problem.dt)?;
    let mut stream = Xoshiro256StarStar::seed_from_u64(problem.seed);
    let streams: Vec<Xoshiro256StarStar> = (0..problem.records)
        .map(|_| {
            let this = stream.clone();
            stream.jump();
            this
        })
        .collect();
    let stats: Vec<Result<RecordStats, MonteCarloError>> = streams
        .into_par_iter()
        .enumerate()
        .map(|(record, rng)| simulate_record(problem, &system, steps, record, rng))
        .collect();
    let stats = stats.into_iter().collect::<Result<Vec<_>, _>>()?;
    let outputs = problem.c.nrows();
    let column = |pick: &dyn Fn(&RecordStats) -> f64| stats.iter().map(pick).collect::<Vec<f64>>();
    let samples = (problem.records * (steps + 1)) as f64;
    let output_std = (0..outputs)
        .map(|i| {
            let sum: f64 = stats.iter().map(|s| s.sum[i]).sum();
            let sum_sq: f64 = stats.iter().map(|s| s.sum_sq[i]).sum();
            let variance = (sum_sq - sum * sum / samples) / (samples - 1.0).max(1.0);
            variance.max(0.0).sqrt()
        })
        .collect();
    Ok(MonteCarloMaxima {
        outputs: (0..outputs).map(|i| Band::of(&column(&|s| s.output_max[i]))).collect(),
        magnitudes: (0..problem.magnitudes.len())
            .map(|j| Band::of(&column(&|s| s.magnitude_max[j])))
            .collect(),
        output_std,
        coarse_gap: (0..outputs)
            .map(|i| {
                let gap: f64 = stats.iter().map(|s| s.output_max[i] - s.output_max_even[i]).sum();
                gap / problem.records as f64
            })
            .collect(),
        dt: problem.dt,
        steps,
        records: problem.records,
        clipped_fraction: system.clipped_fraction,
        initial_clipped_fraction: system.initial_clipped_fraction,
    })
}

/// The checks that need no decomposition; the number of steps.
fn validate(problem: &MonteCarloProblem) -> Result<usize, MonteCarloError> {
    let (a, c) = (problem.a, problem.c);
    let r = a.nrows();
    check_shape("A", a, r, r, "a square matrix")?;
    check_shape("C", c, c.nrows(), r, &format!("k×{r}: one column per state of A"))?;
    check_finite("C", c)?;
    let (dt, duration) = (problem.dt, problem.duration);
    if !(dt.is_finite() && dt > 0.0) {
        return Err(MonteCarloError::BadDt { dt });
    }
    if !(duration.is_finite() && duration > 0.0) {
        return Err(MonteCarloError::BadDuration { duration });
    }
    if problem.records == 0 {
        return Err(MonteCarloError::NoRecords);
    }
    for (j, m) in problem.magnitudes.iter().enumerate() {
        let bad = |rule: String| Err(MonteCarloError::BadMagnitude { magnitude: j, rule });
        if m.rows.is_empty() {
            return bad("no rows: a magnitude needs at least one output".into());
        }
        if m.rows.len() != m.mean.len() {
            return bad(format!(
                "{} rows but {} mean components: one mean per row",
                m.rows.len(),
                m.mean.len()
            ));
        }
        if let Some(row) = m.rows.iter().find(|&&row| row >= c.nrows()) {
            return bad(format!("row {row} is not an output (C has {} rows)", c.nrows()));
        }
        if let Some(v) = m.mean.iter().find(|v| !v.is_finite()) {
            return bad(format!("mean component {v} is not finite"));
        }
    }
    let steps = (duration / dt - STEP_ROUNDING).ceil().max(1.0);
    let flops = 4.0 * problem.records as f64 * steps * (r * r) as f64;
    if flops > WORK_CAP_FLOPS {
        return Err(MonteCarloError::WorkCap {
            records: problem.records,
            steps,
            states: r,
            flops,
            cap: WORK_CAP_FLOPS,
        });
    }
    Ok(steps as usize)
}

/// One record from its own generator.
fn simulate_record(
    problem: &MonteCarloProblem,
    system: &DiscreteSystem,
    steps: usize,
    record: usize,
    rng: Xoshiro256StarStar,
) -> Result<RecordStats, MonteCarloError> {
    let r = problem.a.nrows();
    let k = problem.c.nrows();
    let mut normal = Normal::new(rng);
    let mut xi = vec![0.0; system.initial_factor.ncols()];
    let mut eps = vec![0.0; system.noise_factor.ncols()];
    let (mut z, mut next, mut y) = (vec![0.0; r], vec![0.0; r], vec![0.0; k]);
    let mut stats = RecordStats {
        output_max: vec![0.0; k],
        output_max_even: vec![0.0; k],
        magnitude_max: vec![0.0; problem.magnitudes.len()],
        sum: vec![0.0; k],
        sum_sq: vec![0.0; k],
    };
    normal.fill(&mut xi);
    mul_vec_into(&system.initial_factor, &xi, &mut z);
    for step in 0..=steps {
        if step > 0 {
            normal.fill(&mut eps);
            mul_vec_into(&system.phi, &z, &mut next);
            add_mul_vec(&system.noise_factor, &eps, &mut next);
            std::mem::swap(&mut z, &mut next);
        }
        mul_vec_into(problem.c, &z, &mut y);
        record_sample(problem, &y, step % 2 == 0, &mut stats);
    }
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    if finite(&stats.output_max) && finite(&stats.magnitude_max) && finite(&stats.sum_sq) {
        Ok(stats)
    } else {
        Err(MonteCarloError::NonFiniteRecord { record })
    }
}

/// Fold one sample into the record's maxima and sums (a NaN sticks: `max_nan`); `even`:
/// the sample also belongs to the record at 2Δt.
fn record_sample(problem: &MonteCarloProblem, y: &[f64], even: bool, stats: &mut RecordStats) {
    for (i, &yi) in y.iter().enumerate() {
        stats.output_max[i] = max_nan(stats.output_max[i], yi.abs());
        if even {
            stats.output_max_even[i] = max_nan(stats.output_max_even[i], yi.abs());
        }
        stats.sum[i] += yi;
        stats.sum_sq[i] += yi * yi;
    }
    for (j, m) in problem.magnitudes.iter().enumerate() {
        let sq: f64 = m
            .rows
            .iter()
            .zip(&m.mean)
            .map(|(&row, mean)| (mean + y[row]) * (mean + y[row]))
            .sum();
        stats.magnitude_max[j] = max_nan(stats.magnitude_max[j], sq.sqrt());
    }
}

/// `max(m, v)` that keeps a NaN once seen (`f64::max` would drop it).
fn max_nan(m: f64, v: f64) -> f64 {
    if m.is_nan() {
        m
    } else if v.is_nan() || v > m {
        v
    } else {
        m
    }
}
