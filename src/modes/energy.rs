//! Modal kinetic-energy shares by group (MODEL.md section 11; NETWORK.md section 11).
//!
//! A mode `X(t) = Re(v e^{λt})` has velocities `λ × (displacement part of v)`, so its
//! kinetic energy is `½|λ|² δᴴ M δ` over the displacements δ: the shares are ratios of
//! `δᴴ M δ` terms, and they stay defined for λ = 0 (neutral yaw, frozen rotations).
//!
//! Coordinates and masses, per group ([`super::groups`]):
//! - a line's free node i (mass μℓ₀): its displacement along the node's frame
//!   (t̂ axial, n̂ in-plane, ê out-of-plane; [`super::geometry`]) → `tether_axial`,
//!   `tether_normal`, `tether_lateral` (summed over the lines);
//! - a **carried** body (the only body on its line's end) **pivots about its attachment
//!   point**: translation of that point along the line's end frame → `aerostat_axial`,
//!   `aerostat_normal`, `aerostat_lateral`; body rotation vector (p, q, r axes) → `roll`,
//!   `pitch`, `yaw`. With ρ = r_cm − r₁ = −r₁ (body), `v_cm = v₁ − ρ × ω`, so
//!   `T = ½ qᴴ (Gᴴ M_e G + diag(0, J)) q` with `G = [Rᵀ B, −[ρ]×]`. Measuring translation
//!   at the pivot is what separates the pitch and roll modes (the aerostat rocking about
//!   its confluence point) from the pendulum (the confluence point swinging);
//! - a body held by several lines: translation of its c.m. along the wind frame
//!   (û, v̂, ŵ) (G = [Rᵀ W, 0] for a rigid one), and its rotation as above.
//!
//! The share of coordinate k is `Re(q̄_k (M q)_k) / (qᴴ M q)`: exact in sum (the shares
//! add up to 1 and their total is the kinetic energy), with each cross term of a rigid
//! body's 6×6 mass matrix split evenly between its two coordinates. Node and point-mass
//! matrices are diagonal, so their shares are their own energies, in [0, 1]. A rigid
//! body's are not: translation at the pivot couples to rotation through ρ, and when
//! the attachment point sways against a rotation the cross terms are negative, so the
//! split can put a share below 0 and another above 1 (the baseline's roll mode at 20 m/s:
//! roll 1.33, attachment lateral −0.43). How far is reported as `split_excess` = the sum
//! of the negative shares' magnitudes, which is also how far the positive ones sum past 1;
//! so every share lies in [−split_excess, 1 + split_excess], and all are in [0, 1] exactly
//! when it is 0. The classifier divides its confidence by 1 + split_excess, so a split
//! like the roll mode's is never named with confidence 1.
//!
//! The flat fields of [`EnergyShares`] sum over the groups (for the single tether they are
//! its tether's and its aerostat's); any other topology also lists every group's shares
//! in `groups`.

use nalgebra::{Complex, DMatrix, DVector, Matrix3, Vector3};
use serde::Serialize;

use super::geometry::TrimGeometry;
use super::groups::{Groups, LineEnd};
use crate::model::params::Aerostat;
use crate::model::state::{EULER, POSITION};
use crate::model::topology::{BodyDynamics, End};
use crate::model::Model;

type C = Complex<f64>;

/// The names of a line's directions, in frame order.
pub const LINE_DIRECTIONS: [&str; 3] = ["axial", "inplane", "outofplane"];
/// The names of a free body's translation directions (wind frame), in frame order.
pub const WIND_DIRECTIONS: [&str; 3] = ["along", "cross", "vertical"];
/// The names of a rigid body's rotations (body axes p, q, r).
pub const ROTATIONS: [&str; 3] = ["roll", "pitch", "yaw"];

/// One group's share in one direction.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GroupShare {
    /// A line or body name.
    pub group: String,
    /// `axial`/`inplane`/`outofplane` (a line, or a carried body's translation),
    /// `along`/`cross`/`vertical` (a free body's translation), `roll`/`pitch`/`yaw`.
    pub direction: &'static str,
    pub share: f64,
}

/// Energy shares by group, summing to 1, each within [−split_excess, 1 + split_excess].
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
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
    /// Every group's shares (empty, and not written, for the single tether).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub groups: Vec<GroupShare>,
}

/// A body's displacement in a mode.
#[derive(Debug, Clone)]
pub struct BodyDisplacement {
    /// Carried: of the attachment point along the carrying line's end frame; else of the
    /// c.m. along the wind frame.
    pub translation: [C; 3],
    /// Body rotation vector (rigid bodies).
    pub rotation: Option<[C; 3]>,
}

/// Displacements of a mode, per group.
#[derive(Debug, Clone)]
pub struct ModalDisplacement {
    /// Per line, nodes 0 … n along each node's frame (an anchored end is zero).
    pub lines: Vec<Vec<[C; 3]>>,
    pub bodies: Vec<BodyDisplacement>,
}

/// Per group `δᴴ M δ` terms [kg·(unit of δ)²] and their total.
#[derive(Debug, Clone)]
pub struct ModalEnergy {
    /// Per line, (axial, in-plane, out-of-plane) of its free nodes.
    pub lines: Vec<[f64; 3]>,
    /// Per body, translation (3) then rotation (3, rigid bodies).
    pub bodies: Vec<Vec<f64>>,
    pub total: f64,
}

impl ModalEnergy {
    /// Line `l`'s share in direction `k`.
    pub fn line_share(&self, l: usize, k: usize) -> f64 {
        self.lines[l][k] / self.total
    }

    /// Body `b`'s share in coordinate `k` (translation 0–2, rotation 3–5).
    pub fn body_share(&self, b: usize, k: usize) -> f64 {
        self.bodies[b][k] / self.total
    }
}

fn cvec(x: &DVector<C>, k: usize) -> Vector3<C> {
    Vector3::new(x[k], x[k + 1], x[k + 2])
}

fn complex(m: &Matrix3<f64>) -> Matrix3<C> {
    m.map(|v| C::new(v, 0.0))
}

fn project(frame: &[Vector3<f64>; 3], d: &Vector3<C>) -> [C; 3] {
    frame.map(|e| d.x * e.x + d.y * e.y + d.z * e.z)
}

/// Displacement part of a full-state eigenvector, per group.
pub fn modal_displacement(
    model: &Model,
    groups: &Groups,
    geometry: &TrimGeometry,
    x: &DVector<C>,
) -> ModalDisplacement {
    let layout = model.layout();
    // Per body: c.m. displacement and rotation vector (inertial / body axes).
    let motion: Vec<(Vector3<C>, Option<Vector3<C>>)> = (0..groups.bodies.len())
        .map(|b| {
            let s = layout.body(b);
            let rotation = geometry.bodies[b]
                .as_ref()
                .map(|a| complex(&a.euler_to_rotation) * cvec(x, s + EULER));
            (cvec(x, s + POSITION), rotation)
        })
        .collect();
    let point_motion = |b: usize, point: &Vector3<f64>| {
        let (centre, rotation) = &motion[b];
        match (rotation, &geometry.bodies[b]) {
            (Some(w), Some(a)) => centre + complex(&a.rotation) * w.cross(&point.map(|v| C::new(v, 0.0))),
            _ => *centre,
        }
    };
    let end_motion = |end: &End| match end {
        End::Anchor(_) => Vector3::zeros(),
        End::Body { body, point } => point_motion(*body, point),
    };
    let lines: Vec<Vec<[C; 3]>> = model
        .lines()
        .iter()
        .enumerate()
        .map(|(l, line)| {
            let frames = &geometry.lines[l];
            let n = line.elements();
            let mut nodes = vec![project(&frames[0], &end_motion(&line.bottom))];
            nodes.extend((1..n).map(|i| project(&frames[i], &cvec(x, layout.line_node(l, i)))));
            nodes.push(project(&frames[n], &end_motion(&line.top)));
            nodes
        })
        .collect();
    let bodies = groups
        .bodies
        .iter()
        .enumerate()
        .map(|(b, g)| BodyDisplacement {
            translation: match g.carried_by {
                Some((l, LineEnd::Bottom, _)) => lines[l][0],
                Some((l, LineEnd::Top, _)) => *lines[l].last().expect("nodes 0 … n"),
                None => project(&geometry.wind_frame, &motion[b].0),
            },
            rotation: motion[b].1.map(|w| [w.x, w.y, w.z]),
        })
        .collect();
    ModalDisplacement { lines, bodies }
}

/// A rigid body's 6×6 mass matrix in (translation along `basis` of the point at `rho`
/// from the c.m. (body frame), body rotation vector) coordinates.
fn rigid_mass_matrix(
    a: &Aerostat,
    rotation: &Matrix3<f64>,
    basis: &[Vector3<f64>; 3],
    rho: Vector3<f64>,
) -> DMatrix<f64> {
    let basis = Matrix3::from_columns(basis);
    let mut g = DMatrix::zeros(3, 6);
    g.view_mut((0, 0), (3, 3)).copy_from(&(rotation.transpose() * basis));
    g.view_mut((0, 3), (3, 3)).copy_from(&(-rho.cross_matrix()));
    let me = DMatrix::from_diagonal(&DVector::from_column_slice(a.effective_mass.as_slice()));
    let mut m = g.transpose() * me * &g;
    let j = if a.freeze_rotation { Matrix3::zeros() } else { a.inertia };
    let mut lower = m.view_mut((3, 3), (3, 3));
    lower += j;
    m
}

/// The mass matrix of body `b` in the coordinates of its [`BodyDisplacement`].
pub fn body_mass_matrix(model: &Model, groups: &Groups, geometry: &TrimGeometry, b: usize) -> DMatrix<f64> {
    match &model.bodies()[b].dynamics {
        BodyDynamics::Rigid(a) => {
            let attitude = geometry.attitude(b);
            match groups.bodies[b].carried_by {
                Some((l, end, point)) => {
                    let frames = &geometry.lines[l];
                    let frame = if end == LineEnd::Top {
                        frames.last()
                    } else {
                        frames.first()
                    };
                    rigid_mass_matrix(a, &attitude.rotation, frame.expect("nodes 0 … n"), -point)
                }
                None => rigid_mass_matrix(a, &attitude.rotation, &geometry.wind_frame, Vector3::zeros()),
            }
        }
        BodyDynamics::Point(p) => DMatrix::from_diagonal_element(3, 3, p.inertial_mass()),
    }
}

/// The `δᴴ M δ` terms of a modal displacement, per group.
pub fn modal_energy(model: &Model, groups: &Groups, geometry: &TrimGeometry, d: &ModalDisplacement) -> ModalEnergy {
    let lines: Vec<[f64; 3]> = d
        .lines
        .iter()
        .zip(&groups.lines)
        .map(|(nodes, g)| {
            let mut e = [0.0; 3];
            for node in &nodes[1..nodes.len() - 1] {
                for k in 0..3 {
                    e[k] += g.node_mass * node[k].norm_sqr();
                }
            }
            e
        })
        .collect();
    let bodies: Vec<Vec<f64>> = d
        .bodies
        .iter()
        .enumerate()
        .map(|(b, body)| {
            let mut q: Vec<C> = body.translation.to_vec();
            q.extend(body.rotation.iter().flatten());
            let q = DVector::from_vec(q);
            let m = body_mass_matrix(model, groups, geometry, b).map(|v| C::new(v, 0.0));
            let mq = &m * &q;
            (0..q.len()).map(|k| (q[k].conj() * mq[k]).re).collect()
        })
        .collect();
    let lines_total: f64 = lines.iter().map(|e| e.iter().sum::<f64>()).sum();
    let bodies_total: f64 = bodies.iter().map(|e| e.iter().sum::<f64>()).sum();
    ModalEnergy {
        lines,
        bodies,
        total: lines_total + bodies_total,
    }
}

/// The shares of a modal energy (all zero when its total is not positive).
pub fn shares_of(groups: &Groups, energy: &ModalEnergy) -> EnergyShares {
    let total = energy.total;
    if total.is_nan() || total <= 0.0 {
        return EnergyShares::default();
    }
    let line_sum = |k: usize| energy.lines.iter().map(|e| e[k] / total).sum::<f64>();
    let body_sum = |k: usize| {
        energy
            .bodies
            .iter()
            .filter(|e| e.len() > k)
            .map(|e| e[k] / total)
            .sum::<f64>()
    };
    let split_excess = -energy
        .bodies
        .iter()
        .flatten()
        .map(|b| (b / total).min(0.0))
        .sum::<f64>();
    let mut listed = vec![];
    if !groups.single_tether {
        for (g, e) in groups.lines.iter().zip(&energy.lines) {
            for (k, direction) in LINE_DIRECTIONS.iter().enumerate() {
                listed.push(GroupShare {
                    group: g.name.clone(),
                    direction,
                    share: e[k] / total,
                });
            }
        }
        for (g, e) in groups.bodies.iter().zip(&energy.bodies) {
            let translation = if g.carried_by.is_some() {
                LINE_DIRECTIONS
            } else {
                WIND_DIRECTIONS
            };
            for (k, direction) in translation.iter().chain(ROTATIONS.iter()).take(e.len()).enumerate() {
                listed.push(GroupShare {
                    group: g.name.clone(),
                    direction,
                    share: e[k] / total,
                });
            }
        }
    }
    EnergyShares {
        tether_axial: line_sum(0),
        tether_normal: line_sum(1),
        tether_lateral: line_sum(2),
        aerostat_axial: body_sum(0),
        aerostat_normal: body_sum(1),
        aerostat_lateral: body_sum(2),
        roll: body_sum(3),
        pitch: body_sum(4),
        yaw: body_sum(5),
        split_excess,
        groups: listed,
    }
}

/// Energy shares of a modal displacement, and the total `δᴴ M δ` they are shares of.
pub fn energy_shares(
    model: &Model,
    groups: &Groups,
    geometry: &TrimGeometry,
    d: &ModalDisplacement,
) -> (EnergyShares, f64) {
    let energy = modal_energy(model, groups, geometry, d);
    (shares_of(groups, &energy), energy.total)
}
