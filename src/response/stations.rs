//! The gust stations of a case at a trim, with their turbulence (RESPONSE.md sections 2–3).
//!
//! - **Which**: the `turbulence.stations` of the case: the aerostat (its c.m.), the payload
//!   P of a network, and with `elements` every line element's midpoint (`tether.e3`,
//!   `tether2.e1`, `leash.e4`).
//! - **Height** h: the station's trim height (the c.m. for a body, the midpoint of the
//!   element's trim chord); mean speed `V = U(h)` of the case's profile.
//! - **Statistics**: σ = (σ_u, σ_v, σ_w) and L = (L_u, L_v, L_w) by the spectrum's standard
//!   at h (MIL-F-8785C for Dryden and von Kármán, IEC 61400-1 for Kaimal), or the case's
//!   explicit lengths; frozen turbulence `τ = L/V` [s]. A station with V = 0 has no
//!   turbulence (σ = 0: frozen turbulence needs a mean wind).
//! - **Axes**: (û, v̂, ŵ) of the mean wind ([`crate::model::gust::wind_axes`]).

use nalgebra::Vector3;
use serde::Serialize;

use crate::model::gust::{wind_axes, StationPoint};
use crate::model::loads::Pose;
use crate::model::topology::{BodyDynamics, End};
use crate::model::turbulence::scales;
use crate::model::turbulence::spectrum::SpectrumKind;
use crate::model::turbulence_case::{ScaleLengths, StationKind, TurbulenceSpec};
use crate::model::Model;

/// One station's turbulence.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Station {
    pub name: String,
    #[serde(skip)]
    pub point: StationPoint,
    /// Trim position, inertial [m] (its z is the height h).
    pub position: [f64; 3],
    /// Trim height h [m].
    pub height: f64,
    /// Mean wind V = U(h) [m/s].
    pub mean_speed: f64,
    /// σ_u, σ_v, σ_w [m/s].
    pub sigma: [f64; 3],
    /// L_u, L_v, L_w [m].
    pub scale_length: [f64; 3],
    /// τ = L/V per component [s]; 0 without turbulence.
    pub time_constant: [f64; 3],
    #[serde(skip)]
    pub axes: [Vector3<f64>; 3],
}

impl Station {
    /// Has the station any turbulence (V > 0 and σ > 0)?
    pub fn turbulent(&self) -> bool {
        self.mean_speed > 0.0 && self.sigma.iter().any(|s| *s > 0.0)
    }
}

/// The body called `name`.
fn body_named(model: &Model, name: &str) -> Option<usize> {
    model.bodies().iter().position(|b| b.name == name)
}

/// The trim position of a body's c.m. [m].
fn body_position(model: &Model, body: usize, trim: &[f64]) -> Vector3<f64> {
    let k = model.layout().body(body);
    match model.bodies()[body].dynamics {
        BodyDynamics::Rigid(_) => Pose::of_rigid(k, trim).position,
        BodyDynamics::Point(_) => Pose::of_point(k, trim).position,
    }
}

/// The trim position of node `i` (0 … n) of line `line` [m].
fn node_position(model: &Model, line: usize, i: usize, trim: &[f64]) -> Vector3<f64> {
    let l = &model.lines()[line];
    let n = l.elements();
    let end_position = |end: &End| match end {
        End::Anchor(r) => *r,
        End::Body { body, point } => {
            let k = model.layout().body(*body);
            match model.bodies()[*body].dynamics {
                BodyDynamics::Rigid(_) => Pose::of_rigid(k, trim).point(point).0,
                BodyDynamics::Point(_) => Pose::of_point(k, trim).position,
            }
        }
    };
    match i {
        0 => end_position(&l.bottom),
        i if i == n => end_position(&l.top),
        i => {
            let k = model.layout().line_node(line, i);
            Vector3::new(trim[k], trim[k + 1], trim[k + 2])
        }
    }
}

/// σ and L of one station at height `h` with mean speed `v`.
fn statistics(spec: &TurbulenceSpec, h: f64, v: f64) -> ([f64; 3], [f64; 3]) {
    let (sigma, rule_lengths) = match spec.spectrum {
        SpectrumKind::KaimalIec => (scales::iec_sigmas(spec.intensity, v), scales::iec_scale_lengths(h)),
        SpectrumKind::Dryden | SpectrumKind::VonKarman => {
            (scales::mil_sigmas(spec.intensity, v, h), scales::mil_scale_lengths(h))
        }
    };
    let lengths = match &spec.scale_lengths {
        ScaleLengths::Rule(_) => rule_lengths,
        ScaleLengths::Given(l) => *l,
    };
    (sigma, lengths)
}

/// The stations of `spec` on `model` at the trim state `trim` and reference speed `u`.
pub fn stations(model: &Model, spec: &TurbulenceSpec, u: f64, trim: &[f64]) -> Vec<Station> {
    let network = body_named(model, "payload").is_some();
    let axes = wind_axes(&model.wind.direction());
    let mut points: Vec<(String, StationPoint, Vector3<f64>)> = vec![];
    for kind in spec.stations(network) {
        match kind {
            StationKind::Aerostat | StationKind::Payload => {
                let b = body_named(model, kind.as_str()).unwrap_or(0);
                points.push((
                    kind.as_str().to_string(),
                    StationPoint::Body(b),
                    body_position(model, b, trim),
                ));
            }
            StationKind::Elements => {
                for (l, line) in model.lines().iter().enumerate() {
                    for e in 1..=line.elements() {
                        let mid = 0.5 * (node_position(model, l, e - 1, trim) + node_position(model, l, e, trim));
                        points.push((
                            format!("{}.e{e}", line.name),
                            StationPoint::Element { line: l, element: e },
                            mid,
                        ));
                    }
                }
            }
        }
    }
    points
        .into_iter()
        .map(|(name, point, position)| {
            let height = position.z;
            let mean_speed = model.wind.speed(u, height).max(0.0);
            let (sigma, scale_length) = if mean_speed > 0.0 {
                statistics(spec, height, mean_speed)
            } else {
                ([0.0; 3], statistics(spec, height, 1.0).1)
            };
            let time_constant = if mean_speed > 0.0 {
                scale_length.map(|l| l / mean_speed)
            } else {
                [0.0; 3]
            };
            Station {
                name,
                point,
                position: position.into(),
                height,
                mean_speed,
                sigma,
                scale_length,
                time_constant,
                axes,
            }
        })
        .collect()
}
