//! Right-hand side `Ẋ = f(X)` (MODEL.md sections 5.1 and 6).
//!
//! - free node i: `ṙ_i = v_i`, `v̇_i = F_i / (μ ℓ₀)` (inertial);
//! - aerostat translation, body components of the c.m.'s inertial acceleration:
//!   `inertial` form `M_e (Rᵀ r̈) = F_B`;
//!   `relative` form `M_e (Rᵀ r̈) = F_B + M_A (ω × v_r) − ω × (M_A v_r) + M_A Rᵀ (dw/dz) ż`,
//!   `v_r = V_a`; the last term (zero in uniform wind) comes from `v̇_r` in a wind that
//!   changes with height, which MODEL.md 5.1 leaves out;
//!   then `r̈ = R (Rᵀ r̈)`;
//! - rotation: `J ω̇ = M_B − ω × (J ω)`; Euler rates from [`euler_rates`];
//! - `freeze_rotation`: ω̇ = 0 and the Euler angles do not change (point-mass limit).
//!
//! [`state_derivative_into`] allocates nothing once its `loads` buffer has been used for
//! the same tether (tested with a counting allocator in `tests/allocation_free.rs`).

use nalgebra::Vector3;

use super::case::AddedMassForm;
use super::frames::euler_rates;
use super::loads::{loads_into, Loads};
use super::params::Model;
use super::state::{StateLayout, EULER, POSITION, RATES, VELOCITY};
use super::tether::ElementDamping;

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
    let layout = StateLayout::new(model.tether.elements);
    loads_into(model, damping, wind_speed, x, loads);
    let l = &*loads;
    let node_mass = model.tether.node_mass;
    for i in 1..model.tether.elements {
        let k = layout.node(i);
        let acc = l.node_forces[i - 1] / node_mass;
        for c in 0..3 {
            xdot[k + c] = x[k + 3 + c];
            xdot[k + 3 + c] = acc[c];
        }
    }
    let a = &model.aerostat;
    let pose = &l.pose;
    let mut force = l.aerostat_force;
    if a.added_mass_form == AddedMassForm::Relative {
        let v_r = l.aerostat.v_air;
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
            a.inertia_inverse * (l.aerostat_moment - w.cross(&(a.inertia * w))),
            euler_rates(pose.euler.x, pose.euler.y, &w),
        )
    };
    let b = layout.aerostat();
    for c in 0..3 {
        xdot[b + POSITION + c] = pose.velocity[c];
        xdot[b + VELOCITY + c] = acc[c];
        xdot[b + EULER + c] = euler_dot[c];
        xdot[b + RATES + c] = omega_dot[c];
    }
}

/// `f(X)` as a new vector.
pub fn state_derivative(model: &Model, damping: &ElementDamping, wind_speed: f64, x: &[f64]) -> Vec<f64> {
    let mut xdot = vec![0.0; x.len()];
    state_derivative_into(model, damping, wind_speed, x, &mut xdot, &mut Loads::default());
    xdot
}
