//! The gust response of a scan's design points (`scan --response`, issue 15): at every
//! wind speed of a design's sweep, the response of the library's sweep entry point
//! ([`sweep_responses`]: the case's `turbulence` section, expected maxima by Rice's formula
//! only) reduced to what a gain scan maps:
//! - the payload's focal-plane error rms [m] (NETWORK.md 12.1): `payload.out_of_plane`
//!   (defocus), the two in-plane components `payload.in_plane.azimuthal` and
//!   `.zenithal`, their root-sum-square `payload.in_plane` and the 3-D `payload.offset`;
//! - the winch power rms [W] (`tether<j>.winch_power`, T̄_j L̇_j, RESPONSE.md 6.2) per winch,
//!   and the **sum of the winches' rms** (an upper bound on the rms of the total power,
//!   reached when the winches' powers are fully correlated; the rms of the total needs
//!   their cross-covariances, which the sweep's response does not keep). A winch power of
//!   infinite rms (the winch speed reads white noise: k_d with gust inertia at P) is null,
//!   and so is the sum.
//!
//! Only a stationary response has numbers: a point with an unstable (or neutral) mode has
//! no stationary response and is recorded as such (`status` `not_stationary`, with the
//! mode in `reason`), never as a number; so are U = 0 (`no_turbulence`) and a speed
//! without an analysis (`failed`). `stable` is the analysis' verdict
//! ([`crate::analysis::Analysis::stable`]), null without an analysis.

use serde::Serialize;

use crate::model::{Case, Model};
use crate::response::{Maxima, Response, Status};
use crate::sweep::responses::sweep_responses;
use crate::sweep::Sweep;

/// The payload's focal-plane error rms [m] (null: the output is missing).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PayloadRms {
    pub out_of_plane: Option<f64>,
    pub in_plane_azimuthal: Option<f64>,
    pub in_plane_zenithal: Option<f64>,
    /// sqrt(σ_az² + σ_ze²).
    pub in_plane: Option<f64>,
    /// sqrt(trace Σ_e): the 3-D error.
    pub offset: Option<f64>,
}

/// One winch's power rms [W] (null when infinite).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WinchRms {
    /// `tether<j>`.
    pub tether: String,
    pub rms: Option<f64>,
}

/// The winch power rms [W].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WinchPowerRms {
    pub winches: Vec<WinchRms>,
    /// Σ_j rms(P_j) (null when one is infinite).
    pub sum_of_rms: Option<f64>,
}

/// What a design point's response is at one speed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ResponseStatus {
    Stationary,
    /// A mode is not damped: no stationary response.
    NotStationary,
    /// U = 0, or no station has turbulence.
    NoTurbulence,
    /// No analysis, or the response could not be computed.
    Failed,
}

impl ResponseStatus {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Stationary => "stationary",
            Self::NotStationary => "not_stationary",
            Self::NoTurbulence => "no_turbulence",
            Self::Failed => "failed",
        }
    }
}

/// A design point's response at one speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointResponse {
    pub wind_speed: f64,
    /// The analysis' verdict (null without an analysis).
    pub stable: Option<bool>,
    pub status: ResponseStatus,
    /// Why there are no statistics (null when stationary).
    pub reason: Option<String>,
    /// Null without statistics, or without a payload.
    pub payload: Option<PayloadRms>,
    /// Null without statistics, or without a winch controller's outputs.
    pub winch_power: Option<WinchPowerRms>,
}

fn output_rms(r: &Response, name: &str) -> Option<f64> {
    r.outputs
        .iter()
        .find(|o| o.name == name)
        .map(|o| o.rms)
        .filter(|v| v.is_finite())
}

fn magnitude_rms(r: &Response, name: &str) -> Option<f64> {
    r.magnitudes
        .iter()
        .find(|m| m.name == name)
        .map(|m| m.rms)
        .filter(|v| v.is_finite())
}

fn payload(r: &Response) -> Option<PayloadRms> {
    r.outputs
        .iter()
        .any(|o| o.name.starts_with("payload."))
        .then(|| PayloadRms {
            out_of_plane: output_rms(r, "payload.out_of_plane"),
            in_plane_azimuthal: output_rms(r, "payload.in_plane.azimuthal"),
            in_plane_zenithal: output_rms(r, "payload.in_plane.zenithal"),
            in_plane: magnitude_rms(r, "payload.in_plane"),
            offset: magnitude_rms(r, "payload.offset"),
        })
}

fn winch_power(r: &Response) -> Option<WinchPowerRms> {
    let winches: Vec<WinchRms> = r
        .outputs
        .iter()
        .filter_map(|o| {
            o.name.strip_suffix(".winch_power").map(|tether| WinchRms {
                tether: tether.to_string(),
                rms: Some(o.rms).filter(|v| v.is_finite()),
            })
        })
        .collect();
    if winches.is_empty() {
        return None;
    }
    let sum_of_rms = winches.iter().map(|w| w.rms).sum::<Option<f64>>();
    Some(WinchPowerRms { winches, sum_of_rms })
}

/// The responses at every speed of a design's sweep, in speed order (see the module doc).
pub fn point_responses(case: &Case, model: &Model, sweep: &Sweep) -> Vec<PointResponse> {
    sweep_responses(case, model, sweep, Maxima::RiceOnly)
        .into_iter()
        .zip(&sweep.points)
        .map(|(s, p)| {
            let stable = p.analysis().map(|a| a.stable());
            let blank = |status, reason| PointResponse {
                wind_speed: s.wind_speed,
                stable,
                status,
                reason: Some(reason),
                payload: None,
                winch_power: None,
            };
            match &s.response {
                None => blank(
                    ResponseStatus::Failed,
                    p.failure().or_else(|| s.reason.clone()).unwrap_or_default(),
                ),
                Some(r) => match &r.status {
                    Status::Stationary => PointResponse {
                        wind_speed: s.wind_speed,
                        stable,
                        status: ResponseStatus::Stationary,
                        reason: None,
                        payload: payload(r),
                        winch_power: winch_power(r),
                    },
                    Status::NotStationary { .. } => blank(
                        ResponseStatus::NotStationary,
                        r.status.message(s.wind_speed).unwrap_or_default(),
                    ),
                    Status::NoTurbulence { .. } => blank(
                        ResponseStatus::NoTurbulence,
                        r.status.message(s.wind_speed).unwrap_or_default(),
                    ),
                },
            }
        })
        .collect()
}

/// A design's worst (largest) `value` over the speeds above zero: None when a speed above
/// zero has no stationary response (or `value` is missing there), or there is none.
pub fn worst_over_speeds(responses: &[PointResponse], value: impl Fn(&PointResponse) -> Option<f64>) -> Option<f64> {
    let above: Vec<&PointResponse> = responses.iter().filter(|r| r.wind_speed > 0.0).collect();
    if above.is_empty() {
        return None;
    }
    above
        .iter()
        .map(|r| (r.status == ResponseStatus::Stationary).then(|| value(r)).flatten())
        .collect::<Option<Vec<f64>>>()?
        .into_iter()
        .max_by(f64::total_cmp)
}

/// Whether the design is stable at every speed above zero: Some(false) when unstable at
/// one, None when a speed has no analysis (and none is unstable).
pub fn stable_over_speeds(responses: &[PointResponse]) -> Option<bool> {
    let above = responses.iter().filter(|r| r.wind_speed > 0.0);
    let mut all = Some(true);
    for r in above {
        match r.stable {
            Some(false) => return Some(false),
            None => all = None,
            Some(true) => {}
        }
    }
    all
}
