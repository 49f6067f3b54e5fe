//! The static compliance of a point-mass body (the payload P): `C = ∂p*/∂F` (NETWORK.md
//! section 12.3; check 6 of section 13), for a static force F on the body with every line's
//! unstretched length fixed.
//!
//! **Law**: linearised about the trim with zero velocities, the accelerations are
//! `v̇ = A_vq δq + B_v F` with q every position and angle state, v every velocity and rate
//! state, `A_vq` the rows of the state matrix of v's derivatives against the columns of q,
//! and `B_v = e_k / m` in the body's velocity rows (m its inertial mass, lumped plus added,
//! [`PointMass::inertial_mass`]). The new equilibrium solves `A_vq δq = −B_v F`; C's column
//! k is the body's position rows of δq for the unit force e_k. Damping acts on velocities
//! only, so it does not enter. Rows and columns come from the layout's kinds and owners.
//!
//! **Singular A_vq** (a rigid body's neutral yaw at zero wind): the minimum-norm solution
//! (SVD of the row-equilibrated `A_vq`, singular values below [`RANK_TOLERANCE`] × σ_max
//! dropped), refused when a dropped
//! direction moves the body (more than [`NULL_MOTION_LIMIT`] of its unit norm) or when the
//! solution leaves a residual (above [`BALANCE_LIMIT`]: the force drives a neutral direction).
//!
//! **Frame and units**: inertial axes (x, y, z of the state); C in m/N, `K = C⁻¹` in N/m.
//! At zero wind the loads are conservative and C is symmetric; in wind drag is not, and
//! the report gives the symmetric part's principal axes, C's singular values and the
//! relative asymmetry `‖C − Cᵀ‖_F / ‖C‖_F`.

use nalgebra::{DMatrix, Matrix3, SymmetricEigen, Vector3};

use crate::linearize::{self, LinearizeError};
use crate::model::state::{Owner, StateKind};
use crate::model::topology::{BodyDynamics, PointMass};
use crate::model::{ElementDamping, Model};
use crate::settings::LinearizeSettings;
use crate::trim::Trim;

/// Singular values of the row-equilibrated `A_vq` below this fraction of the largest are its
/// null space. The physical spread (the softest static direction over the stiffest element)
/// is many decades above it (set B's sphere network: 2.1e-5 with sag, 3.3e-5 weightless,
/// tests/network_compliance.rs); a neutral direction's finite-difference column is round-off.
pub const RANK_TOLERANCE: f64 = 1e-12;

/// The largest component in the body's position rows a dropped (unit) null vector may have.
pub const NULL_MOTION_LIMIT: f64 = 1e-6;

/// The largest relative residual `‖A_vq δq + B F‖/‖B F‖` (row-equilibrated) of an
/// equilibrium: the least-squares solution's round-off is ≲ 1e-12.
pub const BALANCE_LIMIT: f64 = 1e-8;

/// C and what is derived from it.
#[derive(Debug, Clone)]
pub struct Compliance {
    /// The body's index.
    pub body: usize,
    /// `C = ∂p*/∂F` in inertial axes [m/N].
    pub inertial: Matrix3<f64>,
    /// `K = C⁻¹` [N/m].
    pub stiffness: Matrix3<f64>,
    /// The eigenvalues of C's symmetric part, ascending [m/N].
    pub principal_values: [f64; 3],
    /// The unit eigenvector of each principal value (columns, same order).
    pub principal_axes: Matrix3<f64>,
    /// C's singular values, descending [m/N].
    pub singular_values: [f64; 3],
    /// `‖C − Cᵀ‖_F / ‖C‖_F` [-].
    pub asymmetry: f64,
    /// How many directions of `A_vq` were dropped as its null space.
    pub null_directions: usize,
    /// The smallest singular value of the row-equilibrated `A_vq` over the largest [-]: its
    /// conditioning, and the margin of the physical directions above [`RANK_TOLERANCE`].
    pub smallest_singular_value: f64,
    /// The largest component of a dropped unit null vector in the body's position rows
    /// (0 when none was dropped).
    pub null_motion: f64,
}

impl Compliance {
    /// C in another orthonormal basis whose columns are `basis`'s (e.g. the focal basis
    /// e_in, e_out, ẑ'): `Rᵀ C R` [m/N].
    pub fn in_basis(&self, basis: &Matrix3<f64>) -> Matrix3<f64> {
        basis.transpose() * self.inertial * basis
    }
}

#[derive(Debug, Clone, thiserror::Error)]
pub enum ComplianceError {
    #[error("body {body}: the model has {bodies} bodies")]
    NoBody { body: usize, bodies: usize },
    #[error("body `{name}` is rigid: the compliance is defined for a point mass")]
    NotAPointMass { name: String },
    #[error("state `{state}` is auxiliary (a controller): the static solve covers mechanics only")]
    Auxiliary { state: String },
    #[error(transparent)]
    Linearize(#[from] LinearizeError),
    #[error("the null space of A_vq moves `{name}` by {motion} per unit vector (limit {limit})")]
    NullSpaceMovesBody { name: String, motion: f64, limit: f64 },
    #[error("a static force on `{name}` has no equilibrium: relative residual {residual} (limit {limit})")]
    Unbalanced { name: String, residual: f64, limit: f64 },
    #[error("C[{row}][{column}] = {value} is not finite")]
    NonFinite { row: usize, column: usize, value: f64 },
    #[error("C is singular (singular values {singular_values:?} m/N): no stiffness")]
    Singular { singular_values: [f64; 3] },
}

/// C of body `body` (a point mass) at the trim.
pub fn payload_compliance(
    model: &Model,
    trim: &Trim,
    damping: &ElementDamping,
    settings: &LinearizeSettings,
    body: usize,
) -> Result<Compliance, ComplianceError> {
    let bodies = model.bodies();
    let point = point_mass(model, body)?;
    let name = bodies[body].name.clone();
    let layout = model.layout();
    if let Some(e) = layout.entries().iter().find(|e| e.kind == StateKind::Auxiliary) {
        return Err(ComplianceError::Auxiliary { state: e.name.clone() });
    }
    let sm = linearize::state_matrix(model, damping, trim, settings)?;
    let of_kinds = |kinds: [StateKind; 2]| -> Vec<usize> {
        (0..layout.len())
            .filter(|&i| kinds.contains(&layout.entries()[i].kind))
            .collect()
    };
    let q = of_kinds([StateKind::Position, StateKind::Angle]);
    let v = of_kinds([StateKind::Velocity, StateKind::Rate]);
    // The body's own rows: its velocity rows among v, its position columns among q.
    let own = |list: &[usize], kind: StateKind| -> [usize; 3] {
        [0, 1, 2].map(|k| {
            list.iter()
                .position(|&i| {
                    let e = &layout.entries()[i];
                    e.owner == Owner::Body(body) && e.kind == kind && e.component == k
                })
                .expect("a point mass has x, y, z and vx, vy, vz")
        })
    };
    let (velocity_rows, position_columns) = (own(&v, StateKind::Velocity), own(&q, StateKind::Position));
    let mut a_vq = DMatrix::from_fn(v.len(), q.len(), |r, c| sm.a[(v[r], q[c])]);
    let mut rhs = DMatrix::zeros(v.len(), 3);
    for k in 0..3 {
        rhs[(velocity_rows[k], k)] = -1.0 / point.inertial_mass();
    }
    // Row equilibration: each row over its largest entry. The rows are accelerations, whose
    // scale is 1/mass, and the masses span many decades (a weightless tether's nodes); the
    // solution and the null space do not change.
    for r in 0..v.len() {
        let scale = a_vq.row(r).amax();
        if scale > 0.0 {
            a_vq.row_mut(r).scale_mut(1.0 / scale);
            rhs.row_mut(r).scale_mut(1.0 / scale);
        }
    }
    let svd = a_vq.clone().svd(true, true);
    let sigma_max = svd.singular_values.max();
    let eps = RANK_TOLERANCE * sigma_max;
    let v_t = svd.v_t.as_ref().expect("V requested");
    let mut null_directions = 0;
    let mut null_motion: f64 = 0.0;
    for (i, &s) in svd.singular_values.iter().enumerate() {
        if s <= eps {
            null_directions += 1;
            let motion = position_columns.iter().map(|&c| v_t[(i, c)].abs()).fold(0.0, f64::max);
            null_motion = null_motion.max(motion);
        }
    }
    if null_motion > NULL_MOTION_LIMIT {
        return Err(ComplianceError::NullSpaceMovesBody {
            name,
            motion: null_motion,
            limit: NULL_MOTION_LIMIT,
        });
    }
    let dq = svd.solve(&rhs, eps).expect("U and V requested");
    // A dropped direction the force drives (a left null vector with a component in B F)
    // has no static balance: the least-squares δq would not be an equilibrium.
    let residual = (&a_vq * &dq - &rhs).norm() / rhs.norm();
    if residual.is_nan() || residual > BALANCE_LIMIT {
        return Err(ComplianceError::Unbalanced {
            name,
            residual,
            limit: BALANCE_LIMIT,
        });
    }
    let c = Matrix3::from_fn(|r, k| dq[(position_columns[r], k)]);
    if let Some(i) = c.iter().position(|x| !x.is_finite()) {
        return Err(ComplianceError::NonFinite {
            row: i % 3,
            column: i / 3,
            value: c[i],
        });
    }
    let null = NullSpace {
        directions: null_directions,
        motion: null_motion,
        smallest_singular_value: svd.singular_values.min() / sigma_max,
    };
    summarize(c, body, null)
}

fn point_mass(model: &Model, body: usize) -> Result<&PointMass, ComplianceError> {
    let bodies = model.bodies();
    let b = bodies.get(body).ok_or(ComplianceError::NoBody {
        body,
        bodies: bodies.len(),
    })?;
    match &b.dynamics {
        BodyDynamics::Point(p) => Ok(p),
        BodyDynamics::Rigid(_) => Err(ComplianceError::NotAPointMass { name: b.name.clone() }),
    }
}

/// What the SVD of `A_vq` found (see [`Compliance`]'s fields of the same names).
struct NullSpace {
    directions: usize,
    motion: f64,
    smallest_singular_value: f64,
}

/// The derived quantities of C.
fn summarize(c: Matrix3<f64>, body: usize, null: NullSpace) -> Result<Compliance, ComplianceError> {
    let svd = c.svd(false, false);
    let mut singular_values = [svd.singular_values[0], svd.singular_values[1], svd.singular_values[2]];
    singular_values.sort_by(|a, b| b.total_cmp(a));
    let stiffness = c
        .try_inverse()
        .filter(|k| k.iter().all(|x| x.is_finite()))
        .ok_or(ComplianceError::Singular { singular_values })?;
    let symmetric = (c + c.transpose()) * 0.5;
    let eigen = SymmetricEigen::new(symmetric);
    let mut order = [0, 1, 2];
    order.sort_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j]).then(i.cmp(&j)));
    let principal_values = order.map(|i| eigen.eigenvalues[i]);
    let columns: Vec<Vector3<f64>> = order
        .iter()
        .map(|&i| eigen.eigenvectors.column(i).into_owned())
        .collect();
    let principal_axes = Matrix3::from_columns(&columns);
    let asymmetry = (c - c.transpose()).norm() / c.norm();
    Ok(Compliance {
        body,
        inertial: c,
        stiffness,
        principal_values,
        principal_axes,
        singular_values,
        asymmetry,
        null_directions: null.directions,
        null_motion: null.motion,
        smallest_singular_value: null.smallest_singular_value,
    })
}
