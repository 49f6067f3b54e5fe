//! Right-hand side `Ẋ = f(X)` (MODEL.md sections 5.1 and 6).
//!
//! Over the topology's lines and bodies (state offsets from the model's layout):
//! - free node i of every line: `ṙ_i = v_i`, `v̇_i = F_i / (μ ℓ₀)` (inertial);
//! - a point mass: `ṙ = v`, `v̇ = F / (m_lumped + m_added)` (inertial);
//! - auxiliary states (after the mechanics): their linear law ([`super::auxiliary`]);
//!   a winch controller's states: its law ([`super::control`]);
//! - a rigid aerostat's translation, body components of the c.m.'s inertial acceleration:
//!   `inertial` form `M_e (Rᵀ r̈) = F_B`;
//!   `relative` form `M_e (Rᵀ r̈) = F_B + M_A (ω × v_r) − ω × (M_A v_r) + M_A Rᵀ (dw/dz) ż`,
//!   `v_r = V_a`; the last term (zero in uniform wind) comes from `v̇_r` in a wind that
//!   changes with height, which MODEL.md 5.1 leaves out;
//!   then `r̈ = R (Rᵀ r̈)`;
//! - rotation: `J ω̇ = M_B − ω × (J ω)`; Euler rates from [`euler_rates`];
//! - `freeze_rotation`: ω̇ = 0 and the Euler angles do not change (point-mass limit).
//!
//! [`state_derivative_into`] allocates nothing once its `loads` buffer has been used for
//! the same model (tested with a counting allocator in `tests/allocation_free.rs`).

use nalgebra::Vector3;

use super::case::AddedMassForm;
use super::frames::euler_rates;
use super::loads::BodyLoads;
use super::loads::{loads_into, Loads};
use super::params::Aerostat;
use super::params::Model;
use super::state::{EULER, POSITION, RATES, VELOCITY};
use super::tether::ElementDamping;
use super::topology::BodyDynamics;

/// `f(X)` written into `xdot`; `loads` is overwritten with the loads it was computed from
/// (pass the same buffer to every call: then nothing is allocated).
pub fn state_derivative_into(
    model: &Model,
    damping: &ElementDamping,
    wind_speed: f64,
    x: &[f64],
    xdot: &mut [f64],
    loads: &mut Loads,
) {
    let layout = model.layout();
    loads_into(model, damping, wind_speed, x, loads);
    let l = &*loads;
    for (line, (spec, line_loads)) in model.lines().iter().zip(&l.lines).enumerate() {
        let node_mass = spec.tether.node_mass;
        let base = layout.line_offset(line);
        for (i, force) in line_loads.node_forces.iter().enumerate() {
            let k = base + 6 * i;
            let acc = force / node_mass;
            for c in 0..3 {
                xdot[k + c] = x[k + 3 + c];
                xdot[k + 3 + c] = acc[c];
            }
        }
    }
    for (b, (body, body_loads)) in model.bodies().iter().zip(&l.bodies).enumerate() {
        let k = layout.body(b);
        match &body.dynamics {
            BodyDynamics::Rigid(a) => rigid_derivative(model, a, wind_speed, body_loads, &mut xdot[k..k + 12]),
            BodyDynamics::Point(p) => {
                let pose = &body_loads.pose;
                let acc = body_loads.force / p.inertial_mass();
                for c in 0..3 {
                    xdot[k + POSITION + c] = pose.velocity[c];
                    xdot[k + VELOCITY + c] = acc[c];
                }
            }
        }
    }
    for group in model.auxiliary() {
        group.derivative_into(x, xdot);
    }
    if let Some(control) = model.control() {
        control.derivative_into(x, xdot);
    }
}

/// The 12 derivatives of a rigid aerostat from its loads.
fn rigid_derivative(model: &Model, a: &Aerostat, wind_speed: f64, l: &BodyLoads, xdot: &mut [f64]) {
    let pose = &l.pose;
    let mut force = l.force;
    if a.added_mass_form == AddedMassForm::Relative {
        let v_r = l.own.v_air;
        let m_a = a.added_mass;
        let shear = pose.rotation.transpose() * model.wind.gradient(wind_speed, pose.position.z) * pose.velocity.z;
        force += m_a.component_mul(&pose.omega.cross(&v_r)) - pose.omega.cross(&m_a.component_mul(&v_r))
            + m_a.component_mul(&shear);
    }
    let acc = pose.rotation * force.component_div(&a.effective_mass);
    let (omega_dot, euler_dot) = if a.freeze_rotation {
        (Vector3::zeros(), Vector3::zeros())
    } else {
        let w = pose.omega;
        (
            a.inertia_inverse * (l.moment - w.cross(&(a.inertia * w))),
            euler_rates(pose.euler.x, pose.euler.y, &w),
        )
    };
    for c in 0..3 {
        xdot[POSITION + c] = pose.velocity[c];
        xdot[VELOCITY + c] = acc[c];
        xdot[EULER + c] = euler_dot[c];
        xdot[RATES + c] = omega_dot[c];
    }
}

/// The state derivative of a unit force [N] along the inertial unit vector `direction` on
/// the point mass `body` (at its c.m.): `v̇ = F/(m_lumped + m_added)`, the law of
/// [`state_derivative_into`] — its velocity rows, zero elsewhere. None for a rigid body
/// (its added mass is anisotropic: a force is not one column without its attitude).
pub fn point_force_input(model: &Model, body: usize, direction: &Vector3<f64>) -> Option<Vec<f64>> {
    let BodyDynamics::Point(p) = &model.bodies().get(body)?.dynamics else {
        return None;
    };
    let k = model.layout().body(body);
    let mut column = vec![0.0; model.layout().len()];
    for c in 0..3 {
        column[k + VELOCITY + c] = direction[c] / p.inertial_mass();
    }
    Some(column)
}

/// `f(X)` as a new vector.
pub fn state_derivative(model: &Model, damping: &ElementDamping, wind_speed: f64, x: &[f64]) -> Vec<f64> {
    let mut xdot = vec![0.0; x.len()];
    state_derivative_into(model, damping, wind_speed, x, &mut xdot, &mut Loads::default());
    xdot
}
