//! Block split of A by the system's mirror symmetry (MODEL.md section 9, NETWORK.md
//! section 10).
//!
//! - **Single tether** (the layout's plane y = 0, every point its own image,
//!   [`StateLayout::blocks`]): A permutes into `[[A_long, A_lc], [A_cl, A_lat]]`:
//!   longitudinal = every x and z position and velocity, θ and q (4n + 2 states); lateral =
//!   every y position and velocity, φ, ψ, p and r (2n + 4). The blocks are selections of
//!   A's entries ([`Basis::Selection`]).
//! - **A network on a mirror plane** ([`super::plane`]): `A_s = Q_sᵀAQ_s` and
//!   `A_a = Q_aᵀAQ_a` over the plane's orthonormal bases ([`crate::model::state::MirrorMap`]).
//! - Otherwise one full block, with the reason ([`super::plane::Whole`]).
//!
//! At a symmetric trim the coupling blocks vanish up to finite-difference noise; their
//! largest entries are reported against A's largest.

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use super::basis::Basis;
use super::plane::{self, PlaneChoice, Whole};
use crate::model::state::StateKind;
use crate::model::{Model, StateLayout};

pub use crate::model::state::BlockKind;

/// One diagonal block `QᵀAQ` and its coordinates Q.
#[derive(Debug, Clone)]
pub struct Block {
    pub kind: BlockKind,
    pub matrix: DMatrix<f64>,
    pub basis: Basis,
}

impl Block {
    /// The same block of another matrix over the same states (A at half steps).
    pub fn of(&self, a: &DMatrix<f64>) -> Self {
        Self {
            kind: self.kind,
            matrix: self.basis.project(a),
            basis: self.basis.clone(),
        }
    }
}

/// The symmetry a split used.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Symmetry {
    /// The layout's plane y = 0: longitudinal and lateral.
    Layout,
    /// The mirror plane at `azimuth` [rad]; the trim's asymmetry ([`plane::asymmetry`]).
    Plane { azimuth: f64, asymmetry: f64 },
    /// None: one full block, and why.
    Whole(Whole),
}

/// The coupling figure (for a network on a mirror plane: symmetric for longitudinal,
/// antisymmetric for lateral).
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct Coupling {
    /// max |∂f_long/∂X_lat| (the block A_lc).
    pub longitudinal_from_lateral: f64,
    /// max |∂f_lat/∂X_long| (the block A_cl).
    pub lateral_from_longitudinal: f64,
    /// max |A|.
    pub matrix_max: f64,
    /// The larger coupling entry divided by max |A|.
    pub relative: f64,
}

fn max_abs(a: &DMatrix<f64>) -> f64 {
    crate::numeric::max_abs(a.iter().copied())
}

/// The coupling figure of the first two blocks (zero with one block).
fn coupling(a: &DMatrix<f64>, blocks: &[Block]) -> Coupling {
    let (lc, cl) = match blocks {
        [first, second, ..] => (
            max_abs(&Basis::between(&first.basis, a, &second.basis)),
            max_abs(&Basis::between(&second.basis, a, &first.basis)),
        ),
        _ => (0.0, 0.0),
    };
    let matrix_max = max_abs(a);
    Coupling {
        longitudinal_from_lateral: lc,
        lateral_from_longitudinal: cl,
        matrix_max,
        relative: lc.max(cl) / matrix_max.max(f64::MIN_POSITIVE),
    }
}

/// Split A into the blocks of the layout's symmetry ([`StateLayout::blocks`]:
/// longitudinal then lateral for a mirror-symmetric system, else one full block). With
/// `frozen_rotation` (the point-mass limit) the Euler angles and body rates are constrained
/// to their trim values, so they are left out of every block: their rows are zero and
/// would only add λ = 0 constraint modes. The coupling figure is over the off-diagonal
/// parts between the first two blocks (zero with one block).
pub fn split(layout: &StateLayout, a: &DMatrix<f64>, frozen_rotation: bool) -> (Vec<Block>, Coupling) {
    let keep = |i: &usize| !(frozen_rotation && is_rotation(layout, *i));
    let blocks: Vec<Block> = layout
        .blocks()
        .into_iter()
        .map(|(kind, states)| {
            let basis = Basis::Selection(states.into_iter().filter(keep).collect());
            Block {
                kind,
                matrix: basis.project(a),
                basis,
            }
        })
        .collect();
    let coupling = coupling(a, &blocks);
    (blocks, coupling)
}

fn is_rotation(layout: &StateLayout, i: usize) -> bool {
    matches!(layout.kind(i), StateKind::Angle | StateKind::Rate)
}

/// Split A at the trim `state` (wind speed `wind_speed` [m/s]) by the plane it lies on
/// ([`plane::choose`]): the layout's blocks ([`split`]), or symmetric then antisymmetric
/// over the plane's bases, or one full block. With `frozen_rotation`, coordinates on Euler
/// angles or body rates are left out as in [`split`].
pub fn split_at(
    model: &Model,
    state: &[f64],
    wind_speed: f64,
    a: &DMatrix<f64>,
    frozen_rotation: bool,
) -> (Vec<Block>, Coupling, Symmetry) {
    let layout = model.layout();
    let (map, symmetry) = match plane::choose(model, state, wind_speed) {
        PlaneChoice::Layout => {
            let (blocks, coupling) = split(layout, a, frozen_rotation);
            return (blocks, coupling, Symmetry::Layout);
        }
        PlaneChoice::Whole(why) => {
            let (blocks, coupling) = split(layout, a, frozen_rotation);
            return (blocks, coupling, Symmetry::Whole(why));
        }
        PlaneChoice::Plane { map, asymmetry } => {
            let azimuth = map.plane.azimuth;
            (map, Symmetry::Plane { azimuth, asymmetry })
        }
    };
    let basis = |q: &DMatrix<f64>, names: &[String]| {
        let keep: Vec<usize> = (0..q.ncols())
            .filter(|&k| !(frozen_rotation && (0..q.nrows()).any(|i| q[(i, k)] != 0.0 && is_rotation(layout, i))))
            .collect();
        Basis::orthonormal(
            q.select_columns(&keep),
            keep.iter().map(|&k| names[k].clone()).collect(),
        )
    };
    let blocks: Vec<Block> = [
        (BlockKind::Symmetric, basis(&map.symmetric, &map.symmetric_names)),
        (
            BlockKind::Antisymmetric,
            basis(&map.antisymmetric, &map.antisymmetric_names),
        ),
    ]
    .into_iter()
    .map(|(kind, basis)| Block {
        kind,
        matrix: basis.project(a),
        basis,
    })
    .collect();
    let coupling = coupling(a, &blocks);
    (blocks, coupling, symmetry)
}
