//! The gust response at every speed of a sweep (`sweep --response`; RESPONSE.md): each
//! analysed point's [`crate::response::respond`], in parallel and collected in speed order;
//! a point without a response (no trim, or the response could not be computed) records why
//! and the sweep goes on. A point with an unstable mode records that status (no statistics).

use rayon::prelude::*;
use serde::Serialize;

use super::Sweep;
use crate::model::{Case, Model};
use crate::response::{respond_with, Maxima, Response};

/// One speed's response, or why there is none.
#[derive(Debug, Clone, Serialize)]
pub struct SweepResponse {
    pub wind_speed: f64,
    pub response: Option<Response>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
}

/// The responses of every point of `sweep`; `maxima`: whether each speed runs the linear
/// Monte Carlo of the maxima (Rice's formula only otherwise: the covariance alone).
pub fn sweep_responses(case: &Case, model: &Model, sweep: &Sweep, maxima: Maxima) -> Vec<SweepResponse> {
    let spec = case.turbulence.clone().unwrap_or_default();
    sweep
        .points
        .par_iter()
        .map(|p| match p.analysis() {
            None => SweepResponse {
                wind_speed: p.wind_speed,
                response: None,
                reason: Some("no analysis at this speed (see the sweep's report)".into()),
            },
            Some(a) => match respond_with(case, model, a, &spec, maxima) {
                Ok(mut r) => {
                    r.system = None;
                    SweepResponse {
                        wind_speed: p.wind_speed,
                        response: Some(r),
                        reason: None,
                    }
                }
                Err(e) => SweepResponse {
                    wind_speed: p.wind_speed,
                    response: None,
                    reason: Some(e.to_string()),
                },
            },
        })
        .collect()
}
