//! Gain and delay margins of the winch loop (RESPONSE.md section 8, issue 15), by
//! eigenvalues of the closed loop A_cl at one wind speed.
//!
//! - **Gain margins**: the loop at κ·(k_p, k_i, k_d) (all gains; then each gain alone, the
//!   others fixed) is the model retuned ([`crate::model::Model::with_loop`]) → controlled
//!   trim from the nominal trim's state (the integrators re-settled for the new gains:
//!   with k_i ≠ 0 the pay-outs do not depend on the gains) → analysis, whose verdict
//!   ([`crate::analysis::Analysis::stable`]: neutral and unresolved modes handled there) is
//!   the point's. Upper: κ doubled from 1 up to [`GAIN_CAP`]; lower: halved down to
//!   [`GAIN_FLOOR`]; then bisection ([`bisect`]) to a relative width of
//!   [`bisect::RELATIVE_TOLERANCE`] in κ. No change up to the cap (floor): no margin (null).
//! - **Delay margin**: the largest total latency τ_L [s] at which the loop is still stable
//!   (RESPONSE.md §8's Δτ added to the case's latency), with the case's Padé order
//!   (τ = τ_L + T_s/2): τ_L − τ_L⁰ doubled from [`DELAY_STEP`] up to [`DELAY_CAP`], then
//!   bisection. With `delay_model: none` the loop has no delay model: no delay margin (null,
//!   with the reason); set `control.delay_model=pade` for one.
//! - **Checks**: fresh analyses at m·(1 ∓ 1 %) (m the bracket's midpoint) on the stable
//!   and unstable sides must be stable and unstable ([`Check`]).
//! - **Refinement** ([`refine`]): between the two checks, the crossing mode's σ = 0 by
//!   regula falsi to 1e-10 relative: the margin where its eigenvalue is on the imaginary
//!   axis (the verdict changes a little later, where σ leaves the neutral band). The
//!   loop transfer's κ_up agrees with it to ~1e-9 on set B (RESPONSE.md §10 check 8 asks
//!   1e-6; `tests/loop_transfer.rs`).
//! - **An unstable nominal loop** has no margin: its failing modes are reported (name, ω),
//!   with the largest stable κ < 1 of all gains (κ halved from 1 to the floor, then
//!   bisected), and no delay margin.
//!
//! The crossing mode is the most unstable mode (largest σ, then name) at the bracket's
//! unstable end.
//! - **`delay_model: sampled`**: each point's verdict is the sampled-data loop's
//!   ([`crate::margins::sampled`], |z| < 1) at the point's trim (the continuous companion's), and the
//!   delay margin is searched over whole samples d ([`sampled_delay`]): d = round(τ_L/T_s),
//!   so the margin is the largest stable d·T_s, the next sample being unstable.
//! - **Frequency domain** ([`loop_transfer`]): the loop transfer L(jω) of the plant at the
//!   nominal controlled trim ([`plant`]): its eigenloci's κ crossings beside the
//!   eigenvalues' κ_up (compared within the checked interval), the exact-delay margin beside
//!   the Padé model's, and the loop-at-a-time margins. A case whose passive model does not
//!   have the controller's mechanical layout (auxiliary states) has none (a note).

pub mod bisect;
pub mod loop_text;
pub mod loop_transfer;
pub mod plant;
pub mod refine;
pub mod resolvent;
pub mod sampled;
mod sampled_delay;
pub mod series;

use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;
use serde::Serialize;

use crate::analysis::{analyze_trim, Analysis, AnalysisError};
use crate::model::control_case::Gains;
use crate::model::Model;
use crate::modes::Stability;
use crate::settings::Settings;
use crate::trim::{self, controlled::payouts, Trim};
use bisect::{search, Midpoint, Search};

/// The largest gain factor tried [-].
pub const GAIN_CAP: f64 = 1e3;
/// The smallest gain factor tried [-].
pub const GAIN_FLOOR: f64 = 1e-3;
/// The longest latency tried [s] (the case's own limit, `control.latency` ≤ 10 s).
pub const DELAY_CAP: f64 = crate::model::control_case::MAX_LATENCY;
/// The first latency increment [s].
pub const DELAY_STEP: f64 = 0.01;
/// The checks' relative offset from a margin.
pub const CHECK_OFFSET: f64 = 0.01;

#[derive(Debug, Clone, thiserror::Error)]
pub enum MarginError {
    #[error("control: required: the case has no winch controller (a network case with a `control` section, enabled)")]
    NoController,
    #[error("control: the loop at {what} cannot be built with the case's states")]
    Retune { what: String },
    #[error("the loop transfer: {0}")]
    LoopTransfer(#[from] loop_transfer::LoopTransferError),
    #[error("at {what}: {source}")]
    Analysis {
        what: String,
        #[source]
        source: AnalysisError,
    },
    #[error("at {what}: {source}")]
    Sampled {
        what: String,
        #[source]
        source: crate::margins::sampled::SampledError,
    },
}

/// A mode that fails (unstable or undetermined) at a point.
#[derive(Debug, Clone, Serialize)]
pub struct Failing {
    pub name: String,
    pub block: String,
    /// σ = Re λ [1/s].
    pub sigma: f64,
    /// ω_d = |Im λ| [rad/s]: the frequency at which the loop fails.
    pub omega_d: f64,
    pub omega_n: f64,
    pub stability: String,
}

/// One evaluated point: the parameter's value, the verdict, the failing modes (most
/// unstable first).
#[derive(Debug, Clone, Serialize)]
pub struct Point {
    pub value: f64,
    pub stable: bool,
    pub failing: Vec<Failing>,
    /// Every mode's block, σ and ω_d (for [`refine`]).
    #[serde(skip)]
    pub spectrum: Vec<refine::Spectral>,
}

impl Point {
    /// The point of the analysis `a` of `model`: its modes' verdict, or with `delay_model:
    /// sampled` the sampled-data loop's ([`Point::of_sampled`]).
    fn of(value: f64, model: &Model, a: &Analysis, settings: &Settings, what: &str) -> Result<Self, MarginError> {
        if model.control().is_some_and(|c| c.sampled) {
            let s = crate::margins::sampled::at(model, a, settings)
                .expect("a controlled model")
                .map_err(|source| MarginError::Sampled {
                    what: what.to_string(),
                    source,
                })?;
            return Ok(Self::of_sampled(value, &s));
        }
        Ok(Self::of_continuous(value, a))
    }

    /// The sampled loop's verdict; its failing modes with block `sampled`.
    fn of_sampled(value: f64, s: &crate::margins::sampled::SampledAnalysis) -> Self {
        let mut failing: Vec<Failing> = s
            .modes
            .iter()
            .filter(|m| matches!(m.stability, Stability::Unstable | Stability::Undetermined))
            .map(|m| Failing {
                name: m.name.clone(),
                block: "sampled".into(),
                sigma: m.sigma.unwrap_or(f64::NEG_INFINITY),
                omega_d: m.omega.unwrap_or(0.0),
                omega_n: m.s().map_or(0.0, |s| s.norm()),
                stability: m.stability.as_str().to_string(),
            })
            .collect();
        failing.sort_by(|a, b| b.sigma.total_cmp(&a.sigma).then_with(|| a.name.cmp(&b.name)));
        let spectrum = s
            .modes
            .iter()
            .filter_map(|m| {
                Some(refine::Spectral {
                    block: "sampled".into(),
                    sigma: m.sigma?,
                    omega_d: m.omega.unwrap_or(0.0).abs(),
                })
            })
            .collect();
        Self {
            value,
            stable: s.stable,
            failing,
            spectrum,
        }
    }

    fn of_continuous(value: f64, a: &Analysis) -> Self {
        let mut failing: Vec<Failing> = a
            .modes()
            .filter(|m| matches!(m.metrics.stability, Stability::Unstable | Stability::Undetermined))
            .map(|m| Failing {
                name: m.name.clone(),
                block: m.block.as_str().to_string(),
                sigma: m.metrics.sigma,
                omega_d: m.metrics.omega_d.abs(),
                omega_n: m.metrics.omega_n,
                stability: m.metrics.stability.as_str().to_string(),
            })
            .collect();
        failing.sort_by(|a, b| b.sigma.total_cmp(&a.sigma).then_with(|| a.name.cmp(&b.name)));
        let spectrum = a
            .modes()
            .map(|m| refine::Spectral {
                block: m.block.as_str().to_string(),
                sigma: m.metrics.sigma,
                omega_d: m.metrics.omega_d.abs(),
            })
            .collect();
        Self {
            value,
            stable: a.stable(),
            failing,
            spectrum,
        }
    }
}

/// A fresh analysis beside a margin, and whether its verdict is the expected one.
#[derive(Debug, Clone, Serialize)]
pub struct Check {
    pub value: f64,
    pub expected_stable: bool,
    pub stable: bool,
    pub passed: bool,
    pub failing: Vec<Failing>,
}

/// A stability boundary along one parameter.
#[derive(Debug, Clone, Serialize)]
pub struct Margin {
    /// The margin (κ [-] or τ_L [s]): the crossing mode's σ = 0 ([`refine`]), else the
    /// bisection's midpoint.
    pub value: f64,
    /// The verdict's bisection bracket and its midpoint.
    pub stable_side: f64,
    pub unstable_side: f64,
    pub bisection_midpoint: f64,
    /// The σ = 0 refinement between the checks (status `root` or `unrefined` with the reason).
    pub refinement: refine::Refined,
    /// The crossing mode: the most unstable one at `unstable_side`.
    pub mode: Option<Failing>,
    pub inside: Check,
    pub outside: Check,
}

/// The gain margins of one scaling (all gains, or one).
#[derive(Debug, Clone, Serialize)]
pub struct GainMargins {
    /// A stable nominal loop: the κ > 1 where it fails, null when none up to the cap.
    pub upper: Option<Margin>,
    /// A stable nominal loop: the κ < 1 where it fails, null when none down to the floor.
    pub lower: Option<Margin>,
    /// An unstable nominal loop: the largest stable κ < 1 (null when none down to the floor).
    pub stable_below: Option<Margin>,
    /// Why a margin is null.
    pub notes: Vec<String>,
}

#[derive(Debug, Clone, Serialize)]
pub struct PerGain {
    pub kp: GainMargins,
    pub ki: GainMargins,
    pub kd: GainMargins,
}

#[derive(Debug, Clone, Serialize)]
pub struct Nominal {
    pub stable: bool,
    pub failing: Vec<Failing>,
}

/// The margins report.
#[derive(Debug, Clone, Serialize)]
pub struct Margins {
    pub wind_speed: f64,
    pub kp: f64,
    pub ki: f64,
    pub kd: f64,
    /// τ_L [s].
    pub latency: f64,
    /// "none", "pade(n)" or "sampled(d = n)".
    pub delay_model: String,
    /// The bisections' relative tolerance.
    pub tolerance: f64,
    pub gain_cap: f64,
    pub gain_floor: f64,
    pub delay_cap: f64,
    pub nominal: Nominal,
    pub gain_margin: GainMargins,
    pub per_gain: PerGain,
    /// τ_L [s]; null without a stable nominal loop or a delay model, or when none up to the cap.
    pub delay_margin: Option<Margin>,
    /// Why `delay_margin` is null; beside a sampled loop's margin, how it is integer-valued.
    pub delay_margin_note: Option<String>,
    /// The frequency-domain report (null with a note when the plant cannot be built).
    pub loop_transfer: Option<loop_transfer::LoopReport>,
    pub loop_transfer_note: Option<String>,
    /// Trim + analysis evaluations made.
    pub evaluations: usize,
}

/// The closed loop at one wind speed, evaluable at other gains and latencies.
struct Loop<'a> {
    model: &'a Model,
    wind_speed: f64,
    settings: &'a Settings,
    nominal: &'a Trim,
    payouts: Vec<f64>,
    gains: Gains,
    latency: f64,
    count: AtomicUsize,
}

impl Loop<'_> {
    fn evaluate(&self, gains: Gains, latency: f64, value: f64, what: &str) -> Result<Point, MarginError> {
        let what = || format!("{what} = {}", crate::format::fmt_num(value));
        let model = self
            .model
            .with_loop(gains, latency)
            .ok_or_else(|| MarginError::Retune { what: what() })?;
        let c = model.control().expect("a retuned model has its controller");
        let mut seed = self.nominal.state.clone();
        c.settle(&self.payouts, &mut seed);
        let analysis_error = |source| MarginError::Analysis { what: what(), source };
        let t = trim::trim_from_state(&model, self.wind_speed, &self.settings.trim, &seed)
            .map_err(|e| analysis_error(AnalysisError::Trim(e)))?;
        let a = analyze_trim(&model, t, self.settings).map_err(analysis_error)?;
        self.count.fetch_add(1, Ordering::Relaxed);
        Point::of(value, &model, &a, self.settings, &what())
    }

    fn scaled(&self, scale: [bool; 3], kappa: f64, what: &str) -> Result<Point, MarginError> {
        let g = self.gains;
        let f = |on: bool| if on { kappa } else { 1.0 };
        let gains = Gains {
            kp: g.kp * f(scale[0]),
            ki: g.ki * f(scale[1]),
            kd: g.kd * f(scale[2]),
        };
        self.evaluate(gains, self.latency, kappa, what)
    }

    fn delayed(&self, latency: f64) -> Result<Point, MarginError> {
        self.evaluate(self.gains, latency, latency, "τ_L")
    }
}

/// The margin of a crossing, with its two checks and the σ = 0 refinement between them.
fn margin(
    stable: Point,
    unstable: Point,
    evaluate: impl Fn(f64) -> Result<Point, MarginError>,
) -> Result<Margin, MarginError> {
    let midpoint = 0.5 * (stable.value + unstable.value);
    let toward = |side: f64| {
        if side < midpoint {
            midpoint * (1.0 - CHECK_OFFSET)
        } else {
            midpoint * (1.0 + CHECK_OFFSET)
        }
    };
    let (inside_point, outside_point) = (evaluate(toward(stable.value))?, evaluate(toward(unstable.value))?);
    let check = |p: &Point, expected_stable: bool| Check {
        value: p.value,
        expected_stable,
        stable: p.stable,
        passed: p.stable == expected_stable,
        failing: p.failing.clone(),
    };
    let (inside, outside) = (check(&inside_point, true), check(&outside_point, false));
    let mode = unstable.failing.first().cloned();
    let refinement = match (&mode, inside.passed && outside.passed) {
        (Some(f), true) => {
            let target = refine::Spectral {
                block: f.block.clone(),
                sigma: f.sigma,
                omega_d: f.omega_d,
            };
            refine::refine(&target, &inside_point, &outside_point, &evaluate)?
        }
        (None, _) => refine::Refined::Unrefined {
            reason: "no failing mode at the unstable end".into(),
        },
        (_, false) => refine::Refined::Unrefined {
            reason: "a check failed: the bracket is not verified".into(),
        },
    };
    let value = match &refinement {
        refine::Refined::Root { value, .. } => *value,
        refine::Refined::Unrefined { .. } => midpoint,
    };
    Ok(Margin {
        value,
        stable_side: stable.value,
        unstable_side: unstable.value,
        bisection_midpoint: midpoint,
        refinement,
        mode,
        inside,
        outside,
    })
}

fn one_side(
    start: &Point,
    next: impl Fn(f64) -> f64,
    limit: f64,
    evaluate: &(impl Fn(f64) -> Result<Point, MarginError> + Sync),
) -> Result<Option<Margin>, MarginError> {
    match search(start.clone(), next, limit, Midpoint::Geometric, evaluate)? {
        Search::Crossing { stable, unstable } => Ok(Some(margin(stable, unstable, evaluate)?)),
        Search::Unchanged { .. } => Ok(None),
    }
}

fn gain_margins(l: &Loop, scale: [bool; 3], name: &str, nominal: &Point) -> Result<GainMargins, MarginError> {
    let g = l.gains;
    let touched = [g.kp, g.ki, g.kd].iter().zip(scale).any(|(k, on)| on && *k != 0.0);
    let mut out = GainMargins {
        upper: None,
        lower: None,
        stable_below: None,
        notes: vec![],
    };
    if !touched {
        out.notes
            .push(format!("{name}: the scaled gains are zero: scaling changes nothing"));
        return Ok(out);
    }
    let evaluate = |k: f64| l.scaled(scale, k, &format!("κ({name})"));
    let up = |k: f64| 2.0 * k;
    let down = |k: f64| 0.5 * k;
    if nominal.stable {
        let (upper, lower) = rayon::join(
            || one_side(nominal, up, GAIN_CAP, &evaluate),
            || one_side(nominal, down, GAIN_FLOOR, &evaluate),
        );
        out.upper = upper?;
        out.lower = lower?;
        if out.upper.is_none() {
            out.notes.push(format!(
                "{name}: no upper margin: stable up to κ = {}",
                crate::format::fmt_num(GAIN_CAP)
            ));
        }
        if out.lower.is_none() {
            out.notes.push(format!(
                "{name}: no lower margin: stable down to κ = {}",
                crate::format::fmt_num(GAIN_FLOOR)
            ));
        }
    } else {
        out.notes.push(format!(
            "{name}: a margin needs a stable nominal loop; the loop at κ = 1 is unstable"
        ));
        out.stable_below = one_side(nominal, down, GAIN_FLOOR, &evaluate)?;
        if out.stable_below.is_none() {
            out.notes.push(format!(
                "{name}: unstable for every κ down to {}",
                crate::format::fmt_num(GAIN_FLOOR)
            ));
        }
    }
    Ok(out)
}

/// The margins of the closed loop of `model` at `wind_speed` (see the module doc).
pub fn margins(model: &Model, wind_speed: f64, settings: &Settings) -> Result<Margins, MarginError> {
    let c = model.control().ok_or(MarginError::NoController)?;
    let nominal_what = || "the nominal gains".to_string();
    let a = crate::analysis::analyze(model, wind_speed, settings).map_err(|source| MarginError::Analysis {
        what: nominal_what(),
        source,
    })?;
    let nominal = Point::of(1.0, model, &a, settings, &nominal_what())?;
    let l = Loop {
        model,
        wind_speed,
        settings,
        nominal: &a.trim,
        payouts: payouts(model, &a.trim.state).expect("a controlled model"),
        gains: c.gains,
        latency: c.latency,
        count: AtomicUsize::new(1),
    };
    let scalings: [([bool; 3], &str); 4] = [
        ([true; 3], "all gains"),
        ([true, false, false], "k_p"),
        ([false, true, false], "k_i"),
        ([false, false, true], "k_d"),
    ];
    let scans = scalings
        .par_iter()
        .map(|(scale, name)| gain_margins(&l, *scale, name, &nominal))
        .collect::<Vec<_>>();
    let (delay_margin, delay_margin_note) = delay_margin(&l, &nominal)?;
    let mut scans = scans.into_iter().collect::<Result<Vec<_>, _>>()?.into_iter();
    let mut next = || scans.next().expect("four scans");
    let gain_margin = next();
    let bisection = loop_transfer::Bisection {
        kappa_upper: gain_margin.upper.as_ref().map(|m| {
            (
                m.value,
                m.inside.value.min(m.outside.value),
                m.inside.value.max(m.outside.value),
            )
        }),
        delay_margin: delay_margin.as_ref().map(|m| m.value),
    };
    let (loop_transfer, loop_transfer_note) = match plant::Plant::at(model, &a, settings) {
        Ok(p) => {
            let lt = loop_transfer::LoopTransfer::new(&p, c);
            (Some(loop_transfer::report(&lt, nominal.stable, bisection)?), None)
        }
        Err(e @ plant::PlantError::Layout { .. }) => (None, Some(e.to_string())),
        Err(e) => return Err(loop_transfer::LoopTransferError::from(e).into()),
    };
    let per_gain = PerGain {
        kp: next(),
        ki: next(),
        kd: next(),
    };
    Ok(Margins {
        wind_speed,
        kp: c.gains.kp,
        ki: c.gains.ki,
        kd: c.gains.kd,
        latency: c.latency,
        delay_model: match &c.delay {
            _ if c.sampled => format!(
                "sampled(d = {})",
                crate::margins::sampled::shift_of(c.latency, c.sample_period).unwrap_or(0)
            ),
            Some(p) => format!("pade({})", p.order),
            None => "none".into(),
        },
        tolerance: bisect::RELATIVE_TOLERANCE,
        gain_cap: GAIN_CAP,
        gain_floor: GAIN_FLOOR,
        delay_cap: DELAY_CAP,
        nominal: Nominal {
            stable: nominal.stable,
            failing: nominal.failing,
        },
        gain_margin,
        per_gain,
        delay_margin,
        delay_margin_note,
        loop_transfer,
        loop_transfer_note,
        evaluations: l.count.load(Ordering::Relaxed),
    })
}

fn delay_margin(l: &Loop, nominal: &Point) -> Result<(Option<Margin>, Option<String>), MarginError> {
    if !nominal.stable {
        return Ok((
            None,
            Some("a margin needs a stable nominal loop: the loop at the case's latency is unstable".into()),
        ));
    }
    if l.model.control().is_some_and(|c| c.delay.is_none()) {
        return Ok((
            None,
            Some(
                "delay_model none: the loop has no delay model (set control.delay_model=pade for a delay margin)"
                    .into(),
            ),
        ));
    }
    if l.model.control().is_some_and(|c| c.sampled) {
        return sampled_delay::margin(l);
    }
    let t0 = l.latency;
    if t0 >= DELAY_CAP {
        return Ok((None, Some("the case's latency is at the cap already".into())));
    }
    let start = Point {
        value: t0,
        ..nominal.clone()
    };
    let evaluate = |t: f64| l.delayed(t);
    let next = |t: f64| t0 + (2.0 * (t - t0)).max(DELAY_STEP);
    match search(start, next, DELAY_CAP, Midpoint::Arithmetic, evaluate)? {
        Search::Crossing { stable, unstable } => Ok((Some(margin(stable, unstable, evaluate)?), None)),
        Search::Unchanged { .. } => Ok((
            None,
            Some(format!(
                "no delay margin: stable up to τ_L = {} s",
                crate::format::fmt_num(DELAY_CAP)
            )),
        )),
    }
}
