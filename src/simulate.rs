//! Nonlinear time response against the linear one (MODEL.md section 13: the thesis'
//! Figure 3.1), from the trim plus a perturbation of the aerostat's position and attitude
//! (the attitude only for a rigid aerostat), for any topology: the single tether or the
//! tri-tethered system of NETWORK.md. What is recorded: [`variables`].
//!
//! - Nonlinear: classical Runge–Kutta (RK4) on `Ẋ = f(X)` with a fixed step chosen from
//!   the fastest eigenvalue of the state matrix, `h = Δt_out / ceil(Δt_out |λ|max)`, so
//!   that `h |λ|max ≤ 1`: inside RK4's stability region (|hλ| < 2.8) for the stiff axial
//!   tether modes, with a local error ~ (h|λ|)⁵/120 on them.
//! - Linear: `δX(t) = exp(A t) δX₀`, stepped exactly with `exp(A Δt_out)`.
//! - Agreement: per variable, the RMS of (nonlinear − linear) over the run divided by the
//!   RMS of the linear response (a normalized RMS difference); a variable whose linear
//!   response is below [`ROUND_OFF_FLOOR`] × the largest response (each variable over its
//!   scale: positions over the system's size, [`variables::system_size`]) is not excited
//!   linearly and gets no ratio.
//!
//! A controller with `delay_model: sampled` is run as the sampled controller instead
//! ([`sampled`]: true delay line, held winch speed, compared at the sample instants).
//!
//! Only the aerostat is perturbed (every other node and body starts at its trim), as in
//! the thesis. The run records whether it leaves the model's validity (a fin past 90°,
//! i.e. reversed flow, or a slack element of any line).
//!
//! Limits, checked before the run ([`SimulateError`], bad input): at most
//! [`MAX_OUTPUT_SAMPLES`] output samples, and at most [`MAX_WORK`] state-steps (RK4 steps
//! × states + output samples × states², the linear propagation) — about three minutes
//! on a 2-core machine. A run whose state stops being finite, or whose aerostat moves
//! more than [`DIVERGENCE_RADIUS`] × the system's size (the tether length of the single
//! tether) from its trim, has diverged: it stops there and
//! says when and how ([`SimulateError::Diverged`]).

pub mod sampled;
pub mod turbulence;
pub mod variables;

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use crate::analysis::Analysis;
use crate::model::loads::{loads_into, Loads};
use crate::model::state::{EULER, POSITION};
use crate::model::topology::BodyDynamics;
use crate::model::{state_derivative_into, Model};
use crate::trim::{ValidityWarning, WarningKind};
pub use variables::{Source, Variable};

/// The perturbation of the aerostat: c.m. position [m] and Euler angles [rad].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Perturbation {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub phi: f64,
    pub theta: f64,
    pub psi: f64,
}

impl Perturbation {
    /// The thesis' perturbation: 0.1 m on each translation, 0.01 rad on each rotation.
    pub const THESIS: Self = Self {
        x: 0.1,
        y: 0.1,
        z: 0.1,
        phi: 0.01,
        theta: 0.01,
        psi: 0.01,
    };

    pub fn scaled(&self, k: f64) -> Self {
        Self {
            x: k * self.x,
            y: k * self.y,
            z: k * self.z,
            phi: k * self.phi,
            theta: k * self.theta,
            psi: k * self.psi,
        }
    }

    fn as_array(&self) -> [f64; 6] {
        [self.x, self.y, self.z, self.phi, self.theta, self.psi]
    }
}

/// Names of the six recorded deviations of the single tether.
pub const VARIABLES: [&str; 6] = ["x", "y", "z", "phi", "theta", "psi"];

#[derive(Debug, Clone, Serialize)]
pub struct Simulation {
    pub wind_speed: f64,
    pub perturbation: Perturbation,
    pub duration: f64,
    /// Output interval Δt_out [s].
    pub output_interval: f64,
    /// RK4 step h [s].
    pub step: f64,
    /// |λ|max of the state matrix [1/s].
    pub fastest_eigenvalue: f64,
    /// The system's size [m] ([`variables::system_size`]): the divergence radius's unit.
    pub system_size: f64,
    /// The recorded variables ([`variables`]): for the single tether the aerostat's x, y,
    /// z [m], φ, θ, ψ [rad] ([`VARIABLES`]).
    pub variables: Vec<Variable>,
    pub times: Vec<f64>,
    /// Deviations from the trim per output time, one per variable.
    pub nonlinear: Vec<Vec<f64>>,
    pub linear: Vec<Vec<f64>>,
    /// Normalized RMS difference per variable; None where the linear response is below
    /// the round-off floor ([`ROUND_OFF_FLOOR`] × the largest RMS response of any
    /// variable, each over its scale): "not excited".
    pub agreement: Vec<Option<f64>>,
    /// Per variable: the linear response is below the floor but the nonlinear one is not
    /// (excited only through the nonlinearity; no ratio to give).
    pub nonlinear_only: Vec<bool>,
    /// Reasons the nonlinear run left the model's validity (empty when it did not).
    pub validity_warnings: Vec<ValidityWarning>,
}

/// A response whose RMS is below this fraction of the largest one (each over its scale:
/// positions over the system's size, angles in rad, tensions over the trim's) is
/// round-off: not excited.
pub const ROUND_OFF_FLOOR: f64 = 1e-9;
/// At most this many output samples.
pub const MAX_OUTPUT_SAMPLES: usize = 1_000_000;
/// At most this much work: RK4 steps × states + output samples × states².
pub const MAX_WORK: f64 = 5e9;
/// The run has diverged when the aerostat is farther than this many system sizes
/// ([`variables::system_size`]: tether lengths for the single tether) from its trim position.
pub const DIVERGENCE_RADIUS: f64 = 10.0;

#[derive(Debug, thiserror::Error)]
pub enum SimulateError {
    #[error(
        "{} output samples (duration {duration:e} s / interval {interval:e} s); at most {MAX_OUTPUT_SAMPLES}", count(*samples)
    )]
    TooManySamples { samples: f64, duration: f64, interval: f64 },
    #[error(
        "the run needs {} RK4 steps of h = {step:.3e} s (|λ|max = {fastest:.4e} 1/s) over {states} states: work {} state-steps, at most {MAX_WORK:e} (about three minutes); shorten --duration, or use fewer tether elements", count(*steps), count(*work)
    )]
    TooMuchWork {
        steps: f64,
        step: f64,
        fastest: f64,
        states: usize,
        work: f64,
    },
    #[error("the nonlinear run diverged at t = {time:.4} s: {reason}")]
    Diverged { time: f64, reason: String },
    /// The sampled-data loop of a `delay_model: sampled` run could not be built ([`sampled`]).
    #[error("the sampled controller's run: {reason}")]
    SampledLoop { reason: String },
    /// A rotation perturbed on an aerostat that has none (a point-mass sphere).
    #[error("--perturb: `{variable}` must be 0: the aerostat is a point mass (no rotation; only x, y, z)")]
    NoRotation { variable: &'static str },
}

/// A count for a message: `1.2346e10`, or "more than 1e308" where it overflowed.
fn count(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.4e}")
    } else {
        "more than 1e308".into()
    }
}

impl SimulateError {
    /// A limit of the input (bad input), not a failed run.
    pub fn is_limit(&self) -> bool {
        !matches!(self, Self::Diverged { .. } | Self::SampledLoop { .. })
    }
}

/// Each variable's deviation from the trim at state `x` (tensions: `tensions` minus the trim's).
fn deviation(vars: &[Variable], x: &[f64], trim: &[f64], tensions: &[f64], trim_tensions: &[f64]) -> Vec<f64> {
    vars.iter()
        .map(|v| match v.source {
            Source::State(i) => x[i] - trim[i],
            Source::TopTension(l) => tensions[l] - trim_tensions[l],
        })
        .collect()
}

/// The linear response's deviations at `dx` (tensions through their gradients).
fn linear_deviation(vars: &[Variable], dx: &[f64], gradients: &[Vec<f64>]) -> Vec<f64> {
    vars.iter()
        .map(|v| match v.source {
            Source::State(i) => dx[i],
            Source::TopTension(l) => gradients[l].iter().zip(dx).map(|(g, d)| g * d).sum(),
        })
        .collect()
}

pub fn simulate(
    model: &Model,
    analysis: &Analysis,
    perturbation: Perturbation,
    duration: f64,
    output_interval: f64,
) -> Result<Simulation, SimulateError> {
    let layout = model.layout();
    let n = layout.len();
    let u = analysis.wind_speed;
    let trim = &analysis.trim.state;
    let a = &analysis.state_matrix.a;
    let fastest = fastest_rate(analysis);
    let samples = output_samples(duration, output_interval)?;
    let substeps_f = (output_interval * fastest).ceil().max(1.0);
    let steps = samples * substeps_f;
    let work = steps * n as f64 + samples * (n * n) as f64;
    if work.is_nan() || work > MAX_WORK {
        return Err(SimulateError::TooMuchWork {
            steps,
            step: output_interval / substeps_f,
            fastest,
            states: n,
            work,
        });
    }
    let substeps = substeps_f as usize;
    let h = output_interval / substeps as f64;
    let outputs = samples as usize;
    let size = variables::system_size(model, trim);
    let divergence_limit = DIVERGENCE_RADIUS * size;
    let damping = &analysis.damping;
    let vars = variables::variables(model, damping, u, trim);
    let gradients = variables::tension_gradients(model, damping, u, trim, &vars);

    let aerostat = variables::aerostat_body(model);
    let rigid = model.bodies()[aerostat].is_rigid();
    let mut dx0 = DVector::zeros(n);
    let base = layout.body(aerostat);
    let offsets = [POSITION, POSITION + 1, POSITION + 2, EULER, EULER + 1, EULER + 2];
    for ((k, v), name) in offsets.iter().zip(perturbation.as_array()).zip(VARIABLES) {
        if *k >= EULER && !rigid {
            if v != 0.0 {
                return Err(SimulateError::NoRotation { variable: name });
            }
            continue;
        }
        dx0[base + k] = v;
    }
    let propagator: DMatrix<f64> = (a * output_interval).exp();
    let mut lin = dx0.clone();
    let mut x: Vec<f64> = trim.iter().zip(dx0.iter()).map(|(t, d)| t + d).collect();

    let mut k1 = vec![0.0; n];
    let mut k2 = vec![0.0; n];
    let mut k3 = vec![0.0; n];
    let mut k4 = vec![0.0; n];
    let mut tmp = vec![0.0; n];
    let mut times = vec![0.0];
    let mut buffer = Loads::default();
    let trim_tensions = variables::top_tensions(model, damping, u, trim, &mut buffer);
    let tensions = variables::top_tensions(model, damping, u, &x, &mut buffer);
    let mut nonlinear = vec![deviation(&vars, &x, trim, &tensions, &trim_tensions)];
    let mut linear = vec![linear_deviation(&vars, lin.as_slice(), &gradients)];
    let single = model.is_single_tether();
    // The trim's own warnings first (overload, strain beyond the limit…), then the run's.
    let mut warnings: Vec<ValidityWarning> = analysis.summary.validity_warnings.clone();
    // One warning per kind: the first time it happens.
    let mut warn = |kind: WarningKind, message: String| {
        if !warnings.iter().any(|w| w.kind == kind) {
            warnings.push(ValidityWarning::new(kind, message));
        }
    };
    for step_out in 1..=outputs {
        for _ in 0..substeps {
            state_derivative_into(model, damping, u, &x, &mut k1, &mut buffer);
            for i in 0..n {
                tmp[i] = x[i] + 0.5 * h * k1[i];
            }
            state_derivative_into(model, damping, u, &tmp, &mut k2, &mut buffer);
            for i in 0..n {
                tmp[i] = x[i] + 0.5 * h * k2[i];
            }
            state_derivative_into(model, damping, u, &tmp, &mut k3, &mut buffer);
            for i in 0..n {
                tmp[i] = x[i] + h * k3[i];
            }
            state_derivative_into(model, damping, u, &tmp, &mut k4, &mut buffer);
            for i in 0..n {
                x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        lin = &propagator * lin;
        let t = step_out as f64 * output_interval;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(SimulateError::Diverged {
                time: t,
                reason: format!("state `{}` is no longer finite{}", layout.name(i), after(&warnings)),
            });
        }
        let a = base + POSITION;
        let distance = (0..3).map(|k| (x[a + k] - trim[a + k]).powi(2)).sum::<f64>().sqrt();
        if distance > divergence_limit {
            let radius = if single {
                format!("{DIVERGENCE_RADIUS} tether lengths")
            } else {
                format!("{DIVERGENCE_RADIUS} × the system's size ({size:.1} m)")
            };
            return Err(SimulateError::Diverged {
                time: t,
                reason: format!(
                    "the aerostat is {distance:.4e} m from its trim, more than {radius}{}",
                    after(&warnings)
                ),
            });
        }
        loads_into(model, damping, u, &x, &mut buffer);
        let l = &buffer;
        for (body, loads) in model.bodies().iter().zip(&l.bodies) {
            let BodyDynamics::Rigid(rigid) = &body.dynamics else {
                continue;
            };
            for (fin, load) in rigid.fins.iter().zip(&loads.own.fins) {
                if load.alpha.abs() > std::f64::consts::FRAC_PI_2 {
                    warn(
                        WarningKind::FinReversedFlow,
                        format!("fin `{}` in reversed flow (|α| > 90°) from t = {t:.1} s", fin.name),
                    );
                }
            }
        }
        for (line, loads) in model.lines().iter().zip(&l.lines) {
            if let Some(e) = loads.elements.iter().position(|e| e.tension <= 0.0) {
                let which = if single {
                    String::new()
                } else {
                    format!("line `{}` ", line.name)
                };
                warn(
                    WarningKind::SlackElement,
                    format!("{which}element {} slack from t = {t:.1} s", e + 1),
                );
            }
        }
        let tensions = variables::tensions_of(l);
        times.push(t);
        nonlinear.push(deviation(&vars, &x, trim, &tensions, &trim_tensions));
        linear.push(linear_deviation(&vars, lin.as_slice(), &gradients));
    }
    // RMS per variable, each over its scale so that all compare.
    let rms = |f: &dyn Fn(usize) -> f64| {
        (times.iter().enumerate().map(|(k, _)| f(k).powi(2)).sum::<f64>() / times.len() as f64).sqrt()
    };
    let count = vars.len();
    let lin_rms: Vec<f64> = (0..count)
        .map(|v| rms(&|k| linear[k][v]) * (1.0 / vars[v].scale))
        .collect();
    let nonlin_rms: Vec<f64> = (0..count)
        .map(|v| rms(&|k| nonlinear[k][v]) * (1.0 / vars[v].scale))
        .collect();
    let floor = ROUND_OFF_FLOOR * lin_rms.iter().chain(&nonlin_rms).fold(0.0_f64, |m, &r| m.max(r));
    let agreement = (0..count)
        .map(|v| {
            let diff_rms = rms(&|k| nonlinear[k][v] - linear[k][v]) * (1.0 / vars[v].scale);
            (lin_rms[v] > floor && lin_rms[v] > 0.0).then(|| diff_rms / lin_rms[v])
        })
        .collect();
    let nonlinear_only = (0..count)
        .map(|v| lin_rms[v] <= floor && nonlin_rms[v] > floor)
        .collect();
    Ok(Simulation {
        system_size: size,
        variables: vars,
        wind_speed: u,
        perturbation,
        duration: outputs as f64 * output_interval,
        output_interval,
        step: h,
        fastest_eigenvalue: fastest,
        times,
        nonlinear,
        linear,
        agreement,
        nonlinear_only,
        validity_warnings: warnings,
    })
}

/// ", after the …" naming the validity warnings seen before the divergence.
fn after(warnings: &[ValidityWarning]) -> String {
    if warnings.is_empty() {
        String::new()
    } else {
        let w: Vec<&str> = warnings.iter().map(|w| w.message.as_str()).collect();
        format!(" (before it: {})", w.join("; "))
    }
}

/// The largest eigenvalue modulus |λ|max [1/s] of an analysis (at least 1e-9): the rate that
/// sets an explicit integrator's step.
pub fn fastest_rate(analysis: &Analysis) -> f64 {
    analysis
        .blocks
        .iter()
        .flat_map(|b| b.eigenvalues.iter())
        .map(|l| l.norm())
        .fold(0.0_f64, f64::max)
        .max(1e-9)
}

/// The output sample count `duration / interval` (rounded), refused above
/// [`MAX_OUTPUT_SAMPLES`] or when not a number.
pub fn output_samples(duration: f64, interval: f64) -> Result<f64, SimulateError> {
    let samples = (duration / interval).round();
    if samples.is_nan() || samples > MAX_OUTPUT_SAMPLES as f64 {
        return Err(SimulateError::TooManySamples {
            samples,
            duration,
            interval,
        });
    }
    Ok(samples)
}
