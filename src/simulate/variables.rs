//! The variables a `simulate` run records and compares, read off the state layout's entries
//! (owner, kind, component: no index arithmetic).
//!
//! - **Single tether** (MODEL.md section 13): the aerostat's c.m. deviation x, y, z [m,
//!   inertial] and Z-Y-X Euler angles φ, θ, ψ [rad]: the thesis' six, named `x` … `psi`.
//! - **Any other topology** (the tri-tethered system of NETWORK.md): every body in body
//!   order, its c.m. x, y, z [m] and, for a rigid body, φ, θ, ψ [rad] (`payload.x`,
//!   `aerostat.phi`, the layout's names); then every line's top tension [N]
//!   (`tether1.top_tension`: the tension of its top element, at P for a ground tether, at
//!   the aerostat for the leash). The linear tension is `T* + ∇T·δX`, its gradient by
//!   central differences of the element law at the trim (the default linearize steps).
//!
//! Each variable has a *scale*: what its deviation is divided by so that all variables
//! compare for the round-off floor (positions over the system's size, angles in rad,
//! tensions over their trim tension).

use serde::Serialize;

use crate::model::loads::{loads_into, Loads};
use crate::model::state::{Owner, StateKind};
use crate::model::topology::{BodyDynamics, End};
use crate::model::{ElementDamping, Model};

/// Where a variable is read from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// State `index` of the layout: its deviation from the trim.
    State(usize),
    /// The top element's tension of line `line`: its deviation from the trim tension.
    TopTension(usize),
}

/// One recorded variable.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Variable {
    /// `x`, `phi` (single tether); `payload.x`, `aerostat.theta`, `leash.top_tension`.
    pub name: String,
    /// The plot's panel title (`φ`, `aerostat.θ`).
    pub label: String,
    pub unit: &'static str,
    #[serde(skip)]
    pub source: Source,
    /// The deviation divided by this compares across variables (see the module docs).
    #[serde(skip)]
    pub scale: f64,
}

/// The index of the body called `aerostat` (every case's model has it; a hand-built
/// topology without one: the first body).
pub fn aerostat_body(model: &Model) -> usize {
    model.bodies().iter().position(|b| b.name == "aerostat").unwrap_or(0)
}

/// The system's size [m]: the tether length of the single tether; otherwise the largest
/// distance from the aerostat's trim position to an anchor (set C's tri-tethered system:
/// ≈ √(R_w² + (R + leash)²), about 450 m).
pub fn system_size(model: &Model, trim: &[f64]) -> f64 {
    if model.is_single_tether() {
        return model.tether().length;
    }
    let a = model.layout().body(aerostat_body(model));
    let far = model
        .lines()
        .iter()
        .flat_map(|l| l.ends())
        .filter_map(|e| match e {
            End::Anchor(p) => Some(((0..3).map(|k| (trim[a + k] - p[k]).powi(2)).sum::<f64>()).sqrt()),
            End::Body { .. } => None,
        })
        .fold(0.0_f64, f64::max);
    if far > 0.0 {
        far
    } else {
        model.lines().iter().map(|l| l.tether.length).sum()
    }
}

const GREEK: [(&str, &str); 3] = [("phi", "φ"), ("theta", "θ"), ("psi", "ψ")];

fn greek(suffix: &str) -> &str {
    GREEK.iter().find(|(k, _)| *k == suffix).map_or(suffix, |(_, g)| g)
}

/// The variables of `model` (see the module docs), with the trim state `trim`.
pub fn variables(model: &Model, damping: &ElementDamping, wind_speed: f64, trim: &[f64]) -> Vec<Variable> {
    let layout = model.layout();
    let size = system_size(model, trim);
    let single = model.is_single_tether();
    let mut out = vec![];
    for (b, body) in model.bodies().iter().enumerate() {
        if single && b != aerostat_body(model) {
            continue;
        }
        let kinds: &[StateKind] = match body.dynamics {
            BodyDynamics::Rigid(_) => &[StateKind::Position, StateKind::Angle],
            BodyDynamics::Point(_) => &[StateKind::Position],
        };
        for kind in kinds {
            for (i, e) in layout.entries().iter().enumerate() {
                if e.owner != Owner::Body(b) || e.kind != *kind {
                    continue;
                }
                let suffix = e.name.rsplit('.').next().unwrap_or(&e.name).to_string();
                let angle = *kind == StateKind::Angle;
                let (name, label) = if single {
                    (suffix.clone(), greek(&suffix).to_string())
                } else {
                    (e.name.clone(), format!("{}.{}", body.name, greek(&suffix)))
                };
                out.push(Variable {
                    name,
                    label,
                    unit: if angle { "rad" } else { "m" },
                    source: Source::State(i),
                    scale: if angle { 1.0 } else { size },
                });
            }
        }
    }
    if !single {
        let tensions = top_tensions(model, damping, wind_speed, trim, &mut Loads::default());
        let largest = tensions.iter().fold(0.0_f64, |m, t| m.max(*t));
        for (l, line) in model.lines().iter().enumerate() {
            let name = format!("{}.top_tension", line.name);
            out.push(Variable {
                label: name.clone(),
                name,
                unit: "N",
                source: Source::TopTension(l),
                scale: if tensions[l] > 0.0 {
                    tensions[l]
                } else {
                    largest.max(1.0)
                },
            });
        }
    }
    out
}

/// Every line's top-element tension at state `x` [N], in line order.
pub fn top_tensions(
    model: &Model,
    damping: &ElementDamping,
    wind_speed: f64,
    x: &[f64],
    buffer: &mut Loads,
) -> Vec<f64> {
    loads_into(model, damping, wind_speed, x, buffer);
    tensions_of(buffer)
}

/// Every line's top-element tension of computed loads [N].
pub fn tensions_of(loads: &Loads) -> Vec<f64> {
    loads
        .lines
        .iter()
        .map(|l| l.elements.last().map_or(0.0, |e| e.tension))
        .collect()
}

/// ∂T_top/∂X per line (rows) at the trim, by central differences with the default
/// linearize steps; empty when no variable is a tension.
pub fn tension_gradients(
    model: &Model,
    damping: &ElementDamping,
    wind_speed: f64,
    trim: &[f64],
    variables: &[Variable],
) -> Vec<Vec<f64>> {
    if !variables.iter().any(|v| matches!(v.source, Source::TopTension(_))) {
        return vec![];
    }
    let layout = model.layout();
    let h = crate::linearize::fd::steps(layout, &crate::settings::Settings::default().linearize, 1.0);
    let lines = model.lines().len();
    let mut grad = vec![vec![0.0; layout.len()]; lines];
    let mut x = trim.to_vec();
    let mut buffer = Loads::default();
    for i in 0..layout.len() {
        x[i] = trim[i] + h[i];
        let plus = top_tensions(model, damping, wind_speed, &x, &mut buffer);
        x[i] = trim[i] - h[i];
        let minus = top_tensions(model, damping, wind_speed, &x, &mut buffer);
        x[i] = trim[i];
        for l in 0..lines {
            grad[l][i] = (plus[l] - minus[l]) / (2.0 * h[i]);
        }
    }
    grad
}
