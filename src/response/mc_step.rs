//! The step Δt of the linear Monte Carlo of the maxima (RESPONSE.md section 9), from the
//! outputs' bandwidth [choice: the spec's `0.2/ω_max` over the modes carrying ≥ 1 % of an
//! output's variance, with ω the outputs' own rms frequency instead of a mode's |λ|]:
//!
//! ```text
//! ω_y = σ_ẏ/σ_y = 2π ν₀          (each output with a finite rate, rad/s)
//! Δt  = min(0.05 s, 0.2 / max_y ω_y)
//! ```
//!
//! **Why not the fastest mode.** The records come from the exact discrete map
//! (`Φ = e^{AΔt}`, `Q_d = P − Φ P Φᵀ`, [`super::monte_carlo::discrete`]): every sample has the
//! stationary statistics at any Δt, so Δt has no stability or accuracy limit; it only decides
//! how closely the samples catch each peak. A mode's |λ| is a frequency only when the mode is
//! lightly damped; for an overdamped mode (real λ: a closed loop's tether axial modes, down to
//! −29 1/s in set B with k_p 0.5, k_i 0.1, which a winch output sees with a few % of its
//! variance) it is a decay rate, and it bends an output's peaks only in proportion to its
//! share. `ω_y² = σ_ẏ²/σ_y²` is the variance-weighted mean of ω² over the output's spectrum:
//! the quantity that sets the curvature at a peak.
//!
//! **What the sampling misses.** For a stationary Gaussian output, Rice's conditional mean of
//! the curvature at a peak of level u is `E[ÿ | y = u, ẏ = 0] = −u ω_y²` (cov(ÿ, y) = −σ_ẏ²,
//! cov(ÿ, ẏ) = 0), so near it `y(t* + τ) ≈ u (1 − ω_y² τ²/2)`. The sample nearest the peak
//! lies at |τ| uniform on [0, Δt/2]: the sampled maximum underestimates the continuous one by
//! the fraction `E[ω_y² τ²/2] = (ω_y Δt)²/24` ([`Step::predicted_loss`]; 0.17 % at
//! `ω_y Δt = 0.2`, and less for every output slower than the one that sets Δt). The estimate
//! holds for `ω_y Δt ≪ 1` and a twice-differentiable path (σ_ÿ finite: a position, whose
//! acceleration reads the gust filters' states). An output whose acceleration reads white
//! noise (σ_ẏ finite, σ_ÿ infinite: a tension, a winch speed) has peaks `u − c|τ|^(3/2)` at
//! small τ, and its deficit shrinks only as Δt^(3/2); a small fast component riding on an
//! output adds to either. So the Monte Carlo also measures the change of the maxima from 2Δt
//! to Δt on the same records ([`super::monte_carlo::MonteCarloMaxima::coarse_gap`]): with a
//! deficit ∝ Δt^p, the gap is `(2^p − 1)` times the deficit at Δt, 3× for p = 2 and 1.8× for
//! p = 3/2, so for any output with a finite rate (p ≥ 1) it bounds the loss at Δt
//! (`tests/monte_carlo_maxima.rs` checks both laws).
//!
//! **Outputs without a finite rate** (they read a gust velocity directly, e.g. the air speed)
//! have rough paths: no Δt resolves their peaks, the sampled maximum converges only as √Δt
//! (for Brownian motion of diffusion σ_B² the deficit is `−ζ(½)/√(2π) σ_B √Δt ≈ 0.5826 σ_B √Δt`;
//! Asmussen, Glynn & Pitman 1995, "Discretization error in simulation of one-dimensional
//! reflecting Brownian motion"). They do not set Δt; their measured gap is reported apart.

use serde::Serialize;

/// The largest step [s] (section 9's choice).
pub const MAX_STEP: f64 = 0.05;

/// The largest `ω_y Δt` [rad] (section 9's 0.2).
pub const STEP_RESOLUTION: f64 = 0.2;

/// One output's rms and rate rms, as the step rule reads them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OutputRates<'a> {
    pub name: &'a str,
    pub rms: f64,
    /// None: infinite.
    pub rate_rms: Option<f64>,
}

impl OutputRates<'_> {
    /// `ω_y = σ_ẏ/σ_y` [rad/s] when both are finite and σ_y > 0.
    pub fn bandwidth(&self) -> Option<f64> {
        match self.rate_rms {
            Some(rate) if self.rms.is_finite() && self.rms > 0.0 && rate.is_finite() => Some(rate / self.rms),
            _ => None,
        }
    }
}

/// The chosen step and what chose it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Step {
    /// Δt [s].
    pub dt: f64,
    /// The largest ω_y over the outputs with a finite rate [rad/s] (None: no such output).
    pub bandwidth: Option<f64>,
    /// The output that has it.
    pub bandwidth_output: Option<String>,
    /// `(ω_y Δt)²/24` for that output: the expected fraction of its maximum the sampling
    /// misses (module docs); every slower output misses less.
    pub predicted_loss: f64,
}

/// The step for these outputs (module docs).
pub fn step(outputs: &[OutputRates]) -> Step {
    let fastest = outputs
        .iter()
        .filter_map(|o| o.bandwidth().map(|w| (w, o.name)))
        .max_by(|a, b| a.0.total_cmp(&b.0).then(b.1.cmp(a.1)));
    let dt = match fastest {
        Some((w, _)) if w > 0.0 => (STEP_RESOLUTION / w).min(MAX_STEP),
        _ => MAX_STEP,
    };
    let omega = fastest.map(|(w, _)| w);
    Step {
        dt,
        bandwidth: omega,
        bandwidth_output: fastest.map(|(_, n)| n.to_string()),
        predicted_loss: omega.map_or(0.0, |w| (w * dt).powi(2) / 24.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn o(name: &str, rms: f64, rate: Option<f64>) -> OutputRates<'_> {
        OutputRates {
            name,
            rms,
            rate_rms: rate,
        }
    }

    /// By hand: ω_y = 20/2 = 10 rad/s → Δt = 0.02 s, loss (0.2)²/24 = 1/600; a slow output
    /// alone hits the 0.05 s cap (ω_y = 0.5: loss (0.025)²/24); rough and still outputs never
    /// set the step.
    #[test]
    fn the_fastest_output_sets_the_step() {
        let s = step(&[
            o("slow", 1.0, Some(0.5)),
            o("fast", 2.0, Some(20.0)),
            o("rough", 1.0, None),
            o("still", 0.0, Some(1.0)),
        ]);
        assert!((s.dt - 0.02).abs() < 1e-15);
        assert_eq!(s.bandwidth_output.as_deref(), Some("fast"));
        assert!((s.predicted_loss - 1.0 / 600.0).abs() < 1e-15);
        let slow = step(&[o("slow", 1.0, Some(0.5)), o("rough", 1.0, None)]);
        assert_eq!(slow.dt, MAX_STEP);
        assert!((slow.predicted_loss - 0.025f64.powi(2) / 24.0).abs() < 1e-15);
        let none = step(&[o("rough", 1.0, None)]);
        assert_eq!((none.dt, none.bandwidth, none.predicted_loss), (MAX_STEP, None, 0.0));
    }
}
