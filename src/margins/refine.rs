//! The zero crossing of the crossing mode's growth rate σ = Re λ [1/s] along a margin's
//! parameter (κ [-] or τ_L [s]), after the verdict's bisection ([`super::bisect`]).
//!
//! The verdict changes where a mode leaves the neutral band (σ > `settings.modes.neutral_rate`
//! or its finite-difference uncertainty), not at σ = 0; and the bisection stops at a
//! relative width of [`super::bisect::RELATIVE_TOLERANCE`]. The margin proper is where the
//! crossing mode's eigenvalue is on the imaginary axis, which the loop transfer's
//! `det(I + κL(jω)) = 0` also finds (RESPONSE.md §10 check 8: agreement to 1e-6). So the
//! mode found failing at the bracket's unstable end is followed (in the same block, the
//! eigenvalue nearest to its last one) between the two checks at ∓1 % — one clearly
//! stable, one clearly unstable — and σ(v) = 0 is solved by the Illinois variant of
//! regula falsi until the bracket is [`ROOT_TOLERANCE`] wide (relative) or
//! |σ| ≤ [`SIGMA_TOLERANCE`]. Each iterate is a full trim + analysis.
//!
//! No root is claimed when the followed mode's σ does not change sign between the checks
//! (another mode crosses first, or the checks failed): the margin then stays the
//! bisection's midpoint ([`Refined::Unrefined`], with the reason).

use serde::Serialize;

use super::{MarginError, Point};

/// The root's bracket stops at this relative width.
pub const ROOT_TOLERANCE: f64 = 1e-10;
/// |σ| at which an iterate is the root [1/s].
pub const SIGMA_TOLERANCE: f64 = 1e-11;
/// Iterations at most (Illinois converges superlinearly: a handful suffice).
const MAX_ITERATIONS: usize = 40;

/// A mode of a point's spectrum: block, σ, ω_d (Im λ ≥ 0).
#[derive(Debug, Clone, PartialEq)]
pub struct Spectral {
    pub block: String,
    pub sigma: f64,
    pub omega_d: f64,
}

/// The outcome of the refinement.
#[derive(Debug, Clone, Serialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Refined {
    /// σ = 0 of the followed mode at `value`.
    Root {
        value: f64,
        /// σ of the followed mode at `value` [1/s].
        sigma: f64,
        /// Its ω_d there [rad/s].
        omega_d: f64,
        iterations: usize,
    },
    Unrefined {
        reason: String,
    },
}

/// The mode of `point` nearest to `target` in the same block.
pub fn follow<'a>(point: &'a Point, target: &Spectral) -> Option<&'a Spectral> {
    point
        .spectrum
        .iter()
        .filter(|m| m.block == target.block)
        .min_by(|a, b| {
            let d = |m: &Spectral| (m.sigma - target.sigma).hypot(m.omega_d - target.omega_d);
            d(a).total_cmp(&d(b))
        })
}

/// σ(v) = 0 for the mode `target` between the evaluated points `a` and `b` (see the module
/// doc); `evaluate` makes a point.
pub fn refine(
    target: &Spectral,
    a: &Point,
    b: &Point,
    evaluate: impl Fn(f64) -> Result<Point, MarginError>,
) -> Result<Refined, MarginError> {
    let unrefined = |reason: String| Ok(Refined::Unrefined { reason });
    let (Some(ma), Some(mb)) = (follow(a, target), follow(b, target)) else {
        return unrefined("the crossing mode is not in the checks' spectra".into());
    };
    let (mut xa, mut fa, mut xb, mut fb) = (a.value, ma.sigma, b.value, mb.sigma);
    if fa * fb > 0.0 {
        return unrefined(format!(
            "the crossing mode's σ has one sign at both checks ({fa:e} and {fb:e} 1/s)"
        ));
    }
    let mut last = if fa.abs() < fb.abs() { ma.clone() } else { mb.clone() };
    let mut side = 0i8;
    for iteration in 1..=MAX_ITERATIONS {
        let x = (xa * fb - xb * fa) / (fb - fa);
        if !x.is_finite() {
            return unrefined("the regula falsi step is not finite".into());
        }
        let p = evaluate(x)?;
        let Some(m) = follow(&p, &last) else {
            return unrefined("the crossing mode left the spectrum".into());
        };
        let f = m.sigma;
        last = m.clone();
        let done = f.abs() <= SIGMA_TOLERANCE || (xb - xa).abs() <= ROOT_TOLERANCE * x.abs().max(f64::MIN_POSITIVE);
        if done {
            return Ok(Refined::Root {
                value: x,
                sigma: f,
                omega_d: m.omega_d,
                iterations: iteration,
            });
        }
        if f * fb > 0.0 {
            xb = x;
            fb = f;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            xa = x;
            fa = f;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
    }
    unrefined(format!("no root to {ROOT_TOLERANCE:e} in {MAX_ITERATIONS} iterations"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(v: f64) -> Point {
        // A mode whose σ crosses zero at v = 1.3: σ = 0.25 (v − 1.3) + 0.4 (v − 1.3)².
        let d = v - 1.3;
        Point {
            value: v,
            stable: d < 0.0,
            failing: vec![],
            spectrum: vec![
                Spectral {
                    block: "sym".into(),
                    sigma: 0.25 * d + 0.4 * d * d,
                    omega_d: 5.6 + 0.1 * d,
                },
                Spectral {
                    block: "sym".into(),
                    sigma: -0.3,
                    omega_d: 2.0,
                },
                Spectral {
                    block: "anti".into(),
                    sigma: 0.0,
                    omega_d: 5.6,
                },
            ],
        }
    }

    #[test]
    fn finds_the_zero_of_the_followed_mode() {
        let target = Spectral {
            block: "sym".into(),
            sigma: 1e-5,
            omega_d: 5.6,
        };
        let r = refine(&target, &point(1.28), &point(1.32), |v| Ok(point(v))).unwrap();
        let Refined::Root { value, iterations, .. } = r else {
            panic!("{r:?}")
        };
        assert!((value - 1.3).abs() < 1e-9, "{value}");
        assert!(iterations < 15, "{iterations}");
    }

    #[test]
    fn says_why_when_the_mode_does_not_change_sign() {
        let target = Spectral {
            block: "sym".into(),
            sigma: 0.0,
            omega_d: 5.6,
        };
        let r = refine(&target, &point(1.31), &point(1.32), |v| Ok(point(v))).unwrap();
        assert!(matches!(r, Refined::Unrefined { .. }), "{r:?}");
    }
}
