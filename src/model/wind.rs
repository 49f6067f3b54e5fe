//! Steady wind (MODEL.md section 3): `w(z) = (−U(z), 0, 0)` in the inertial frame.
//!
//! `uniform`: U(z) = U. `power_law`: U(z) = U_ref (z/z_ref)^p for z > 0 and 0 at or below
//! the ground, where U_ref is the wind speed given to the command.

use nalgebra::Vector3;

use super::case::WindSpec;

/// The largest reference wind speed [m/s]: the aerodynamic laws are incompressible, which
/// holds to about Mach 0.3 (≈ 100 m/s at sea level); beyond it every result would be
/// outside the model.
pub const MAX_WIND_SPEED: f64 = 100.0;

/// A reference wind speed the model accepts: finite and in [0, [`MAX_WIND_SPEED`]] m/s.
pub fn is_valid_wind_speed(u: f64) -> bool {
    (0.0..=MAX_WIND_SPEED).contains(&u)
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WindProfile {
    Uniform,
    PowerLaw { reference_height: f64, exponent: f64 },
}

impl From<&WindSpec> for WindProfile {
    fn from(spec: &WindSpec) -> Self {
        match *spec {
            WindSpec::Uniform {} => Self::Uniform,
            WindSpec::PowerLaw {
                reference_height,
                exponent,
            } => Self::PowerLaw {
                reference_height,
                exponent,
            },
        }
    }
}

impl WindProfile {
    /// Wind speed U(z) [m/s] for the reference speed `u_ref`.
    pub fn speed(&self, u_ref: f64, z: f64) -> f64 {
        match *self {
            Self::Uniform => u_ref,
            Self::PowerLaw {
                reference_height,
                exponent,
            } => {
                if z <= 0.0 {
                    0.0
                } else {
                    u_ref * (z / reference_height).powf(exponent)
                }
            }
        }
    }

    /// Does U(z) change with height (so that the trim must follow the aerostat's height)?
    pub fn varies_with_height(&self) -> bool {
        matches!(*self, Self::PowerLaw { exponent, .. } if exponent != 0.0)
    }

    /// dw/dz, inertial components [1/s].
    pub fn gradient(&self, u_ref: f64, z: f64) -> Vector3<f64> {
        match *self {
            Self::Uniform => Vector3::zeros(),
            Self::PowerLaw { exponent, .. } => {
                if z <= 0.0 {
                    Vector3::zeros()
                } else {
                    Vector3::new(-exponent * self.speed(u_ref, z) / z, 0.0, 0.0)
                }
            }
        }
    }

    /// Wind velocity w(z), inertial components [m/s].
    pub fn velocity(&self, u_ref: f64, z: f64) -> Vector3<f64> {
        Vector3::new(-self.speed(u_ref, z), 0.0, 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn profiles() {
        assert_eq!(WindProfile::Uniform.velocity(7.0, 123.0), Vector3::new(-7.0, 0.0, 0.0));
        let p = WindProfile::PowerLaw {
            reference_height: 10.0,
            exponent: 0.5,
        };
        assert!((p.speed(4.0, 40.0) - 8.0).abs() < 1e-12);
        assert_eq!(p.speed(4.0, 0.0), 0.0);
        assert_eq!(p.speed(4.0, -1.0), 0.0);
        let h = 1e-4;
        let fd = (p.velocity(4.0, 40.0 + h) - p.velocity(4.0, 40.0 - h)) / (2.0 * h);
        assert!((fd - p.gradient(4.0, 40.0)).norm() < 1e-8);
    }
}
