//! The payload quantities of a network case at one trim (NETWORK.md section 12): where P
//! is, its mean-wind offset from the focal point split into focal-plane errors, and its
//! static compliance ([`super::compliance`]).
//!
//! **Law** (section 12.1): `e = p − p_d` at P, with `p_d = R (sin θ_ze cos θ_az,
//! sin θ_ze sin θ_az, cos θ_ze)` and the focal line `n̂ = p_d/R`. Out of plane (defocus,
//! positive away from the reflector) `e_out = n̂ᵀe`; in plane `e_∥ = (I − n̂n̂ᵀ)e`, magnitude
//! `e_in = ‖e_∥‖`, components on `ê_az = ẑ × n̂/‖ẑ × n̂‖` and `ê_ze = ê_az × n̂`; at
//! θ_ze = 0 (ẑ × n̂ = 0) on the wind frame's û (for ê_ze) and v̂ (for ê_az) [choice of
//! section 12.1]. The 3-D error is `‖e‖`. With the passive lengths (section 4) the offset
//! is the mean-wind offset δp̄ of section 12.2; at zero wind it is the trim's tolerance.
//!
//! **Frame and units**: inertial axes N, metres; C in m/N.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::compliance::{payload_compliance, Compliance, ComplianceError};
use super::Analysis;
use crate::model::network::wind_frame::WindFrame;
use crate::model::network::{Geometry, Pointing};
use crate::model::{Case, Model};

/// The payload body's name in a network model.
pub const PAYLOAD: &str = "payload";

/// `‖ẑ × n̂‖` below this is the zenith (θ_ze = 0 to round-off): the focal basis is the wind
/// frame's.
pub const ZENITH_TOLERANCE: f64 = 1e-12;

/// Which axes the in-plane components are on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InPlaneBasis {
    /// ê_az, ê_ze of the pointing.
    Focal,
    /// û (for ê_ze), v̂ (for ê_az) of the wind frame: the pointing is the zenith.
    Wind,
}

/// The focal-plane errors of one offset `e` [m].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FocalError {
    /// e = p − p_d, inertial [m].
    pub vector: [f64; 3],
    /// e_in = ‖(I − n̂n̂ᵀ)e‖ [m].
    pub in_plane: f64,
    /// e_out = n̂ᵀe [m], positive away from the reflector.
    pub out_of_plane: f64,
    /// ê_azᵀe [m] (v̂ᵀe at the zenith).
    pub azimuthal: f64,
    /// ê_zeᵀe [m] (ûᵀe at the zenith).
    pub zenithal: f64,
    /// ‖e‖ [m].
    pub norm: f64,
    pub basis: InPlaneBasis,
}

impl FocalError {
    /// The errors of `e` for the focal line `n` (unit) and the wind frame `wind`.
    pub fn of(e: Vector3<f64>, n: Vector3<f64>, wind: &WindFrame) -> Self {
        let out_of_plane = n.dot(&e);
        let in_plane_vector = e - n * out_of_plane;
        let (e_az, e_ze, basis) = in_plane_axes(&n, wind);
        Self {
            vector: e.into(),
            in_plane: in_plane_vector.norm(),
            out_of_plane,
            azimuthal: e_az.dot(&e),
            zenithal: e_ze.dot(&e),
            norm: e.norm(),
            basis,
        }
    }
}

/// The in-plane axes (ê_az, ê_ze) of the focal line `n` (unit): `ê_az = ẑ × n̂/‖ẑ × n̂‖`,
/// `ê_ze = ê_az × n̂`; at the zenith the wind frame's v̂ and û (section 12.1's choice).
pub fn in_plane_axes(n: &Vector3<f64>, wind: &WindFrame) -> (Vector3<f64>, Vector3<f64>, InPlaneBasis) {
    let z_cross_n = Vector3::z().cross(n);
    if z_cross_n.norm() <= ZENITH_TOLERANCE {
        (wind.v, wind.u, InPlaneBasis::Wind)
    } else {
        let e_az = z_cross_n.normalize();
        (e_az, e_az.cross(n), InPlaneBasis::Focal)
    }
}

/// The focal frame of a network case: p_d, n̂ and the in-plane axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FocalFrame {
    pub desired_position: Vector3<f64>,
    pub normal: Vector3<f64>,
    pub azimuthal: Vector3<f64>,
    pub zenithal: Vector3<f64>,
    pub basis: InPlaneBasis,
}

/// The focal frame of a network case (None for the single tether).
pub fn focal_frame(case: &Case) -> Option<FocalFrame> {
    let n = case.network.as_ref()?;
    let geometry = Geometry {
        focal_length: n.focal_length,
        winch_radius: n.winch_radius,
    };
    let pointing = Pointing::from_degrees(n.zenith_deg, n.azimuth_deg);
    let normal = geometry.focal_line(&pointing);
    let wind = WindFrame::toward(case.environment.wind.direction_deg().unwrap_or(0.0).to_radians());
    let (azimuthal, zenithal, basis) = in_plane_axes(&normal, &wind);
    Some(FocalFrame {
        desired_position: geometry.desired_position(&pointing),
        normal,
        azimuthal,
        zenithal,
        basis,
    })
}

/// Where P is at a trim and how far it is from the focal point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PayloadState {
    /// p, inertial [m].
    pub position: [f64; 3],
    /// p_d [m].
    pub desired_position: [f64; 3],
    /// n̂ (unit).
    pub focal_line: [f64; 3],
    pub offset: FocalError,
}

/// The payload state of `a`, for a network case with a body named [`PAYLOAD`] (None for
/// any other case).
pub fn payload_state(case: &Case, a: &Analysis) -> Option<PayloadState> {
    let n = case.network.as_ref()?;
    let body = a.summary.bodies.iter().find(|b| b.name == PAYLOAD)?;
    let geometry = Geometry {
        focal_length: n.focal_length,
        winch_radius: n.winch_radius,
    };
    let pointing = Pointing::from_degrees(n.zenith_deg, n.azimuth_deg);
    let p_d = geometry.desired_position(&pointing);
    let focal = geometry.focal_line(&pointing);
    let wind = WindFrame::toward(case.environment.wind.direction_deg().unwrap_or(0.0).to_radians());
    let p = Vector3::from(body.position);
    Some(PayloadState {
        position: body.position,
        desired_position: p_d.into(),
        focal_line: focal.into(),
        offset: FocalError::of(p - p_d, focal, &wind),
    })
}

/// The payload's compliance at the analysis' trim (its element damping and the case's
/// linearization settings); None when the model has no body named [`PAYLOAD`].
pub fn payload_compliance_at(case: &Case, model: &Model, a: &Analysis) -> Option<Result<Compliance, ComplianceError>> {
    let body = model.bodies().iter().position(|b| b.name == PAYLOAD)?;
    Some(payload_compliance(
        model,
        &a.trim,
        &a.damping,
        &case.settings.linearize,
        body,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// At the zenith the in-plane components are on û, v̂; off it on ê_az, ê_ze, and
    /// e_in² + e_out² = ‖e‖² always.
    #[test]
    fn focal_errors() {
        let wind = WindFrame::toward(0.0);
        let e = Vector3::new(0.3, -0.2, 0.1);
        let f = FocalError::of(e, Vector3::z(), &wind);
        assert_eq!(f.basis, InPlaneBasis::Wind);
        assert_eq!((f.zenithal, f.azimuthal, f.out_of_plane), (0.3, -0.2, 0.1));
        assert!((f.in_plane - 0.3f64.hypot(0.2)).abs() < 1e-15);
        let g = Geometry {
            focal_length: 10.0,
            winch_radius: 20.0,
        };
        let n = g.focal_line(&Pointing::from_degrees(60.0, 30.0));
        let f = FocalError::of(e, n, &wind);
        assert_eq!(f.basis, InPlaneBasis::Focal);
        assert!((f.in_plane.powi(2) + f.out_of_plane.powi(2) - e.norm_squared()).abs() < 1e-15);
        assert!((f.azimuthal.hypot(f.zenithal) - f.in_plane).abs() < 1e-15);
        // ê_az = (−sin θ_az, cos θ_az, 0).
        let (s, c) = 30f64.to_radians().sin_cos();
        assert!((f.azimuthal - (-s * e.x + c * e.y)).abs() < 1e-15);
    }
}
