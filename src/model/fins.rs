//! Fin aerodynamics (thesis 2.5.2–2.5.3, MODEL.md section 5.4), body frame.
//!
//! For fin i at `r_i` with roll γ_i: local air-relative velocity `V_L = V_a + ω × r_i`
//! (body), local components `V_i = Rx(γ_i) V_L = (u_i, v_i, w_i)`, `α_i = atan2(w_i, u_i)`;
//!
//! ```text
//! C_L = C_Lα α_i  (|α_i| ≤ α_stall),   C_Lα α_stall sign(α_i) beyond (flat)
//! C_D = C_D0 + (C_Lα α_i)² / (π A e)
//! L = ½ρ A_f |V_i|² C_L,   D = ½ρ A_f |V_i|² C_D
//! F_i = Rx(γ_i)ᵀ Ry(α_i) (−D, 0, −L),   M_i = r_i × F_i
//! ```
//!
//! Drag opposes the local velocity, lift is normal to it in the fin's normal plane and
//! opposes the cross-flow. The law is meant for forward flow (|α_i| < 90°).

use nalgebra::Vector3;

use super::frames::{fin_local, flow_to_fin};
use super::params::Fin;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FinLoad {
    /// α_i [rad].
    pub alpha: f64,
    /// |α_i| beyond α_stall.
    pub stalled: bool,
    /// Force [N], body.
    pub force: Vector3<f64>,
    /// Moment about the c.m. [N·m], body.
    pub moment: Vector3<f64>,
}

pub fn fin_load(fin: &Fin, rho: f64, v_air: &Vector3<f64>, omega: &Vector3<f64>) -> FinLoad {
    let local = fin_local(fin.roll);
    let v_i = local * (v_air + omega.cross(&fin.position));
    let alpha = v_i.z.atan2(v_i.x);
    let stalled = alpha.abs() > fin.stall_angle;
    let c_l = if stalled {
        fin.lift_slope * fin.stall_angle * alpha.signum()
    } else {
        fin.lift_slope * alpha
    };
    let induced = (fin.lift_slope * alpha).powi(2) / (std::f64::consts::PI * fin.aspect_ratio * fin.oswald_efficiency);
    let c_d = fin.parasitic_drag + induced;
    let q_area = 0.5 * rho * fin.area * v_i.norm_squared();
    let force = local.transpose() * flow_to_fin(alpha) * Vector3::new(-q_area * c_d, 0.0, -q_area * c_l);
    FinLoad {
        alpha,
        stalled,
        force,
        moment: fin.position.cross(&force),
    }
}
