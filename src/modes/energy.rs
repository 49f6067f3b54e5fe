//! Modal kinetic-energy shares (MODEL.md section 11).
//!
//! A mode `X(t) = Re(v e^{λt})` has velocities `λ × (displacement part of v)`, so its
//! kinetic energy is `½|λ|² δᴴ M δ` over the displacements δ: the shares are ratios of
//! `δᴴ M δ` terms, and they stay defined for λ = 0 (neutral yaw, frozen rotations).
//!
//! Coordinates and masses:
//! - tether node i (mass μℓ₀): its displacement along the local tether frame
//!   (t̂ axial, n̂ in-plane normal, ŷ lateral) → `tether_axial`, `tether_normal`,
//!   `tether_lateral`;
//! - the aerostat as a rigid body **pivoting about its attachment point**: translation of
//!   the attachment point along the top frame (t̂, n̂, ŷ) → `aerostat_axial`,
//!   `aerostat_normal`, `aerostat_lateral`; body rotation vector (p, q, r axes) → `roll`,
//!   `pitch`, `yaw`. With ρ = r_cm − r₁ = −r₁ (body), `v_cm = v₁ − ρ × ω`, so
//!   `T = ½ qᴴ (Gᴴ M_e G + diag(0, J)) q` with `G = [Rᵀ B, −[ρ]×]`. Measuring translation
//!   at the pivot is what separates the pitch and roll modes (the aerostat rocking about
//!   its confluence point) from the pendulum (the confluence point swinging).
//!
//! The share of coordinate k is `Re(q̄_k (M q)_k) / (qᴴ M q)`: exact in sum (the shares
//! add up to 1 and their total is the kinetic energy), with each cross term of the
//! aerostat's 6×6 pivot mass matrix split evenly between its two coordinates. The tether
//! nodes' mass matrix is diagonal, so their shares are their own energies, in [0, 1]. The
//! aerostat's are not: translation at the pivot couples to rotation through ρ, and when
//! the attachment point sways against a rotation the cross terms are negative, so the
//! split can put a share below 0 and another above 1 (the baseline's roll mode at 20 m/s:
//! roll 1.33, attachment lateral −0.43). How far is reported as `split_excess` = the sum
//! of the negative shares' magnitudes, which is also how far the positive ones sum past 1;
//! so every share lies in [−split_excess, 1 + split_excess], and all are in [0, 1] exactly
//! when it is 0. The classifier divides its confidence by 1 + split_excess, so a split
//! like the roll mode's is never named with confidence 1.

use nalgebra::{Complex, DMatrix, DVector, Matrix3, Vector3};
use serde::Serialize;

use super::geometry::TrimGeometry;
use crate::model::state::{EULER, POSITION};
use crate::model::Model;

type C = Complex<f64>;

/// Energy shares by group, summing to 1, each within [−split_excess, 1 + split_excess].
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct EnergyShares {
    pub tether_axial: f64,
    pub tether_normal: f64,
    pub tether_lateral: f64,
    pub aerostat_axial: f64,
    pub aerostat_normal: f64,
    pub aerostat_lateral: f64,
    pub roll: f64,
    pub pitch: f64,
    pub yaw: f64,
    /// Σ of the negative shares' magnitudes (≥ 0; 0 when every share is in [0, 1]).
    pub split_excess: f64,
}

/// Displacements of a mode in tether-aligned components.
#[derive(Debug, Clone)]
pub struct ModalDisplacement {
    /// Nodes 1 … n (n = attachment point): (axial, normal, lateral) components.
    pub nodes: Vec<[C; 3]>,
    /// Body rotation vector of the aerostat.
    pub rotation: [C; 3],
}

fn cvec(x: &DVector<C>, k: usize) -> Vector3<C> {
    Vector3::new(x[k], x[k + 1], x[k + 2])
}

fn project(frame: &[Vector3<f64>; 3], d: &Vector3<C>) -> [C; 3] {
    frame.map(|e| d.x * e.x + d.y * e.y + d.z * e.z)
}

/// Displacement part of a full-state eigenvector, in tether-aligned components.
pub fn modal_displacement(model: &Model, geometry: &TrimGeometry, x: &DVector<C>) -> ModalDisplacement {
    let layout = model.layout();
    let a = layout.aerostat();
    let mut nodes: Vec<[C; 3]> = (1..layout.elements())
        .map(|i| project(&geometry.frames[i - 1], &cvec(x, layout.node(i))))
        .collect();
    let e = geometry.euler_to_rotation.map(|v| C::new(v, 0.0));
    let rotation = e * cvec(x, a + EULER);
    let r1 = model.aerostat().attachment.map(|v| C::new(v, 0.0));
    let r = geometry.rotation.map(|v| C::new(v, 0.0));
    let attach = cvec(x, a + POSITION) + r * rotation.cross(&r1);
    nodes.push(project(geometry.frames.last().expect("n >= 1"), &attach));
    ModalDisplacement {
        nodes,
        rotation: [rotation.x, rotation.y, rotation.z],
    }
}

/// The aerostat's 6×6 mass matrix in (attachment translation along the top frame, body
/// rotation vector) coordinates.
pub fn pivot_mass_matrix(model: &Model, geometry: &TrimGeometry) -> DMatrix<f64> {
    let a = &model.aerostat();
    let top = geometry.frames.last().expect("n >= 1");
    let basis = Matrix3::from_columns(top);
    let rho = -a.attachment;
    let mut g = DMatrix::zeros(3, 6);
    g.view_mut((0, 0), (3, 3))
        .copy_from(&(geometry.rotation.transpose() * basis));
    g.view_mut((0, 3), (3, 3)).copy_from(&(-rho.cross_matrix()));
    let me = DMatrix::from_diagonal(&DVector::from_column_slice(a.effective_mass.as_slice()));
    let mut m = g.transpose() * me * &g;
    let j = if a.freeze_rotation { Matrix3::zeros() } else { a.inertia };
    let mut lower = m.view_mut((3, 3), (3, 3));
    lower += j;
    m
}

/// Energy shares of a modal displacement, and the total `δᴴ M δ` [kg·(unit of δ)²] they
/// are shares of.
pub fn energy_shares(model: &Model, geometry: &TrimGeometry, d: &ModalDisplacement) -> (EnergyShares, f64) {
    let m_node = model.tether().node_mass;
    let n = d.nodes.len();
    let mut tether = [0.0; 3];
    for node in &d.nodes[..n - 1] {
        for k in 0..3 {
            tether[k] += m_node * node[k].norm_sqr();
        }
    }
    let top = d.nodes[n - 1];
    let q = DVector::from_vec(vec![
        top[0],
        top[1],
        top[2],
        d.rotation[0],
        d.rotation[1],
        d.rotation[2],
    ]);
    let m = pivot_mass_matrix(model, geometry).map(|v| C::new(v, 0.0));
    let mq = &m * &q;
    let body: Vec<f64> = (0..6).map(|k| (q[k].conj() * mq[k]).re).collect();
    let total = tether.iter().sum::<f64>() + body.iter().sum::<f64>();
    if total.is_nan() || total <= 0.0 {
        return (EnergyShares::default(), 0.0);
    }
    let shares = EnergyShares {
        tether_axial: tether[0] / total,
        tether_normal: tether[1] / total,
        tether_lateral: tether[2] / total,
        aerostat_axial: body[0] / total,
        aerostat_normal: body[1] / total,
        aerostat_lateral: body[2] / total,
        roll: body[3] / total,
        pitch: body[4] / total,
        yaw: body[5] / total,
        split_excess: 0.0,
    };
    let split_excess = -body.iter().map(|b| (b / total).min(0.0)).sum::<f64>();
    let shares = EnergyShares { split_excess, ..shares };
    (shares, total)
}
