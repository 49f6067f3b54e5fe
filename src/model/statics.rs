//! Gravity and buoyancy on the aerostat (MODEL.md section 5.2), body frame.
//!
//! Weight `m_a g` down at the c.m. (no moment); buoyancy `F_b` up (inertial z) at the
//! centre of buoyancy `r_b`: `M = r_b × (Rᵀ F_b ẑ)`. N and N·m.

use nalgebra::{Matrix3, Vector3};

use super::params::Aerostat;

/// Body-frame force and moment about the c.m.; `rotation` is R (body → inertial).
pub fn gravity_buoyancy(aerostat: &Aerostat, gravity: f64, rotation: &Matrix3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let up_body = rotation.transpose() * Vector3::z();
    let buoyancy = aerostat.buoyancy * up_body;
    let weight = -aerostat.lumped_mass * gravity * up_body;
    (buoyancy + weight, aerostat.centre_of_buoyancy.cross(&buoyancy))
}
