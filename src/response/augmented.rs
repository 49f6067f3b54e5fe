//! The augmented linear system of RESPONSE.md section 1: the mechanics with every gust
//! station's shaping filter appended as layout entries.
//!
//! ```text
//! ż = A_a z + B_n n,     z = [x; ξ],     A_a = [[A, B_g C_f], [0, F]],     E[n nᵀ] = I δ
//! ```
//!
//! - Each station's filter is one auxiliary group `gust.<station>` of the layout: its u, v
//!   and w filters in that order (states `u1 …`, `v1 …`, `w1 …`), each in observable
//!   canonical form whose first state is the gust velocity itself
//!   ([`crate::model::turbulence::filter`]); F is block diagonal over these blocks.
//! - **A_a** is the state matrix of the augmented model at the trim (filters at rest), by
//!   the same coloured central differences as A ([`crate::linearize::fd`]). Its mechanical
//!   block is A (the gust states are zero at the trim and add exactly nothing); its columns
//!   at the gust velocities are `B_g = ∂f/∂g` with velocity-sized steps (section 2).
//! - **B_n**: the filters' noise gains. Coherence `none`: one noise per station and
//!   component (3 per station); `full`: one noise vector (u, v, w) drives every station's
//!   own filters (section 4).
//! - A station without turbulence (V = 0) gets no filter.
//! - **Gust inertia** (`turbulence.gust_inertia`, section 2; off by default): the
//!   Froude–Krylov force and the added mass, `F = (ρV I + M_A) ġ` at the c.m. of each body
//!   station, enter through B_ġ, the column of a unit gust acceleration along û, v̂, ŵ
//!   ([`crate::model::rhs::gust_acceleration_input`]; the aerostat, and P only with its
//!   added-mass option: element stations get none). ġ of a component is its filter's first
//!   row, `ġ = F_0 ξ_block + b_0 n`, so `A_a[:, block] += B_ġ,c F_0` and
//!   `B_n[:, noise] += B_ġ,c b_0`: the mechanical block A is untouched, and the noise now
//!   reaches the body's velocity rows directly (its acceleration has no finite variance).
//!   Off, A_a and B_n are bit for bit those without the option.
//! - The gust input of the transfer functions (section 4) is `B_g + jω B_ġ`, kept apart as
//!   [`Augmented::gust_input`] and [`Augmented::gust_acceleration_input`] (with gust
//!   inertia, A_a's columns at the gust velocities are no longer B_g alone).

use std::ops::Range;

use nalgebra::DMatrix;

use super::error::ResponseError;
use super::stations::Station;
use crate::linearize::fd;
use crate::model::auxiliary::{AuxiliaryState, LinearAuxiliary};
use crate::model::gust::StationPoint;
use crate::model::rhs::gust_acceleration_input;
use crate::model::state::Parity;
use crate::model::turbulence::filter::{shaping_filter, ShapingFilter};
use crate::model::turbulence::spectrum::Component;
use crate::model::turbulence_case::{Coherence, TurbulenceSpec};
use crate::model::{ElementDamping, Model};
use crate::settings::LinearizeSettings;

/// The augmented system at one trim.
#[derive(Debug, Clone)]
pub struct Augmented {
    /// The model with its gust filters.
    pub model: Model,
    /// The augmented trim state (filters at rest).
    pub state: Vec<f64>,
    /// A_a.
    pub a: DMatrix<f64>,
    /// B_n, (n + m) × k.
    pub noise: DMatrix<f64>,
    /// Mechanical states n (the first n of z).
    pub mechanical: usize,
    /// The filter blocks of F (ranges of z), one per station and component.
    pub filter_blocks: Vec<Range<usize>>,
    /// The name of each noise input (`aerostat.u` for coherence `none`, `u` for `full`).
    pub noise_names: Vec<String>,
    /// Layout index of each station's u, v, w gust velocity state (stations with
    /// turbulence only, in station order).
    pub gust_states: Vec<(String, [usize; 3])>,
    /// B_g = ∂f/∂g, n × 3s: the mechanical rows of A_a's columns at the gust velocities
    /// before the gust inertia (columns in the order of `gust_states`, u, v, w each).
    pub gust_input: DMatrix<f64>,
    /// B_ġ, n × 3s: the state derivative of a unit gust acceleration per station and
    /// component (zero without gust inertia, and at stations without a fluid volume).
    pub gust_acceleration_input: DMatrix<f64>,
    /// The stations whose bodies take the gust inertia (empty when it is off).
    pub gust_inertia_stations: Vec<String>,
}

/// B_ġ's columns of one station (u, v, w): None when the station is not a body or its body
/// has no fluid volume (a point without displaced or added mass).
fn station_inertia(model: &Model, station: &Station, state: &[f64]) -> Option<[Vec<f64>; 3]> {
    let StationPoint::Body(body) = station.point else {
        return None;
    };
    let columns = station
        .axes
        .map(|axis| gust_acceleration_input(model, body, state, &axis).expect("a station's body exists"));
    columns.iter().any(|c| c.iter().any(|v| *v != 0.0)).then_some(columns)
}

/// The mirror parity of a gust component under the plane y = 0 of the single tether's
/// layout (û = −x̂ and ŵ = ẑ are in the plane, v̂ = −ŷ is normal to it).
fn parity(component: Component) -> Parity {
    match component {
        Component::V => Parity::Odd,
        Component::U | Component::W => Parity::Even,
    }
}

/// One station's filters as an auxiliary group: blocks u, v, w in order.
fn station_group(station: &Station, filters: &[ShapingFilter; 3], velocity_step: f64) -> LinearAuxiliary {
    let m: usize = filters.iter().map(|f| f.dynamics.nrows()).sum();
    let mut dynamics = DMatrix::zeros(m, m);
    let mut states = vec![];
    let mut at = 0;
    for (c, f) in filters.iter().enumerate() {
        let k = f.dynamics.nrows();
        dynamics.view_mut((at, at), (k, k)).copy_from(&f.dynamics);
        let scales = f.state_scales();
        for (i, suffix) in f.state_suffixes.iter().enumerate() {
            // The gust velocity (state 0) takes the velocity step of the mechanics; the
            // filter's inner states enter nothing but their own linear rows, where any
            // step is exact: one proportional to their size.
            let step = if i == 0 {
                velocity_step
            } else {
                (velocity_step * scales[i] / scales[0].max(f64::MIN_POSITIVE)).max(f64::MIN_POSITIVE)
            };
            states.push(AuxiliaryState {
                suffix: suffix.clone(),
                unit: if i == 0 { "m/s".into() } else { format!("m/s^{}", i + 1) },
                step: if step.is_finite() && step > 0.0 {
                    step
                } else {
                    velocity_step
                },
                parity: parity(Component::ALL[c]),
            });
        }
        at += k;
    }
    LinearAuxiliary {
        name: format!("gust.{}", station.name),
        states,
        dynamics,
        inputs: vec![],
    }
}

/// Build the augmented system of `model` at the trim `trim` (reference speed `u`).
pub fn augment(
    model: &Model,
    damping: &ElementDamping,
    u: f64,
    trim: &[f64],
    stations: &[Station],
    turbulence: &TurbulenceSpec,
    settings: &LinearizeSettings,
) -> Result<Augmented, ResponseError> {
    let (spectrum, coherence) = (turbulence.spectrum, turbulence.coherence);
    let n = model.layout().len();
    let mut augmented = model.clone();
    let mut filters_of = vec![];
    let turbulent: Vec<&Station> = stations.iter().filter(|s| s.turbulent()).collect();
    for station in turbulent.iter().copied() {
        let filters = Component::ALL
            .map(|c| shaping_filter(spectrum, c, station.sigma[c.index()], station.time_constant[c.index()]));
        let filters = [filters[0].clone()?, filters[1].clone()?, filters[2].clone()?];
        let group = station_group(station, &filters, settings.step_velocity);
        augmented = augmented
            .with_gust_station(&station.name, station.point, station.axes, group)
            .map_err(|source| ResponseError::Station {
                station: station.name.clone(),
                source,
            })?;
        filters_of.push((station.name.clone(), filters));
    }
    let total = augmented.layout().len();
    let mut state = trim.to_vec();
    state.resize(total, 0.0);
    let steps = fd::steps(augmented.layout(), settings, 1.0);
    let a = fd::jacobian_coloured(&augmented, damping, u, &state, &steps);
    if let Some(k) = a.iter().position(|v| !v.is_finite()) {
        let names = augmented.layout().names();
        let (i, j) = (k % total, k / total);
        return Err(ResponseError::NonFinite {
            what: format!("A_a[{}, {}]", names[i], names[j]),
            value: a[(i, j)],
        });
    }
    let inputs = match coherence {
        Coherence::Full => 3,
        Coherence::None | Coherence::Frequency => 3 * filters_of.len(),
    };
    let mut noise = DMatrix::zeros(total, inputs);
    let mut filter_blocks = vec![];
    let mut noise_names = vec![];
    if coherence == Coherence::Full {
        noise_names.extend(Component::ALL.iter().map(|c| c.as_str().to_string()));
    }
    let mut gust_states = vec![];
    let mut at = n;
    for (s, (name, filters)) in filters_of.iter().enumerate() {
        let layout = augmented.layout();
        let index = |suffix: &str| layout.index_of(&format!("gust.{name}.{suffix}"));
        gust_states.push((
            name.clone(),
            [index("u1"), index("v1"), index("w1")].map(|i| i.expect("a station's filter has u1, v1, w1")),
        ));
        for (c, f) in filters.iter().enumerate() {
            let k = f.dynamics.nrows();
            let column = match coherence {
                Coherence::Full => c,
                Coherence::None | Coherence::Frequency => {
                    noise_names.push(format!("{name}.{}", Component::ALL[c].as_str()));
                    3 * s + c
                }
            };
            for i in 0..k {
                noise[(at + i, column)] = f.noise_gain[i];
            }
            filter_blocks.push(at..at + k);
            at += k;
        }
    }
    let gust_columns: Vec<usize> = gust_states.iter().flat_map(|(_, s)| s.iter().copied()).collect();
    let gust_input = DMatrix::from_fn(n, gust_columns.len(), |i, j| a[(i, gust_columns[j])]);
    let mut a = a;
    let mut gust_acceleration = DMatrix::zeros(n, gust_columns.len());
    let mut gust_inertia_stations = vec![];
    if turbulence.gust_inertia {
        for (s, station) in turbulent.iter().enumerate() {
            let Some(columns) = station_inertia(&augmented, station, &state) else {
                continue;
            };
            gust_inertia_stations.push(station.name.clone());
            for (c, column) in columns.iter().enumerate() {
                let block = filter_blocks[3 * s + c].clone();
                let f = &filters_of[s].1[c];
                let noise_column = match coherence {
                    Coherence::Full => c,
                    Coherence::None | Coherence::Frequency => 3 * s + c,
                };
                for (i, &v) in column.iter().enumerate().take(n).filter(|(_, v)| **v != 0.0) {
                    gust_acceleration[(i, 3 * s + c)] = v;
                    for (j, z) in block.clone().enumerate() {
                        a[(i, z)] += v * f.dynamics[(0, j)];
                    }
                    noise[(i, noise_column)] += v * f.noise_gain[0];
                }
            }
        }
    }
    Ok(Augmented {
        model: augmented,
        state,
        a,
        noise,
        mechanical: n,
        filter_blocks,
        noise_names,
        gust_states,
        gust_input,
        gust_acceleration_input: gust_acceleration,
        gust_inertia_stations,
    })
}
