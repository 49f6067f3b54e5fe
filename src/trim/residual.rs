//! The symmetric-plane static residual (MODEL.md section 7) that Newton drives to zero.
//!
//! Unknowns (2n + 1): `[x₁, z₁, …, x_(n−1), z_(n−1), X_cm, Z_cm, θ]`; every y, φ, ψ and
//! velocity is zero. Residual: the x and z net forces on every free node, the inertial
//! x and z net force on the aerostat, and its pitch moment, scaled to be dimensionless:
//! forces by the net lift F_b − m_a g, the moment by net lift × |r₁| (at least 1 m).
//!
//! Its round-off floor grows with n: a node position of size up to the tether length L
//! carries an error ε L, which the element stiffness k = EA/ℓ₀ = EA n/L turns into a
//! force error k ε L = EA n ε. Scaled by the net lift, that is ~1e-12 at n = 10 but 1e-10
//! at n = 1000 and 2e-10 at n = 2000 for the baseline (measured: 6e-13, 1.2e-11 and
//! 1.1e-10 at n = 10, 100, 1000). A convergence tolerance below the floor cannot be met,
//! so the trim's is at least [`ROUND_OFF_MARGIN`] times it ([`ResidualScale::tolerance`]).

use super::newton::Colouring;
use crate::model::state::{StateLayout, EULER, POSITION};
use crate::model::{loads::loads, ElementDamping, Model};

/// The trim's tolerance is at least this many times the residual's round-off floor: the
/// floor estimate is met to within 1.2× at n = 10 … 1000, and 4× leaves the tolerance at
/// the configured 1e-10 up to n = 200 for the baseline.
pub const ROUND_OFF_MARGIN: f64 = 4.0;

/// Scales of the residual.
#[derive(Debug, Clone, Copy)]
pub struct ResidualScale {
    /// [N].
    pub force: f64,
    /// [N·m].
    pub moment: f64,
    /// Round-off floor of the scaled residual, `ε k L / force` (dimensionless).
    pub round_off: f64,
}

impl ResidualScale {
    pub fn of(model: &Model) -> Self {
        let force = model.net_lift().abs().max(1.0);
        let t = &model.tether;
        Self {
            force,
            moment: force * model.aerostat.attachment.norm().max(1.0),
            round_off: f64::EPSILON * t.element_stiffness * t.length / force,
        }
    }

    /// The convergence tolerance: `configured`, or [`ROUND_OFF_MARGIN`] × the round-off
    /// floor where that is larger (a long, finely discretized tether).
    pub fn tolerance(&self, configured: f64) -> f64 {
        configured.max(ROUND_OFF_MARGIN * self.round_off)
    }
}

/// Number of symmetric-plane unknowns for n elements.
pub fn unknowns(elements: usize) -> usize {
    2 * elements + 1
}

/// Which unknowns reach which residual rows, and a colouring of the Jacobian's columns.
///
/// Node i's force is the sum of its two elements' loads, and an element's load depends on
/// its two end nodes only (its drag on the wind at its own midpoint). So node i's unknowns
/// reach the rows of nodes i − 1, i, i + 1, and the aerostat's rows when i = n − 1 (the top
/// element pulls on the aerostat); the aerostat's unknowns (position and θ move the
/// attachment point) reach the rows of node n − 1 and its own. Nodes three apart reach
/// disjoint rows: colours x and z of nodes i mod 3, and one colour per aerostat unknown,
/// 9 colours (18 residuals for a Jacobian at any n, instead of 2(2n + 1)).
pub fn residual_colouring(elements: usize) -> Colouring {
    let free = elements.saturating_sub(1);
    let m = 2 * free;
    let node_rows = |i: usize| (2 * (i - 1)..2 * i).collect::<Vec<usize>>();
    let aerostat_rows: Vec<usize> = (m..m + 3).collect();
    let mut rows = vec![vec![]; m + 3];
    for i in 1..=free {
        let mut r: Vec<usize> = vec![];
        for k in [i.wrapping_sub(1), i, i + 1] {
            if (1..=free).contains(&k) {
                r.extend(node_rows(k));
            }
        }
        if i == free {
            r.extend(&aerostat_rows);
        }
        rows[2 * (i - 1)] = r.clone();
        rows[2 * (i - 1) + 1] = r;
    }
    let mut top: Vec<usize> = if free > 0 { node_rows(free) } else { vec![] };
    top.extend(&aerostat_rows);
    for row in rows.iter_mut().skip(m) {
        *row = top.clone();
    }
    let mut groups: Vec<Vec<usize>> = (0..6)
        .map(|colour| {
            (1..=free)
                .filter(|i| i % 3 == colour / 2)
                .map(|i| 2 * (i - 1) + colour % 2)
                .collect::<Vec<usize>>()
        })
        .filter(|g| !g.is_empty())
        .collect();
    groups.extend((m..m + 3).map(|c| vec![c]));
    Colouring { groups, rows }
}

/// Full state (velocities zero) from the symmetric-plane unknowns.
pub fn state_from_unknowns(layout: &StateLayout, u: &[f64]) -> Vec<f64> {
    let mut x = vec![0.0; layout.len()];
    for i in 1..layout.elements {
        let k = layout.node(i);
        x[k] = u[2 * (i - 1)];
        x[k + 2] = u[2 * (i - 1) + 1];
    }
    let a = layout.aerostat();
    let m = 2 * layout.free_nodes();
    x[a + POSITION] = u[m];
    x[a + POSITION + 2] = u[m + 1];
    x[a + EULER + 1] = u[m + 2];
    x
}

/// Symmetric-plane unknowns from a full state.
pub fn unknowns_from_state(layout: &StateLayout, x: &[f64]) -> Vec<f64> {
    let mut u = Vec::with_capacity(unknowns(layout.elements));
    for i in 1..layout.elements {
        let k = layout.node(i);
        u.push(x[k]);
        u.push(x[k + 2]);
    }
    let a = layout.aerostat();
    u.extend([x[a + POSITION], x[a + POSITION + 2], x[a + EULER + 1]]);
    u
}

/// Scaled full 3-D static residual ‖·‖∞ at a state (velocities taken as zero): every
/// component of every node force and of the aerostat's force and moment, scaled like the
/// symmetric-plane residual. +∞ if anything is not finite.
pub fn full_static_residual(model: &Model, wind_speed: f64, scale: &ResidualScale, x: &[f64]) -> f64 {
    let l = loads(model, &ElementDamping::none(model.tether.elements), wind_speed, x);
    let forces = l
        .node_forces
        .iter()
        .chain(std::iter::once(&l.aerostat_force))
        .flat_map(|f| f.iter().map(|v| v / scale.force).collect::<Vec<_>>());
    let moments = l.aerostat_moment.iter().map(|m| m / scale.moment).collect::<Vec<_>>();
    crate::numeric::max_abs(forces.chain(moments))
}

/// Scaled static residual at the unknowns `u`.
pub fn static_residual(model: &Model, wind_speed: f64, scale: &ResidualScale, u: &[f64]) -> Vec<f64> {
    let layout = StateLayout::new(model.tether.elements);
    let x = state_from_unknowns(&layout, u);
    let l = loads(model, &ElementDamping::none(layout.elements), wind_speed, &x);
    let mut r = Vec::with_capacity(u.len());
    for f in &l.node_forces {
        r.push(f.x / scale.force);
        r.push(f.z / scale.force);
    }
    let f = l.pose.rotation * l.aerostat_force;
    r.push(f.x / scale.force);
    r.push(f.z / scale.force);
    r.push(l.aerostat_moment.y / scale.moment);
    r
}
