//! The symmetric-plane static residual (MODEL.md section 7) that Newton drives to zero.
//!
//! Unknowns, from the state layout ([`trim_unknowns`]): every position and attitude state,
//! only the mirror-even ones when the system is mirror-symmetric (its trim lies in the
//! x–z plane); every other state is zero. For the single tether these are the 2n + 1
//! `[x₁, z₁, …, x_(n−1), z_(n−1), X_cm, Z_cm, θ]`. Residual, one row per unknown (the load
//! dual to it): the inertial net force component on a node or body for a position, the
//! body-frame moment component for an Euler angle (φ, θ, ψ ↔ M_x, M_y, M_z); scaled to be
//! dimensionless: forces by the net lift Σ(F_b − m_a g), moments by net lift × the largest
//! |r| of a line end on a rigid body (at least 1 m). Its Jacobian's sparsity comes from the
//! layout too ([`residual_colouring`]).
//!
//! Its round-off floor grows with n: a node position of size up to the tether length L
//! carries an error ε L, which the element stiffness k = EA/ℓ₀ = EA n/L turns into a
//! force error k ε L = EA n ε. Scaled by the net lift, that is ~1e-12 at n = 10 but 1e-10
//! at n = 1000 and 2e-10 at n = 2000 for the baseline (measured: 6e-13, 1.2e-11 and
//! 1.1e-10 at n = 10, 100, 1000). A convergence tolerance below the floor cannot be met,
//! so the trim's is at least [`ROUND_OFF_MARGIN`] times it ([`ResidualScale::tolerance`]).

use crate::jacobian::{Colouring, Pattern};
use crate::model::state::{Owner, Parity, StateKind, StateLayout};
use crate::model::topology::End;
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
    /// Round-off floor of the scaled residual, `ε max(k L) / force` (dimensionless).
    pub round_off: f64,
}

impl ResidualScale {
    pub fn of(model: &Model) -> Self {
        let force = model.net_lift().abs().max(1.0);
        let arm = model
            .lines()
            .iter()
            .flat_map(|l| l.ends())
            .filter_map(|end| match end {
                End::Body { body, point } if model.bodies()[*body].is_rigid() => Some(point.norm()),
                _ => None,
            })
            .fold(1.0, f64::max);
        let stiffest = model
            .lines()
            .iter()
            .map(|l| f64::EPSILON * l.tether.element_stiffness * l.tether.length)
            .fold(0.0, f64::max);
        Self {
            force,
            moment: force * arm,
            round_off: stiffest / force,
        }
    }

    /// The convergence tolerance: `configured`, or [`ROUND_OFF_MARGIN`] × the round-off
    /// floor where that is larger (a long, finely discretized tether).
    pub fn tolerance(&self, configured: f64) -> f64 {
        configured.max(ROUND_OFF_MARGIN * self.round_off)
    }
}

/// The trim's unknowns: the states it solves for, in state order.
pub fn trim_unknowns(layout: &StateLayout) -> Vec<usize> {
    let symmetric = layout.mirror_symmetric();
    layout
        .entries()
        .iter()
        .enumerate()
        .filter(|(_, e)| matches!(e.kind, StateKind::Position | StateKind::Angle))
        .filter(|(_, e)| !symmetric || e.parity == Parity::Even)
        .map(|(i, _)| i)
        .collect()
}

/// The colouring of the static residual's Jacobian: the layout's point adjacency (an
/// element's load depends on its two end points only, its drag on the wind at its own
/// midpoint or ends) restricted to the unknowns, coloured greedily. For the single tether:
/// node i's unknowns reach the rows of nodes i − 1, i, i + 1 (and the aerostat's when
/// i = n − 1); the aerostat's those of node n − 1 and its own; about 9 groups at any n.
pub fn residual_colouring(layout: &StateLayout) -> Colouring {
    let unknowns = trim_unknowns(layout);
    Colouring::of(Pattern::new(
        layout.pattern_between(&unknowns, &unknowns),
        unknowns.len(),
    ))
}

/// Full state (velocities zero) from the unknowns.
pub fn state_from_unknowns(layout: &StateLayout, u: &[f64]) -> Vec<f64> {
    let mut x = vec![0.0; layout.len()];
    for (&i, &v) in trim_unknowns(layout).iter().zip(u) {
        x[i] = v;
    }
    x
}

/// The unknowns of a full state.
pub fn unknowns_from_state(layout: &StateLayout, x: &[f64]) -> Vec<f64> {
    trim_unknowns(layout).iter().map(|&i| x[i]).collect()
}

/// Scaled full 3-D static residual ‖·‖∞ at a state (velocities taken as zero): every
/// component of every node force, of every body's force (body frame) and of every rigid
/// body's moment, scaled like the residual. +∞ if anything is not finite.
pub fn full_static_residual(model: &Model, wind_speed: f64, scale: &ResidualScale, x: &[f64]) -> f64 {
    let l = loads(model, &ElementDamping::none(model.total_elements()), wind_speed, x);
    let nodes = l.lines.iter().flat_map(|line| line.node_forces.iter());
    let forces = nodes
        .chain(l.bodies.iter().map(|b| &b.force))
        .flat_map(|f| f.iter().map(|v| v / scale.force).collect::<Vec<_>>());
    let moments = model
        .bodies()
        .iter()
        .zip(&l.bodies)
        .filter(|(body, _)| body.is_rigid())
        .flat_map(|(_, b)| b.moment.iter().map(|m| m / scale.moment).collect::<Vec<_>>());
    crate::numeric::max_abs(forces.chain(moments))
}

/// Scaled static residual at the unknowns `u`: one row per unknown.
pub fn static_residual(model: &Model, wind_speed: f64, scale: &ResidualScale, u: &[f64]) -> Vec<f64> {
    let layout = model.layout();
    let x = state_from_unknowns(layout, u);
    let l = loads(model, &ElementDamping::none(model.total_elements()), wind_speed, &x);
    trim_unknowns(layout)
        .iter()
        .map(|&i| {
            let e = &layout.entries()[i];
            match (e.owner, e.kind) {
                (Owner::Node { line, node }, _) => l.lines[line].node_forces[node - 1][e.component] / scale.force,
                (Owner::Body(b), StateKind::Position) => {
                    let body = &l.bodies[b];
                    (body.pose.rotation * body.force)[e.component] / scale.force
                }
                (Owner::Body(b), _) => l.bodies[b].moment[e.component] / scale.moment,
                (Owner::Auxiliary { .. }, _) => unreachable!("trim unknowns are positions and angles"),
            }
        })
        .collect()
}
