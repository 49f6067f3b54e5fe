//! Monte Carlo of the **nonlinear** model in turbulence against the linear covariance
//! (RESPONSE.md section 10, check 12): `aerostab simulate CASE --wind U --turbulence`.
//!
//! **Gusts**: the response's augmented model ([`crate::response::augmented`]): every
//! station's shaping filter is a layout entry of the model, so the model's own state
//! derivative integrates the filters with the mechanics; they are driven by discrete white
//! noise held over each step, `ż = f(z) + B_n n_k`, `n_k ~ N(0, I/h)` ("the same filters on
//! discrete noise of variance 1/Δt"). Seeded ([`noise`]): the same seed gives bit-identical
//! numbers on any number of threads; every intensity runs the same seeds.
//!
//! **Integration** ([`record`]): classical RK4 at the fixed step of `simulate`,
//! `h = Δt / ceil(Δt |λ|max)` (h|λ|max ≤ 1; Δt the sampling interval `--interval`, |λ|max
//! over the modes and the filters' 1/τ), from the trim with the filters at rest. A
//! **burn-in** of [`BURN_IN_TIME_CONSTANTS`] time constants, the slowest of 1/|Re λ| over
//! the modes and the filters' τ, is discarded (the start's transient covariance decays to
//! e^−10 of itself), capped at [`MAX_BURN_IN`] s (the report then says how much of the
//! transient is left). Then `--records` records of `--duration` T each, sampled every Δt.
//!
//! **Common random numbers**: beside each nonlinear record the linear system
//! `δż = A_a δz + B_n n_k` is stepped by the same RK4 on the same noise; and each record
//! is an **antithetic pair** (the nonlinear model on n_k and on −n_k, [`record`]), which
//! cancels the first-order sampling noise of the nonlinear/linear comparison. Per output
//! ([`crate::response::outputs`]; y about its trim value h(z*), nonlinear `h(z) − h(z*)`,
//! linear `C δz`):
//! - the **Lyapunov rms** `sqrt(C P Cᵀ)` of the response;
//! - the **discrete rms** `sqrt(C P_d Cᵀ)` of the linear scheme itself ([`discrete`]),
//!   what the linear simulation estimates without bias, and the **discretization bias**
//!   P_d/P in rms (zero-order-held noise and RK4 at step h);
//! - the **linear** and **nonlinear sample rms** `sqrt(⟨y²⟩)` about the trim value (the
//!   nonlinear one includes its mean shift);
//! - the **paired difference** `rms_nl/rms_lin − 1` over the same noise: the sampling noise
//!   common to both cancels. Its expectation is second order in I_u (a quadratic term q of
//!   the response adds `2⟨y_lin q⟩ + ⟨q²⟩` to the mean square, and `E[y_lin q] = 0` for
//!   Gaussian y_lin). Without the antithetic member its sampling error would be first
//!   order (`2⟨y_lin q⟩` over a finite run is not zero: measured on the baseline at 10 m/s,
//!   5 elements, 0.1–0.7 % at I_u = 0.01 for N·T = 4800 s); the pair removes that term;
//! - the **paired mean difference** `⟨y_nl − y_lin⟩` (the nonlinear mean shift, second
//!   order in I_u, with a second-order error) and the **normalized rms difference**
//!   `sqrt(⟨(y_nl − y_lin)²⟩/⟨y_lin²⟩)` (the nonlinear part of the response against the
//!   linear one, first order in I_u): both precise even for short runs, and both grow with
//!   the intensity.
//!
//! Errors are jackknife standard errors over the records and 95 % intervals with
//! t₀.₉₇₅(N − 1) ([`statistics`]).
//!
//! **Intensities**: each of `--intensities` scales every station's σ (the noise gains
//! B_n; the filters' dynamics do not change), so every linear rms scales exactly with
//! I_u while the nonlinear difference grows with it.
//!
//! **Refusals**: `turbulence.gust_inertia` (the Froude–Krylov and added-mass force on ġ is
//! a term of the linear augmented system only; the nonlinear right-hand side has no gust
//! acceleration, and ġ of a filter driven by held discrete noise jumps at every step, so
//! this comparison would not be like with like); a point without a stationary response (a mode not damped: the message of
//! [`crate::response::Status`]), or without turbulence; bad settings (the option and its
//! rule); a job past [`MAX_WORK`] state-steps (records × intensities × steps × states).
//!
//! **Cost** (the shared 2-core machine, release, measured): the baseline at 10 m/s
//! (10 elements, 71 augmented states, |λ|max = 439 1/s, h = 2.27 ms, burn-in 5 × 95.4 s
//! of the lateral pendulum, which dominates the cost: 477 s per record against T = 60 s)
//! runs the defaults (4 antithetic records of 60 s at 3 intensities, 4.0e8 state-steps)
//! in 37 s (33 s of CPU); with `--set tether.elements=5` (41 states, h = 4.5 ms) 12
//! records × 300 s at one intensity (2.2e8 state-steps) take about 25 s. Longer records
//! are cheap next to the burn-in: more T per record is the efficient way to more
//! precision. [`MAX_WORK`] is about three minutes of one core.

pub mod discrete;
pub mod noise;
pub mod record;
pub mod statistics;

use rayon::prelude::*;
use serde::Serialize;

use crate::analysis::payload::focal_frame;
use crate::analysis::Analysis;
use crate::format::fmt_num;
use crate::model::{Case, Model};
use crate::response::{outputs, respond_with, ResponseError, Status};
use record::{run_record, RecordSetup, RecordSums};
pub use statistics::Estimate;

/// The burn-in in time constants of the slowest mode or filter.
pub const BURN_IN_TIME_CONSTANTS: f64 = 5.0;
/// The longest burn-in [s].
pub const MAX_BURN_IN: f64 = 1200.0;
/// At most this much work: intensities × records × 2 (the antithetic pair) × RK4 steps ×
/// augmented states.
pub const MAX_WORK: f64 = 2e9;
/// Measured cost of one state-step (one RK4 step of one state of one member of a pair,
/// with its share of the linear step) on one core [s] (the baseline at 10 m/s: 33 s of
/// CPU for 4.0e8 at 10 elements).
pub const SECONDS_PER_STATE_STEP: f64 = 8e-8;
/// At most this many records.
pub const MAX_RECORDS: usize = 100_000;
/// At most this many intensities.
pub const MAX_INTENSITIES: usize = 10;

/// The settings of a Monte Carlo.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MonteCarloSettings {
    /// N, at least 2 (the errors come from the spread across records).
    pub records: usize,
    /// T of each record after the burn-in [s].
    pub duration: f64,
    /// Δt, the sampling interval [s].
    pub interval: f64,
    pub seed: u64,
    /// I_u of each run, increasing, each in (0, MAX_INTENSITY].
    pub intensities: Vec<f64>,
}

impl MonteCarloSettings {
    /// The defaults: 4 records of 60 s sampled every 0.1 s, seed 1, I_u = 0.01, 0.04, 0.08.
    pub fn defaults() -> Self {
        Self {
            records: 4,
            duration: 60.0,
            interval: 0.1,
            seed: 1,
            intensities: vec![0.01, 0.04, 0.08],
        }
    }

    /// Check every rule: the first broken one, naming its option.
    pub fn validate(&self) -> Result<(), TurbulenceError> {
        let bad = |option: &'static str, rule: String| Err(TurbulenceError::Invalid { option, rule });
        if !(2..=MAX_RECORDS).contains(&self.records) {
            return bad(
                "records",
                format!(
                    "must be 2 … {MAX_RECORDS} (the standard errors come from the spread across records), got {}",
                    self.records
                ),
            );
        }
        for (option, v) in [("duration", self.duration), ("interval", self.interval)] {
            if !(v.is_finite() && v > 0.0) {
                return bad(option, format!("must be a finite number > 0 s, got {}", fmt_num(v)));
            }
        }
        if self.duration < self.interval {
            return bad(
                "duration",
                format!(
                    "must be at least the sampling interval (--interval {} s), got {} s",
                    fmt_num(self.interval),
                    fmt_num(self.duration)
                ),
            );
        }
        let max = crate::model::turbulence_case::MAX_INTENSITY;
        if self.intensities.is_empty() || self.intensities.len() > MAX_INTENSITIES {
            return bad(
                "intensities",
                format!(
                    "must list 1 … {MAX_INTENSITIES} intensities, got {}",
                    self.intensities.len()
                ),
            );
        }
        for (k, &i) in self.intensities.iter().enumerate() {
            if !(i.is_finite() && i > 0.0 && i <= max) {
                return bad(
                    "intensities",
                    format!("each must be in (0, {max}] (I_u = σ_u/U), got {}", fmt_num(i)),
                );
            }
            if k > 0 && i <= self.intensities[k - 1] {
                return bad(
                    "intensities",
                    format!(
                        "must increase, got {} after {}",
                        fmt_num(i),
                        fmt_num(self.intensities[k - 1])
                    ),
                );
            }
        }
        Ok(())
    }
}

#[derive(Debug, thiserror::Error)]
pub enum TurbulenceError {
    /// A setting breaks its rule (bad input).
    #[error("--{option}: {rule}")]
    Invalid { option: &'static str, rule: String },
    /// A case field the nonlinear Monte Carlo does not model (bad input).
    #[error("{field}: {rule}")]
    Unsupported { field: &'static str, rule: String },
    #[error("the Monte Carlo needs {} RK4 steps of h = {step:.3e} s (|λ|max = {fastest:.4e} 1/s; burn-in {burn_in:.1} s + T = {duration} s, {records} records × {intensities} intensities) over {states} states: work {work:.4e} state-steps (about {seconds:.0} s on one core), at most {MAX_WORK:e}; use fewer --records, --intensities or a shorter --duration, or fewer tether elements", fmt_steps(*steps))]
    TooMuchWork {
        steps: f64,
        step: f64,
        fastest: f64,
        burn_in: f64,
        duration: f64,
        records: usize,
        intensities: usize,
        states: usize,
        work: f64,
        seconds: f64,
    },
    /// No stationary response (a mode is not damped): the response's sentence.
    #[error("{message}")]
    NotStationary { message: String },
    /// No turbulence at this point (U = 0).
    #[error("--turbulence: {message}")]
    NoTurbulence { message: String },
    #[error(transparent)]
    Response(#[from] ResponseError),
    #[error(transparent)]
    Discrete(#[from] discrete::NotContracting),
    #[error("the nonlinear run diverged at I_u = {intensity}, record {record}, t = {time:.4} s (burn-in included): {reason}")]
    Diverged {
        intensity: f64,
        record: usize,
        time: f64,
        reason: String,
    },
}

fn fmt_steps(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.4e}")
    } else {
        "more than 1e308".into()
    }
}

impl TurbulenceError {
    /// Bad input or a job past its budget (exit 2), not a failed run.
    pub fn is_limit(&self) -> bool {
        matches!(
            self,
            Self::Invalid { .. } | Self::Unsupported { .. } | Self::TooMuchWork { .. } | Self::NoTurbulence { .. }
        )
    }
}

/// The burn-in and where it comes from.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BurnIn {
    /// Discarded time per record [s] (a whole number of sampling intervals).
    pub seconds: f64,
    /// The slowest time constant [s] and what has it (`lateral.pendulum`, `gust filter`).
    pub time_constant: f64,
    pub slowest: String,
    /// Was [`MAX_BURN_IN`] reached?
    pub capped: bool,
    /// What is left of the start's transient covariance, e^(−2 · burn-in/τ).
    pub transient_left: f64,
}

/// One output at one intensity.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OutputComparison {
    pub name: String,
    pub unit: &'static str,
    /// h(z*), the trim value.
    pub trim_value: f64,
    /// sqrt(C P Cᵀ): the continuous Lyapunov covariance.
    pub lyapunov_rms: f64,
    /// sqrt(C P_d Cᵀ): the discrete linear scheme's stationary rms.
    pub discrete_rms: f64,
    /// discrete_rms / lyapunov_rms − 1 (None when the output is not excited: rms 0).
    pub discretization_bias: Option<f64>,
    /// Sample rms of the linear simulation (about 0).
    pub linear_rms: Estimate,
    /// Sample rms of the nonlinear simulation about the trim value.
    pub nonlinear_rms: Estimate,
    /// rms_nl / rms_lin − 1 over the same noise (None when the output is not excited
    /// linearly: a record's linear rms is 0).
    pub paired_difference: Option<Estimate>,
    /// ⟨y_nl − y_lin⟩ over the same noise: the nonlinear mean shift.
    pub mean_difference: Estimate,
    /// sqrt(⟨(y_nl − y_lin)²⟩ / ⟨y_lin²⟩) (None when not excited linearly).
    pub normalized_difference: Option<Estimate>,
}

/// The runs at one intensity.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IntensityRun {
    pub intensity: f64,
    pub outputs: Vec<OutputComparison>,
    /// Fraction of the nonlinear samples with a slack element.
    pub slack_fraction: f64,
}

/// The Monte Carlo.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MonteCarlo {
    pub wind_speed: f64,
    pub settings: MonteCarloSettings,
    /// RK4 step h [s] and |λ|max [1/s].
    pub step: f64,
    pub fastest_eigenvalue: f64,
    pub burn_in: BurnIn,
    /// Samples per record (T/Δt).
    pub samples_per_record: usize,
    /// Augmented states (mechanics + filters).
    pub states: usize,
    /// intensities × records × 2 × steps × states.
    pub work: f64,
    pub runs: Vec<IntensityRun>,
}

impl MonteCarlo {
    /// Per output: does the normalized rms difference increase from intensity to
    /// intensity? (None when the output is not excited.)
    pub fn grows(&self, output: usize) -> Option<bool> {
        let d: Option<Vec<f64>> = self
            .runs
            .iter()
            .map(|r| r.outputs[output].normalized_difference.map(|e| e.value))
            .collect();
        d.map(|d| d.windows(2).all(|w| w[1] > w[0]))
    }

    /// Per intensity, the largest normalized rms difference over the outputs.
    pub fn largest_difference(&self) -> Vec<(f64, String)> {
        self.runs
            .iter()
            .map(|r| {
                r.outputs
                    .iter()
                    .filter_map(|o| o.normalized_difference.map(|e| (e.value, o.name.clone())))
                    .max_by(|a, b| a.0.total_cmp(&b.0).then(b.1.cmp(&a.1)))
                    .unwrap_or((0.0, String::new()))
            })
            .collect()
    }
}

/// The slowest time constant over the modes (1/|Re λ|) and the filters (τ).
fn slowest(analysis: &Analysis, filter_tau: f64) -> (f64, String) {
    let mut best = (filter_tau, "gust filter (τ = L/V)".to_string());
    for m in analysis.modes() {
        let tau = 1.0 / m.eigenvalue[0].abs();
        if m.eigenvalue[0] < 0.0 && tau > best.0 {
            best = (tau, format!("{}.{}", m.block.as_str(), m.name));
        }
    }
    best
}

/// Run the Monte Carlo of `case` at the analysis' wind speed (its `turbulence` section,
/// the intensity replaced by each of the settings').
pub fn monte_carlo(
    case: &Case,
    model: &Model,
    analysis: &Analysis,
    settings: &MonteCarloSettings,
) -> Result<MonteCarlo, TurbulenceError> {
    settings.validate()?;
    let u = analysis.wind_speed;
    let base = case.turbulence.clone().unwrap_or_default();
    if base.gust_inertia {
        return Err(TurbulenceError::Unsupported {
            field: "turbulence.gust_inertia",
            rule: "the nonlinear Monte Carlo has no gust inertia (the Froude–Krylov and added-mass force (ρV I + M_A) ġ is a term of the linear response only; the nonlinear model's right-hand side has no gust acceleration, and the held discrete noise makes ġ jump at every step): run `simulate --turbulence` with it off (the default), `response` with it on".into(),
        });
    }
    let mut systems = vec![];
    for &intensity in &settings.intensities {
        let spec = crate::model::turbulence_case::TurbulenceSpec {
            intensity,
            ..base.clone()
        };
        let response = respond_with(case, model, analysis, &spec, crate::response::Maxima::RiceOnly)?;
        match &response.status {
            Status::Stationary => {}
            Status::NotStationary { .. } => {
                return Err(TurbulenceError::NotStationary {
                    message: response.status.message(u).unwrap_or_default(),
                })
            }
            Status::NoTurbulence { .. } => {
                return Err(TurbulenceError::NoTurbulence {
                    message: response.status.message(u).unwrap_or_default(),
                })
            }
        }
        systems.push(response);
    }
    let first = systems[0]
        .system
        .as_ref()
        .expect("a stationary response has its system");
    let aug = &first.augmented;
    let states = aug.state.len();
    let filter_tau = systems[0]
        .stations
        .iter()
        .flat_map(|s| s.time_constant)
        .fold(0.0_f64, f64::max);
    let fastest_filter = systems[0]
        .stations
        .iter()
        .flat_map(|s| s.time_constant)
        .filter(|t| *t > 0.0)
        .map(|t| 1.0 / t)
        .fold(0.0_f64, f64::max);
    let fastest = analysis
        .blocks
        .iter()
        .flat_map(|b| b.eigenvalues.iter())
        .map(|l| l.norm())
        .fold(fastest_filter, f64::max)
        .max(1e-9);
    let dt = settings.interval;
    let substeps_f = (dt * fastest).ceil().max(1.0);
    let h = dt / substeps_f;
    let (tau, what) = slowest(analysis, filter_tau);
    let wanted = BURN_IN_TIME_CONSTANTS * tau;
    let capped = wanted > MAX_BURN_IN;
    let burn_in_samples = (wanted.min(MAX_BURN_IN) / dt).ceil();
    let samples = (settings.duration / dt).round().max(1.0);
    let steps = (burn_in_samples + samples) * substeps_f;
    let jobs = (settings.records * settings.intensities.len()) as f64;
    let work = 2.0 * jobs * steps * states as f64;
    if work.is_nan() || work > MAX_WORK {
        return Err(TurbulenceError::TooMuchWork {
            steps,
            step: h,
            fastest,
            burn_in: burn_in_samples * dt,
            duration: settings.duration,
            records: settings.records,
            intensities: settings.intensities.len(),
            states,
            work,
            seconds: work * SECONDS_PER_STATE_STEP,
        });
    }
    let burn_in = BurnIn {
        seconds: burn_in_samples * dt,
        time_constant: tau,
        slowest: what,
        capped,
        transient_left: (-2.0 * burn_in_samples * dt / tau).exp(),
    };
    let (list, _) = outputs::outputs(&aug.model, focal_frame(case).as_ref());
    let trim_outputs: Vec<f64> = systems[0].outputs.iter().map(|o| o.mean).collect();
    assert_eq!(
        list.len(),
        trim_outputs.len(),
        "the response's outputs are the output list"
    );
    let aerostat = crate::simulate::variables::aerostat_body(&aug.model);
    let aerostat_position = aug.model.layout().body(aerostat) + crate::model::state::POSITION;
    let divergence_limit =
        crate::simulate::DIVERGENCE_RADIUS * crate::simulate::variables::system_size(model, &analysis.trim.state);
    let maps: Vec<discrete::Rk4Map> = systems
        .iter()
        .map(|r| {
            let s = r.system.as_ref().expect("stationary");
            discrete::rk4_map(&s.augmented.a, &s.augmented.noise, h)
        })
        .collect();
    let mut discrete_rms = vec![];
    for (r, map) in systems.iter().zip(&maps) {
        let c = &r.system.as_ref().expect("stationary").c;
        let p = discrete::stationary_covariance(map, h)?;
        let cp = c * p * c.transpose();
        discrete_rms.push(
            (0..list.len())
                .map(|k| cp[(k, k)].max(0.0).sqrt())
                .collect::<Vec<f64>>(),
        );
    }
    let setups: Vec<RecordSetup> = systems
        .iter()
        .zip(&maps)
        .map(|(r, map)| {
            let s = r.system.as_ref().expect("stationary");
            RecordSetup {
                model: &aug.model,
                damping: &analysis.damping,
                wind_speed: u,
                trim: &aug.state,
                outputs: &list,
                trim_outputs: &trim_outputs,
                c: &s.c,
                noise_gain: &s.augmented.noise,
                map,
                step: h,
                substeps: substeps_f as usize,
                burn_in_samples: burn_in_samples as usize,
                samples: samples as usize,
                aerostat_position,
                divergence_limit,
            }
        })
        .collect();
    let n = settings.records;
    let results: Vec<Result<RecordSums, record::Diverged>> = (0..setups.len() * n)
        .into_par_iter()
        .map(|job| run_record(&setups[job / n], settings.seed, (job % n) as u64))
        .collect();
    let mut runs = vec![];
    for (i, chunk) in results.chunks(n).enumerate() {
        let mut sums = vec![];
        for (record, r) in chunk.iter().enumerate() {
            match r {
                Ok(s) => sums.push(s),
                Err(d) => {
                    return Err(TurbulenceError::Diverged {
                        intensity: settings.intensities[i],
                        record,
                        time: d.time,
                        reason: d.reason.clone(),
                    })
                }
            }
        }
        runs.push(compare(
            &systems[i],
            &discrete_rms[i],
            &sums,
            settings.intensities[i],
            samples,
        ));
    }
    Ok(MonteCarlo {
        wind_speed: u,
        settings: settings.clone(),
        step: h,
        fastest_eigenvalue: fastest,
        burn_in,
        samples_per_record: samples as usize,
        states,
        work,
        runs,
    })
}

/// The estimates of one intensity from its records.
fn compare(
    response: &crate::response::Response,
    discrete_rms: &[f64],
    sums: &[&RecordSums],
    intensity: f64,
    samples: f64,
) -> IntensityRun {
    let outputs = response
        .outputs
        .iter()
        .enumerate()
        .map(|(k, o)| {
            let records: Vec<Vec<f64>> = sums.iter().map(|s| s.outputs[k].to_vec()).collect();
            let excited = o.rms > 0.0 && records.iter().all(|r| r[3] > 0.0);
            OutputComparison {
                name: o.name.clone(),
                unit: o.unit,
                trim_value: o.mean,
                lyapunov_rms: o.rms,
                discrete_rms: discrete_rms[k],
                discretization_bias: (o.rms > 0.0).then(|| discrete_rms[k] / o.rms - 1.0),
                linear_rms: statistics::jackknife(&records, |m| m[3].sqrt()),
                nonlinear_rms: statistics::jackknife(&records, |m| m[1].sqrt()),
                paired_difference: excited.then(|| statistics::jackknife(&records, |m| (m[1] / m[3]).sqrt() - 1.0)),
                mean_difference: statistics::jackknife(&records, |m| m[0] - m[2]),
                normalized_difference: excited.then(|| statistics::jackknife(&records, |m| (m[4] / m[3]).sqrt())),
            }
        })
        .collect();
    let slack: usize = sums.iter().map(|s| s.slack_samples).sum();
    IntensityRun {
        intensity,
        outputs,
        slack_fraction: slack as f64 / (samples * sums.len() as f64),
    }
}
