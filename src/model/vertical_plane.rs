//! A vertical plane through the origin at azimuth φ (counter-clockwise from +x seen from
//! above, NETWORK.md section 3.2): its normal m̂ = (−sin φ, cos φ, 0), its horizontal
//! in-plane direction l̂ = (cos φ, sin φ, 0) and the reflection S = I − 2m̂m̂ᵀ in it.

use nalgebra::{Matrix3, Vector3};

/// m̂ of the plane at azimuth `phi` [rad].
pub fn normal(phi: f64) -> Vector3<f64> {
    Vector3::new(-phi.sin(), phi.cos(), 0.0)
}

/// l̂ of the plane at azimuth `phi` [rad].
pub fn in_plane(phi: f64) -> Vector3<f64> {
    Vector3::new(phi.cos(), phi.sin(), 0.0)
}

/// S = I − 2m̂m̂ᵀ of the plane at azimuth `phi` [rad].
pub fn reflection(phi: f64) -> Matrix3<f64> {
    let m = normal(phi);
    Matrix3::identity() - 2.0 * m * m.transpose()
}
