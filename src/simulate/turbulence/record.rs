//! One record of the turbulence Monte Carlo: the nonlinear augmented model and its linear
//! system integrated side by side on the same noise (common random numbers).
//!
//! - **Nonlinear**: classical RK4 on `ż = f(z) + B_n n_k` (f: the augmented model's state
//!   derivative, its gust filters included as layout entries), the noise `n_k ~ N(0, I/h)`
//!   held over step k, from the augmented trim z* (filters at rest).
//! - **Linear**: the same RK4 step of `δż = A_a δz + B_n n_k` as its exact map
//!   `δz ← Φ δz + Γ n_k` ([`super::discrete`]), from δz = 0.
//! - **Sampling**: after the burn-in, every `substeps` steps (the sampling interval Δt):
//!   the outputs' deviations from their trim values, `h(z) − h(z*)` nonlinear
//!   ([`crate::response::outputs::evaluate`]) and `C δz` linear. The record keeps per output
//!   the averages of y_nl, y_nl², y_lin, y_lin² and (y_nl − y_lin)² over its samples.
//! - **Divergence**: a state that stops being finite, or an aerostat farther than
//!   [`crate::simulate::DIVERGENCE_RADIUS`] system sizes from its trim, checked every
//!   `substeps` steps, burn-in included.

use nalgebra::{DMatrix, DVector};

use super::discrete::Rk4Map;
use super::noise::Noise;
use crate::model::loads::Loads;
use crate::model::{state_derivative_into, ElementDamping, Model};
use crate::response::outputs::{evaluate, Output};

/// What a record integrates, shared by every record of one intensity.
pub struct RecordSetup<'a> {
    pub model: &'a Model,
    pub damping: &'a ElementDamping,
    pub wind_speed: f64,
    /// z* (the augmented trim).
    pub trim: &'a [f64],
    pub outputs: &'a [Output],
    /// h(z*) per output.
    pub trim_outputs: &'a [f64],
    /// C, outputs × states.
    pub c: &'a DMatrix<f64>,
    /// B_n, states × noise inputs.
    pub noise_gain: &'a DMatrix<f64>,
    pub map: &'a Rk4Map,
    /// RK4 step h [s].
    pub step: f64,
    /// Steps per sample.
    pub substeps: usize,
    /// Burn-in, in samples (of `substeps` steps).
    pub burn_in_samples: usize,
    /// Recorded samples.
    pub samples: usize,
    /// The aerostat's position states (x, y, z) and the divergence radius [m].
    pub aerostat_position: usize,
    pub divergence_limit: f64,
}

/// One record's averages: per output `[ȳ_nl, ⟨y_nl²⟩, ȳ_lin, ⟨y_lin²⟩, ⟨(y_nl − y_lin)²⟩]`.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordSums {
    pub outputs: Vec<[f64; 5]>,
    /// Samples with a slack element (tension ≤ 0) in any line of the nonlinear model.
    pub slack_samples: usize,
}

/// The record diverged at `time` (from the start, burn-in included) [s].
#[derive(Debug, Clone, PartialEq)]
pub struct Diverged {
    pub time: f64,
    pub reason: String,
}

/// Integrate record `record` of `seed`.
pub fn run_record(s: &RecordSetup, seed: u64, record: u64) -> Result<RecordSums, Diverged> {
    let n = s.trim.len();
    let inputs = s.noise_gain.ncols();
    let h = s.step;
    let noise_scale = 1.0 / h.sqrt();
    let mut rng = Noise::for_record(seed, record);
    let mut z = s.trim.to_vec();
    let mut dz = DVector::<f64>::zeros(n);
    let mut dz_next = DVector::<f64>::zeros(n);
    let mut noise = DVector::<f64>::zeros(inputs);
    let mut forcing = DVector::<f64>::zeros(n);
    let (mut k1, mut k2, mut k3, mut k4, mut tmp) =
        (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut loads = Loads::default();
    let mut sums = vec![[0.0; 5]; s.outputs.len()];
    let mut slack_samples = 0;
    let mut y_lin = DVector::<f64>::zeros(s.outputs.len());
    for sample in 0..s.burn_in_samples + s.samples {
        for _ in 0..s.substeps {
            for v in noise.iter_mut() {
                *v = noise_scale * rng.normal();
            }
            forcing.gemv(1.0, s.noise_gain, &noise, 0.0);
            let g = forcing.as_slice();
            let f = |x: &[f64], out: &mut [f64], loads: &mut Loads| {
                state_derivative_into(s.model, s.damping, s.wind_speed, x, out, loads);
                for (o, gi) in out.iter_mut().zip(g) {
                    *o += gi;
                }
            };
            f(&z, &mut k1, &mut loads);
            for i in 0..n {
                tmp[i] = z[i] + 0.5 * h * k1[i];
            }
            f(&tmp, &mut k2, &mut loads);
            for i in 0..n {
                tmp[i] = z[i] + 0.5 * h * k2[i];
            }
            f(&tmp, &mut k3, &mut loads);
            for i in 0..n {
                tmp[i] = z[i] + h * k3[i];
            }
            f(&tmp, &mut k4, &mut loads);
            for i in 0..n {
                z[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            dz_next.gemv(1.0, &s.map.phi, &dz, 0.0);
            dz_next.gemv(1.0, &s.map.gamma, &noise, 1.0);
            std::mem::swap(&mut dz, &mut dz_next);
        }
        let time = ((sample + 1) * s.substeps) as f64 * h;
        check(s, &z, time)?;
        if sample < s.burn_in_samples {
            continue;
        }
        let y = evaluate(s.model, s.damping, s.wind_speed, s.outputs, &z, &mut loads);
        if loads.lines.iter().any(|l| l.elements.iter().any(|e| e.tension <= 0.0)) {
            slack_samples += 1;
        }
        y_lin.gemv(1.0, s.c, &dz, 0.0);
        for (k, sum) in sums.iter_mut().enumerate() {
            let nl = y[k] - s.trim_outputs[k];
            let lin = y_lin[k];
            sum[0] += nl;
            sum[1] += nl * nl;
            sum[2] += lin;
            sum[3] += lin * lin;
            sum[4] += (nl - lin) * (nl - lin);
        }
    }
    let count = s.samples as f64;
    for sum in &mut sums {
        for v in sum.iter_mut() {
            *v /= count;
        }
    }
    Ok(RecordSums {
        outputs: sums,
        slack_samples,
    })
}

/// The divergence tests at time `time`.
fn check(s: &RecordSetup, z: &[f64], time: f64) -> Result<(), Diverged> {
    if let Some(i) = z.iter().position(|v| !v.is_finite()) {
        return Err(Diverged {
            time,
            reason: format!("state `{}` is no longer finite", s.model.layout().name(i)),
        });
    }
    let a = s.aerostat_position;
    let distance = (0..3).map(|k| (z[a + k] - s.trim[a + k]).powi(2)).sum::<f64>().sqrt();
    if distance > s.divergence_limit {
        return Err(Diverged {
            time,
            reason: format!(
                "the aerostat is {distance:.4e} m from its trim, more than {} m",
                crate::format::fmt_num(s.divergence_limit)
            ),
        });
    }
    Ok(())
}
