//! Aerodynamic drag on a point mass: a sphere of diameter D (NETWORK.md sections 5.2, 5.3,
//! 6.2, 6.3), inertial frame, SI units.
//!
//! - Law: `F = −½ ρ C_D A |v_r| v_r` [N], with `A = π D²/4` [m²] and `v_r = ṗ − w(z)` the
//!   point's velocity relative to the air [m/s] (the model's wind at the point's height).
//! - `C_D` is a constant ([`DragLaw::Constant`]), or Morrison's correlation for a smooth
//!   sphere ([`DragLaw::Morrison`], [`morrison`]; F. A. Morrison, *An Introduction to Fluid
//!   Mechanics*, Cambridge University Press, 2013; NETWORK.md section 6.3) at
//!   `Re = |v_r| D/ν`, held at its `Re = 10⁶` value above 10⁶ (the correlation's range).
//! - Smoothness: `|v| v` is C¹. Under Morrison's law the force is written as
//!   `−½ ρ A (ν/D) (Re C_D) v_r`, and `Re C_D → 24` as `Re → 0` (Stokes drag), so the force
//!   is finite, continuous and C¹ at `v_r = 0` too: central differences at U = 0 work for
//!   both laws.
//!
//! Constructed through [`PointDrag::new`], which refuses a non-finite or non-positive
//! diameter, coefficient or viscosity.

use nalgebra::Vector3;

/// The Reynolds number above which Morrison's correlation is held constant [-].
pub const MORRISON_RE_MAX: f64 = 1e6;

/// How the drag coefficient is found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DragLaw {
    /// A constant C_D [-].
    Constant(f64),
    /// Morrison's C_D(Re), with the air's kinematic viscosity ν [m²/s].
    Morrison { kinematic_viscosity: f64 },
}

/// The drag of a sphere of diameter D (a payload, a spherical aerostat).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointDrag {
    diameter: f64,
    law: DragLaw,
}

/// A drag parameter that is not finite and positive.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("point drag: {field} = {value} must be finite and positive")]
pub struct PointDragError {
    pub field: &'static str,
    pub value: f64,
}

/// Re · C_D(Re) of Morrison's correlation, finite down to Re = 0 (where it is 24): the
/// third term's `x^−7.94/(1 + x^−8)` is written `x^0.06/(1 + x^8)`. For `0 ≤ re ≤ 10⁶`.
fn morrison_re_cd(re: f64) -> f64 {
    let a = re / 5.0;
    let x = re / 2.63e5;
    let y = re / 1e6;
    24.0 + 2.6 * re * a / (1.0 + a.powf(1.52))
        + 0.411 * re * x.powf(0.06) / (1.0 + x.powi(8))
        + 0.25 * re * y / (1.0 + y)
}

/// Morrison's drag coefficient of a smooth sphere at Reynolds number `re` > 0, held at its
/// value at [`MORRISON_RE_MAX`] above it:
///
/// `C_D = 24/Re + 2.6 (Re/5)/(1 + (Re/5)^1.52) + 0.411 (Re/2.63e5)^−7.94/(1 + (Re/2.63e5)^−8)
///        + 0.25 (Re/1e6)/(1 + Re/1e6)`.
pub fn morrison(re: f64) -> f64 {
    let re = re.min(MORRISON_RE_MAX);
    morrison_re_cd(re) / re
}

impl PointDrag {
    pub fn new(diameter: f64, law: DragLaw) -> Result<Self, PointDragError> {
        let check = |field, value: f64| {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else {
                Err(PointDragError { field, value })
            }
        };
        check("diameter", diameter)?;
        match law {
            DragLaw::Constant(cd) => check("drag_coefficient", cd)?,
            DragLaw::Morrison { kinematic_viscosity } => check("kinematic_viscosity", kinematic_viscosity)?,
        }
        Ok(Self { diameter, law })
    }

    /// D [m].
    pub fn diameter(&self) -> f64 {
        self.diameter
    }

    pub fn law(&self) -> DragLaw {
        self.law
    }

    /// A = π D²/4 [m²].
    pub fn area(&self) -> f64 {
        std::f64::consts::PI * self.diameter * self.diameter / 4.0
    }

    /// C_D at the air speed `speed` = |v_r| [m/s] (> 0 for Morrison's law).
    pub fn coefficient(&self, speed: f64) -> f64 {
        match self.law {
            DragLaw::Constant(cd) => cd,
            DragLaw::Morrison { kinematic_viscosity } => morrison(speed * self.diameter / kinematic_viscosity),
        }
    }

    /// The drag force [N] at the air-relative velocity `v_r` [m/s], inertial.
    pub fn force(&self, rho: f64, v_r: &Vector3<f64>) -> Vector3<f64> {
        let half_rho_a = 0.5 * rho * self.area();
        match self.law {
            DragLaw::Constant(cd) => -half_rho_a * cd * v_r.norm() * v_r,
            DragLaw::Morrison { kinematic_viscosity } => {
                let nu = kinematic_viscosity;
                let re = v_r.norm() * self.diameter / nu;
                // Re C_D, with C_D held above the correlation's range.
                let re_cd = if re <= MORRISON_RE_MAX {
                    morrison_re_cd(re)
                } else {
                    re * morrison(MORRISON_RE_MAX)
                };
                -half_rho_a * (nu / self.diameter) * re_cd * v_r
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    /// The printed formula evaluated independently (python3, the formula as NETWORK.md
    /// section 6.3 prints it, `24/Re + …`): these digits are its output, to 1e-13 relative
    /// (the reordered evaluation here rounds differently).
    #[test]
    fn morrison_against_independent_values() {
        let reference = [
            (0.1, 240.22115950498508),
            (1.0, 24.67292984918038),
            (100.0, 1.0381252789837834),
            (1e4, 0.39260172957727624),
            (2.63e5, 0.26677122925511054),
            (5e5, 0.09240070073485858),
            (1e6, 0.1295886614537276),
        ];
        for (re, cd) in reference {
            assert!(rel(morrison(re), cd) < 1e-13, "Re = {re}: {} vs {cd}", morrison(re));
        }
    }

    /// Held above 10⁶: continuous there, constant beyond.
    #[test]
    fn morrison_is_held_above_its_range() {
        let at = morrison(MORRISON_RE_MAX);
        assert!(rel(morrison(MORRISON_RE_MAX * (1.0 - 1e-9)), at) < 1e-8);
        assert_eq!(morrison(MORRISON_RE_MAX * (1.0 + 1e-9)), at);
        assert_eq!(morrison(9e6), at);
        // The force is continuous through Re = 10⁶ as well.
        let d = PointDrag::new(
            6.57,
            DragLaw::Morrison {
                kinematic_viscosity: 1.46e-5,
            },
        )
        .unwrap();
        let speed = MORRISON_RE_MAX * 1.46e-5 / 6.57;
        let f = |s: f64| d.force(1.229, &Vector3::new(s, 0.0, 0.0)).x;
        assert!(rel(f(speed * (1.0 - 1e-10)), f(speed * (1.0 + 1e-10))) < 1e-9);
    }

    /// Constant C_D: the set-B sphere (D = 6.57 m, C_D = 0.15, A = 33.90 m²) at 6 m/s of
    /// relative air speed along (3, 4, 0)/5: |F| = ½ · 1.229 · 0.15 · 33.90 · 36 = 112.5 N
    /// (by hand: ½ρ = 0.6145; × 0.15 = 0.092175; A = π 6.57²/4 = 33.9016; × 0.092175 =
    /// 3.12488; × 36 = 112.496), opposite to v_r.
    #[test]
    fn constant_drag_against_a_hand_value() {
        let d = PointDrag::new(6.57, DragLaw::Constant(0.15)).unwrap();
        assert!((d.area() - 33.9016).abs() < 1e-4, "{}", d.area());
        let v = Vector3::new(3.6, 4.8, 0.0);
        let f = d.force(1.229, &v);
        assert!((f.norm() - 112.496).abs() < 1e-3, "{}", f.norm());
        assert!((f.normalize() + v.normalize()).norm() < 1e-15);
    }

    /// Morrison's law at v_r → 0 is Stokes drag, F = −3πρνD v_r, and it is finite at 0.
    #[test]
    fn morrison_drag_is_stokes_at_rest() {
        let (nu, diameter, rho) = (1.46e-5, 2.0, 1.229);
        let d = PointDrag::new(
            diameter,
            DragLaw::Morrison {
                kinematic_viscosity: nu,
            },
        )
        .unwrap();
        assert_eq!(d.force(rho, &Vector3::zeros()), Vector3::zeros());
        let v = Vector3::new(0.0, 0.0, 1e-12);
        let stokes = -3.0 * std::f64::consts::PI * rho * nu * diameter * v.z;
        assert!(rel(d.force(rho, &v).z, stokes) < 1e-4);
        // And equal to −½ρ C_D A |v| v away from 0.
        let v = Vector3::new(6.0, 0.0, 0.0);
        let expected = -0.5 * rho * d.coefficient(6.0) * d.area() * 36.0;
        assert!(rel(d.force(rho, &v).x, expected) < 1e-14);
    }

    #[test]
    fn bad_parameters_are_errors() {
        assert!(PointDrag::new(f64::NAN, DragLaw::Constant(0.2)).is_err());
        assert!(PointDrag::new(1.0, DragLaw::Constant(-0.2)).is_err());
        let e = PointDrag::new(
            1.0,
            DragLaw::Morrison {
                kinematic_viscosity: 0.0,
            },
        )
        .unwrap_err();
        assert_eq!(e.field, "kinematic_viscosity");
    }
}
