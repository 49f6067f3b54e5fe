//! Zero-wind pitch from the attachment point (thesis eq. 2.9, MODEL.md section 2).
//!
//! Moments about the c.m. at zero wind, with the tether pulling straight down on the
//! attachment point `(x_l, 0, z_l)` with force `F_lz` and buoyancy `F_b` up at
//! `(x_b, 0, z_b)` (weight acts at the c.m. and has no moment):
//!
//! ```text
//! tan θ₀ = (F_b x_b − F_lz x_l) / (F_lz z_l − F_b z_b)
//! ```
//!
//! θ positive nose-down. The tool solves x_l with the model's own pull
//! `F_lz = F_b − m_a g` so that its zero-wind trim is exactly θ₀.

/// θ₀ [rad] for attachment `(x_l, z_l)`, buoyancy `f_b` at `(x_b, z_b)`, pull `f_lz`.
pub fn zero_wind_pitch(x_l: f64, z_l: f64, f_b: f64, x_b: f64, z_b: f64, f_lz: f64) -> f64 {
    ((f_b * x_b - f_lz * x_l) / (f_lz * z_l - f_b * z_b)).atan()
}

/// x_l [m] that gives zero-wind pitch `theta0` [rad] (eq. 2.9 solved for x_l).
pub fn attachment_x_for_pitch(theta0: f64, z_l: f64, f_b: f64, x_b: f64, z_b: f64, f_lz: f64) -> f64 {
    (f_b * x_b - theta0.tan() * (f_lz * z_l - f_b * z_b)) / f_lz
}

#[cfg(test)]
mod tests {
    use super::*;

    /// MODEL.md section 2: θ₀ = −4°, z_l = −11 m with the thesis' pull F_lz = 2749.7 N
    /// gives x_l = 0.764 m (quoted to 1 mm, hence the 5e-4 m tolerance).
    #[test]
    fn thesis_attachment_point() {
        let x_l = attachment_x_for_pitch((-4f64).to_radians(), -11.0, 6260.7, 0.710, 0.524, 2749.7);
        assert!((x_l - 0.764).abs() < 5e-4, "x_l = {x_l}");
        let back = zero_wind_pitch(x_l, -11.0, 6260.7, 0.710, 0.524, 2749.7);
        assert!((back - (-4f64).to_radians()).abs() < 1e-14);
    }
}
