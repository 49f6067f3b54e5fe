//! The wind frame W (NETWORK.md section 1): `û = (cos θ_w, sin θ_w, 0)` along the mean
//! wind (θ_w the azimuth it blows toward, counter-clockwise from +x), `v̂ = ẑ × û`
//! (cross-wind, to the left of the wind), `ŵ = ẑ`. Unit vectors, inertial components.

use nalgebra::Vector3;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindFrame {
    pub u: Vector3<f64>,
    pub v: Vector3<f64>,
    pub w: Vector3<f64>,
}

impl WindFrame {
    /// The frame of a wind blowing toward `theta_w` [rad].
    pub fn toward(theta_w: f64) -> Self {
        let (s, c) = theta_w.sin_cos();
        let u = Vector3::new(c, s, 0.0);
        let w = Vector3::z();
        Self { u, v: w.cross(&u), w }
    }

    /// Components (along, cross, up) of an inertial vector.
    pub fn components(&self, x: &Vector3<f64>) -> Vector3<f64> {
        Vector3::new(self.u.dot(x), self.v.dot(x), self.w.dot(x))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Right-handed and orthonormal; θ_w = 0 is N itself, θ_w = 90° has v̂ = −x.
    #[test]
    fn orthonormal_right_handed() {
        for deg in [0.0, 30.0, 90.0, 150.0, 300.0] {
            let f = WindFrame::toward(f64::to_radians(deg));
            assert!((f.u.cross(&f.v) - f.w).norm() < 1e-15);
            assert!(f.u.dot(&f.v).abs() < 1e-15 && (f.u.norm() - 1.0).abs() < 1e-15);
            assert!((f.components(&f.u) - Vector3::x()).norm() < 1e-15);
        }
        let f = WindFrame::toward(0.0);
        assert_eq!((f.u, f.v, f.w), (Vector3::x(), Vector3::y(), Vector3::z()));
        let f = WindFrame::toward(90f64.to_radians());
        assert!((f.v + Vector3::x()).norm() < 1e-15);
    }
}
