//! One tether element of the lumped-mass chain (MODEL.md section 4), inertial frame.
//!
//! - stretch `l = |r_top − r_bot|`, unit vector `t̂ = (r_top − r_bot)/l`;
//! - tension-only: `T = k (l − ℓ₀) + b l̇` for `l > ℓ₀`, else 0, with `k = E A_t/ℓ₀`
//!   (ℓ₀ = L/n, or L/n + ΔL on a winched line's bottom element: [`Tether::rest`]),
//!   `l̇ = t̂·(v_top − v_bot)`; b comes from [`ElementDamping`];
//! - drag, `F_n = −½ ρ C_dn d_t l' |v_n| v_n`, `F_t = −½ ρ C_dt π d_t l' |v_t| v_t`, with
//!   `v_t = (v_rel·t̂) t̂`, `v_n = v_rel − v_t`, lumped by the tether's [`DragLumping`]:
//!   - `element_mean` (the thesis): `v_rel = (v_top + v_bot)/2 − w(z_mid)` over the whole
//!     element, `l' = l`, half of the force to each end. On a sine shape the mean velocity
//!     of harmonic k is cos(kπ/2n) of the nodes', so the chain keeps only cos²(kπ/2n) of
//!     that harmonic's linearized drag damping;
//!   - `node` (lumped-mass mooring codes such as MoorDyn): each end's half-element,
//!     `l' = l/2`, from that end's own `v_rel = v_end − w(z_end)`, applied to that end. A
//!     free node so collects the drag of its tributary length (half of each adjacent
//!     element), the attachment point that of the top half-element; the linearized drag
//!     is diagonal over the nodes, like the lumped masses, and damps every harmonic as the
//!     continuum does.
//!
//!   With the tether at rest (the trim) in uniform wind both give the same forces.
//!
//! Forces in N. The element pulls its top end down the chain (`−T t̂`) and its bottom end
//! up (`+T t̂`).

use nalgebra::Vector3;

use super::case::{DampingRule, DragLumping};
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
    /// Aerodynamic drag on the whole element [N] (`drag_on_bottom + drag_on_top`).
    pub drag: Vector3<f64>,
    /// The part of the drag applied at the bottom end [N].
    pub drag_on_bottom: Vector3<f64>,
    /// The part of the drag applied at the top end [N].
    pub drag_on_top: Vector3<f64>,
    pub force_on_top: Vector3<f64>,
    pub force_on_bottom: Vector3<f64>,
}

/// The wind [m/s] at an element's bottom end, midpoint and top end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementWind {
    pub bottom: Vector3<f64>,
    pub mid: Vector3<f64>,
    pub top: Vector3<f64>,
}

impl ElementWind {
    /// One wind for the whole element (its ends included).
    pub fn uniform(w: Vector3<f64>) -> Self {
        Self {
            bottom: w,
            mid: w,
            top: w,
        }
    }
}

/// Drag [N] on a straight piece of tether of length `length` along `tangent`, moving at
/// `v_rel` relative to the air.
fn drag_force(tether: &Tether, rho: f64, length: f64, tangent: &Vector3<f64>, v_rel: &Vector3<f64>) -> Vector3<f64> {
    let v_t = tangent * v_rel.dot(tangent);
    let v_n = v_rel - v_t;
    let d = tether.diameter;
    -0.5 * rho * tether.normal_drag * d * length * v_n.norm() * v_n
        - 0.5 * rho * tether.tangential_drag * std::f64::consts::PI * d * length * v_t.norm() * v_t
}

/// Loads of one element, given its ends, its damping b [N·s/m], the wind at its midpoint
/// (taken for its ends too: see [`element_load_in`]) and the air density.
pub fn element_load(
    tether: &Tether,
    damping: f64,
    rho: f64,
    ends: (&Vector3<f64>, &Vector3<f64>),
    velocities: (&Vector3<f64>, &Vector3<f64>),
    wind_mid: &Vector3<f64>,
) -> ElementLoad {
    element_load_in(tether, damping, rho, ends, velocities, &ElementWind::uniform(*wind_mid))
}

/// Loads of one element, given its ends, its damping b [N·s/m], the wind at its ends and
/// midpoint, and the air density; the drag lumped by `tether.drag_lumping`.
pub fn element_load_in(
    tether: &Tether,
    damping: f64,
    rho: f64,
    ends: (&Vector3<f64>, &Vector3<f64>),
    velocities: (&Vector3<f64>, &Vector3<f64>),
    wind: &ElementWind,
) -> ElementLoad {
    let rest = (tether.element_length, tether.element_stiffness);
    element_load_rest(tether, rest, damping, rho, ends, velocities, wind)
}

/// [`element_load_in`] with the element's own rest length ℓ₀ [m] and stiffness k [N/m]
/// (`rest`, from [`Tether::rest`]: the bottom element of a winched line).
pub fn element_load_rest(
    tether: &Tether,
    (l0, stiffness): (f64, f64),
    damping: f64,
    rho: f64,
    (r_bot, r_top): (&Vector3<f64>, &Vector3<f64>),
    (v_bot, v_top): (&Vector3<f64>, &Vector3<f64>),
    wind: &ElementWind,
) -> ElementLoad {
    let chord = r_top - r_bot;
    let length = chord.norm();
    let tangent = if length > 0.0 { chord / length } else { Vector3::zeros() };
    let tension = if length > l0 {
        let stretch_rate = tangent.dot(&(v_top - v_bot));
        // Tension only: a fast-closing taut element cannot push.
        (stiffness * (length - l0) + damping * stretch_rate).max(0.0)
    } else {
        0.0
    };
    let (drag_on_bottom, drag_on_top) = match tether.drag_lumping {
        DragLumping::ElementMean => {
            let half = drag_force(tether, rho, length, &tangent, &((v_top + v_bot) / 2.0 - wind.mid)) / 2.0;
            (half, half)
        }
        DragLumping::Node => (
            drag_force(tether, rho, length / 2.0, &tangent, &(v_bot - wind.bottom)),
            drag_force(tether, rho, length / 2.0, &tangent, &(v_top - wind.top)),
        ),
    };
    ElementLoad {
        tension,
        length,
        tangent,
        drag: drag_on_bottom + drag_on_top,
        drag_on_bottom,
        drag_on_top,
        force_on_top: -tension * tangent + drag_on_top,
        force_on_bottom: tension * tangent + drag_on_bottom,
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

    /// Every line's rule, lines in model order, with the trim's element tensions of every
    /// line concatenated (the layout's element order).
    pub fn at_trim_of_lines(lines: &[super::topology::Line], gravity: f64, trim_tensions: &[f64]) -> Self {
        let mut start = 0;
        let mut out = Vec::with_capacity(trim_tensions.len());
        for line in lines {
            let n = line.elements();
            out.extend(Self::at_trim(&line.tether, gravity, &trim_tensions[start..start + n]).0);
            start += n;
        }
        Self(out)
    }

    /// The case's rule, with the element tensions of the trim.
    pub fn at_trim(tether: &Tether, gravity: f64, trim_tensions: &[f64]) -> Self {
        if let Some(b) = tether.constant_damping {
            return Self(vec![b; trim_tensions.len()]);
        }
        let zeta = tether.damping_ratio;
        let element_mass = tether.node_mass;
        Self(
            trim_tensions
                .iter()
                .enumerate()
                .map(|(i, &t)| (tether.stiffness(i + 1), t))
                .map(|(k, t)| match tether.damping_rule {
                    DampingRule::TrimTension => 2.0 * zeta * (k * t.max(0.0) / gravity).sqrt(),
                    DampingRule::ElementMass => 2.0 * zeta * (k * element_mass).sqrt(),
                    DampingRule::Moordyn => zeta * (k * element_mass).sqrt(),
                    DampingRule::KelvinVoigt => 2.0 * zeta * (tether.elements as f64 * k * t.max(0.0) / gravity).sqrt(),
                })
                .collect(),
        )
    }
}
