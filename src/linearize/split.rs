//! Longitudinal / lateral decoupling (MODEL.md section 9).
//!
//! The blocks come from the layout's mirror map ([`StateLayout::blocks`]). For the single
//! tether, A permutes into `[[A_long, A_lc], [A_cl, A_lat]]`: longitudinal = every x and z
//! position and velocity, θ and q (4n + 2 states); lateral = every y position and
//! velocity, φ, ψ, p and r (2n + 4). At a symmetric trim the coupling blocks vanish up to
//! finite-difference noise; their largest entries are reported against A's largest.

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use crate::model::state::StateKind;
use crate::model::StateLayout;

pub use crate::model::state::BlockKind;

/// One diagonal block and the full-state indices of its states.
#[derive(Debug, Clone)]
pub struct Block {
    pub kind: BlockKind,
    pub matrix: DMatrix<f64>,
    pub states: Vec<usize>,
}

/// The coupling figure.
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

fn sub(a: &DMatrix<f64>, rows: &[usize], cols: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), cols.len(), |i, j| a[(rows[i], cols[j])])
}

fn max_abs(a: &DMatrix<f64>) -> f64 {
    crate::numeric::max_abs(a.iter().copied())
}

/// max |a[(i, j)]| over rows × cols, without building the sub-matrix.
fn max_abs_of(a: &DMatrix<f64>, rows: &[usize], cols: &[usize]) -> f64 {
    crate::numeric::max_abs(cols.iter().flat_map(|&j| rows.iter().map(move |&i| a[(i, j)])))
}

/// Split A into the blocks of the layout's symmetry ([`StateLayout::blocks`]:
/// longitudinal then lateral for a mirror-symmetric system, else one full block). With
/// `frozen_rotation` (the point-mass limit) the Euler angles and body rates are constrained
/// to their trim values, so they are left out of every block: their rows are zero and
/// would only add λ = 0 constraint modes. The coupling figure is over the off-diagonal
/// parts between the first two blocks (zero with one block).
pub fn split(layout: &StateLayout, a: &DMatrix<f64>, frozen_rotation: bool) -> (Vec<Block>, Coupling) {
    let keep = |i: &usize| !(frozen_rotation && matches!(layout.kind(*i), StateKind::Angle | StateKind::Rate));
    let blocks: Vec<Block> = layout
        .blocks()
        .into_iter()
        .map(|(kind, states)| {
            let states: Vec<usize> = states.into_iter().filter(keep).collect();
            Block {
                kind,
                matrix: sub(a, &states, &states),
                states,
            }
        })
        .collect();
    let (lc, cl) = match blocks.as_slice() {
        [first, second, ..] => (
            max_abs_of(a, &first.states, &second.states),
            max_abs_of(a, &second.states, &first.states),
        ),
        _ => (0.0, 0.0),
    };
    let matrix_max = max_abs(a);
    let coupling = Coupling {
        longitudinal_from_lateral: lc,
        lateral_from_longitudinal: cl,
        matrix_max,
        relative: lc.max(cl) / matrix_max.max(f64::MIN_POSITIVE),
    };
    (blocks, coupling)
}
