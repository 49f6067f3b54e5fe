//! Which mirror plane a trim lies on (NETWORK.md sections 3.2 and 10): a plane of the
//! topology ([`StateLayout::mirror_planes`]) that also holds the wind (U = 0, or û in the
//! plane within [`WIND_TOLERANCE`]) and the trim (its antisymmetric coordinates at
//! round-off, [`TRIM_SYMMETRY_TOLERANCE`]: a symmetric problem can have an asymmetric
//! trim). Planes are tried by increasing azimuth; the first that holds all three is used.
//! The layout's own plane y = 0 with every point self-mapped (the single tether,
//! MODEL.md section 9) is not decided here: its trim is symmetric by construction.

use serde::Serialize;

use crate::model::state::{MirrorMap, StateKind, EULER};
use crate::model::Model;

/// |m̂ · û| below which the wind blows in the plane: sin of the angle between them, far
/// above the rounding of a degree value converted to radians (~1e-16).
pub const WIND_TOLERANCE: f64 = 1e-9;

/// The trim's antisymmetric coordinates, relative to its position scale (max |r|, at least
/// 1 m) for positions and in radians for angles, below which it is symmetric. The Newton
/// trim stops at 1e-9 of the load scale; its antisymmetric part on set B is measured at
/// ≤ 5e-16 (U = 0 and 6 m/s; tests/network_mirror.rs), so 1e-9 is round-off with margin
/// while an asymmetric branch is off by metres.
pub const TRIM_SYMMETRY_TOLERANCE: f64 = 1e-9;

/// Why A is kept whole although the layout is not y = 0 symmetric.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "reason", rename_all = "snake_case")]
pub enum Whole {
    /// No vertical plane maps the topology onto itself.
    NoPlane,
    /// The topology has mirror planes but the layout has auxiliary states (their parity is
    /// defined for y = 0 only).
    AuxiliaryStates,
    /// The wind (toward azimuth `wind_azimuth` [rad]) lies in none of the topology's planes.
    WindOffPlanes { wind_azimuth: f64, planes: Vec<f64> },
    /// The trim is not symmetric about any plane that holds the wind: the smallest
    /// asymmetry found (relative, see [`TRIM_SYMMETRY_TOLERANCE`]) and its plane [rad].
    AsymmetricTrim {
        azimuth: f64,
        asymmetry: f64,
        tolerance: f64,
    },
}

/// The plane of a trim.
#[derive(Debug, Clone)]
pub enum PlaneChoice {
    /// The layout's plane y = 0 with every point its own image: long/lat.
    Layout,
    /// A mirror plane: its map, and the trim's measured asymmetry.
    Plane { map: Box<MirrorMap>, asymmetry: f64 },
    /// No plane: keep A whole, and why.
    Whole(Whole),
}

/// max |Q_aᵀ d| of the trim `state`, each coordinate relative to its scale (see
/// [`TRIM_SYMMETRY_TOLERANCE`]). `d` is the state with every rigid body's roll wrapped to
/// (−π, π] and heading measured from the nearest in-plane heading ψ₀ ≡ φ (mod π).
pub fn asymmetry(model: &Model, map: &MirrorMap, state: &[f64]) -> f64 {
    let layout = model.layout();
    let wrap = |a: f64| (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
    let mut d = state.to_vec();
    for (b, body) in model.bodies().iter().enumerate() {
        if body.is_rigid() {
            let k = layout.body(b) + EULER;
            d[k] = wrap(d[k]);
            let from = d[k + 2] - map.plane.azimuth;
            d[k + 2] = from - (from / std::f64::consts::PI).round() * std::f64::consts::PI;
        }
    }
    let position_scale = layout
        .entries()
        .iter()
        .zip(state)
        .filter(|(e, _)| e.kind == StateKind::Position)
        .map(|(_, x)| x.abs())
        .fold(1.0, f64::max);
    let q = &map.antisymmetric;
    (0..q.ncols())
        .map(|k| {
            let column = q.column(k);
            let value: f64 = column.iter().zip(&d).map(|(a, b)| a * b).sum();
            let main = column.iamax();
            let scale = match layout.kind(main) {
                StateKind::Position => position_scale,
                _ => 1.0,
            };
            value.abs() / scale
        })
        .fold(0.0, f64::max)
}

/// The plane of the trim `state` at `wind_speed` (see the module doc).
pub fn choose(model: &Model, state: &[f64], wind_speed: f64) -> PlaneChoice {
    let layout = model.layout();
    if layout.mirror_symmetric() {
        return PlaneChoice::Layout;
    }
    let planes = layout.mirror_planes();
    if planes.is_empty() {
        return PlaneChoice::Whole(Whole::NoPlane);
    }
    let u = model.wind.direction();
    let windward: Vec<_> = planes
        .iter()
        .filter(|p| wind_speed == 0.0 || p.normal().dot(&u).abs() <= WIND_TOLERANCE)
        .collect();
    if windward.is_empty() {
        return PlaneChoice::Whole(Whole::WindOffPlanes {
            wind_azimuth: u.y.atan2(u.x),
            planes: planes.iter().map(|p| p.azimuth).collect(),
        });
    }
    let mut best: Option<(f64, f64)> = None;
    for plane in windward {
        let Some(map) = layout.mirror_map(plane) else {
            return PlaneChoice::Whole(Whole::AuxiliaryStates);
        };
        let asymmetry = asymmetry(model, &map, state);
        if asymmetry <= TRIM_SYMMETRY_TOLERANCE {
            return PlaneChoice::Plane {
                map: Box::new(map),
                asymmetry,
            };
        }
        if best.is_none_or(|(a, _)| asymmetry < a) {
            best = Some((asymmetry, plane.azimuth));
        }
    }
    let (asymmetry, azimuth) = best.expect("at least one plane was tried");
    PlaneChoice::Whole(Whole::AsymmetricTrim {
        azimuth,
        asymmetry,
        tolerance: TRIM_SYMMETRY_TOLERANCE,
    })
}
