//! The exact sampled-data model of the winch loop (RESPONSE.md section 7(b), issue 15):
//! `control.delay_model: sampled`, `command: speed`.
//!
//! - **Plant**: the mechanical model linearized at the controlled trim
//!   ([`crate::margins::plant::Plant`]: A_p, B_u = ∂f/∂ΔL, C_e), augmented with the pay-outs
//!   ΔL and held at the winch speed over each period ([`zoh`]: one matrix exponential).
//! - **Controller** ([`closed_loop`]): at t_k = k T_s the error e_k of P's sampled position,
//!   d = round(τ_L/T_s) register samples, `z_{k+1} = z_k + T_s ẽ_k`, the backward-difference
//!   derivative, `ΔL^cmd_k = k_p ẽ_k + k_i z_k + k_d (ẽ_k − ẽ_{k−1})/T_s`, and the speed
//!   command `u_k = (ΔL^cmd_k − ΔL^cmd_{k−1})/T_s` held over [t_k, t_{k+1}), so that the
//!   length reaches ΔL^cmd_k one period later. The state's entries are named ([`layout`]).
//! - **Stability**: the eigenvalues z of Φ_cl (faer through [`crate::modes::eigen`]), as
//!   `s = ln z / T_s` (principal branch: frequencies above the Nyquist π/T_s alias), |z| < 1
//!   ([`modes`]). With τ_L, the delay margin is integer-valued: d·T_s ([`crate::margins`]).
//!
//! **The effective delay, and the continuous companion.** RESPONSE.md §7(a) gives the Padé
//! loop τ = τ_L + T_s/2: the half period of a zero-order hold of the *length*. The speed
//! command holds the speed instead: the length ramps from ΔL^cmd_{k−1} at t_k to ΔL^cmd_k at
//! t_{k+1}, the linear interpolation of the commands delayed by one whole period. The
//! proportional path's delay is then τ_L + T_s (the integrator's forward sum and the
//! backward difference lag a further T_s/2 on their paths). Set B symmetric, U = 6 m/s,
//! k_p 0.5, k_i 0.1, k_d 0, τ_L = 0.1 s, T_s = 0.1 s (`tests/sampled_loop.rs` prints
//! these): the largest distance of the four least-damped oscillatory sampled s (resolved,
//! below half the Nyquist frequency) from the continuous loop's eigenvalues is 0.031 1/s
//! for Padé(2) at τ_L + T_s = 0.2 s, 0.084 1/s for Padé(1) at 0.2 s, but 0.27 1/s for
//! Padé(2) at RESPONSE.md's τ_L + T_s/2 = 0.15 s, and 0.36 1/s for the loop without delay.
//! So τ_L + T_s/2 is not the right comparator for the speed command (it is for a held
//! length), and the model's continuous companion (its trim, its continuous modes, the
//! names of the discrete modes) is the Padé(2) loop at τ_L + T_s
//! ([`crate::model::control::Controller::pade_delay`]).
//!
//! Units: s, m, rad; z dimensionless; s [1/s].

pub mod closed_loop;
pub mod layout;
pub mod modes;
pub mod text;
pub mod zoh;

use nalgebra::{Complex, DMatrix};
use serde::Serialize;

use crate::analysis::Analysis;
use crate::margins::plant::{Plant, PlantError};
use crate::model::control::Controller;
use crate::model::control_case::Gains;
use crate::model::Model;
use crate::modes::{ModesError, Verdict};
use crate::settings::Settings;
pub use layout::{DiscreteLayout, Group};
pub use modes::DiscreteMode;

pub use crate::model::control_case::MAX_SHIFT;

#[derive(Debug, Clone, thiserror::Error)]
pub enum SampledError {
    #[error("the sampled loop's plant: {0}")]
    Plant(#[from] PlantError),
    #[error("the sampled loop's hold: {0}")]
    Exponential(String),
    #[error("the sampled loop's eigenvalues: {0}")]
    Eigen(#[from] ModesError),
    #[error(
        "control.latency: τ_L = {latency} s at T_s = {period} s is d = {shift} register samples; at most {MAX_SHIFT}"
    )]
    Shift { latency: f64, period: f64, shift: f64 },
}

/// d = round(τ_L/T_s) (ties away from zero), refused past [`MAX_SHIFT`].
pub fn shift_of(latency: f64, period: f64) -> Result<usize, SampledError> {
    let d = (latency / period).round();
    if !(d >= 0.0 && d <= MAX_SHIFT as f64) {
        return Err(SampledError::Shift {
            latency,
            period,
            shift: d,
        });
    }
    Ok(d as usize)
}

/// The discrete closed loop of one plant.
#[derive(Debug, Clone)]
pub struct SampledLoop {
    /// T_s [s].
    pub period: f64,
    /// τ_L [s].
    pub latency: f64,
    pub gains: Gains,
    pub layout: DiscreteLayout,
    /// Φ_cl.
    pub transition: DMatrix<f64>,
}

impl SampledLoop {
    /// The loop of `plant` with the gains, latency and period given; the winches numbered
    /// `numbers`, the plant's entries named `plant_names`.
    pub fn new(
        plant: &Plant,
        plant_names: Vec<String>,
        numbers: &[usize],
        gains: Gains,
        latency: f64,
        period: f64,
    ) -> Result<Self, SampledError> {
        let shift = shift_of(latency, period)?;
        let layout = DiscreteLayout::new(plant_names, numbers, shift, gains.ki != 0.0, gains.kd != 0.0);
        let hold = zoh::hold(&plant.a, &plant.b_u, period)?;
        let transition = closed_loop::transition(&layout, &hold, &plant.c_e, gains, period);
        Ok(Self {
            period,
            latency,
            gains,
            layout,
            transition,
        })
    }

    /// The loop of `model`'s controller at its plant `plant`.
    pub fn of(model: &Model, c: &Controller, plant: &Plant) -> Result<Self, SampledError> {
        let names = (0..plant.a.nrows()).map(|i| model.layout().name(i)).collect();
        let numbers: Vec<usize> = c.winches.iter().map(|w| w.number).collect();
        Self::new(plant, names, &numbers, c.gains, c.latency, c.sample_period)
    }

    /// d.
    pub fn shift(&self) -> usize {
        self.layout.shift()
    }
}

/// The sampled loop's analysis (the `sampled_loop` section of `analyze`'s report).
#[derive(Debug, Clone, Serialize)]
pub struct SampledAnalysis {
    /// T_s [s].
    pub period: f64,
    /// τ_L [s].
    pub latency: f64,
    /// d = round(τ_L/T_s) register samples.
    pub shift: usize,
    /// The modelled latency d·T_s [s].
    pub modelled_latency: f64,
    /// The proportional path's effective delay d·T_s + T_s [s] (the companion's τ).
    pub effective_delay: f64,
    /// π/T_s [rad/s]: s of a faster mode is its alias.
    pub nyquist: f64,
    /// The discrete state's entries, in order.
    pub states: Vec<String>,
    /// One per eigenvalue with Im z ≥ 0, largest |z| first.
    pub modes: Vec<DiscreteMode>,
    /// The spectral radius max |z|.
    pub spectral_radius: f64,
    pub least_damped: Option<DiscreteMode>,
    pub verdict: Verdict,
    /// No mode unstable or undetermined: the loop's verdict.
    pub stable: bool,
    /// Every eigenvalue z (both of each pair), [Re, Im].
    #[serde(skip)]
    pub eigenvalues: Vec<Complex<f64>>,
}

impl SampledAnalysis {
    /// The analysis of `l`, its modes named against the continuous companion's `companion`.
    pub fn of(l: &SampledLoop, neutral_rate: f64, companion: &[&crate::modes::Mode]) -> Result<Self, SampledError> {
        let triples = crate::modes::eigen::eigen_decomposition(&l.transition)?;
        let eigenvalues: Vec<Complex<f64>> = triples.iter().map(|t| t.value).collect();
        let modes = modes::modes(&triples, &l.layout, l.period, neutral_rate, companion);
        let verdict = Verdict::of(modes.iter().map(|m| m.stability));
        let d = l.shift();
        Ok(Self {
            period: l.period,
            latency: l.latency,
            shift: d,
            modelled_latency: d as f64 * l.period,
            effective_delay: (d + 1) as f64 * l.period,
            nyquist: std::f64::consts::PI / l.period,
            states: l.layout.names.clone(),
            spectral_radius: modes.iter().map(|m| m.modulus).fold(0.0, f64::max),
            least_damped: modes::least_damped(&modes).cloned(),
            verdict,
            stable: verdict.is_stable(),
            modes,
            eigenvalues,
        })
    }
}

/// The sampled loop of `model` (a controller with `delay_model: sampled`, or any
/// controller: its gains, τ_L and T_s) at the closed-loop analysis `a`; None without a
/// controller.
pub fn at(model: &Model, a: &Analysis, settings: &Settings) -> Option<Result<SampledAnalysis, SampledError>> {
    model.control()?;
    Some(loop_at(model, a, settings).and_then(|l| {
        let companion: Vec<&crate::modes::Mode> = a.modes().collect();
        SampledAnalysis::of(&l, settings.modes.neutral_rate, &companion)
    }))
}

/// The discrete loop of `model`'s controller at the analysis `a` (its plant at the trim).
pub fn loop_at(model: &Model, a: &Analysis, settings: &Settings) -> Result<SampledLoop, SampledError> {
    let c = model.control().ok_or(PlantError::NoController)?;
    let plant = Plant::at(model, a, settings)?;
    SampledLoop::of(model, c, &plant)
}
