//! The nonlinear run of the sampled-data winch loop (`control.delay_model: sampled`,
//! RESPONSE.md section 7(b)) against its discrete linear model ([`crate::margins::sampled`]).
//!
//! - **Nonlinear**: the mechanical model (the controller's companion states left out), its
//!   three winches' pay-outs ΔL_j(t) prescribed per period as the speed command's ramp
//!   `ΔL_j(t) = ΔL_{j,k} + u_{j,k}(t − t_k)` on the bottom element, integrated by RK4 with
//!   h = T_s / ceil(T_s |λ|max) (h|λ|max ≤ 1, as [`super::simulate`]). At each sample
//!   instant t_k the controller reads the payload's true position (the exact nonlinear
//!   error e_j = d_j − ‖p − p_wj‖), delays it by a true shift register of d samples, and
//!   updates `z_{k+1} = z_k + T_s ẽ_k`, `ΔL^cmd_k = k_p ẽ_k + k_i z_k + k_d (ẽ_k − ẽ_{k−1})/T_s`,
//!   `u_k = (ΔL^cmd_k − ΔL_k)/T_s` (so ΔL_{k+1} = ΔL^cmd_k exactly). It starts at the
//!   controlled trim (pay-outs ΔL*, z* with k_p e* + k_i z* = ΔL*, register and previous
//!   error at e*) plus the aerostat's perturbation.
//! - **Linear**: `s_{k+1} = Φ_cl s_k` from the same perturbation.
//! - **Agreement** at the sample instants: the RMS over the samples of |δp_nl − δp_lin|
//!   (P's position deviation [m]) over the RMS of |δp_lin|, and likewise for the pay-outs.
//!
//! Limits and divergence as [`super::simulate`]'s ([`super::SimulateError`]).

use nalgebra::DVector;
use serde::Serialize;

use super::{Perturbation, SimulateError, MAX_WORK, VARIABLES};
use crate::analysis::Analysis;
use crate::model::loads::Loads;
use crate::model::state::{EULER, POSITION};
use crate::model::{state_derivative_into, Model};
use crate::settings::Settings;

/// The sampled run (module doc).
#[derive(Debug, Clone, Serialize)]
pub struct SampledRun {
    pub wind_speed: f64,
    pub perturbation: Perturbation,
    /// T_s [s].
    pub period: f64,
    /// d register samples.
    pub shift: usize,
    /// K·T_s [s].
    pub duration: f64,
    /// RK4 step h [s] and steps per period.
    pub step: f64,
    pub substeps: usize,
    /// |λ|max of the analysis [1/s].
    pub fastest_eigenvalue: f64,
    /// t_k [s], k = 0 … K.
    pub times: Vec<f64>,
    /// P's position deviation [m] at t_k: nonlinear, discrete linear.
    pub payload: Vec<[f64; 3]>,
    pub payload_linear: Vec<[f64; 3]>,
    /// δΔL_j [m] at t_k, per winch: nonlinear, discrete linear.
    pub payouts: Vec<Vec<f64>>,
    pub payouts_linear: Vec<Vec<f64>>,
    /// RMS|δp_nl − δp_lin| / RMS|δp_lin| over the samples.
    pub payload_agreement: f64,
    /// The same for the pay-outs (None when the linear pay-outs are all zero).
    pub payout_agreement: Option<f64>,
}

/// RMS over the samples of the vector difference, over the RMS of `b`'s norm.
fn relative_rms(a: &[Vec<f64>], b: &[Vec<f64>]) -> Option<f64> {
    let diff: f64 = a
        .iter()
        .zip(b)
        .map(|(x, y)| x.iter().zip(y).map(|(p, q)| (p - q).powi(2)).sum::<f64>())
        .sum();
    let base: f64 = b.iter().map(|y| y.iter().map(|q| q * q).sum::<f64>()).sum();
    (base > 0.0).then(|| (diff / base).sqrt())
}

/// The sampled run of `model` (a controller with `delay_model: sampled`) from its
/// analysis `analysis`, over `duration` [s] (rounded to whole periods).
pub fn simulate_sampled(
    model: &Model,
    analysis: &Analysis,
    settings: &Settings,
    perturbation: Perturbation,
    duration: f64,
) -> Result<SampledRun, SimulateError> {
    let fail = |e: crate::margins::sampled::SampledError| SimulateError::SampledLoop { reason: e.to_string() };
    let c = model.control().ok_or_else(|| SimulateError::SampledLoop {
        reason: "the model has no winch controller".into(),
    })?;
    let discrete = crate::margins::sampled::loop_at(model, analysis, settings).map_err(fail)?;
    let period = c.sample_period;
    let d = discrete.shift();
    let g = c.gains;
    let u = analysis.wind_speed;
    let trim = &analysis.trim.state;
    let n = c.mechanical;
    let winches = c.winches.len();
    let fastest = super::fastest_rate(analysis);
    let samples = super::output_samples(duration, period)?;
    let substeps_f = (period * fastest).ceil().max(1.0);
    let size = discrete.layout.len();
    let work = samples * substeps_f * n as f64 + samples * (size * size) as f64;
    if work.is_nan() || work > MAX_WORK {
        return Err(SimulateError::TooMuchWork {
            steps: samples * substeps_f,
            step: period / substeps_f,
            fastest,
            states: n,
            work,
        });
    }
    let (samples, substeps) = (samples as usize, substeps_f as usize);
    let h = period / substeps as f64;

    // The rest: ΔL*, e*, z*.
    let rest_payouts = crate::trim::controlled::payouts(model, trim).expect("a controlled model");
    let rest_errors: Vec<f64> = (0..winches).map(|w| c.error(w, trim).0).collect();
    let mut per_line = vec![0.0; model.lines().len()];
    for (w, winch) in c.winches.iter().enumerate() {
        per_line[winch.line] = rest_payouts[w];
    }
    let mut plant = model.passive(&per_line);

    // The perturbation, on the aerostat.
    let aerostat = super::variables::aerostat_body(model);
    let rigid = model.bodies()[aerostat].is_rigid();
    let base = model.layout().body(aerostat);
    let offsets = [POSITION, POSITION + 1, POSITION + 2, EULER, EULER + 1, EULER + 2];
    let mut dx0 = vec![0.0; n];
    for ((k, v), name) in offsets.iter().zip(perturbation.as_array()).zip(VARIABLES) {
        if *k >= EULER && !rigid {
            if v != 0.0 {
                return Err(SimulateError::NoRotation { variable: name });
            }
            continue;
        }
        dx0[base + k] = v;
    }
    let mut x: Vec<f64> = trim[..n].iter().zip(&dx0).map(|(t, d)| t + d).collect();
    let mut linear = DVector::zeros(size);
    for (i, v) in dx0.iter().enumerate() {
        linear[i] = *v;
    }

    // The controller's memory, per winch.
    let mut payout = rest_payouts.clone();
    let mut integral: Vec<f64> = (0..winches)
        .map(|w| {
            if g.ki != 0.0 {
                (rest_payouts[w] - g.kp * rest_errors[w]) / g.ki
            } else {
                0.0
            }
        })
        .collect();
    let mut register: Vec<Vec<f64>> = vec![rest_errors.clone(); d];
    let mut previous = rest_errors.clone();

    let p = c.payload;
    let position = |x: &[f64]| [x[p] - trim[p], x[p + 1] - trim[p + 1], x[p + 2] - trim[p + 2]];
    let linear_position = |s: &DVector<f64>| [s[p], s[p + 1], s[p + 2]];
    let layout = &discrete.layout;
    let linear_payouts = |s: &DVector<f64>| layout.payout.iter().map(|&o| s[o]).collect::<Vec<f64>>();
    let mut times = vec![0.0];
    let mut payload = vec![position(&x)];
    let mut payload_linear = vec![linear_position(&linear)];
    let mut payouts = vec![vec![0.0; winches]];
    let mut payouts_linear = vec![linear_payouts(&linear)];

    let (mut k1, mut k2, mut k3, mut k4, mut tmp) =
        (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut buffer = Loads::default();
    let lines: Vec<usize> = c.winches.iter().map(|w| w.line).collect();
    for k in 0..samples {
        let errors: Vec<f64> = (0..winches).map(|w| c.error(w, &x).0).collect();
        let delayed = register.last().cloned().unwrap_or_else(|| errors.clone());
        let speed: Vec<f64> = (0..winches)
            .map(|w| {
                let command = g.kp * delayed[w] + g.ki * integral[w] + g.kd * (delayed[w] - previous[w]) / period;
                (command - payout[w]) / period
            })
            .collect();
        let at = |plant: &mut Model, tau: f64| {
            for (w, &line) in lines.iter().enumerate() {
                plant.set_bottom_payout(line, payout[w] + speed[w] * tau);
            }
        };
        for step in 0..substeps {
            let t0 = step as f64 * h;
            at(&mut plant, t0);
            state_derivative_into(&plant, &analysis.damping, u, &x, &mut k1, &mut buffer);
            at(&mut plant, t0 + 0.5 * h);
            for i in 0..n {
                tmp[i] = x[i] + 0.5 * h * k1[i];
            }
            state_derivative_into(&plant, &analysis.damping, u, &tmp, &mut k2, &mut buffer);
            for i in 0..n {
                tmp[i] = x[i] + 0.5 * h * k2[i];
            }
            state_derivative_into(&plant, &analysis.damping, u, &tmp, &mut k3, &mut buffer);
            at(&mut plant, t0 + h);
            for i in 0..n {
                tmp[i] = x[i] + h * k3[i];
            }
            state_derivative_into(&plant, &analysis.damping, u, &tmp, &mut k4, &mut buffer);
            for i in 0..n {
                x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        let t = (k + 1) as f64 * period;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(SimulateError::Diverged {
                time: t,
                reason: format!("state `{}` is no longer finite", model.layout().name(i)),
            });
        }
        for w in 0..winches {
            payout[w] += speed[w] * period;
            if g.ki != 0.0 {
                integral[w] += period * delayed[w];
            }
        }
        if d > 0 {
            register.pop();
            register.insert(0, errors);
        }
        previous = delayed;
        linear = &discrete.transition * linear;
        times.push(t);
        payload.push(position(&x));
        payload_linear.push(linear_position(&linear));
        payouts.push((0..winches).map(|w| payout[w] - rest_payouts[w]).collect());
        payouts_linear.push(linear_payouts(&linear));
    }
    let as_rows = |v: &[[f64; 3]]| v.iter().map(|r| r.to_vec()).collect::<Vec<_>>();
    let payload_agreement = relative_rms(&as_rows(&payload), &as_rows(&payload_linear)).unwrap_or(0.0);
    let payout_agreement = relative_rms(&payouts, &payouts_linear);
    Ok(SampledRun {
        wind_speed: u,
        perturbation,
        period,
        shift: d,
        duration: samples as f64 * period,
        step: h,
        substeps,
        fastest_eigenvalue: fastest,
        times,
        payload,
        payload_linear,
        payouts,
        payouts_linear,
        payload_agreement,
        payout_agreement,
    })
}

/// The run's text for `aerostab simulate` (title: the case's).
pub fn render(title: &str, r: &SampledRun) -> String {
    let p = &r.perturbation;
    let mut s = format!(
        "case {title}, U = {} m/s: the sampled controller (delay_model: sampled; T_s = {} s, d = {} register samples, speed held over each period), {} s from the controlled trim + perturbation x = {} m, y = {} m, z = {} m, φ = {} rad, θ = {} rad, ψ = {} rad\n",
        r.wind_speed, r.period, r.shift, r.duration, p.x, p.y, p.z, p.phi, p.theta, p.psi
    );
    s.push_str(&format!(
        "integrator: RK4 on the mechanical model with the pay-outs prescribed per period; |λ|max = {:.1} 1/s, h = {:.3e} s ({} steps per period); compared with Φ_cl's propagation at the {} sample instants (--interval is not used: the samples are T_s apart)\n",
        r.fastest_eigenvalue,
        r.step,
        r.substeps,
        r.times.len()
    ));
    s.push_str(&format!(
        "agreement (RMS of nonlinear − discrete linear over RMS of linear): payload position {:.2} %, pay-outs {}\n",
        100.0 * r.payload_agreement,
        r.payout_agreement
            .map_or("– (not excited)".into(), |a| format!("{:.2} %", 100.0 * a))
    ));
    s.push_str("no report folder: the sampled run is reported as text only (--out is not written)\n");
    s
}
