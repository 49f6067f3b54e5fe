//! Steady wind (MODEL.md section 3, NETWORK.md section 1): `w(z) = U(z) û` in the inertial
//! frame, û the horizontal unit vector the wind blows toward [m/s].
//!
//! `uniform`: U(z) = U. `power_law`: U(z) = U_ref (z/z_ref)^p for z > 0 and 0 at or below
//! the ground, where U_ref is the wind speed given to the command.
//!
//! Direction ([`Wind`]): MODEL.md's wind blows toward −x, û = (−1, 0, 0) exactly (the
//! default, [`Wind::from`] a profile); the network's blows toward the azimuth θ_w,
//! û = (cos θ_w, sin θ_w, 0) ([`Wind::toward_azimuth`]), MODEL.md's being θ_w = 180°.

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
            WindSpec::Uniform { .. } => Self::Uniform,
            WindSpec::PowerLaw {
                reference_height,
                exponent,
                ..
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

    /// dU/dz [1/s], or `None` where it is zero by the law's form (uniform, or at and below
    /// the ground).
    fn speed_gradient(&self, u_ref: f64, z: f64) -> Option<f64> {
        match *self {
            Self::PowerLaw { exponent, .. } if z > 0.0 => Some(exponent * self.speed(u_ref, z) / z),
            _ => None,
        }
    }
}

/// The mean wind of a model: a profile U(z) blowing toward a fixed horizontal unit vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wind {
    pub profile: WindProfile,
    /// û, the unit vector the wind blows toward, inertial.
    toward: Vector3<f64>,
}

impl From<WindProfile> for Wind {
    /// MODEL.md's wind: toward −x, û = (−1, 0, 0) exactly.
    fn from(profile: WindProfile) -> Self {
        Self {
            profile,
            toward: Vector3::new(-1.0, 0.0, 0.0),
        }
    }
}

impl Wind {
    /// The wind blowing toward the azimuth `theta_w` [rad] (counter-clockwise from +x seen
    /// from above): û = (cos θ_w, sin θ_w, 0).
    pub fn toward_azimuth(profile: WindProfile, theta_w: f64) -> Self {
        Self {
            profile,
            toward: Vector3::new(theta_w.cos(), theta_w.sin(), 0.0),
        }
    }

    /// û, the unit vector the wind blows toward, inertial.
    pub fn direction(&self) -> Vector3<f64> {
        self.toward
    }

    /// Wind speed U(z) [m/s] for the reference speed `u_ref`.
    pub fn speed(&self, u_ref: f64, z: f64) -> f64 {
        self.profile.speed(u_ref, z)
    }

    /// [`WindProfile::varies_with_height`].
    pub fn varies_with_height(&self) -> bool {
        self.profile.varies_with_height()
    }

    /// dw/dz, inertial components [1/s].
    pub fn gradient(&self, u_ref: f64, z: f64) -> Vector3<f64> {
        match self.profile.speed_gradient(u_ref, z) {
            Some(g) => self.toward * g,
            None => Vector3::zeros(),
        }
    }

    /// Wind velocity w(z), inertial components [m/s].
    pub fn velocity(&self, u_ref: f64, z: f64) -> Vector3<f64> {
        self.toward * self.speed(u_ref, z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn profiles() {
        assert_eq!(
            Wind::from(WindProfile::Uniform).velocity(7.0, 123.0),
            Vector3::new(-7.0, 0.0, 0.0)
        );
        let profile = WindProfile::PowerLaw {
            reference_height: 10.0,
            exponent: 0.5,
        };
        let p = Wind::from(profile);
        assert!((p.speed(4.0, 40.0) - 8.0).abs() < 1e-12);
        assert_eq!(p.speed(4.0, 0.0), 0.0);
        assert_eq!(p.speed(4.0, -1.0), 0.0);
        let h = 1e-4;
        let fd = (p.velocity(4.0, 40.0 + h) - p.velocity(4.0, 40.0 - h)) / (2.0 * h);
        assert!((fd - p.gradient(4.0, 40.0)).norm() < 1e-8);
    }

    /// Toward θ_w: the velocity and its gradient turn with û; θ_w = 90° blows toward +y.
    #[test]
    fn direction() {
        let profile = WindProfile::PowerLaw {
            reference_height: 10.0,
            exponent: 0.5,
        };
        let w = Wind::toward_azimuth(profile, 90f64.to_radians());
        let v = w.velocity(4.0, 40.0);
        assert!(v.x.abs() < 1e-15 && (v.y - 8.0).abs() < 1e-12 && v.z == 0.0, "{v:?}");
        let h = 1e-4;
        let fd = (w.velocity(4.0, 40.0 + h) - w.velocity(4.0, 40.0 - h)) / (2.0 * h);
        assert!((fd - w.gradient(4.0, 40.0)).norm() < 1e-8);
        assert!(w.gradient(4.0, 40.0).y > 0.0);
        assert_eq!(Wind::from(WindProfile::Uniform).gradient(4.0, 40.0), Vector3::zeros());
    }
}
