//! Hull aerodynamics of Jones & DeLaurier (thesis 2.5.4, MODEL.md section 5.3), body frame.
//!
//! With the body's air-relative velocity `V_a = (u, v, w)` (body components), `V = |V_a|`,
//! `q₀ = ½ρV²`, `α = acos(u/V)`, unit cross-flow `ĉ = (0, v, w)/sqrt(v² + w²)` and
//! `Δk = k₃ − k₁`:
//!
//! ```text
//! N      =  q₀ [ Δk η_k I₁ sin2α cos(α/2) + (Cd_c)_h J₁ sinα |sinα| ]
//! D      =  q₀ [ (Cd_h)₀ S_h cos²α − Δk η_k I₁ sin2α sin(α/2) ]
//! M_nose = −q₀ [ Δk η_k I₃ sin2α cos(α/2) + (Cd_c)_h J₂ sinα |sinα| ]
//! ```
//!
//! Force (fixed to body axes): `F_h = (−D, 0, 0) − N ĉ`; moment about the c.m.:
//! `M_h = r_nose × F_h − M_nose (x̂ × ĉ)` (N acting M_nose/N ahead of the nose, written
//! without dividing by N). Zero velocity or zero cross-flow: no load, never NaN.
//! The thesis' `cos(α/2)` in the drag is a typo (MODEL.md section 14): `sin(α/2)` here.

use nalgebra::Vector3;

use super::params::Hull;

/// Force [N] and moment about the c.m. [N·m], both body components.
pub fn hull_load(hull: &Hull, rho: f64, nose: &Vector3<f64>, v_air: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let speed = v_air.norm();
    if speed == 0.0 {
        return (Vector3::zeros(), Vector3::zeros());
    }
    let q0 = 0.5 * rho * speed * speed;
    let cross_speed = v_air.y.hypot(v_air.z);
    // α = acos(u/V), computed as atan2 so that it keeps full precision near 0 and π.
    let alpha = cross_speed.atan2(v_air.x);
    let (sin_a, cos_a) = alpha.sin_cos();
    let sin_2a = (2.0 * alpha).sin();
    let potential = hull.delta_k * hull.efficiency * sin_2a;
    let cross = hull.cross_flow_drag * sin_a * sin_a.abs();
    let drag = q0 * (hull.axial_drag * hull.reference_area * cos_a * cos_a - potential * hull.i1 * (alpha / 2.0).sin());
    if cross_speed == 0.0 {
        let force = Vector3::new(-drag, 0.0, 0.0);
        return (force, nose.cross(&force));
    }
    let c_hat = Vector3::new(0.0, v_air.y, v_air.z) / cross_speed;
    let normal = q0 * (potential * hull.i1 * (alpha / 2.0).cos() + cross * hull.j1);
    let m_nose = -q0 * (potential * hull.i3 * (alpha / 2.0).cos() + cross * hull.j2);
    let force = Vector3::new(-drag, 0.0, 0.0) - normal * c_hat;
    let moment = nose.cross(&force) - m_nose * Vector3::x().cross(&c_hat);
    (force, moment)
}
