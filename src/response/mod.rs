//! The linear response about a trim (RESPONSE.md): turbulence through shaping filters at
//! gust stations, white-noise covariances (Lyapunov and frequency-domain routes), spectra,
//! expected maxima, each mode's share of each variance, and harmonic (vortex-shedding)
//! forcing.
//!
//! The chain at one wind speed ([`respond`]): the analysis' trim and modes →
//! the stations and their turbulence ([`stations`]) → the augmented system
//! `ż = A_a z + B_n n` with the filters as layout entries ([`augmented`]) → the outputs and
//! their rows C ([`outputs`]) → the stationary covariance P of `A_a P + P A_aᵀ + B_n B_nᵀ = 0`
//! ([`covariance`]) → standard deviations `sqrt((C P Cᵀ)_ii)`, rates, expected maxima
//! ([`maxima`]) and modal shares.
//!
//! With a winch controller, [`respond`] also computes the passive response at the
//! controlled trim and each output's ratio to it ([`passive_ratio`], section 10.7).
//!
//! **Outcomes** ([`Status`]): a stationary response; none, because a mode is unstable or
//! neutral (statistics need a Hurwitz A_a, section 1: the mode is named with its σ); none,
//! because there is no turbulence (U = 0: frozen turbulence needs a mean wind).

pub mod augmented;
pub mod covariance;
pub mod error;
pub mod frequency_route;
pub mod lyapunov;
pub mod maxima;
pub mod mc_step;
pub mod modal_basis;
pub mod monte_carlo;
pub mod outputs;
pub mod passive_ratio;
pub mod reduced;
pub mod stations;
pub mod transfer;
pub mod vortex;
pub mod vortex_sensitivity;

pub use error::ResponseError;

use serde::Serialize;

use crate::analysis::payload::focal_frame;
use crate::analysis::Analysis;
use crate::linearize::BlockKind;
use crate::model::turbulence::spectrum::SpectrumKind;
use crate::model::turbulence_case::{Coherence, TurbulenceSpec};
use crate::model::{Case, Model};
use crate::modes::Stability;
use augmented::Augmented;
use covariance::Covariance;
use stations::Station;

/// Whether there is a stationary response.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Status {
    Stationary,
    /// A mode is unstable (or neutral, or undecided): no stationary response.
    NotStationary {
        mode: String,
        block: BlockKind,
        stability: Stability,
        /// Re λ [1/s].
        sigma: f64,
        /// Im λ [rad/s].
        omega: f64,
    },
    /// No station has turbulence.
    NoTurbulence {
        reason: String,
    },
}

impl Status {
    /// The sentence a report prints for a response without statistics.
    pub fn message(&self, wind_speed: f64) -> Option<String> {
        let u = crate::format::fmt_num(wind_speed);
        match self {
            Self::Stationary => None,
            Self::NotStationary {
                mode,
                block,
                stability,
                sigma,
                omega,
            } => Some(format!(
                "no stationary response at U = {u} m/s: mode {mode} ({} block) is {} (σ = {} 1/s, ω = {} rad/s); the linear statistics need every mode damped",
                block.as_str(),
                stability.as_str(),
                crate::format::fmt_num(*sigma),
                crate::format::fmt_num(*omega)
            )),
            Self::NoTurbulence { reason } => Some(format!("no turbulence at U = {u} m/s: {reason}")),
        }
    }
}

/// One mode's share of an output's variance.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeShare {
    /// The mode's name, or [`covariance::DIRECT_GUST`].
    pub mode: String,
    /// Its block (None for the direct gust share).
    pub block: Option<BlockKind>,
    /// Its fraction of the variance (the fractions of all modes sum to 1; a cross term can
    /// make one negative).
    pub fraction: f64,
}

/// The statistics of one scalar output.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OutputStatistics {
    pub name: String,
    pub unit: &'static str,
    /// Its trim (mean) value.
    pub mean: f64,
    /// Standard deviation of the fluctuation about the mean.
    pub rms: f64,
    /// Standard deviation of its rate [unit/s]; None when infinite.
    pub rate_rms: Option<f64>,
    /// ν₀ [1/s].
    pub zero_crossing_rate: Option<f64>,
    /// E[max |y − ȳ|] over the duration: Rice's where 2ν₀T ≥ 10, else the linear Monte
    /// Carlo's median (`expected_max_method` says which).
    pub expected_max: Option<f64>,
    /// `rice` | `monte_carlo` | null.
    pub expected_max_method: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub expected_max_note: Option<String>,
    /// The linear Monte Carlo's band of max |y − ȳ| over the duration (section 9).
    pub monte_carlo: Option<monte_carlo::Band>,
    /// sqrt(mean² + rms²).
    pub total_rms: f64,
    /// The modes' shares of the variance, largest |fraction| first (those ≥ 1 %).
    pub shares: Vec<ModeShare>,
    /// `sqrt(rms² + |a|²/2)`: the fluctuation with the vortex forcing's harmonic amplitude
    /// a (independent of the turbulence), when there is one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub with_vortex_rms: Option<f64>,
    /// With a winch controller: `passive_rms` and `ratio_to_passive` ([`passive_ratio`]).
    #[serde(flatten)]
    pub passive: Option<passive_ratio::PassiveRatio>,
}

/// A magnitude of several outputs (`payload.in_plane`, `payload.offset`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MagnitudeStatistics {
    pub name: String,
    pub unit: &'static str,
    pub components: Vec<String>,
    /// ‖mean‖ of the components.
    pub mean: f64,
    /// sqrt(Σ variances of the components).
    pub rms: f64,
    /// sqrt(‖mean‖² + rms²).
    pub total_rms: f64,
    /// The linear Monte Carlo's band of max_t ‖mean + fluctuation‖ over the duration (the
    /// thesis' e_max for `payload.offset`).
    pub expected_max: Option<monte_carlo::Band>,
}

/// The response at one wind speed.
#[derive(Debug, Clone, Serialize)]
pub struct Response {
    pub wind_speed: f64,
    pub status: Status,
    pub spectrum: SpectrumKind,
    pub intensity: f64,
    pub coherence: Coherence,
    /// T of the expected maxima [s].
    pub duration: f64,
    /// `turbulence.gust_inertia`: the Froude–Krylov force and added mass (ρV I + M_A) ġ.
    pub gust_inertia: bool,
    /// The stations that take it (their bodies have a fluid volume; empty when off).
    pub gust_inertia_stations: Vec<String>,
    pub stations: Vec<Station>,
    /// How the covariance was solved, with its residual (None without statistics).
    pub covariance: Option<covariance::Summary>,
    /// How the maxima's Monte Carlo ran (None without one).
    pub maxima: Option<MaximaRun>,
    pub outputs: Vec<OutputStatistics>,
    pub magnitudes: Vec<MagnitudeStatistics>,
    /// The spherical aerostat's vortex-shedding response (section 5), when it has one.
    pub vortex: Option<vortex::VortexResponse>,
    /// With a winch controller ([`respond`] only): the passive response at the controlled
    /// trim that the outputs' ratios compare with.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub passive: Option<passive_ratio::PassiveComparison>,
    /// The augmented system and output rows (for `--export-matrix` and the spectra).
    #[serde(skip)]
    pub system: Option<System>,
}

impl Response {
    /// `sqrt(σ² + |a|²/2)` of the output `name` (turbulence with the vortex forcing), when it
    /// has one.
    pub fn with_vortex_rms(&self, name: &str) -> Option<f64> {
        self.outputs
            .iter()
            .find(|o| o.name == name)
            .and_then(|o| o.with_vortex_rms)
    }

    /// The text report's line on the gust inertia (section 2), newline-terminated.
    pub fn gust_inertia_line(&self) -> String {
        if !self.gust_inertia {
            return "  gust inertia: off (gust drag only)\n".into();
        }
        let law = "Froude–Krylov + added mass, (ρV I + M_A) ġ at a body station's c.m.";
        let at = match (self.gust_inertia_stations.is_empty(), &self.status) {
            (false, _) => format!(": {}", self.gust_inertia_stations.join(", ")),
            (true, Status::Stationary) => {
                ": no station takes it (the aerostat, and P only with its added-mass option)".into()
            }
            (true, _) => String::new(),
        };
        format!("  gust inertia: on ({law}; none at element stations){at}\n")
    }
}

/// The linear Monte Carlo of the maxima (section 9): the exact discrete system of the
/// modes that matter ([`reduced`]) with every filter state, at the step of [`mc_step`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MaximaRun {
    pub records: usize,
    pub seed: u64,
    /// Δt = min(0.05 s, 0.2/ω_y), ω_y = σ_ẏ/σ_y the largest over the outputs with a finite
    /// rate ([`mc_step`]) [s].
    pub dt: f64,
    pub steps: usize,
    /// Modes kept in the subsystem, and the least variance fraction it keeps of an output.
    pub modes_kept: usize,
    pub least_retained: f64,
    /// How Δt was chosen and the fraction of a maximum the sampling is expected to miss.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub step: Option<mc_step::Step>,
    /// The largest relative change of an output's maxima from 2Δt to Δt on the same records
    /// (mean gap / median), over the outputs with a finite rate: a bound of their sampling
    /// loss at Δt ([`monte_carlo::maxima`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gap_smooth: Option<SamplingGap>,
    /// The same over the outputs without a finite rate (rough paths: a measurement only; their
    /// sampled maxima converge as √Δt, [`mc_step`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gap_rough: Option<SamplingGap>,
    /// Why it did not run, when it did not.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub skipped: Option<String>,
}

/// One output's relative change of its sampled maxima from 2Δt to Δt.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SamplingGap {
    pub output: String,
    /// Mean over the records of (max at Δt − max at 2Δt), over the median max at Δt [-].
    pub relative: f64,
}

/// The linear system behind a response.
#[derive(Debug, Clone)]
pub struct System {
    pub augmented: Augmented,
    /// C, outputs × (n + m).
    pub c: nalgebra::DMatrix<f64>,
    pub solution: Covariance,
}

/// The first mode that is not damped (largest Re λ among the unstable, undecided and
/// neutral modes), if any.
fn undamped_mode(analysis: &Analysis) -> Option<Status> {
    analysis
        .modes()
        .filter(|m| m.metrics.stability != Stability::Stable)
        .max_by(|a, b| a.eigenvalue[0].total_cmp(&b.eigenvalue[0]).then(b.name.cmp(&a.name)))
        .map(|m| Status::NotStationary {
            mode: m.name.clone(),
            block: m.block,
            stability: m.metrics.stability,
            sigma: m.eigenvalue[0],
            omega: m.eigenvalue[1],
        })
}

/// The response of `case` (its `turbulence` section, or the defaults) at the analysis'
/// wind speed, with the vortex response's sensitivity ([`vortex_sensitivity`]) unless the
/// case leaves it out (a sweep's [`respond_with`] never computes it).
pub fn respond(case: &Case, model: &Model, analysis: &Analysis) -> Result<Response, ResponseError> {
    let spec = case.turbulence.clone().unwrap_or_default();
    let mut response = respond_with(case, model, analysis, &spec, Maxima::MonteCarlo)?;
    vortex_sensitivity::attach(case, model, analysis, &mut response);
    passive_ratio::attach(case, model, analysis, &spec, &mut response);
    Ok(response)
}

/// Which expected maxima a response computes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Maxima {
    /// Rice's formula where it holds, the linear Monte Carlo for the rest (section 9).
    MonteCarlo,
    /// Rice's formula only (a sweep's quick response: the covariance alone).
    RiceOnly,
}

/// [`respond`] with an explicit turbulence section and choice of maxima.
pub fn respond_with(
    case: &Case,
    model: &Model,
    analysis: &Analysis,
    spec: &TurbulenceSpec,
    maxima: Maxima,
) -> Result<Response, ResponseError> {
    let u = analysis.wind_speed;
    let stations = stations::stations(model, spec, u, &analysis.trim.state);
    let mut response = Response {
        wind_speed: u,
        status: Status::Stationary,
        spectrum: spec.spectrum,
        intensity: spec.intensity,
        coherence: spec.coherence,
        duration: spec.duration,
        gust_inertia: spec.gust_inertia,
        gust_inertia_stations: vec![],
        stations,
        covariance: None,
        maxima: None,
        outputs: vec![],
        magnitudes: vec![],
        vortex: None,
        passive: None,
        system: None,
    };
    let turbulent = response.stations.iter().any(Station::turbulent);
    if u == 0.0 {
        response.status = Status::NoTurbulence {
            reason: "frozen turbulence needs a mean wind (U = 0)".into(),
        };
        return Ok(response);
    }
    if let Some(status) = undamped_mode(analysis) {
        response.status = status;
        return Ok(response);
    }
    if model.frozen_rotation() {
        return Err(ResponseError::FrozenRotation);
    }
    let settings = &case.settings.linearize;
    let focal = focal_frame(case);
    if !turbulent {
        let (list, magnitudes) = outputs::outputs(model, focal.as_ref());
        let (mut means, mut c) =
            outputs::linearize_outputs(model, &analysis.damping, u, &list, &analysis.trim.state, settings);
        outputs::rate_rows(&list, &mut means, &mut c, &analysis.state_matrix.a, None, 0.0);
        response.vortex = vortex::vortex_response(case, model, analysis, &list, &magnitudes, &c);
        response.status = Status::NoTurbulence {
            reason: if spec.intensity == 0.0 {
                "the turbulence intensity is 0".into()
            } else {
                "no station has a mean wind".into()
            },
        };
        return Ok(response);
    }
    let frequency_only = spec.spectrum == SpectrumKind::KaimalIec || spec.coherence == Coherence::Frequency;
    // The frequency route takes only the gust columns of A_a: any rational filters give
    // the structure (Dryden's, independent stations).
    let structure = TurbulenceSpec {
        spectrum: SpectrumKind::Dryden,
        coherence: Coherence::None,
        ..spec.clone()
    };
    let aug = augmented::augment(
        model,
        &analysis.damping,
        u,
        &analysis.trim.state,
        &response.stations,
        if frequency_only { &structure } else { spec },
        settings,
    )?;
    response.gust_inertia_stations = aug.gust_inertia_stations.clone();
    let (list, magnitudes) = outputs::outputs(&aug.model, focal.as_ref());
    let (mut means, mut c) = outputs::linearize_outputs(&aug.model, &analysis.damping, u, &list, &aug.state, settings);
    let white = outputs::rate_rows(
        &list,
        &mut means,
        &mut c,
        &aug.a,
        Some(&aug.noise),
        covariance::NOISE_FEED_TOLERANCE,
    );
    response.vortex = vortex::vortex_response(case, model, analysis, &list, &magnitudes, &c);
    let harmonic_rms = |k: usize| response.vortex.as_ref().map(|v| v.outputs[k].rms);
    let (stats, summary, solution) = if frequency_only {
        let toward = model.wind.direction();
        let (stats, summary) =
            frequency_route::frequency_statistics(&aug, analysis, &response.stations, spec, &c, &toward)?;
        (stats, summary, None)
    } else {
        let solution = covariance::solve(&aug, analysis)?;
        let stats = covariance::output_statistics(&solution, &aug, &c)?;
        (stats, solution.summary(), Some(solution))
    };
    let basis = solution.as_ref().and_then(|s| s.modal.as_ref().map(|(_, b)| b));
    for (k, o) in list.iter().enumerate() {
        if white[k] {
            response.outputs.push(white_noise_output(o, means[k]));
            continue;
        }
        let (sigma, rate) = stats.sigma_and_rate(k);
        let max = maxima::expected_maximum(sigma, rate, spec.duration);
        response.outputs.push(OutputStatistics {
            name: o.name.clone(),
            unit: o.unit,
            mean: means[k],
            rms: sigma,
            rate_rms: rate,
            zero_crossing_rate: maxima::zero_crossing_rate(sigma, rate),
            expected_max: max.value(),
            expected_max_method: max.value().map(|_| "rice"),
            expected_max_note: max.note(),
            monte_carlo: None,
            total_rms: means[k].hypot(sigma),
            shares: stats.shares(k, analysis, basis),
            with_vortex_rms: harmonic_rms(k).map(|a| sigma.hypot(a)),
            passive: None,
        });
    }
    for m in magnitudes {
        let mean = m.components.iter().map(|&k| means[k].powi(2)).sum::<f64>().sqrt();
        let rms = m.components.iter().map(|&k| stats.variance(k)).sum::<f64>().sqrt();
        response.magnitudes.push(MagnitudeStatistics {
            name: m.name.clone(),
            unit: m.unit,
            components: m.components.iter().map(|&k| list[k].name.clone()).collect(),
            mean,
            rms,
            total_rms: mean.hypot(rms),
            expected_max: None,
        });
    }
    if let (Some(solution), Maxima::MonteCarlo) = (&solution, maxima) {
        run_maxima(&mut response, &aug, &c, solution, &stats, spec, &means);
    }
    response.covariance = Some(summary);
    // The frequency route has no rational system to export (its A_a's filters are Dryden's
    // placeholders).
    response.system = solution.map(|solution| System {
        augmented: aug,
        c,
        solution,
    });
    Ok(response)
}

/// The statistics of an output that reads white noise (a winch speed or power with
/// `c_ΔL B_n ≠ 0`, [`outputs::rate_rows`]): infinite rms (null in JSON), no rate nor maxima.
fn white_noise_output(o: &outputs::Output, mean: f64) -> OutputStatistics {
    OutputStatistics {
        name: o.name.clone(),
        unit: o.unit,
        mean,
        rms: f64::INFINITY,
        rate_rms: None,
        zero_crossing_rate: None,
        expected_max: None,
        expected_max_method: None,
        expected_max_note: Some(
            "infinite variance: the pay-out reads a white-noise-driven state (c_ΔL B_n ≠ 0, gust inertia at P with k_d); a derivative filter or a winch lag makes it finite".into(),
        ),
        monte_carlo: None,
        total_rms: f64::INFINITY,
        shares: vec![],
        with_vortex_rms: None,
        passive: None,
    }
}

/// Run the linear Monte Carlo of the maxima and fill in the outputs' bands (and the
/// expected maxima Rice's formula cannot give).
fn run_maxima(
    response: &mut Response,
    aug: &Augmented,
    c: &nalgebra::DMatrix<f64>,
    solution: &Covariance,
    stats: &covariance::OutputCovariance,
    spec: &TurbulenceSpec,
    means: &[f64],
) {
    let skipped = |why: String| MaximaRun {
        records: spec.maxima_records,
        seed: spec.maxima_seed,
        dt: 0.0,
        steps: 0,
        modes_kept: 0,
        least_retained: 0.0,
        step: None,
        gap_smooth: None,
        gap_rough: None,
        skipped: Some(why),
    };
    let Some((_, basis)) = &solution.modal else {
        response.maxima = Some(skipped("the modal route did not run: no modal subsystem".into()));
        return;
    };
    let reduced = match reduced::reduce(aug, solution.p(), c, basis, &stats.share_fractions()) {
        Ok(r) => r,
        Err(e) => {
            response.maxima = Some(skipped(e.to_string()));
            return;
        }
    };
    let rates: Vec<mc_step::OutputRates> = response
        .outputs
        .iter()
        .map(|o| mc_step::OutputRates {
            name: &o.name,
            rms: o.rms,
            rate_rms: o.rate_rms,
        })
        .collect();
    let step = mc_step::step(&rates);
    let dt = step.dt;
    let index = |name: &str| response.outputs.iter().position(|o| o.name == name);
    let magnitudes: Vec<monte_carlo::Magnitude> = response
        .magnitudes
        .iter()
        .map(|m| {
            let rows: Vec<usize> = m.components.iter().filter_map(|n| index(n)).collect();
            monte_carlo::Magnitude {
                mean: rows.iter().map(|&k| means[k]).collect(),
                rows,
            }
        })
        .collect();
    let problem = monte_carlo::MonteCarloProblem {
        a: &reduced.a,
        p: &reduced.p,
        c: &reduced.c,
        magnitudes: &magnitudes,
        dt,
        duration: spec.duration,
        records: spec.maxima_records,
        seed: spec.maxima_seed,
    };
    match monte_carlo::run(&problem) {
        Ok(mc) => {
            let (gap_smooth, gap_rough) = sampling_gaps(&response.outputs, &mc);
            for (o, band) in response.outputs.iter_mut().zip(&mc.outputs) {
                if !o.rms.is_finite() {
                    continue;
                }
                o.monte_carlo = Some(*band);
                if o.expected_max.is_none() && o.rms > 0.0 {
                    o.expected_max = Some(band.median);
                    o.expected_max_method = Some("monte_carlo");
                }
            }
            for (m, band) in response.magnitudes.iter_mut().zip(&mc.magnitudes) {
                m.expected_max = Some(*band);
            }
            response.maxima = Some(MaximaRun {
                records: mc.records,
                seed: spec.maxima_seed,
                dt: mc.dt,
                steps: mc.steps,
                modes_kept: reduced.kept.len(),
                least_retained: reduced.retained.iter().copied().fold(1.0, f64::min),
                step: Some(step),
                gap_smooth,
                gap_rough,
                skipped: None,
            });
        }
        Err(e) => response.maxima = Some(skipped(e.to_string())),
    }
}

/// The largest relative gap between an output's maxima at Δt and at 2Δt (mean gap over the
/// median), over the outputs with a finite rate and over the rest: (smooth, rough). Outputs
/// that do not move or read white noise are left out.
fn sampling_gaps(
    outputs: &[OutputStatistics],
    mc: &monte_carlo::MonteCarloMaxima,
) -> (Option<SamplingGap>, Option<SamplingGap>) {
    let mut smooth: Option<SamplingGap> = None;
    let mut rough: Option<SamplingGap> = None;
    for ((o, band), gap) in outputs.iter().zip(&mc.outputs).zip(&mc.coarse_gap) {
        if !(o.rms.is_finite() && o.rms > 0.0 && band.median > 0.0) {
            continue;
        }
        let relative = gap / band.median;
        let finite_rate = o.rate_rms.is_some_and(f64::is_finite);
        let slot = if finite_rate { &mut smooth } else { &mut rough };
        if slot.as_ref().is_none_or(|s| relative > s.relative) {
            *slot = Some(SamplingGap {
                output: o.name.clone(),
                relative,
            });
        }
    }
    (smooth, rough)
}
