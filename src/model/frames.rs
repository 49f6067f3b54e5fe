//! Frames and attitude (MODEL.md section 1).
//!
//! Inertial frame N: origin at the anchor, x and y horizontal, z up; the wind blows
//! toward −x. Body frame B: origin at the c.m., x to the nose, y to port, z up. Attitude
//! by Z-Y-X Euler angles (ψ yaw, θ pitch, φ roll): `R = Rz(ψ) Ry(θ) Rx(φ)` maps body
//! components to inertial ones. With y to port, **positive θ is nose-down**.

use nalgebra::{Matrix3, Rotation3, Vector3};

/// `R = Rz(ψ)·Ry(θ)·Rx(φ)`, body → inertial.
pub fn body_to_inertial(phi: f64, theta: f64, psi: f64) -> Matrix3<f64> {
    Rotation3::from_euler_angles(phi, theta, psi).into_inner()
}

/// Euler-angle rates (φ̇, θ̇, ψ̇) from body rates ω = (p, q, r):
/// `φ̇ = p + (q sinφ + r cosφ) tanθ`, `θ̇ = q cosφ − r sinφ`, `ψ̇ = (q sinφ + r cosφ)/cosθ`.
pub fn euler_rates(phi: f64, theta: f64, omega: &Vector3<f64>) -> Vector3<f64> {
    let (sp, cp) = phi.sin_cos();
    let (p, q, r) = (omega.x, omega.y, omega.z);
    let s = q * sp + r * cp;
    Vector3::new(p + s * theta.tan(), q * cp - r * sp, s / theta.cos())
}

/// The matrix E with `ω = E (φ̇, θ̇, ψ̇)`: the inverse of [`euler_rates`]. It also maps a
/// small Euler-angle increment to the body-frame rotation vector of that increment.
pub fn euler_to_body_rates(phi: f64, theta: f64) -> Matrix3<f64> {
    let (sp, cp) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    Matrix3::new(1.0, 0.0, -st, 0.0, cp, sp * ct, 0.0, -sp, cp * ct)
}

/// Roll about x by γ as a change of components (MODEL.md 5.4):
/// `Rx(γ) = [[1,0,0],[0,cos γ, sin γ],[0,−sin γ, cos γ]]` takes body components to a fin's
/// local components.
pub fn fin_local(gamma: f64) -> Matrix3<f64> {
    let (s, c) = gamma.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c)
}

/// `Ry(α) = [[cos α, 0, −sin α], [0, 1, 0], [sin α, 0, cos α]]` of MODEL.md 5.4, which
/// turns a (drag, 0, lift) triple from the flow's axes into the fin's local axes.
pub fn flow_to_fin(alpha: f64) -> Matrix3<f64> {
    let (s, c) = alpha.sin_cos();
    Matrix3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn rotation_is_zyx_and_theta_positive_is_nose_down() {
        let (phi, theta, psi) = (0.3, -0.2, 1.1);
        let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), phi);
        let ry = Rotation3::from_axis_angle(&Vector3::y_axis(), theta);
        let rz = Rotation3::from_axis_angle(&Vector3::z_axis(), psi);
        let expected = (rz * ry * rx).into_inner();
        assert_relative_eq!(body_to_inertial(phi, theta, psi), expected, epsilon = 1e-15);
        // Nose (body x) under θ = +10°: it must point below the horizon.
        let nose = body_to_inertial(0.0, 10f64.to_radians(), 0.0) * Vector3::x();
        assert!(nose.z < 0.0);
    }

    #[test]
    fn frame_round_trips() {
        let r = body_to_inertial(0.4, -0.7, 2.0);
        let v = Vector3::new(1.0, -2.0, 0.5);
        assert_relative_eq!(r.transpose() * (r * v), v, epsilon = 1e-14);
        let g = fin_local(0.7);
        assert_relative_eq!(g.transpose() * (g * v), v, epsilon = 1e-14);
        let e = euler_to_body_rates(0.4, -0.7);
        let rates = euler_rates(0.4, -0.7, &v);
        assert_relative_eq!(e * rates, v, epsilon = 1e-13);
    }

    #[test]
    fn euler_rates_match_the_rotation_derivative() {
        // Ṙ = R [ω]× : compare with a central difference of R along the Euler rates.
        let (phi, theta, psi) = (0.2, 0.3, -0.4);
        let omega = Vector3::new(0.05, -0.02, 0.03);
        let rates = euler_rates(phi, theta, &omega);
        let h = 1e-6;
        let rp = body_to_inertial(phi + h * rates.x, theta + h * rates.y, psi + h * rates.z);
        let rm = body_to_inertial(phi - h * rates.x, theta - h * rates.y, psi - h * rates.z);
        let rdot = (rp - rm) / (2.0 * h);
        let expected = body_to_inertial(phi, theta, psi) * omega.cross_matrix();
        assert_relative_eq!(rdot, expected, epsilon = 1e-9);
    }
}
