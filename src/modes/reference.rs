//! Analytic reference periods: a buoyant mass on a string (MODEL.md section 12).
//!
//! With top tension T (the trim's; F_b − m_a g at zero wind), `m_x = m + k₁ρV`,
//! `m_y = m_z = m + k₃ρV`, tether mass `m_t = μL`:
//! - pendulum `ω = sqrt(T/(m L))` with m = m_x (longitudinal) or m_y (lateral);
//! - axial spring `ω = sqrt(E A_t/(m_z L))`;
//! - k-th transverse harmonic `ω_k = (kπ/L) sqrt(T/μ)`; the lumped chain's is lower by
//!   `sin(kπ/2n)/(kπ/2n)`;
//! - continuum: string fixed at the anchor with top mass M: `x tan x = m_t/M`,
//!   `ω = (x/L) c`, `c = sqrt(T/μ)` (transverse) or `sqrt(E A_t/μ)` (axial); the first
//!   root is the pendulum (or axial spring), the next ones the harmonics (just above kπ).
//!
//! The point-mass limit assumes no rotation and the zero-wind vertical tether; in wind it
//! is the quasi-static estimate with the trim tension.

use serde::Serialize;

use nalgebra::{Matrix3, Vector3};

use super::geometry::TrimGeometry;
use super::groups::Groups;
use crate::linearize::BlockKind;
use crate::model::Model;

/// Effective mass of the pitched body (aerostat mass m, not m_a) along inertial `d`.
fn mass_along(model: &Model, geometry: &TrimGeometry, d: &Vector3<f64>) -> f64 {
    let a = &model.aerostat();
    let body = Matrix3::from_diagonal(&a.added_mass.add_scalar(a.mass));
    let r = geometry.attitude(0).rotation;
    (d.transpose() * r * body * r.transpose() * d)[(0, 0)]
}

/// Reference periods [s] of one named mode.
#[derive(Debug, Clone, Serialize)]
pub struct Reference {
    pub block: BlockKind,
    pub mode: String,
    /// Section 12 point-mass (or ideal-string) formula.
    pub point_mass: f64,
    /// The same with the pitched aerostat's effective mass along the motion,
    /// `M = d̂ᵀ R M_e Rᵀ d̂` (pendulum and axial spring): the body's added mass is
    /// anisotropic, so at θ₀ = −7° the swing direction already carries 1.2 % of k₃ρV.
    pub point_mass_at_trim_attitude: Option<f64>,
    /// The same for the lumped chain of n elements (harmonics only).
    pub lumped_chain: Option<f64>,
    /// Heavy-spring estimate with M + m_t/3 (axial spring only).
    pub heavy_spring: Option<f64>,
    /// Root of `x tan x = m_t/M` (tether mass included).
    pub continuum: f64,
    pub formula: String,
}

/// k-th root (k = 0, 1, …) of `x tan x = c`, c > 0: in (kπ, kπ + π/2).
pub fn x_tan_x_root(c: f64, k: usize) -> f64 {
    let pi = std::f64::consts::PI;
    let (mut lo, mut hi) = (k as f64 * pi, k as f64 * pi + pi / 2.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if mid * mid.tan() < c {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Highest harmonic number listed.
pub const HARMONICS: usize = 3;

/// The references of the single tether (MODEL.md section 12); none for another topology,
/// whose modes these formulas do not describe.
pub fn references(model: &Model, top_tension: f64, geometry: &TrimGeometry) -> Vec<Reference> {
    if !Groups::of(model).single_tether {
        return vec![];
    }
    let a = &model.aerostat();
    let t = &model.tether();
    let tau = std::f64::consts::TAU;
    let pi = std::f64::consts::PI;
    let m_x = a.mass + a.added_mass.x;
    let m_y = a.mass + a.added_mass.y;
    let m_z = a.mass + a.added_mass.z;
    let l = t.length;
    let mu = t.linear_density;
    let m_t = mu * l;
    let c_transverse = (top_tension / mu).sqrt();
    let c_axial = (t.axial_stiffness / mu).sqrt();
    let n = t.elements as f64;
    let top = geometry.top_frame(0);
    let mut out = vec![];
    for (block, m, d) in [
        (BlockKind::Longitudinal, m_x, top[1]),
        (BlockKind::Lateral, m_y, top[2]),
    ] {
        out.push(Reference {
            block,
            mode: "pendulum".into(),
            point_mass: tau * (m * l / top_tension).sqrt(),
            point_mass_at_trim_attitude: Some(tau * (mass_along(model, geometry, &d) * l / top_tension).sqrt()),
            lumped_chain: None,
            heavy_spring: None,
            continuum: tau * l / (x_tan_x_root(m_t / m, 0) * c_transverse),
            formula: format!("2π sqrt(M L / T), M = {m:.1} kg, T = {top_tension:.1} N"),
        });
        for k in 1..=HARMONICS.min(t.elements.saturating_sub(1)) {
            let omega = k as f64 * pi / l * c_transverse;
            let x = k as f64 * pi / (2.0 * n);
            out.push(Reference {
                block,
                mode: format!("tether_harmonic_{k}"),
                point_mass: tau / omega,
                point_mass_at_trim_attitude: None,
                lumped_chain: Some(tau / (omega * x.sin() / x)),
                heavy_spring: None,
                continuum: tau * l / (x_tan_x_root(m_t / m, k) * c_transverse),
                formula: format!("2π / ((kπ/L) sqrt(T/μ)), k = {k}"),
            });
        }
    }
    out.push(Reference {
        block: BlockKind::Longitudinal,
        mode: "axial_spring".into(),
        point_mass: tau * (m_z * l / t.axial_stiffness).sqrt(),
        point_mass_at_trim_attitude: Some(tau * (mass_along(model, geometry, &top[0]) * l / t.axial_stiffness).sqrt()),
        lumped_chain: None,
        heavy_spring: Some(tau * ((m_z + m_t / 3.0) * l / t.axial_stiffness).sqrt()),
        continuum: tau * l / (x_tan_x_root(m_t / m_z, 0) * c_axial),
        formula: format!("2π sqrt(M L / (E A_t)), M = {m_z:.1} kg"),
    });
    out.push(Reference {
        block: BlockKind::Longitudinal,
        mode: "axial_harmonic_1".into(),
        point_mass: tau * l / (pi * c_axial),
        point_mass_at_trim_attitude: None,
        lumped_chain: None,
        heavy_spring: None,
        continuum: tau * l / (x_tan_x_root(m_t / m_z, 1) * c_axial),
        formula: "2π L / (π sqrt(E A_t/μ))".into(),
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_of_x_tan_x() {
        // Small c: x tan x ≈ x² + x⁴/3, so x ≈ sqrt(c)(1 − c/6) (pendulum);
        // large k: x → kπ + c/(kπ).
        let c = 1e-3;
        assert!((x_tan_x_root(c, 0) - c.sqrt() * (1.0 - c / 6.0)).abs() < 1e-8);
        let x2 = x_tan_x_root(c, 2);
        let pi = std::f64::consts::PI;
        assert!((x2 - (2.0 * pi + c / (2.0 * pi))).abs() < 1e-8);
        for k in 0..5 {
            let x = x_tan_x_root(0.7, k);
            assert!((x * x.tan() - 0.7).abs() < 1e-10);
        }
    }
}
