//! One record of the turbulence Monte Carlo: the nonlinear augmented model and its linear
//! system integrated side by side on the same noise (common random numbers).
//!
//! - **Nonlinear**: classical RK4 on `ż = f(z) + B_n n_k` (f: the augmented model's state
//!   derivative, its gust filters included as layout entries), the noise `n_k ~ N(0, I/h)`
//!   held over step k, from the augmented trim z* (filters at rest). A record is an
//!   **antithetic pair**: the same model also on `−n_k`. The linear response flips sign
//!   with the noise while a quadratic part q of the nonlinear one does not, so the pair's
//!   mean square `((y + q)² + (−y + q)²)/2 = y² + q²` has no `2 y q` term: the sampling
//!   noise of the nonlinear/linear comparison drops from first to second order in I_u.
//! - **Linear**: the same RK4 step of `δż = A_a δz + B_n n_k` as its exact map
//!   `δz ← Φ δz + Γ n_k` ([`super::discrete`]), from δz = 0.
//! - **Sampling**: after the burn-in, every `substeps` steps (the sampling interval Δt):
//!   the outputs' deviations from their trim values, `h(z) − h(z*)` nonlinear
//!   ([`crate::response::outputs::evaluate`]) and `C δz` linear (−C δz for the antithetic
//!   member). The record keeps per output the averages over its samples and its pair of
//!   y_nl, y_nl², y_lin (0 by construction), y_lin² and (y_nl − y_lin)².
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
    /// Samples (of both members) with a slack element (tension ≤ 0) in any line of the
    /// nonlinear model.
    pub slack_samples: usize,
}

/// The record diverged at `time` (from the start, burn-in included) [s].
#[derive(Debug, Clone, PartialEq)]
pub struct Diverged {
    pub time: f64,
    pub reason: String,
}

/// The nonlinear state of one member of the pair and its RK4 scratch.
struct Member {
    z: Vec<f64>,
    k: [Vec<f64>; 4],
    tmp: Vec<f64>,
}

impl Member {
    fn new(trim: &[f64]) -> Self {
        let n = trim.len();
        Self {
            z: trim.to_vec(),
            k: [vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]],
            tmp: vec![0.0; n],
        }
    }

    /// One RK4 step h of `ż = f(z) + sign · g`.
    fn step(&mut self, s: &RecordSetup, g: &[f64], sign: f64, loads: &mut Loads) {
        let h = s.step;
        let f = |x: &[f64], out: &mut [f64], loads: &mut Loads| {
            state_derivative_into(s.model, s.damping, s.wind_speed, x, out, loads);
            for (o, gi) in out.iter_mut().zip(g) {
                *o += sign * gi;
            }
        };
        let [k1, k2, k3, k4] = &mut self.k;
        // z + c h k into tmp.
        let stage = |tmp: &mut [f64], z: &[f64], k: &[f64], c: f64| {
            for ((t, zi), ki) in tmp.iter_mut().zip(z).zip(k) {
                *t = zi + c * h * ki;
            }
        };
        f(&self.z, k1, loads);
        stage(&mut self.tmp, &self.z, k1, 0.5);
        f(&self.tmp, k2, loads);
        stage(&mut self.tmp, &self.z, k2, 0.5);
        f(&self.tmp, k3, loads);
        stage(&mut self.tmp, &self.z, k3, 1.0);
        f(&self.tmp, k4, loads);
        for (i, zi) in self.z.iter_mut().enumerate() {
            *zi += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
}

/// Integrate record `record` of `seed` (an antithetic pair).
pub fn run_record(s: &RecordSetup, seed: u64, record: u64) -> Result<RecordSums, Diverged> {
    let n = s.trim.len();
    let inputs = s.noise_gain.ncols();
    let noise_scale = 1.0 / s.step.sqrt();
    let mut rng = Noise::for_record(seed, record);
    let mut pair = [Member::new(s.trim), Member::new(s.trim)];
    let mut dz = DVector::<f64>::zeros(n);
    let mut dz_next = DVector::<f64>::zeros(n);
    let mut noise = DVector::<f64>::zeros(inputs);
    let mut forcing = DVector::<f64>::zeros(n);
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
            for (member, sign) in pair.iter_mut().zip([1.0, -1.0]) {
                member.step(s, forcing.as_slice(), sign, &mut loads);
            }
            dz_next.gemv(1.0, &s.map.phi, &dz, 0.0);
            dz_next.gemv(1.0, &s.map.gamma, &noise, 1.0);
            std::mem::swap(&mut dz, &mut dz_next);
        }
        let time = ((sample + 1) * s.substeps) as f64 * s.step;
        for member in &pair {
            check(s, &member.z, time)?;
        }
        if sample < s.burn_in_samples {
            continue;
        }
        y_lin.gemv(1.0, s.c, &dz, 0.0);
        for (member, sign) in pair.iter().zip([1.0, -1.0]) {
            let y = evaluate(s.model, s.damping, s.wind_speed, s.outputs, &member.z, &mut loads);
            if loads.lines.iter().any(|l| l.elements.iter().any(|e| e.tension <= 0.0)) {
                slack_samples += 1;
            }
            for (k, sum) in sums.iter_mut().enumerate() {
                let nl = y[k] - s.trim_outputs[k];
                let lin = sign * y_lin[k];
                sum[0] += nl;
                sum[1] += nl * nl;
                sum[2] += lin;
                sum[3] += lin * lin;
                sum[4] += (nl - lin) * (nl - lin);
            }
        }
    }
    let count = 2.0 * s.samples as f64;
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
