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
//! perturbation meets a nose-up moment). The search scans ±80° for every sign change,
//! bisects each, and takes the stable root nearest the seed (eq. 2.9, or the previous
//! trim) among those the caller accepts (the aerostat must still be pulled up).

use nalgebra::Vector3;

use crate::model::loads::{aerostat_loads, Pose};
use crate::model::Model;

/// Pitch moment G(θ) [N·m] at c.m. position `position` in wind `wind_speed`.
pub fn pitch_balance(model: &Model, wind_speed: f64, position: &Vector3<f64>, theta: f64) -> f64 {
    let pose = Pose::at_rest(*position, theta);
    let loads = aerostat_loads(model, wind_speed, &pose);
    (loads.moment + model.aerostat().attachment.cross(&(-loads.force))).y
}

/// Largest |θ| the search goes to [rad]: 80°, short of the Euler singularity at 90°.
const THETA_LIMIT: f64 = 80.0 * std::f64::consts::PI / 180.0;

/// Grid of the root scan [rad]: 0.25°.
const SCAN_STEP: f64 = 0.25 * std::f64::consts::PI / 180.0;

/// Every root of G in ±80°, each with whether it is statically stable (dG/dθ < 0).
pub fn pitch_roots(model: &Model, wind_speed: f64, position: &Vector3<f64>) -> Vec<(f64, bool)> {
    let g = |t: f64| pitch_balance(model, wind_speed, position, t);
    let steps = (2.0 * THETA_LIMIT / SCAN_STEP).round() as usize;
    let mut roots = vec![];
    let mut t0 = -THETA_LIMIT;
    let mut g0 = g(t0);
    for k in 1..=steps {
        let t1 = -THETA_LIMIT + k as f64 * SCAN_STEP;
        let g1 = g(t1);
        if g0 == 0.0 || g0.signum() != g1.signum() {
            roots.push((bisect(&g, t0, t1), g0 > g1));
        }
        (t0, g0) = (t1, g1);
    }
    roots
}

/// The trim pitch: among the statically stable roots of G within ±80° that `accept`
/// (e.g. a positive net vertical force), the one nearest `seed`; `None` when there is none.
pub fn trim_pitch(
    model: &Model,
    wind_speed: f64,
    position: &Vector3<f64>,
    seed: f64,
    accept: &dyn Fn(f64) -> bool,
) -> Option<f64> {
    pitch_roots(model, wind_speed, position)
        .into_iter()
        .filter(|&(t, stable)| stable && accept(t))
        .map(|(t, _)| t)
        .min_by(|a, b| (a - seed).abs().total_cmp(&(b - seed).abs()))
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
