//! The aerostat's pitch balance at a trim (MODEL.md sections 2 and 7).
//!
//! At a static equilibrium the tether's force on the aerostat is exactly minus the sum F
//! of all its other loads (gravity, buoyancy, hull, fins), applied at the attachment
//! point r₁. So the trim pitch solves a scalar equation in θ alone, for a given c.m.
//! height (the wind there):
//!
//! ```text
//! G(θ) = [ M(θ) + r₁ × (−F(θ)) ]_y = 0        (body frame, N·m)
//! ```
//!
//! At zero wind this is eq. 2.9. A statically stable root has dG/dθ < 0 (a nose-down
//! perturbation meets a nose-up moment); the search starts at a seed (eq. 2.9, or the
//! previous trim) and brackets the nearest sign change, preferring a stable root.

use nalgebra::Vector3;

use crate::model::frames::body_to_inertial;
use crate::model::loads::{aerostat_loads, Pose};
use crate::model::Model;

/// Pitch moment G(θ) [N·m] at c.m. position `position` in wind `wind_speed`.
pub fn pitch_balance(model: &Model, wind_speed: f64, position: &Vector3<f64>, theta: f64) -> f64 {
    let pose = Pose {
        position: *position,
        velocity: Vector3::zeros(),
        euler: Vector3::new(0.0, theta, 0.0),
        omega: Vector3::zeros(),
        rotation: body_to_inertial(0.0, theta, 0.0),
    };
    let loads = aerostat_loads(model, wind_speed, &pose);
    (loads.moment + model.aerostat.attachment.cross(&(-loads.force))).y
}

/// Largest |θ| the search goes to [rad]: 80°, short of the Euler singularity at 90°.
const THETA_LIMIT: f64 = 80.0 * std::f64::consts::PI / 180.0;

/// Root of G near `seed` [rad], or `None` when there is no sign change within ±80°.
pub fn trim_pitch(model: &Model, wind_speed: f64, position: &Vector3<f64>, seed: f64) -> Option<f64> {
    let g = |t: f64| pitch_balance(model, wind_speed, position, t);
    let g0 = g(seed);
    if g0 == 0.0 {
        return Some(seed);
    }
    // Expand outward on both sides; a stable root lies above the seed when G > 0 there.
    let preferred = if g0 > 0.0 { 1.0 } else { -1.0 };
    let mut step = 1e-3;
    while step < 2.0 * THETA_LIMIT {
        for direction in [preferred, -preferred] {
            let t = seed + direction * step;
            if t.abs() > THETA_LIMIT {
                continue;
            }
            let gt = g(t);
            if gt.signum() != g0.signum() {
                let (lo, hi) = if direction > 0.0 { (seed, t) } else { (t, seed) };
                return Some(bisect(&g, lo, hi));
            }
        }
        step *= 1.6;
    }
    None
}

/// Bisection to the last bit (G is cheap, and may have kinks at fin stall).
fn bisect(g: &dyn Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let g_lo = g(lo);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        let gm = g(mid);
        if gm == 0.0 {
            return mid;
        }
        if gm.signum() == g_lo.signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}
