//! One tether element of the lumped-mass chain (MODEL.md section 4), inertial frame.
//!
//! - stretch `l = |r_top − r_bot|`, unit vector `t̂ = (r_top − r_bot)/l`;
//! - tension-only: `T = k (l − ℓ₀) + b l̇` for `l > ℓ₀`, else 0, with `k = E A_t/ℓ₀`,
//!   `l̇ = t̂·(v_top − v_bot)`; b comes from [`ElementDamping`];
//! - drag from the midpoint relative velocity `v_rel = (v_top + v_bot)/2 − w(z_mid)`:
//!   `F_n = −½ ρ C_dn d_t l |v_n| v_n`, `F_t = −½ ρ C_dt π d_t l |v_t| v_t`, half to each end.
//!
//! Forces in N. The element pulls its top end down the chain (`−T t̂`) and its bottom end
//! up (`+T t̂`).

use nalgebra::Vector3;

use super::case::DampingRule;
use super::params::Tether;

/// Loads of one element on its two end nodes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementLoad {
    /// T [N] (0 when slack).
    pub tension: f64,
    /// Stretched length l [m].
    pub length: f64,
    /// t̂, bottom → top (zero for a zero-length element).
    pub tangent: Vector3<f64>,
    /// Aerodynamic drag on the whole element [N].
    pub drag: Vector3<f64>,
    pub force_on_top: Vector3<f64>,
    pub force_on_bottom: Vector3<f64>,
}

/// Loads of one element, given its ends, its damping b [N·s/m], the wind at its midpoint
/// and the air density.
pub fn element_load(
    tether: &Tether,
    damping: f64,
    rho: f64,
    (r_bot, r_top): (&Vector3<f64>, &Vector3<f64>),
    (v_bot, v_top): (&Vector3<f64>, &Vector3<f64>),
    wind_mid: &Vector3<f64>,
) -> ElementLoad {
    let chord = r_top - r_bot;
    let length = chord.norm();
    let tangent = if length > 0.0 { chord / length } else { Vector3::zeros() };
    let l0 = tether.element_length;
    let tension = if length > l0 {
        let stretch_rate = tangent.dot(&(v_top - v_bot));
        // Tension only: a fast-closing taut element cannot push.
        (tether.element_stiffness * (length - l0) + damping * stretch_rate).max(0.0)
    } else {
        0.0
    };
    let v_rel = (v_top + v_bot) / 2.0 - wind_mid;
    let v_t = tangent * v_rel.dot(&tangent);
    let v_n = v_rel - v_t;
    let d = tether.diameter;
    let drag = -0.5 * rho * tether.normal_drag * d * length * v_n.norm() * v_n
        - 0.5 * rho * tether.tangential_drag * std::f64::consts::PI * d * length * v_t.norm() * v_t;
    ElementLoad {
        tension,
        length,
        tangent,
        drag,
        force_on_top: -tension * tangent + drag / 2.0,
        force_on_bottom: tension * tangent + drag / 2.0,
    }
}

/// Per-element damping coefficients b [N·s/m], fixed at the trim (MODEL.md section 4).
///
/// - `trim_tension`: `b = 2 ζ_t sqrt(k T_trim/g)` (the thesis: ζ_t measured on a hanging load);
/// - `element_mass`: `b = 2 ζ_t sqrt(k μ ℓ₀)`;
/// - `moordyn`: `b = ζ_t sqrt(k μ ℓ₀)` (a quarter of the segment mass as reference);
/// - `kelvin_voigt`: `b = 2 ζ_t sqrt(n k T_trim/g)` (material damping: b scales like k
///   with 1/ℓ₀, and the whole tether with its trim tension hanging has damping ratio ζ_t).
///
/// With the per-element rules the whole tether's axial damping ratio falls like 1/√n
/// (ζ_axial ≈ ζ_t sqrt(m_ref/(n M)) for top mass M): a discretization dependence the
/// thesis' rule carries; `kelvin_voigt` is free of it.
#[derive(Debug, Clone, PartialEq)]
pub struct ElementDamping(pub Vec<f64>);

impl ElementDamping {
    /// No damping: for static evaluations, where every stretch rate is zero anyway.
    pub fn none(elements: usize) -> Self {
        Self(vec![0.0; elements])
    }

    /// The case's rule, with the element tensions of the trim.
    pub fn at_trim(tether: &Tether, gravity: f64, trim_tensions: &[f64]) -> Self {
        let k = tether.element_stiffness;
        let zeta = tether.damping_ratio;
        let element_mass = tether.node_mass;
        Self(
            trim_tensions
                .iter()
                .map(|&t| match tether.damping_rule {
                    DampingRule::TrimTension => 2.0 * zeta * (k * t.max(0.0) / gravity).sqrt(),
                    DampingRule::ElementMass => 2.0 * zeta * (k * element_mass).sqrt(),
                    DampingRule::Moordyn => zeta * (k * element_mass).sqrt(),
                    DampingRule::KelvinVoigt => 2.0 * zeta * (tether.elements as f64 * k * t.max(0.0) / gravity).sqrt(),
                })
                .collect(),
        )
    }
}
